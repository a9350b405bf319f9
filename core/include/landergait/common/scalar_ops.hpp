#pragma once
// Branch-free building blocks for code templated on the scalar. The same
// algorithm runs with double, with ceres::Jet (forward-mode derivatives)
// and with a SIMD batch of samples (landergait/simd/simd_batch.hpp), so it must
// not branch on a value: a comparison yields a mask (bool for double and
// Jet, a lane mask for a batch) and `select` picks per lane.
// No Ceres header here: a Jet is recognised by its members, so LanderGait::core
// needs Ceres only where a user differentiates with it (and includes ceres/jet.h).
#include <utility>

/// Inlines a helper that returns a struct of intermediates. Without it the
/// compiler may keep such a helper out of line, and then every member of a
/// SIMD batch goes through memory although the caller reads only a few: the
/// AVX2 kernel lost 4-9 % that way (benchmarks/README.md, "House").
#if defined(__GNUC__) || defined(__clang__)
#define LANDERGAIT_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define LANDERGAIT_ALWAYS_INLINE inline
#endif

namespace landergait {

/// m ? a : b, per lane for a batch.
inline double select(bool m, double a, double b) { return m ? a : b; }
/// m ? a : b for a forward-mode scalar (ceres::Jet: value `.a`, derivatives `.v`).
template <class J, class = decltype(std::declval<const J&>().a, std::declval<const J&>().v)>
J select(bool m, const J& a, const J& b) {
  return m ? a : b;
}

/// The smaller / larger of two values, per lane (derivative of the chosen one).
template <class S> S min_of(const S& a, const S& b) { return select(a < b, a, b); }
template <class S> S max_of(const S& a, const S& b) { return select(a < b, b, a); }

}  // namespace landergait
