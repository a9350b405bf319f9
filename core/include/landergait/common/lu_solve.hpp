#pragma once
// Solving with an Eigen LU factorisation by substitution written out, for
// scalars that carry derivatives (ceres::Jet). Eigen's own triangular solve
// of a vector (TriangularSolverVector.h) skips every right-hand-side entry
// that compares equal to zero; a Jet compares its value only, so an entry
// whose value is 0 but whose derivative is not loses its derivative, and the
// solution's derivatives are wrong. Here every entry takes part. For plain
// numbers skipping a zero is exact, and Eigen's blocked solve is faster
// (the swing evaluator builds splines per evaluation), so they keep it.
// docs/trajectories.md.
#include <Eigen/Core>
#include <Eigen/LU>

#include <type_traits>

namespace landergait {

/// x with A x = b for the factorisation lu = PartialPivLU(A) (P A = L U);
/// b a vector or a matrix of right-hand sides. No allocation beyond the result's
/// (and Eigen's own for plain numbers).
template <class Matrix, class Rhs>
typename Rhs::PlainObject lu_solve(const Eigen::PartialPivLU<Matrix>& lu, const Rhs& b) {
  if constexpr (std::is_arithmetic<typename Matrix::Scalar>::value) {
    return lu.solve(b);
  } else {
    const auto& m = lu.matrixLU();
    const Eigen::Index n = m.rows();
    typename Rhs::PlainObject x = lu.permutationP() * b;
    for (Eigen::Index i = 1; i < n; ++i)  // L: unit lower triangle
      for (Eigen::Index k = 0; k < i; ++k) x.row(i) -= m(i, k) * x.row(k);
    for (Eigen::Index i = n - 1; i >= 0; --i) {  // U: upper triangle
      for (Eigen::Index k = i + 1; k < n; ++k) x.row(i) -= m(i, k) * x.row(k);
      x.row(i) /= m(i, i);
    }
    return x;
  }
}

}  // namespace landergait
