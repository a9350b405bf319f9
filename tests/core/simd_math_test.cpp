// Accuracy and special values of landergait/simd/simd_math.hpp, for 2, 4 and 8
// lanes. Each function is compared with
//  * glibc's double function (std::exp, ...): the ulp distance between the
//    two results, counted on the integer representation, must be <= 2;
//  * the x87 long double function (expl, ...; about 2^-11 double ulp
//    accurate): the error of the vector result in double ulps of the true
//    value must stay below 1 ulp.
// (glibc's tanh is itself up to 2.1 ulp off near |x| = 0.2 - 1, which is why
// tanh reaches 2 ulp from glibc while its true error stays below 0.57.)
// Results must also be bit-identical for 2, 4 and 8 lanes.
// over a few hundred thousand arguments per function: log-uniform over the
// whole double range plus dense sampling of the regions where these
// functions are hard to get right.
#include "landergait/simd/simd_math.hpp"

#include <gtest/gtest.h>
#ifdef LANDERGAIT_HAVE_SLEEF
#include <immintrin.h>
#include <sleef.h>
#endif

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace simd = landergait::simd;

typedef double v2d __attribute__((vector_size(16)));
typedef double v4d __attribute__((vector_size(32)));
typedef double v8d __attribute__((vector_size(64)));

static_assert(simd::detail::is_double_vector<v2d>::value);
static_assert(simd::detail::is_double_vector<v8d>::value);
static_assert(!simd::detail::is_double_vector<double>::value);
static_assert(!simd::detail::is_double_vector<double*>::value);
static_assert(!simd::detail::is_double_vector<std::vector<double>>::value);

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMin = std::numeric_limits<double>::min();         // smallest normal
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr double kMax = std::numeric_limits<double>::max();

// ---- ulp measures ----------------------------------------------------------

// Monotonic integer image of a double: consecutive doubles differ by 1, and
// +0 and -0 coincide.
int64_t ordered(double d) {
  int64_t i;
  std::memcpy(&i, &d, sizeof i);
  return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;
}

// Distance in ulps between two results; NaN matches only NaN.
uint64_t ulp_distance(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : UINT64_MAX;
  const int64_t ia = ordered(a), ib = ordered(b);
  return ia > ib ? static_cast<uint64_t>(ia) - static_cast<uint64_t>(ib)
                 : static_cast<uint64_t>(ib) - static_cast<uint64_t>(ia);
}

// Error of r in ulps of the true value ref (long double), counting the
// gradual underflow range in units of the smallest subnormal and results
// beyond DBL_MAX as correctly rounded when r is the infinity of that sign.
double ulp_error(double r, long double ref) {
  if (std::isnan(r) || std::isnan(ref)) return std::isnan(r) && std::isnan(ref) ? 0.0 : 1e300;
  const long double a = std::fabs(ref);
  const long double overflow = std::ldexp(2.0L, 1023) - std::ldexp(1.0L, 970);  // rounds to inf
  if (std::isinf(r)) {
    if (std::signbit(r) != std::signbit(ref)) return 1e300;
    if (a >= overflow) return 0.0;
    return static_cast<double>((std::ldexp(2.0L, 1023) - a) / std::ldexp(1.0L, 971));
  }
  int e = 0;
  std::frexp(a, &e);  // a = m 2^e, m in [0.5, 1)
  long double ulp = std::ldexp(1.0L, std::max(e - 53, -1074));
  if (e > 1024) ulp = std::ldexp(1.0L, 971);
  return static_cast<double>(std::fabs(static_cast<long double>(r) - ref) / ulp);
}

// ---- evaluation in lanes ---------------------------------------------------

template <class V> constexpr int lanes = static_cast<int>(sizeof(V) / sizeof(double));

// f applied to xs (and ys) W lanes at a time; lanes past the end get 1.0.
// f(x, r) stores its result in r (functions that return vectors by value
// would draw GCC's -Wpsabi note on targets without AVX).
template <class V, class F> std::vector<double> eval1(const std::vector<double>& xs, F f) {
  std::vector<double> out(xs.size());
  for (std::size_t i = 0; i < xs.size(); i += lanes<V>) {
    V x;
    for (int l = 0; l < lanes<V>; ++l) x[l] = i + l < xs.size() ? xs[i + l] : 1.0;
    V r;
    f(x, r);
    for (int l = 0; l < lanes<V> && i + l < xs.size(); ++l) out[i + l] = r[l];
  }
  return out;
}
template <class V, class F>
std::vector<double> eval2(const std::vector<double>& xs, const std::vector<double>& ys, F f) {
  std::vector<double> out(xs.size());
  for (std::size_t i = 0; i < xs.size(); i += lanes<V>) {
    V x, y;
    for (int l = 0; l < lanes<V>; ++l) {
      x[l] = i + l < xs.size() ? xs[i + l] : 1.0;
      y[l] = i + l < ys.size() ? ys[i + l] : 1.0;
    }
    V r;
    f(x, y, r);
    for (int l = 0; l < lanes<V> && i + l < xs.size(); ++l) out[i + l] = r[l];
  }
  return out;
}

