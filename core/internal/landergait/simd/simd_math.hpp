#pragma once
// Accurate, branch-free elementary functions on GCC vector-extension lanes
// of doubles, for batching samples of a model across SIMD lanes:
//
//   typedef double v4d __attribute__((vector_size(32)));
//   v4d y = landergait::simd::exp(x);
//
// API (namespace landergait::simd; V is any GCC vector of doubles of 16,
// 32, 64, ... bytes, i.e. 2, 4, 8, ... lanes, deduced from the argument):
//   V exp(const V&)   V log(const V&)   V tanh(const V&)
//   V atan2(const V& y, const V& x)     V pow(const V& x, const V& y)
//   V sqrt(const V&)  V abs(const V&)
// Each lane gets what the glibc function gives for that lane's arguments,
// to within the accuracy below, special values included.
//
// How: lane-wise arithmetic, comparisons (integer masks -1/0 in a vector of
// long long of the same size) and selects only, so everything stays in
// SIMD registers. No branches on values, no table look-ups, no calls into
// libm. A vector wider than the target's registers is split into register-
// wide pieces first (two v2d per v4d on plain x86-64, two v4d per v8d with
// AVX2): GCC's own lowering of too-wide vectors turns selects into scalar
// code. Integer <-> double conversions use the 2^52 "shifter" bit tricks,
// not __builtin_convertvector: AVX2 has no 64-bit integer <-> double
// conversion, and GCC would scalarise it.
//
// Accuracy (tests/core/simd_math_test.cpp: several hundred thousand
// arguments per function over the whole double range and its hard regions,
// 2, 4 and 8 lanes, against glibc and against the x87 long double
// functions; the method of each function is described at it):
//              true error (ulp)           distance to glibc's double result
//   exp        < 0.62 (normal results)    <= 1 ulp
//   log        < 0.79                     <= 1 ulp
//   tanh       < 0.57                     <= 2 ulp (glibc's tanh itself is
//                                                   off by up to 2.1 ulp)
//   atan2      < 0.57                     <= 1 ulp
//   pow        < 0.54 (normal results)    <= 1 ulp
//   sqrt, abs  exact (sqrt correctly rounded)
// Results in the subnormal range are rounded twice (to 53 bits, then to
// the subnormal's precision), so there the error is < 0.75 ulp of the
// subnormal spacing. IEEE special values (signed zeros, infinities, NaN,
// overflow to inf, gradual underflow) follow C99 Annex F like glibc;
// subnormal arguments and results are handled, not flushed. errno and the
// floating-point exception flags are not maintained like libm's.
//
// Compile notes:
// * Do not build with -ffast-math (refused below): the algorithms rely on
//   IEEE rounding (error-free transformations such as 2Sum) and on NaN and
//   infinity semantics. They are written so that GCC's default
//   floating-point contraction (a*b+c -> fma, on in C++ with -mfma or
//   -mavx512f) cannot break them: wherever the exact error of a product is
//   needed it comes from an explicit fma when the target has one (and may
//   contract), and from a Dekker split otherwise (no fma, no contraction).
// * sqrt uses the SSE2 / AVX / AVX-512 sqrt intrinsics: without
//   -fno-math-errno (which the project does not use) GCC does not vectorise
//   a loop of __builtin_sqrt, because of errno. Other targets get that loop.
// * Everything is always_inline and lives in an inline namespace named
//   after the instruction set (abi_avx2_fma, abi_base, ...), so translation
//   units built with different -m flags never share a copy whose
//   instructions or vector calling convention differ.
// * -Wpsabi: see the end of this file.
#include <cstddef>
#include <type_traits>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define LANDERGAIT_SIMD_X86 1
#endif

// Hardware fma present (and so GCC may contract a*b+c into it).
#if defined(__FP_FAST_FMA) || defined(__FMA__) || defined(__AVX512F__) || defined(__FMA4__)
#define LANDERGAIT_SIMD_HAS_FMA 1
#endif

#if defined(__AVX512F__)
#define LANDERGAIT_SIMD_ABI abi_avx512f
#elif defined(__AVX2__) && defined(__FMA__)
#define LANDERGAIT_SIMD_ABI abi_avx2_fma
#elif defined(__AVX__) && defined(LANDERGAIT_SIMD_HAS_FMA)
#define LANDERGAIT_SIMD_ABI abi_avx_fma
#elif defined(__AVX2__)
#define LANDERGAIT_SIMD_ABI abi_avx2
#elif defined(__AVX__)
#define LANDERGAIT_SIMD_ABI abi_avx
#elif defined(LANDERGAIT_SIMD_HAS_FMA)
#define LANDERGAIT_SIMD_ABI abi_fma
#elif defined(__SSE4_1__)
#define LANDERGAIT_SIMD_ABI abi_sse41
#else
#define LANDERGAIT_SIMD_ABI abi_base
#endif

#if defined(__FAST_MATH__) && !defined(LANDERGAIT_SIMD_ALLOW_FAST_MATH)
#error "landergait/simd/simd_math.hpp needs IEEE arithmetic: do not compile it with -ffast-math"
#endif

