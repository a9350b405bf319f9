#pragma once
// Branch-free building blocks for code templated on the scalar. The same
// algorithm runs with double, with ceres::Jet (forward-mode derivatives)
// and with a SIMD batch of samples (landergait/simd_batch.hpp), so it must
// not branch on a value: a comparison yields a mask (bool for double and
// Jet, a lane mask for a batch) and `select` picks per lane.
#include <ceres/jet.h>

namespace landergait {

/// m ? a : b, per lane for a batch.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <class T, int N>
ceres::Jet<T, N> select(bool m, const ceres::Jet<T, N>& a, const ceres::Jet<T, N>& b) {
  return m ? a : b;
}

/// The smaller / larger of two values, per lane (derivative of the chosen one).
template <class S> S min_of(const S& a, const S& b) { return select(a < b, a, b); }
template <class S> S max_of(const S& a, const S& b) { return select(a < b, b, a); }

}  // namespace landergait