struct Worst {
  uint64_t libm_ulps = 0;   // max distance to glibc
  double libm_x = 0, libm_y = 0;
  double true_ulps = 0;     // max error against long double
  double true_x = 0, true_y = 0;
  double normal_ulps = 0;   // the same, over results in the normal range
};

void account(Worst& w, double r, double libm, long double ref, double x, double y) {
  const uint64_t d = ulp_distance(r, libm);
  if (d > w.libm_ulps || (d == UINT64_MAX && w.libm_ulps != UINT64_MAX)) {
    w.libm_ulps = d; w.libm_x = x; w.libm_y = y;
  }
  const double e = ulp_error(r, ref);
  if (e > w.true_ulps) { w.true_ulps = e; w.true_x = x; w.true_y = y; }
  if (std::fabs(ref) >= kMin && std::fabs(ref) <= kMax && e > w.normal_ulps) w.normal_ulps = e;
}

void report(const char* fn, int width, const Worst& w, std::size_t n) {
  std::printf("  %-6s %d lanes, %zu args: max %llu ulp from glibc (at %.17g, %.17g), "
              "max %.3f ulp true error (at %.17g, %.17g), %.3f ulp for normal results\n",
              fn, width, n, static_cast<unsigned long long>(w.libm_ulps), w.libm_x, w.libm_y, w.true_ulps,
              w.true_x, w.true_y, w.normal_ulps);
}

// A lane's result does not depend on the batch width (bit for bit). Not
// with -mavx512f alone (no -mfma, no -mavx512vl): then GCC can contract
// a*b+c into an fma for zmm registers but not for xmm / ymm ones, so the
// 8-lane results differ in rounding (all are as accurate).
void expect_same_across_widths(const char* name, const std::vector<double> (&got)[3]) {
#if defined(__AVX512F__) && !defined(__FMA__)
  return;
#endif
  std::size_t differ = 0;
  for (std::size_t i = 0; i < got[0].size(); ++i)
    differ += std::memcmp(&got[0][i], &got[1][i], sizeof(double)) != 0 ||
              std::memcmp(&got[0][i], &got[2][i], sizeof(double)) != 0;
  EXPECT_EQ(differ, 0u) << name << ": results differ between 2, 4 and 8 lanes";
}

constexpr uint64_t kMaxUlpFromLibm = 2;  // the bound this header claims
constexpr double kMaxTrueUlps = 1.0;     // and its real accuracy

template <class VF, class LF, class RF>
void check1(const char* name, const std::vector<double>& xs, VF vf, LF libm, RF ref) {
  std::vector<double> want(xs.size());
  std::vector<long double> truth(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    want[i] = libm(xs[i]);
    truth[i] = ref(static_cast<long double>(xs[i]));
  }
  const std::vector<double> got[3] = {eval1<v2d>(xs, vf), eval1<v4d>(xs, vf), eval1<v8d>(xs, vf)};
  expect_same_across_widths(name, got);
  for (int k = 0; k < 3; ++k) {
    Worst w;
    for (std::size_t i = 0; i < xs.size(); ++i) account(w, got[k][i], want[i], truth[i], xs[i], 0.0);
    report(name, 2 << k, w, xs.size());
    EXPECT_LE(w.libm_ulps, kMaxUlpFromLibm) << name << ", " << (2 << k) << " lanes, x = " << w.libm_x;
    EXPECT_LT(w.true_ulps, kMaxTrueUlps) << name << ", " << (2 << k) << " lanes, x = " << w.true_x;
  }
}