#define LANDERGAIT_SIMD_INLINE inline __attribute__((always_inline))

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace landergait::simd {
inline namespace LANDERGAIT_SIMD_ABI {

namespace detail {

// ---------------------------------------------------------------------------
// Vector plumbing
// ---------------------------------------------------------------------------

template <class V, class = void> struct is_double_vector : std::false_type {};
template <class V>
struct is_double_vector<
    V, std::enable_if_t<!std::is_class_v<V> && !std::is_pointer_v<V> && !std::is_array_v<V> &&
                        !std::is_arithmetic_v<V> &&
                        std::is_same_v<std::decay_t<decltype(std::declval<V&>()[0])>, double> &&
                        sizeof(V) >= 16 && (sizeof(V) & (sizeof(V) - 1)) == 0>> : std::true_type {};

template <class V> struct traits {
  static constexpr int lanes = static_cast<int>(sizeof(V) / sizeof(double));
  typedef long long I __attribute__((vector_size(sizeof(V))));           // masks
  typedef unsigned long long U __attribute__((vector_size(sizeof(V))));  // bits
};
template <class V> using I = typename traits<V>::I;
template <class V> using U = typename traits<V>::U;

template <class V> using enable = std::enable_if_t<is_double_vector<V>::value, int>;

template <class V> LANDERGAIT_SIMD_INLINE U<V> bits(const V& v) { return (U<V>)v; }       // reinterpret
template <class V> LANDERGAIT_SIMD_INLINE V from_bits(const U<V>& u) { return (V)u; }     // reinterpret
template <class V> LANDERGAIT_SIMD_INLINE V splat(double c) { return V{} + c; }
template <class V> LANDERGAIT_SIMD_INLINE U<V> splat_u(unsigned long long c) { return U<V>{} + c; }

// m ? a : b per lane (m is a -1/0 lane mask from a comparison). Plain SSE2
// has no blend instruction, and there GCC 12 expands some vector `?:`
// (masks combined with integer operations) into per-lane branches, so
// that target gets the and / andnot / or form instead.
template <class V> LANDERGAIT_SIMD_INLINE V sel(const I<V>& m, const V& a, const V& b) {
#if defined(LANDERGAIT_SIMD_X86) && !defined(__SSE4_1__)
  const U<V> mu = (U<V>)m;
  return from_bits<V>((mu & bits(a)) | (~mu & bits(b)));
#else
  return m ? a : b;
#endif
}

// m ? c : 0 per lane (one and).
template <class V> LANDERGAIT_SIMD_INLINE V when(const I<V>& m, double c) {
  return from_bits<V>((U<V>)m & bits(splat<V>(c)));
}
// m1 ? c1 : m2 ? c2 : 0, for masks that are never both set.
template <class V> LANDERGAIT_SIMD_INLINE V pick(const I<V>& m1, double c1, const I<V>& m2, double c2) {
  return from_bits<V>(bits(when<V>(m1, c1)) | bits(when<V>(m2, c2)));
}

// a with its sign bit flipped where m is set.
template <class V> LANDERGAIT_SIMD_INLINE V neg_if(const I<V>& m, const V& a) {
  return from_bits<V>(bits(a) ^ ((U<V>)m & splat_u<V>(0x8000000000000000ull)));
}
template <class V> LANDERGAIT_SIMD_INLINE V fabs(const V& a) {
  return from_bits<V>(bits(a) & splat_u<V>(0x7fffffffffffffffull));
}
// |a| with the sign of s.
template <class V> LANDERGAIT_SIMD_INLINE V copysign(const V& a, const V& s) {
  return from_bits<V>((bits(a) & splat_u<V>(0x7fffffffffffffffull)) |
                      (bits(s) & splat_u<V>(0x8000000000000000ull)));
}
// The sign bit of a as a mask (true for -0.0 too).
template <class V> LANDERGAIT_SIMD_INLINE I<V> signbit(const V& a) { return (I<V>)bits(a) >> 63; }

// Halves of a vector, for splitting onto narrower native registers.
template <class V> struct half {
  typedef double H __attribute__((vector_size(sizeof(V) / 2)));
  static constexpr std::size_t n = sizeof(V) / (2 * sizeof(double));  // lanes of H
  template <std::size_t... K>
  LANDERGAIT_SIMD_INLINE static H lo_(const V& v, std::index_sequence<K...>) {
    return __builtin_shufflevector(v, v, K...);
  }
  template <std::size_t... K>
  LANDERGAIT_SIMD_INLINE static H hi_(const V& v, std::index_sequence<K...>) {
    return __builtin_shufflevector(v, v, (K + n)...);
  }
  template <std::size_t... K>
  LANDERGAIT_SIMD_INLINE static V join_(const H& l, const H& h, std::index_sequence<K...>) {
    return __builtin_shufflevector(l, h, K...);
  }
  LANDERGAIT_SIMD_INLINE static H lo(const V& v) { return lo_(v, std::make_index_sequence<n>()); }
  LANDERGAIT_SIMD_INLINE static H hi(const V& v) { return hi_(v, std::make_index_sequence<n>()); }
  LANDERGAIT_SIMD_INLINE static V join(const H& l, const H& h) {
    return join_(l, h, std::make_index_sequence<2 * n>());
  }
};

// The widest vector the target has registers for. Wider vectors are split
// into such pieces before any computation: GCC's own lowering of too-wide
// vectors turns the `?:` selects into scalar code.
#if defined(__AVX512F__)
constexpr std::size_t kNativeBytes = 64;
#elif defined(__AVX__)
constexpr std::size_t kNativeBytes = 32;
#else
constexpr std::size_t kNativeBytes = 16;
#endif

// f(x), evaluated on native-width pieces of x (and y).
template <class V, class F> LANDERGAIT_SIMD_INLINE V on_native(const V& x, F f) {
  if constexpr (sizeof(V) > kNativeBytes) {
    typedef half<V> h;
    return h::join(on_native(h::lo(x), f), on_native(h::hi(x), f));
  } else {
    return f(x);
  }
}
template <class V, class F> LANDERGAIT_SIMD_INLINE V on_native(const V& x, const V& y, F f) {
  if constexpr (sizeof(V) > kNativeBytes) {
    typedef half<V> h;
    return h::join(on_native(h::lo(x), h::lo(y), f), on_native(h::hi(x), h::hi(y), f));
  } else {
    return f(x, y);
  }
}

// Correctly rounded square root per lane.
template <class V> LANDERGAIT_SIMD_INLINE V vsqrt(const V& a) {
#if defined(LANDERGAIT_SIMD_X86) && defined(__SSE2__)
#if defined(__AVX512F__)
  // (maskz: GCC 12's _mm512_sqrt_pd draws -Wuninitialized from its header)
  if constexpr (sizeof(V) == 64) return (V)_mm512_maskz_sqrt_pd((__mmask8)0xff, (__m512d)a); else
#endif
#if defined(__AVX__)
  if constexpr (sizeof(V) == 32) return (V)_mm256_sqrt_pd((__m256d)a); else
#endif
  if constexpr (sizeof(V) == 16) return (V)_mm_sqrt_pd((__m128d)a);
  else {
    typedef half<V> h;
    return h::join(vsqrt(h::lo(a)), vsqrt(h::hi(a)));
  }
#else
  V r = a;
  for (int i = 0; i < traits<V>::lanes; ++i) r[i] = __builtin_sqrt(a[i]);
  return r;
#endif
}

#if defined(LANDERGAIT_SIMD_HAS_FMA)
// a*b+c with one rounding (only used where the target has an fma).
template <class V> LANDERGAIT_SIMD_INLINE V vfma(const V& a, const V& b, const V& c) {
#if defined(LANDERGAIT_SIMD_X86) && defined(__AVX512F__)
  if constexpr (sizeof(V) == 64) return (V)_mm512_fmadd_pd((__m512d)a, (__m512d)b, (__m512d)c); else
#endif
#if defined(LANDERGAIT_SIMD_X86) && defined(__FMA__)
  if constexpr (sizeof(V) == 32) return (V)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c);
  else if constexpr (sizeof(V) == 16) return (V)_mm_fmadd_pd((__m128d)a, (__m128d)b, (__m128d)c);
  else {
    typedef half<V> h;
    return h::join(vfma(h::lo(a), h::lo(b), h::lo(c)), vfma(h::hi(a), h::hi(b), h::hi(c)));
  }
#else
  {
    V r = a;
    for (int i = 0; i < traits<V>::lanes; ++i) r[i] = __builtin_fma(a[i], b[i], c[i]);
    return r;
  }
#endif
}
#endif

// ---------------------------------------------------------------------------
// Error-free transformations (Knuth 2Sum, Dekker Fast2Sum, exact product)
// ---------------------------------------------------------------------------

// s + e == a + b exactly, for any a, b (no overflow). Outputs may alias inputs.
template <class V> LANDERGAIT_SIMD_INLINE void two_sum(const V& a, const V& b, V& s, V& e) {
  const V t = a + b;
  const V v = t - a;
  e = (a - (t - v)) + (b - v);
  s = t;
}
// s + e == a + b exactly, when exponent(a) >= exponent(b) (or a == 0).
template <class V> LANDERGAIT_SIMD_INLINE void fast_two_sum(const V& a, const V& b, V& s, V& e) {
  const V t = a + b;
  e = (a - t) + b;
  s = t;
}
// p + e == a*b (exact with an fma; to about 2^-105 |p| otherwise), barring
// overflow and underflow.
template <class V> LANDERGAIT_SIMD_INLINE void two_prod(const V& a, const V& b, V& p, V& e) {
  const V t = a * b;
#if defined(LANDERGAIT_SIMD_HAS_FMA)
  e = vfma(a, b, V(-t));
  p = t;
#else
  // No fma, so no contraction either. Split each operand into its top 26
  // bits and the rest by masking (cannot overflow, unlike the 2^27+1
  // multiply); ah*bh, ah*bl, al*bh are exact, al*bl nearly so (SLEEF's
  // ddmul uses the same split).
  const U<V> m = splat_u<V>(0xfffffffff8000000ull);
  const V ah = from_bits<V>(bits(a) & m), al = a - ah;
  const V bh = from_bits<V>(bits(b) & m), bl = b - bh;
  e = (((ah * bh - t) + ah * bl) + al * bh) + al * bl;
  p = t;
#endif
}

// ---------------------------------------------------------------------------
// Constants
// ---------------------------------------------------------------------------

constexpr double kShift = 0x1.8p52;  // x + kShift - kShift rounds |x| < 2^51 to an integer
constexpr double kLog2e = 1.4426950408889634074;  // 0x3ff71547652b82fe
// ln 2 = kLn2Hi + kLn2Lo (fdlibm): kLn2Hi has 32 significant bits, so n*kLn2Hi
// is exact for |n| < 2^21.
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000
constexpr double kLn2Lo = 1.90821492927058770002e-10;  // 0x3dea39ef35793c76
constexpr double kInf = __builtin_inf();
constexpr double kNaN = __builtin_nan("");

// 2^n for integer-valued n in [-1022, 1023]: the shifter leaves n + 1023 in
// the low mantissa bits, which the shift moves into the exponent field.
template <class V> LANDERGAIT_SIMD_INLINE V pow2i(const V& n) {
  return from_bits<V>(bits(V(n + (kShift + 1023.0))) << 52);
}
// x * 2^n for integer-valued n in [-2044, 2046], in two exact steps so
// that results overflow to inf and underflow gradually (one rounding) just
// like a single multiplication by the true power would.
template <class V> LANDERGAIT_SIMD_INLINE V scale2(const V& x, const V& n) {
  const V n1 = (n * 0.5 + kShift) - kShift;
  const V n2 = n - n1;
  return (x * pow2i(n1)) * pow2i(n2);
}

// ---------------------------------------------------------------------------
// exp kernel
// ---------------------------------------------------------------------------

// (P(r) - 1/2) / r for SLEEF's xexp polynomial P (coefficients 1/6 ... of
// r^0 ... r^9), by Estrin's scheme: shorter dependency chains than Horner.
template <class V> LANDERGAIT_SIMD_INLINE V exp_poly_u(const V& r) {
  const V r2 = r * r, r4 = r2 * r2;
  const V p01 = r * 0.0416666666666665047591422 + 0.166666666666666851703837;
  const V p23 = r * 0.00138888888889774492207962 + 0.00833333333331652721664984;
  const V p45 = r * 2.4801587159235472998791e-05 + 0.000198412698960509205564975;
  const V p67 = r * 2.75573911234900471893338e-07 + 2.75572362911928827629423e-06;
  const V p89 = r * 2.08860621107283687536341e-09 + 2.51112930892876518610661e-08;
  return (p01 + r2 * p23) + r4 * ((p45 + r2 * p67) + r4 * p89);
}

// hi + lo ~= exp(rh + rl) for |rh| <= ~0.347 and |rl| <= ~2^-53 |rh|:
//   exp(r) = 1 + r + r^2 P(r) = 1 + r + r^2/2 + r^3 u(r)
// with the minimax polynomial P of SLEEF's xexp (Shibata, sleefdp.c,
// Boost licence; on [-ln2/2, ln2/2] the relative error of 1 + r + r^2 P(r)
// is 2^-61.8, and 2^-60.2 relative to exp(r) - 1, checked with mpmath).
// The three leading terms are summed exactly (r^2 as a double-double), and
// only lo (< 0.01) is rounded, so hi + lo carries exp(r) to about 2^-59
// absolute: tanh needs that, as expm1 = 2^n exp(r) - 1 cancels; pow uses
// it too.
template <class V> LANDERGAIT_SIMD_INLINE void exp_kernel(const V& rh, const V& rl, V& hi, V& lo) {
  const V u = exp_poly_u(rh);  // (P(r) - 1/2) / r
  V sh, sl;
  two_prod(rh, rh, sh, sl);
  V h1, l1;
  fast_two_sum(splat<V>(1.0), rh, h1, l1);
  V h2, l2;
  two_sum(h1, V(0.5 * sh), h2, l2);
  hi = h2;
  lo = (l1 + l2) + ((sh * rh) * u + (0.5 * sl + (rl + rl * rh)));
}

// Cheaper variant for exp itself: 1 + r is exact as hi + part of lo, but
// r^2 P(r) (< 0.07) is formed and rounded in plain double, about 2^-56
// absolute; exp rounds hi + lo to 53 bits anyway, so this costs about 0.1
// ulp (0.61 instead of 0.52 ulp) for ~15% fewer instructions.
template <class V> LANDERGAIT_SIMD_INLINE void exp_kernel_fast(const V& rh, const V& rl, V& hi, V& lo) {
  const V u = exp_poly_u(rh) * rh + 0.5;  // P(r)
  hi = 1.0 + rh;
  lo = ((1.0 - hi) + rh) + ((rh * rh) * u + (rl + rl * rh));
}

// ---------------------------------------------------------------------------
// log argument reduction: x = 2^k * z, z in [sqrt(2)/2, sqrt(2))
// ---------------------------------------------------------------------------

// For x > 0 finite (other lanes give garbage, to be replaced by the caller).
template <class V> LANDERGAIT_SIMD_INLINE void log_reduce(const V& x, V& k, V& z) {
  const I<V> sub = x < 0x1p-1022;  // subnormal: scale up exactly first
  const V xs = sel<V>(sub, x * 0x1p54, x);
  const U<V> ix = bits(xs);
  // tmp's top 12 bits hold k (two's complement) such that ix - (k << 52)
  // lies in [0x3fe6a09e667f3bcd, 2 * that): the musl / ARM optimized-routines
  // normalisation, done without a branch or an arithmetic shift.
  const U<V> tmp = ix - 0x3fe6a09e667f3bcdull;
  const U<V> kb = (tmp ^ 0x8000000000000000ull) >> 52;  // k + 2048 in [0, 4095]
  k = from_bits<V>(kb | splat_u<V>(0x4330000000000000ull)) - (0x1p52 + 2048.0);
  k = sel<V>(sub, k - 54.0, k);
  z = from_bits<V>(ix - (tmp & 0xfff0000000000000ull));
}

// log(x) as a double-double hi + lo with relative error about 2^-68, for
// x > 0 finite. SLEEF's logk scheme: with u = (z-1)/(z+1),
//   log z = 2 atanh u = 2u + (2/3) u^3 + u^5 T(u^2),
// u, u^2, u^3 and 2/3 + u^2 T in double-double; T is SLEEF's minimax
// polynomial (on u^2 <= 0.04; here u^2 <= 0.0295, where the error of the
// u^5 T term is below 2^-68.5 relative to log z).
template <class V> LANDERGAIT_SIMD_INLINE void log_dd(const V& x, V& hi, V& lo) {
  V k, z;
  log_reduce(x, k, z);
  const V num = z - 1.0;  // exact (Sterbenz)
  V dh, dl;
  fast_two_sum(splat<V>(1.0), z, dh, dl);
  const V rcp = 1.0 / dh;
  const V uh = num * rcp;
  V p, e;
  two_prod(uh, dh, p, e);
  const V ul = (((num - p) - e) - uh * dl) * rcp;  // num - p is exact
  // u^2
  V sh, sl;
  two_prod(uh, uh, sh, sl);
  sl = sl + (uh + uh) * ul;
  const V q2 = sh * sh, q4 = q2 * q2;
  const V t01 = sh * 0.285714285714249172087875 + 0.400000000000000077715612;
  const V t23 = sh * 0.181818180850050775676507 + 0.222222222230083560345903;
  const V t45 = sh * 0.13332981086846273921509 + 0.153846227114512262845736;
  const V t67 = sh * 0.103239680901072952701192 + 0.117754809412463995466069;
  const V t = (t01 + q2 * t23) + q4 * ((t45 + q2 * t67) + q4 * 0.116255524079935043668677);
  // m = u^2 * T, then c = 2/3 + m
  V mh, ml;
  two_prod(sh, t, mh, ml);
  ml = ml + sl * t;
  V ch, cl;
  fast_two_sum(splat<V>(0.666666666666666629659233), mh, ch, cl);
  cl = cl + (3.80554962542412056336616e-17 + ml);
  // u^3
  V vh, vl;
  two_prod(sh, uh, vh, vl);
  vl = vl + (sh * ul + sl * uh);
  // u^3 * c
  V wh, wl;
  two_prod(vh, ch, wh, wl);
  wl = wl + (vh * cl + vl * ch);
  // k ln2 + 2u + w
  V s1, e1;
  two_sum(V(k * kLn2Hi), V(uh + uh), s1, e1);  // k*kLn2Hi and 2uh are exact
  V s2, e2;
  two_sum(s1, wh, s2, e2);
  const V rest = e1 + e2 + (k * kLn2Lo + ((ul + ul) + wl));
  fast_two_sum(s2, rest, hi, lo);
}

// ---------------------------------------------------------------------------
// Kernels on native-width vectors (the methods are described at the public
// functions below)
// ---------------------------------------------------------------------------

template <class V> LANDERGAIT_SIMD_INLINE V exp_impl(const V& x) {
  // Clamp (NaN-preserving) so that n stays in scale2's range; the clamped
  // values still overflow / underflow completely.
  V xc = sel<V>(x < -760.0, splat<V>(-760.0), x);
  xc = sel<V>(xc > 720.0, splat<V>(720.0), xc);
  const V n = (xc * kLog2e + kShift) - kShift;
  const V a = xc - n * kLn2Hi;  // exact
  const V b = n * kLn2Lo;
  const V rh = a - b;
  const V rl = (a - rh) - b;
  V hi, lo;
  exp_kernel_fast(rh, rl, hi, lo);
  return scale2(V(hi + lo), n);
}

struct sqrt_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& x) const { return vsqrt(x); }
};
struct exp_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& x) const { return exp_impl(x); }
};

