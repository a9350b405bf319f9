#pragma once
// A batch of W independent samples in SIMD lanes, usable as the scalar of
// the templated model (Eigen matrices of Batch, the kinematics, the
// Newton-Euler sweep, the energy terms). Each arithmetic operation acts on
// all lanes at once; comparisons give lane masks for `select`. GCC vector
// extensions carry the lanes, so the same source compiles to SSE2, AVX2 or
// AVX-512 instructions depending on the target it is built for.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "landergait/common/scalar_ops.hpp"
#include "landergait/simd/simd_math.hpp"

namespace landergait {
// Named after the instruction set (simd_math.hpp), so translation units
// built for different targets never share a copy of Batch code.
inline namespace LANDERGAIT_SIMD_ABI {

template <int W> struct BatchMask;

/// The lane count that fills one register of the target this translation
/// unit is compiled for (AVX2: 4 doubles, SSE2: 2).
#if defined(__AVX2__)
inline constexpr int kDefaultBatchLanes = 4;
#else
inline constexpr int kDefaultBatchLanes = 2;
#endif

/// GCC vector types per lane count (a vector_size that depends on a
/// template parameter is not honoured, so each width is spelled out).
template <int W> struct LaneTypes;
template <> struct LaneTypes<2> {
  typedef double Values __attribute__((vector_size(16)));
  typedef long long Bits __attribute__((vector_size(16)));
};
template <> struct LaneTypes<4> {
  typedef double Values __attribute__((vector_size(32)));
  typedef long long Bits __attribute__((vector_size(32)));
};
template <> struct LaneTypes<8> {
  typedef double Values __attribute__((vector_size(64)));
  typedef long long Bits __attribute__((vector_size(64)));
};

template <int W> struct Batch {
  static_assert(W == 2 || W == 4 || W == 8, "lanes: 2, 4 or 8");
  static constexpr int kLanes = W;
  using Lanes = typename LaneTypes<W>::Values;
  Lanes v;

  Batch() : v(Lanes{} + 0.0) {}
  /// Every lane x.
  explicit Batch(double x) : v(Lanes{} + x) {}
  explicit Batch(Lanes x) : v(x) {}
  double operator[](int i) const { return v[i]; }
  void set(int i, double x) { v[i] = x; }

  Batch& operator+=(const Batch& o) { v += o.v; return *this; }
  Batch& operator-=(const Batch& o) { v -= o.v; return *this; }
  Batch& operator*=(const Batch& o) { v *= o.v; return *this; }
  Batch& operator/=(const Batch& o) { v /= o.v; return *this; }
};

/// Lane mask: all bits set where a comparison holds.
template <int W> struct BatchMask {
  using Bits = typename LaneTypes<W>::Bits;
  Bits m;
  bool all() const {
    for (int i = 0; i < W; ++i)
      if (!m[i]) return false;
    return true;
  }
};

template <int W> Batch<W> operator+(const Batch<W>& a, const Batch<W>& b) { return Batch<W>(a.v + b.v); }
template <int W> Batch<W> operator-(const Batch<W>& a, const Batch<W>& b) { return Batch<W>(a.v - b.v); }
template <int W> Batch<W> operator*(const Batch<W>& a, const Batch<W>& b) { return Batch<W>(a.v * b.v); }
template <int W> Batch<W> operator/(const Batch<W>& a, const Batch<W>& b) { return Batch<W>(a.v / b.v); }
template <int W> Batch<W> operator-(const Batch<W>& a) { return Batch<W>(-a.v); }
template <int W> Batch<W> operator+(const Batch<W>& a) { return a; }
template <int W> Batch<W> operator*(double s, const Batch<W>& a) { return Batch<W>(s * a.v); }
template <int W> Batch<W> operator*(const Batch<W>& a, double s) { return Batch<W>(a.v * s); }
template <int W> Batch<W> operator/(const Batch<W>& a, double s) { return Batch<W>(a.v / s); }
template <int W> Batch<W> operator+(double s, const Batch<W>& a) { return Batch<W>(s + a.v); }
template <int W> Batch<W> operator+(const Batch<W>& a, double s) { return Batch<W>(a.v + s); }
template <int W> Batch<W> operator-(double s, const Batch<W>& a) { return Batch<W>(s - a.v); }
template <int W> Batch<W> operator-(const Batch<W>& a, double s) { return Batch<W>(a.v - s); }

template <int W> BatchMask<W> operator<(const Batch<W>& a, const Batch<W>& b) { return {a.v < b.v}; }
template <int W> BatchMask<W> operator>(const Batch<W>& a, const Batch<W>& b) { return {a.v > b.v}; }
template <int W> BatchMask<W> operator<=(const Batch<W>& a, const Batch<W>& b) { return {a.v <= b.v}; }
template <int W> BatchMask<W> operator>=(const Batch<W>& a, const Batch<W>& b) { return {a.v >= b.v}; }
template <int W> BatchMask<W> operator==(const Batch<W>& a, const Batch<W>& b) { return {a.v == b.v}; }
template <int W> BatchMask<W> operator!=(const Batch<W>& a, const Batch<W>& b) { return {a.v != b.v}; }

/// m ? a : b per lane, as bit operations (plain SSE2 has no blend, and GCC
/// may expand a vector `?:` there into per-lane branches).
template <int W> Batch<W> select(const BatchMask<W>& m, const Batch<W>& a, const Batch<W>& b) {
  using Bits = typename LaneTypes<W>::Bits;
  using Lanes = typename LaneTypes<W>::Values;
  // A cast between GCC vectors of one size reinterprets the bits.
  return Batch<W>((Lanes)((m.m & (Bits)a.v) | (~m.m & (Bits)b.v)));
}

/// Exact zero in every lane (the base-at-rest test of the dynamics).
template <int W> bool exactly_zero(const Batch<W>& x) { return (x == Batch<W>(0.0)).all(); }

/// The elementary functions the model uses, per lane: simd_math.hpp's vector
/// versions (within 1 ulp of glibc, 2 for tanh) where they beat a lane loop
/// over libm; on plain SSE2, glibc's table-driven exp and pow are faster
/// than a two-lane polynomial, so those stay lane loops there.
namespace batch_detail {
template <int W, class F> Batch<W> map(const Batch<W>& a, F f) {
  Batch<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = f(a.v[i]);
  return r;
}
template <int W, class F> Batch<W> map2(const Batch<W>& a, const Batch<W>& b, F f) {
  Batch<W> r;
  for (int i = 0; i < W; ++i) r.v[i] = f(a.v[i], b.v[i]);
  return r;
}
#if defined(__AVX2__) && defined(__FMA__)
inline constexpr bool kVectorExpPow = true;
#else
inline constexpr bool kVectorExpPow = false;
#endif
}  // namespace batch_detail

template <int W> Batch<W> sqrt(const Batch<W>& a) { return Batch<W>(simd::sqrt(a.v)); }
template <int W> Batch<W> abs(const Batch<W>& a) { return Batch<W>(simd::abs(a.v)); }
template <int W> Batch<W> tanh(const Batch<W>& a) { return Batch<W>(simd::tanh(a.v)); }
template <int W> Batch<W> atan2(const Batch<W>& y, const Batch<W>& x) { return Batch<W>(simd::atan2(y.v, x.v)); }
template <int W> Batch<W> exp(const Batch<W>& a) {
  if constexpr (batch_detail::kVectorExpPow) return Batch<W>(simd::exp(a.v));
  return batch_detail::map(a, [](double x) { return std::exp(x); });
}
template <int W> Batch<W> pow(const Batch<W>& a, const Batch<W>& b) {
  if constexpr (batch_detail::kVectorExpPow) return Batch<W>(simd::pow(a.v, b.v));
  return batch_detail::map2(a, b, [](double x, double y) { return std::pow(x, y); });
}

}  // namespace LANDERGAIT_SIMD_ABI
}  // namespace landergait

namespace Eigen {
template <int W> struct NumTraits<landergait::Batch<W>> : NumTraits<double> {
  typedef landergait::Batch<W> Real;
  typedef landergait::Batch<W> NonInteger;
  typedef landergait::Batch<W> Nested;
  typedef landergait::Batch<W> Literal;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