template <class VF, class LF, class RF>
void check2(const char* name, const std::vector<double>& xs, const std::vector<double>& ys, VF vf, LF libm,
            RF ref) {
  std::vector<double> want(xs.size());
  std::vector<long double> truth(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    want[i] = libm(xs[i], ys[i]);
    truth[i] = ref(static_cast<long double>(xs[i]), static_cast<long double>(ys[i]));
  }
  const std::vector<double> got[3] = {eval2<v2d>(xs, ys, vf), eval2<v4d>(xs, ys, vf),
                                      eval2<v8d>(xs, ys, vf)};
  expect_same_across_widths(name, got);
  for (int k = 0; k < 3; ++k) {
    Worst w;
    for (std::size_t i = 0; i < xs.size(); ++i) account(w, got[k][i], want[i], truth[i], xs[i], ys[i]);
    report(name, 2 << k, w, xs.size());
    EXPECT_LE(w.libm_ulps, kMaxUlpFromLibm)
        << name << ", " << (2 << k) << " lanes, at " << w.libm_x << ", " << w.libm_y;
    EXPECT_LT(w.true_ulps, kMaxTrueUlps)
        << name << ", " << (2 << k) << " lanes, at " << w.true_x << ", " << w.true_y;
  }
}

// ---- argument generators ---------------------------------------------------

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(uint64_t seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  // log-uniform in [lo, hi], lo > 0
  double log_uniform(double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
  // log-uniform magnitude over [2^e0, 2^e1) by exponent, with every
  // mantissa equally likely (reaches the subnormals and DBL_MAX).
  double log_uniform2(int e0, int e1) {
    const int e = std::uniform_int_distribution<int>(e0, e1 - 1)(rng);
    return std::ldexp(uniform(1.0, 2.0), e);
  }
  double sign() { return (rng() & 1) ? -1.0 : 1.0; }
  // Any finite double with a random bit pattern.
  double bits() {
    for (;;) {
      const uint64_t b = rng();
      double d;
      std::memcpy(&d, &b, sizeof d);
      if (std::isfinite(d)) return d;
    }
  }
};

// ---- accuracy tests --------------------------------------------------------

std::vector<double> exp_arguments() {
  Gen g(1);
  std::vector<double> xs;
  for (int i = 0; i < 100000; ++i) xs.push_back(g.sign() * g.log_uniform(1e-300, 800.0));
  for (int i = 0; i < 100000; ++i) xs.push_back(g.uniform(-745.2, 709.8));
  for (int i = 0; i < 30000; ++i) xs.push_back(g.uniform(-1.0, 1.0));
  for (int i = 0; i < 30000; ++i) xs.push_back(g.uniform(700.0, 709.8));      // near overflow
  for (int i = 0; i < 10000; ++i) xs.push_back(g.uniform(709.78, 709.79));    // at the threshold
  for (int i = 0; i < 30000; ++i) xs.push_back(g.uniform(-745.2, -708.0));    // subnormal results
  for (int i = 0; i < 10000; ++i) xs.push_back(g.uniform(-745.14, -745.13));  // last subnormal
  for (int i = 0; i < 20000; ++i) {  // near the reduction boundaries (n + 1/2) ln2
    const double n = std::floor(g.uniform(-1070.0, 1020.0));
    xs.push_back((n + 0.5) * 0.6931471805599453 + g.uniform(-1e-9, 1e-9));
  }
  return xs;
}

TEST(SimdMath, ExpAccuracy) {
  const std::vector<double> xs = exp_arguments();
  check1("exp", xs, [](const auto& v, auto& r) { r = simd::exp(v); }, [](double x) { return std::exp(x); },
         [](long double x) { return std::exp(x); });
}

std::vector<double> log_arguments() {
  Gen g(2);
  std::vector<double> xs;
  for (int i = 0; i < 100000; ++i) xs.push_back(g.log_uniform2(-1074, 1024));  // incl. subnormals
  for (int i = 0; i < 60000; ++i) xs.push_back(g.uniform(0.5, 2.0));
  for (int i = 0; i < 60000; ++i) xs.push_back(1.0 + g.sign() * g.log_uniform(1e-16, 0.3));  // near 1
  for (int i = 0; i < 20000; ++i) xs.push_back(std::nextafter(1.0, 2.0 * (i % 2)) + i * 1e-16 * g.sign());
  for (int i = 0; i < 20000; ++i) {  // near the normalisation point sqrt(2)/2 in every binade
    xs.push_back(std::ldexp(0.70710678118654752 * (1.0 + g.uniform(-1e-12, 1e-12)), (i % 2046) - 1021));
  }
  for (int i = 0; i < 40000; ++i) xs.push_back(std::fabs(g.bits()));
  for (double& x : xs)
    if (x == 0.0) x = 1.0;
  return xs;
}

TEST(SimdMath, LogAccuracy) {
  const std::vector<double> xs = log_arguments();
  check1("log", xs, [](const auto& v, auto& r) { r = simd::log(v); }, [](double x) { return std::log(x); },
         [](long double x) { return std::log(x); });
}

std::vector<double> tanh_arguments() {
  Gen g(3);
  std::vector<double> xs;
  for (int i = 0; i < 100000; ++i) xs.push_back(g.log_uniform2(-1074, 5));  // up to 32
  for (int i = 0; i < 100000; ++i) xs.push_back(g.uniform(0.5, 1.0));       // the hard region
  for (int i = 0; i < 50000; ++i) xs.push_back(g.uniform(0.0, 0.6));
  for (int i = 0; i < 40000; ++i) xs.push_back(g.uniform(1.0, 20.0));
  for (int i = 0; i < 10000; ++i) xs.push_back(std::ldexp(g.uniform(0.9, 1.1), -28));  // switch to x
  for (int i = 0; i < 10000; ++i) xs.push_back(g.uniform(18.0, 21.0));                  // result -> 1
  for (int i = 0; i < 10000; ++i) xs.push_back(g.uniform(0.17, 0.18));  // 2x near ln2/2 (n: 0 -> 1)
  for (double& x : xs) x *= g.sign();
  return xs;
}

TEST(SimdMath, TanhAccuracy) {
  const std::vector<double> xs = tanh_arguments();
  check1("tanh", xs, [](const auto& v, auto& r) { r = simd::tanh(v); }, [](double x) { return std::tanh(x); },
         [](long double x) { return std::tanh(x); });
}

/// (y, x) pairs.
std::pair<std::vector<double>, std::vector<double>> atan2_arguments() {
  Gen g(4);
  std::vector<double> ys, xs;
  auto add = [&](double y, double x) {
    ys.push_back(g.sign() * y);  // every quadrant
    xs.push_back(g.sign() * x);
  };
  for (int i = 0; i < 100000; ++i) add(g.log_uniform2(-1074, 1024), g.log_uniform2(-1074, 1024));
  for (int i = 0; i < 60000; ++i) add(g.log_uniform(0.01, 100.0), g.log_uniform(0.01, 100.0));
  for (int i = 0; i < 40000; ++i) {  // near the axes, both ways
    const double x = g.log_uniform(1e-10, 1e10), y = x * g.log_uniform(1e-25, 1e-3);
    if (i % 2) add(y, x); else add(x, y);
  }
  for (int i = 0; i < 30000; ++i) {  // near the diagonals
    const double x = g.log_uniform(1e-5, 1e5);
    add(x * (1.0 + g.uniform(-1e-3, 1e-3)), x);
  }
  for (int i = 0; i < 30000; ++i) {  // around the reduction points |y/x| = 1/4, 11/16 and inverses
    const double x = g.log_uniform(1e-3, 1e3), c = (i % 2) ? 0.25 : 0.6875;
    if (i % 4 < 2) add(x * c * (1.0 + g.uniform(-1e-6, 1e-6)), x);
    else add(x, x * c * (1.0 + g.uniform(-1e-6, 1e-6)));
  }
  for (int i = 0; i < 20000; ++i) add(g.log_uniform2(-1074, -1000), g.log_uniform2(-1074, -1000));
  for (int i = 0; i < 20000; ++i) add(g.bits(), g.bits());
  return {ys, xs};
}

TEST(SimdMath, Atan2Accuracy) {
  const auto [ys, xs] = atan2_arguments();
  check2("atan2", ys, xs, [](const auto& y, const auto& x, auto& r) { r = simd::atan2(y, x); },
         [](double y, double x) { return std::atan2(y, x); },
         [](long double y, long double x) { return std::atan2(y, x); });
}

/// (x, y) pairs.
std::pair<std::vector<double>, std::vector<double>> pow_arguments() {
  Gen g(5);
  std::vector<double> xs, ys;
  auto add = [&](double x, double y) { xs.push_back(x); ys.push_back(y); };
  // x over the whole range, y so that |y log x| stays within the range of
  // exp (and a bit beyond: overflow and underflow)
  for (int i = 0; i < 100000; ++i) {
    const double x = g.log_uniform2(-1074, 1024);
    add(x, g.uniform(-1.0, 1.0) * 760.0 / std::fabs(std::log(x)));
  }
  for (int i = 0; i < 50000; ++i) {  // x near 1 with large |y|: log x must be accurate relatively
    const double x = 1.0 + g.sign() * g.log_uniform(1e-15, 1e-2);
    add(x, g.uniform(-1.0, 1.0) * 740.0 / std::fabs(std::log(x)));
  }
  for (int i = 0; i < 50000; ++i) add(g.uniform(0.5, 2.0), g.uniform(-60.0, 60.0));
  for (int i = 0; i < 40000; ++i) {  // results near overflow and in the subnormal range
    const double x = g.log_uniform(1e-300, 1e300);
    const double t = (i % 2) ? g.uniform(700.0, 709.8) : g.uniform(-745.1, -705.0);
    add(x, t / std::log(x));
  }
  for (int i = 0; i < 30000; ++i) add(g.log_uniform(1e-10, 1e10), g.sign() * g.log_uniform(1e-3, 30.0));
  for (int i = 0; i < 20000; ++i) {  // negative x with integer y
    add(-g.log_uniform(0.1, 10.0), std::floor(g.uniform(-300.0, 300.0)));
  }
  for (int i = 0; i < 10000; ++i) add(g.uniform(0.0, 1e3), std::floor(g.uniform(-8.0, 8.0)) * 0.5);
  return {xs, ys};
}

TEST(SimdMath, PowAccuracy) {
  const auto [xs, ys] = pow_arguments();
  check2("pow", xs, ys, [](const auto& x, const auto& y, auto& r) { r = simd::pow(x, y); },
         [](double x, double y) { return std::pow(x, y); },
         [](long double x, long double y) { return std::pow(x, y); });
}

std::vector<double> sqrt_arguments() {
  Gen g(6);
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, kDenorm, -kDenorm, kMin, kMax, kInf, -kInf, kNaN, 4.0};
  for (int i = 0; i < 100000; ++i) xs.push_back(g.bits());
  for (int i = 0; i < 20000; ++i) xs.push_back(g.log_uniform2(-1074, -1000));
  return xs;
}