template <class V> LANDERGAIT_SIMD_INLINE V log_impl(const V& x) {
  V k, z;
  log_reduce(x, k, z);
  const V f = z - 1.0;
  const V s = f / (2.0 + f);
  const V z2 = s * s;
  const V w = z2 * z2;
  const V t1 = w * (0.3999999999940941908 + w * (0.2222219843214978396 + w * 0.1531383769920937332));
  const V t2 = z2 * (0.6666666666666735130 +
                     w * (0.2857142874366239149 + w * (0.1818357216161805012 + w * 0.1479819860511658591)));
  const V r = t2 + t1;
  const V hfsq = 0.5 * f * f;
  V y = k * kLn2Hi - ((hfsq - (s * (hfsq + r) + k * kLn2Lo)) - f);
  y = sel<V>(x == kInf, x, y);
  y = sel<V>(x == 0.0, splat<V>(-kInf), y);
  y = sel<V>(x < 0.0, splat<V>(kNaN), y);
  y = sel<V>(x != x, x, y);
  return y;
}

struct log_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& x) const { return log_impl(x); }
};

template <class V> LANDERGAIT_SIMD_INLINE V tanh_impl(const V& x) {
  const V ax = fabs(x);
  const V ac = sel<V>(ax > 20.0, splat<V>(20.0), ax);  // NaN passes through
  const V y = ac + ac;
  const V n = (y * kLog2e + kShift) - kShift;  // 0 <= n <= 58
  const V a = y - n * kLn2Hi;
  const V b = n * kLn2Lo;
  const V rh = a - b;
  const V rl = (a - rh) - b;
  V hi, lo;
  exp_kernel(rh, rl, hi, lo);
  const V sc = pow2i(n);
  // em = 2^n (hi + lo) - 1
  V mh, ml;
  two_sum(V(hi * sc), splat<V>(-1.0), mh, ml);
  ml = ml + lo * sc;
  fast_two_sum(mh, ml, mh, ml);
  // d = em + 2
  V dh, dl;
  two_sum(mh, splat<V>(2.0), dh, dl);
  dl = dl + ml;
  // q = em / d in double-double, rounded once at the end
  const V rcp = 1.0 / dh;
  const V qh = mh * rcp;
  V p, e;
  two_prod(qh, dh, p, e);
  const V ql = ((((mh - p) - e) + ml) - qh * dl) * rcp;
  V t = qh + ql;
  t = sel<V>(ax > 20.0, splat<V>(1.0), t);
  t = copysign(t, x);
  return sel<V>(ax < 0x1p-28, x, t);
}

