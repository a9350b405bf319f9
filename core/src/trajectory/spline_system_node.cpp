// The swing spline's system on a recorded pass (quintic_spline.hpp): its
// solve is one tape node (autodiff/dense_solve_node.hpp), so nothing is
// factorised on the tape.
#include "landergait/trajectory/quintic_spline.hpp"

#include "landergait/autodiff/dense_solve_node.hpp"

namespace landergait {
namespace autodiff {

void factorise_spline_system(const SplineMatrix& /*A*/, Eigen::PartialPivLU<SplineMatrix>& /*lu*/) {}

SplineVector solve_spline_system(const SplineMatrix& A, const Eigen::PartialPivLU<SplineMatrix>& /*lu*/, const SplineVector& b) {
  return dense_solve(A, b);
}

SplineMatrix solve_spline_system(const SplineMatrix& A, const Eigen::PartialPivLU<SplineMatrix>& /*lu*/, const SplineMatrix& B) {
  SplineMatrix X(B.rows(), B.cols());
  for (Eigen::Index j = 0; j < B.cols(); ++j) X.col(j) = dense_solve(A, SplineVector(B.col(j)));
  return X;
}

}  // namespace autodiff
}  // namespace landergait