TEST(SimdMath, SqrtAndAbsAreExact) {
  const std::vector<double> xs = sqrt_arguments();
  auto same_bits = [](double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
  };
  auto vsqrt = [](const auto& v, auto& r) { r = simd::sqrt(v); };
  auto vabs = [](const auto& v, auto& r) { r = simd::abs(v); };
  const std::vector<double> s[3] = {eval1<v2d>(xs, vsqrt), eval1<v4d>(xs, vsqrt), eval1<v8d>(xs, vsqrt)};
  const std::vector<double> a[3] = {eval1<v2d>(xs, vabs), eval1<v4d>(xs, vabs), eval1<v8d>(xs, vabs)};
  for (int k = 0; k < 3; ++k) {
    int bad_sqrt = 0, bad_abs = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      bad_sqrt += !same_bits(s[k][i], std::sqrt(xs[i]));
      bad_abs += !same_bits(a[k][i], std::fabs(xs[i]));
    }
    EXPECT_EQ(bad_sqrt, 0) << (2 << k) << " lanes";
    EXPECT_EQ(bad_abs, 0) << (2 << k) << " lanes";
  }
}

// ---- special values --------------------------------------------------------

// The results for these arguments are exact in glibc (zeros, infinities,
// NaN, exactly representable values), so they must match bit for bit
// (including the sign of zero; NaN matches any NaN).
void expect_same(const char* fn, int width, double got, double want, double x, double y = 0.0) {
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << fn << "(" << x << ", " << y << "), " << width << " lanes: " << got;
    return;
  }
  EXPECT_TRUE(std::memcmp(&got, &want, sizeof got) == 0)
      << fn << "(" << x << ", " << y << "), " << width << " lanes: got " << got << " (signbit "
      << std::signbit(got) << "), want " << want << " (signbit " << std::signbit(want) << ")";
}