struct tanh_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& x) const { return tanh_impl(x); }
};

template <class V> LANDERGAIT_SIMD_INLINE V atan2_impl(const V& y, const V& x) {
  const V ax = fabs(x), ay = fabs(y);
  const I<V> xneg = signbit(x);
  // Infinities and (0, 0) map onto finite stand-ins with the same angle.
  const I<V> xinf = ax == kInf, yinf = ay == kInf;
  const I<V> anyinf = xinf | yinf;
  V bx = sel<V>(anyinf, when<V>(xinf, 1.0), ax);
  const V by = sel<V>(anyinf, when<V>(yinf, 1.0), ay);
  bx = sel<V>((bx == 0.0) & (by == 0.0), splat<V>(1.0), bx);
  const I<V> swap = by > bx;
  V num = sel<V>(swap, bx, by);
  V den = sel<V>(swap, by, bx);
  // Scale both by a power of two so that den lies in [2, 4) (no overflow
  // or underflow in the double-double steps; tiny quotients are handled
  // separately below).
  const I<V> small = den < 0x1p-1000;
  num = sel<V>(small, num * 0x1p200, num);
  den = sel<V>(small, den * 0x1p200, den);
  const V sc = from_bits<V>(splat_u<V>(0x7ff0000000000000ull) - (bits(den) & 0x7ff0000000000000ull));
  num = num * sc;
  den = den * sc;
  // Reduction point c and atan(c) = kh + kl (fdlibm's atanhi / atanlo).
  const I<V> c1 = num >= 0.6875 * den, ch = (num >= 0.25 * den) & ~c1;
  const V c = pick<V>(c1, 1.0, ch, 0.5);
  const V kh = pick<V>(c1, 7.85398163397448278999e-01, ch, 4.63647609000806093515e-01);
  const V kl = pick<V>(c1, 3.06161699786838301793e-17, ch, 2.26987774529616870924e-17);
  const V tn = num - c * den;  // exact (Sterbenz) for c = 1/2 and 1
  V dh, dl;
  two_sum(den, V(c * num), dh, dl);  // c * num is exact
  const V rcp = 1.0 / dh;
  const V th = tn * rcp;
  V p, e;
  two_prod(th, dh, p, e);
  const V tl = (((tn - p) - e) - th * dl) * rcp;
  // atan(th + tl) ~= th - th R(th^2) + tl (1 - th^2)
  const V z = th * th;
  const V w = z * z;
  const V s1 = z * (3.33333333333329318027e-01 +
                    w * (1.42857142725034663711e-01 +
                         w * (9.09088713343650656196e-02 +
                              w * (6.66107313738753120669e-02 +
                                   w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
  const V s2 = w * (-1.99999999998764832476e-01 +
                    w * (-1.11111104054623557880e-01 +
                         w * (-7.69187620504482999495e-02 +
                              w * (-5.83357013379057348645e-02 + w * -3.65315727442169155270e-02))));
  const V small_part = (tl - tl * z) - th * (s1 + s2);
  // angle = B + sg * (atan(c) + atan(t)), with
  //   no swap, x >= 0: B = 0,    sg = +1      swap, x >= 0: B = pi/2, sg = -1
  //   no swap, x <  0: B = pi,   sg = -1      swap, x <  0: B = pi/2, sg = +1
  const I<V> neg = swap ^ xneg;  // sg = -1
  const I<V> bpi = xneg & ~swap;
  const V bh = pick<V>(swap, 1.57079632679489655800e+00, bpi, 3.14159265358979311600e+00);
  const V bl = pick<V>(swap, 6.12323399573676603587e-17, bpi, 1.22464679914735320717e-16);
  V gh, gl;
  two_sum(bh, neg_if<V>(neg, kh), gh, gl);
  gl = gl + (bl + neg_if<V>(neg, kl));
  V rh, re;
  two_sum(gh, neg_if<V>(neg, th), rh, re);
  V angle = rh + ((re + gl) + neg_if<V>(neg, small_part));
  // |y/x| < 2^-30 with x > 0: atan2 = y/x rounded (also gives the correctly
  // rounded subnormal results, and 0 for finite y / +inf).
  angle = sel<V>(~xneg & (ay < 0x1p-30 * ax), V(ay / ax), angle);
  angle = copysign(angle, y);
  return sel<V>((x != x) | (y != y), V(x + y), angle);
}

struct atan2_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& y, const V& x) const {
    return atan2_impl(y, x);
  }
};

template <class V> LANDERGAIT_SIMD_INLINE V pow_impl(const V& x, const V& y) {
  const V ax = fabs(x);
  V lh, ll;
  log_dd(ax, lh, ll);
  // log|x| for |x| = 0 / inf (log_dd assumes finite x > 0)
  lh = sel<V>(ax == 0.0, splat<V>(-kInf), sel<V>(ax == kInf, splat<V>(kInf), lh));
  ll = sel<V>((ax == 0.0) | (ax == kInf), splat<V>(0.0), ll);
  V ph, pl;
  two_prod(y, lh, ph, pl);
  pl = pl + y * ll;
  // Beyond +-760 the result is 0 or inf anyway; drop the (maybe NaN) low
  // part and clamp so the reduction stays in range.
  const I<V> big = fabs(ph) > 760.0;
  pl = sel<V>(big, splat<V>(0.0), pl);
  ph = sel<V>(ph > 760.0, splat<V>(760.0), sel<V>(ph < -760.0, splat<V>(-760.0), ph));
  const V n = (ph * kLog2e + kShift) - kShift;
  const V a = ph - n * kLn2Hi;  // exact
  const V b = n * kLn2Lo;
  V rh, rl;
  fast_two_sum(a, V(pl - b), rh, rl);
  V hi, lo;
  exp_kernel(rh, rl, hi, lo);
  V r = scale2(V(hi + lo), n);
  // Sign and domain for x < 0 (and -0, -inf): y odd integer -> negate,
  // y not an integer -> NaN. |y| >= 2^53 (and inf) counts as even.
  const V ay = fabs(y);
  const V ay_int = sel<V>(ay >= 0x1p52, ay, V((ay + 0x1p52) - 0x1p52));
  const V hy = ay * 0.5;
  const V hy_int = sel<V>(hy >= 0x1p52, hy, V((hy + 0x1p52) - 0x1p52));
  const I<V> yint = ay_int == ay;
  const I<V> yodd = yint & (hy_int != hy);
  r = neg_if<V>(signbit(x) & yodd, r);
  r = sel<V>((x < 0.0) & (x > -kInf) & ~yint & (ay < kInf), splat<V>(kNaN), r);
  r = sel<V>((x != x) | (y != y), V(x + y), r);
  // pow(+-1, +-inf) = 1, pow(1, y) = 1, pow(x, +-0) = 1 (even for NaN)
  r = sel<V>((ax == 1.0) & (ay == kInf), splat<V>(1.0), r);
  r = sel<V>((x == 1.0) | (y == 0.0), splat<V>(1.0), r);
  return r;
}

struct pow_fn {
  template <class V> LANDERGAIT_SIMD_INLINE V operator()(const V& x, const V& y) const {
    return pow_impl(x, y);
  }
};

}  // namespace detail

// ---------------------------------------------------------------------------
// Public functions
// ---------------------------------------------------------------------------

/// |x| per lane (clears the sign bit; NaN stays NaN).
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V abs(const V& x) { return detail::fabs(x); }

/// Correctly rounded square root per lane (sqrt(-0) = -0, sqrt(<0) = NaN).
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V sqrt(const V& x) {
  return detail::on_native(x, detail::sqrt_fn());
}

/// e^x. Method: x = n ln2 + r, |r| <= ln2/2, with n = rint(x/ln2) by the
/// 2^52 shifter and Cody-Waite reduction (fdlibm's ln2 split, keeping the
/// rounding error of r), exp(r) = 1 + r + r^2 P(r) with SLEEF's minimax
/// polynomial P (see exp_kernel_fast), 1 + r kept exact, then scaling by
/// 2^n in two exact steps so that overflow gives inf and gradual underflow
/// rounds like one multiplication. Measured error < 0.62 ulp (normal
/// results), < 0.75 ulp (subnormal results).
/// exp(-inf) = +0, exp(+inf) = +inf, exp(NaN) = NaN, exp(x > 709.79) = inf,
/// exp(x < -745.14) = +0.
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V exp(const V& x) {
  return detail::on_native(x, detail::exp_fn());
}

/// Natural logarithm. Method: fdlibm's e_log.c without its branches:
/// x = 2^k (1+f), sqrt(2)/2 <= 1+f < sqrt(2), s = f/(2+f),
/// log(1+f) = f - (f^2/2 - s (f^2/2 + R(s^2))) with fdlibm's Remez
/// polynomial R (error < 2^-58.45), plus k ln2 in two parts (the
/// normalisation of x, subnormals included, is done on the bits). fdlibm
/// proves < 1 ulp; measured < 0.79 ulp. (A double-double log, as pow uses,
/// would give 0.5 ulp at about 1.6x the cost.)
/// log(+-0) = -inf, log(x<0) = NaN, log(+inf) = +inf, log(NaN) = NaN.
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V log(const V& x) {
  return detail::on_native(x, detail::log_fn());
}

/// Hyperbolic tangent. Method: for |x| >= 2^-28,
///   tanh|x| = em / (em + 2),  em = expm1(2|x|),
/// with em from the exp kernel as a double-double (2|x| = n ln2 + r) and
/// the quotient formed in double-double (one division), so the only
/// significant rounding is the final one: measured < 0.57 ulp, including
/// the hard region |x| in [0.5, 1] where 1 - 2/(e^2x + 1) in plain double
/// loses about a bit (fdlibm / glibc: up to 2.1 ulp there).
/// tanh(x) = x for |x| < 2^-28 (exactly, incl. -0 and subnormals), +-1 for
/// |x| > 20 and +-inf, NaN for NaN.
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V tanh(const V& x) {
  return detail::on_native(x, detail::tanh_fn());
}

/// atan2(y, x), the angle of (x, y) in [-pi, pi]. Method: fdlibm's atan
/// reduction and polynomial, made branch-free and carried in double-double:
/// with a = min(|x|,|y|), b = max(|x|,|y|) and c in {0, 1/2, 1} chosen by
/// a/b against 1/4 and 11/16 (fdlibm uses 7/16; 1/4 shortens the longest
/// interval and so the polynomial's share of the result),
///   atan(a/b) = atan(c) + atan(t),  t = (a - c b) / (b + c a), |t| <= 0.23,
/// where a - c b is exact and t is formed as a double-double quotient (one
/// division); atan(t) = t - t R(t^2) with fdlibm's polynomial (relative
/// error 2^-57.6). The quadrant constant (0, pi/2 or pi, plus or minus
/// atan(c)) is added in double-double, so the final rounding dominates:
/// measured < 0.57 ulp. |y/x| < 2^-30 with x > 0 gives y/x (correctly
/// rounded, subnormal results too). Special values as C99 Annex F:
/// atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi, atan2(+-y, +-0) = +-pi/2,
/// atan2(+-inf, +-inf) = +-pi/4 or +-3pi/4, NaN in either argument: NaN.
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V atan2(const V& y, const V& x) {
  return detail::on_native(y, x, detail::atan2_fn());
}

/// x^y with C99 Annex F special cases (negative x with integer y,
/// pow(x, +-0) = 1, pow(1, y) = 1, zeros and infinities, NaN). Method
/// (SLEEF's xpow): log|x| as a double-double with relative error ~2^-68
/// (detail::log_dd), times y in double-double, then exp of that
/// double-double with the exp kernel (its low part folded into the reduced
/// argument), so that the final rounding dominates: measured < 0.54 ulp
/// over the full range (< 0.75 ulp for subnormal results), including x near
/// 1 with huge y and results near overflow. The y/2 integer tests use the
/// shifter; |y| >= 2^53 and +-inf count as even integers, as in C.
template <class V, detail::enable<V> = 0> LANDERGAIT_SIMD_INLINE V pow(const V& x, const V& y) {
  return detail::on_native(x, y, detail::pow_fn());
}

}  // inline namespace LANDERGAIT_SIMD_ABI
}  // namespace landergait::simd

#pragma GCC diagnostic pop
#undef LANDERGAIT_SIMD_INLINE

// GCC's -Wpsabi note ("AVX vector return without AVX enabled changes the
// ABI", and the AVX-512 one for 64-byte vectors) fires once per translation
// unit at the first call in the *caller* that returns such a vector, so the
// push/pop above cannot cover it. It only says that such functions must not
// be shared between translation units built with and without AVX, which the
// ISA-named inline namespace above already prevents for this header. So it
// is switched off for the includer too; define
// LANDERGAIT_SIMD_KEEP_PSABI_WARNING to keep it.
#ifndef LANDERGAIT_SIMD_KEEP_PSABI_WARNING
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