template <class V, class F>
void special1(const char* fn, const std::vector<double>& xs, F vf, double (*libm)(double)) {
  const std::vector<double> got = eval1<V>(xs, vf);
  for (std::size_t i = 0; i < xs.size(); ++i) expect_same(fn, lanes<V>, got[i], libm(xs[i]), xs[i]);
}
template <class V, class F>
void special2(const char* fn, const std::vector<double>& xs, const std::vector<double>& ys, F vf,
              double (*libm)(double, double)) {
  const std::vector<double> got = eval2<V>(xs, ys, vf);
  for (std::size_t i = 0; i < xs.size(); ++i)
    expect_same(fn, lanes<V>, got[i], libm(xs[i], ys[i]), xs[i], ys[i]);
}

double libm_exp(double x) { return std::exp(x); }
double libm_log(double x) { return std::log(x); }
double libm_tanh(double x) { return std::tanh(x); }
double libm_atan2(double y, double x) { return std::atan2(y, x); }
double libm_pow(double x, double y) { return std::pow(x, y); }

template <class V> void all_specials() {
  special1<V>("exp",
              {-kInf, kInf, kNaN, -kNaN, 0.0, -0.0, 1000.0, -1000.0, 709.8, -745.2, 710.0, -746.0, 1e308,
               -1e308, kDenorm, -kDenorm, 1e-300, -1e-300, 1e-17, -1e-17, -745.13321910194122},
              [](const V& v, V& r) { r = simd::exp(v); }, &libm_exp);
  special1<V>("log",
              {0.0, -0.0, -1.0, -kDenorm, -kInf, kInf, kNaN, 1.0, 2.0, 0.5, 4.0, 1024.0,
               std::ldexp(1.0, -1074), std::ldexp(1.0, -1022), std::ldexp(1.0, 1023)},
              [](const V& v, V& r) { r = simd::log(v); }, &libm_log);
  special1<V>("tanh",
              {0.0, -0.0, kInf, -kInf, kNaN, 30.0, -30.0, 1e300, -1e300, 19.5, -19.5, kDenorm, -kDenorm,
               kMin, -kMin, 1e-20, -1e-20, 1e-10, -1e-10, std::ldexp(1.0, -29), -std::ldexp(1.0, -29)},
              [](const V& v, V& r) { r = simd::tanh(v); }, &libm_tanh);
  // atan2: every combination of signed zeros, finite values, infinities, NaN
  const double a[] = {0.0, -0.0, 1.0, -1.0, 3.0, -3.0, kDenorm, -kDenorm, kMax, -kMax, kInf, -kInf, kNaN};
  std::vector<double> ys, xs;
  for (double y : a)
    for (double x : a) { ys.push_back(y); xs.push_back(x); }
  special2<V>("atan2", ys, xs, [](const V& y, const V& x, V& r) { r = simd::atan2(y, x); },
              &libm_atan2);
  // pow: C99 Annex F cases
  const double px[] = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, kInf, -kInf, kNaN, 10.0, -8.0, kDenorm};
  const double py[] = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 0.5, -0.5, kInf, -kInf, kNaN,
                       1.0 / 3.0, 400.0, -400.0, 0x1p52 + 1.0, 0x1p53, -0x1p52 - 1.0, 1e300, -1e300, 1074.0};
  std::vector<double> bx, by;
  for (double x : px)
    for (double y : py) { bx.push_back(x); by.push_back(y); }
  // exact finite results
  const double ex[][2] = {{2.0, -1074.0}, {2.0, 1023.0}, {2.0, -1022.0}, {-2.0, 1023.0}, {3.0, 5.0},
                          {-3.0, 5.0}, {4.0, 0.5}, {0.25, -0.5}, {-0.5, 3.0}};
  for (const auto& p : ex) { bx.push_back(p[0]); by.push_back(p[1]); }
  special2<V>("pow", bx, by, [](const V& x, const V& y, V& r) { r = simd::pow(x, y); },
              &libm_pow);
}

TEST(SimdMath, SpecialValues2Lanes) { all_specials<v2d>(); }
TEST(SimdMath, SpecialValues4Lanes) { all_specials<v4d>(); }
TEST(SimdMath, SpecialValues8Lanes) { all_specials<v8d>(); }

// A NaN, infinity or special case in one lane does not disturb the others.
TEST(SimdMath, LanesAreIndependent) {
  const v4d x = {kNaN, 0.5, -kInf, 2.0};
  const v4d y = {1.0, 3.0, 2.0, kNaN};
  const v4d e = simd::exp(x), l = simd::log(x), t = simd::tanh(x), a = simd::atan2(y, x),
            p = simd::pow(x, y);
  EXPECT_LE(ulp_distance(e[1], std::exp(0.5)), 1u);
  EXPECT_LE(ulp_distance(e[3], std::exp(2.0)), 1u);
  EXPECT_LE(ulp_distance(l[1], std::log(0.5)), 1u);
  EXPECT_LE(ulp_distance(t[3], std::tanh(2.0)), 1u);
  EXPECT_LE(ulp_distance(a[1], std::atan2(3.0, 0.5)), 1u);
  EXPECT_LE(ulp_distance(p[1], std::pow(0.5, 3.0)), 1u);
  EXPECT_TRUE(std::isnan(p[3]));
  EXPECT_EQ(p[2], kInf);  // (-inf)^2
}

#ifdef LANDERGAIT_HAVE_SLEEF
// ---- SLEEF on the same arguments (issue 10: measured, benchmarks/README.md) ----
// SLEEF 3.5.1's 1-ulp functions (u10; sqrt: u05), its SSE2 (2 lanes) and
// AVX2 (4 lanes, when this CPU has AVX2 and FMA) builds, measured like
// simd_math above. The printed figures are the measurement
// (benchmarks/README.md); the bound asserted on normal results is SLEEF's
// documented one (1.0 ulp, sqrt 0.5 ulp) where SLEEF 3.5.1 meets it, and the
// measured deviation where it does not (exp near overflow, tanh at tiny x),
// so a different SLEEF shows up here.

// SLEEF's SSE2 builds over arrays (n a multiple of 2; y unused by the
// one-argument functions).
#define LANDERGAIT_SLEEF_SSE2_1(name, fn)                                          \
  void name(const double* x, const double*, double* r, std::size_t n) {           \
    for (std::size_t i = 0; i < n; i += 2) _mm_storeu_pd(r + i, fn(_mm_loadu_pd(x + i))); \
  }
#define LANDERGAIT_SLEEF_SSE2_2(name, fn)                                                              \
  void name(const double* x, const double* y, double* r, std::size_t n) {                            \
    for (std::size_t i = 0; i < n; i += 2) _mm_storeu_pd(r + i, fn(_mm_loadu_pd(x + i), _mm_loadu_pd(y + i))); \
  }
LANDERGAIT_SLEEF_SSE2_1(sleef_sse2_exp, Sleef_expd2_u10sse2)
LANDERGAIT_SLEEF_SSE2_1(sleef_sse2_log, Sleef_logd2_u10sse2)
LANDERGAIT_SLEEF_SSE2_1(sleef_sse2_tanh, Sleef_tanhd2_u10sse2)
LANDERGAIT_SLEEF_SSE2_1(sleef_sse2_sqrt, Sleef_sqrtd2_u05sse2)
LANDERGAIT_SLEEF_SSE2_2(sleef_sse2_atan2, Sleef_atan2d2_u10sse2)
LANDERGAIT_SLEEF_SSE2_2(sleef_sse2_pow, Sleef_powd2_u10sse2)
#undef LANDERGAIT_SLEEF_SSE2_1
#undef LANDERGAIT_SLEEF_SSE2_2

using SleefEval = void (*)(const double*, const double*, double*, std::size_t);
}  // namespace

// SLEEF's AVX2 builds, from a translation unit built for AVX2 (sleef_avx2.cpp).
namespace landergait::sleef_avx2 {
void exp(const double*, const double*, double*, std::size_t);
void log(const double*, const double*, double*, std::size_t);
void tanh(const double*, const double*, double*, std::size_t);
void sqrt(const double*, const double*, double*, std::size_t);
void atan2(const double*, const double*, double*, std::size_t);
void pow(const double*, const double*, double*, std::size_t);
}  // namespace landergait::sleef_avx2

namespace {
namespace sleef_avx2 = landergait::sleef_avx2;

bool cpu_has_avx2() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }

/// Worst errors of each SLEEF build over (xs, ys) (ys empty: one argument);
/// want and truth are glibc's and the long double results.
void measure_sleef(const char* name, const std::vector<double>& xs, const std::vector<double>& ys,
                   const std::vector<double>& want, const std::vector<long double>& truth, SleefEval sse2,
                   SleefEval avx2, double bound) {
  // Padded to whole vectors with 1.0.
  const std::size_t n = xs.size(), padded = (n + 3) / 4 * 4;
  std::vector<double> x(xs), y(ys.empty() ? xs : ys), r(padded);
  x.resize(padded, 1.0);
  y.resize(padded, 1.0);
  const std::pair<SleefEval, int> builds[2] = {{sse2, 2}, {avx2, 4}};
  for (const auto& [eval, width] : builds) {
    if (width == 4 && !cpu_has_avx2()) {
      std::printf("  SLEEF %-6s 4 lanes: not measured, this CPU has no AVX2 + FMA\n", name);
      continue;
    }
    eval(x.data(), y.data(), r.data(), padded);
    Worst w;
    for (std::size_t i = 0; i < n; ++i) account(w, r[i], want[i], truth[i], xs[i], ys.empty() ? 0.0 : ys[i]);
    std::printf("  SLEEF");
    report(name, width, w, n);
    EXPECT_LE(w.normal_ulps, bound) << "SLEEF " << name << ", " << width << " lanes";
  }
}

template <class LF, class RF>
void measure_sleef1(const char* name, const std::vector<double>& xs, SleefEval sse2, SleefEval avx2, LF libm, RF ref,
                    double bound) {
  std::vector<double> want(xs.size());
  std::vector<long double> truth(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    want[i] = libm(xs[i]);
    truth[i] = ref(static_cast<long double>(xs[i]));
  }
  measure_sleef(name, xs, {}, want, truth, sse2, avx2, bound);
}

template <class LF, class RF>
void measure_sleef2(const char* name, const std::vector<double>& xs, const std::vector<double>& ys, SleefEval sse2,
                    SleefEval avx2, LF libm, RF ref, double bound) {
  std::vector<double> want(xs.size());
  std::vector<long double> truth(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    want[i] = libm(xs[i], ys[i]);
    truth[i] = ref(static_cast<long double>(xs[i]), static_cast<long double>(ys[i]));
  }
  measure_sleef(name, xs, ys, want, truth, sse2, avx2, bound);
}

// SLEEF 3.5.1's exp returns inf from x = 709.78271114955758 on (measured by
// bisection), where the true value is finite up to 709.782712893384: the top
// 1.7e-6 of the range. Below it, its documented bound holds.
constexpr double kSleefExpInfinityFrom = 709.78271114955758;
TEST(SleefMath, ExpMeasured) {
  std::vector<double> below, above;
  for (double x : exp_arguments()) (x < kSleefExpInfinityFrom ? below : above).push_back(x);
  measure_sleef1("exp", below, sleef_sse2_exp, sleef_avx2::exp, [](double x) { return std::exp(x); },
                 [](long double x) { return std::exp(x); }, 1.0);
  ASSERT_FALSE(above.empty());
  const std::size_t n = above.size();
  above.resize((n + 1) / 2 * 2, above.back());
  std::vector<double> r(above.size());
  sleef_sse2_exp(above.data(), nullptr, r.data(), above.size());
  int infinite = 0, finite_in_glibc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(std::exp(above[i]));
    finite_in_glibc += finite;
    infinite += finite && std::isinf(r[i]);
  }
  std::printf("  SLEEF  exp    2 lanes: inf for %d of the %d arguments from %.17g on whose glibc result is finite\n",
              infinite, finite_in_glibc, kSleefExpInfinityFrom);
  EXPECT_GT(infinite, 0) << "SLEEF's exp no longer overflows early: measure it again (benchmarks/README.md)";
}
TEST(SleefMath, LogMeasured) {
  measure_sleef1("log", log_arguments(), sleef_sse2_log, sleef_avx2::log,
                 [](double x) { return std::log(x); }, [](long double x) { return std::log(x); }, 1.0);
}
TEST(SleefMath, TanhMeasured) {
  measure_sleef1("tanh", tanh_arguments(), sleef_sse2_tanh, sleef_avx2::tanh,
                 [](double x) { return std::tanh(x); }, [](long double x) { return std::tanh(x); },
                 1.001);  // measured: 1.0005 ulp at x = 1.24e-16 (documented: 1.0)
}
TEST(SleefMath, Atan2Measured) {
  const auto [ys, xs] = atan2_arguments();
  measure_sleef2("atan2", ys, xs, sleef_sse2_atan2, sleef_avx2::atan2,
                 [](double y, double x) { return std::atan2(y, x); },
                 [](long double y, long double x) { return std::atan2(y, x); }, 1.0);
}
TEST(SleefMath, PowMeasured) {
  const auto [xs, ys] = pow_arguments();
  measure_sleef2("pow", xs, ys, sleef_sse2_pow, sleef_avx2::pow,
                 [](double x, double y) { return std::pow(x, y); },
                 [](long double x, long double y) { return std::pow(x, y); }, 1.0);
}
TEST(SleefMath, SqrtMeasured) {
  measure_sleef1("sqrt", sqrt_arguments(), sleef_sse2_sqrt, sleef_avx2::sqrt,
                 [](double x) { return std::sqrt(x); }, [](long double x) { return std::sqrt(x); }, 0.5);
}
#endif  // LANDERGAIT_HAVE_SLEEF

}  // namespace
