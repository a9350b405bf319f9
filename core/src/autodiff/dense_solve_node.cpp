// A dense linear solve as one tape node (autodiff/dense_solve_node.hpp).
#include "landergait/autodiff/dense_solve_node.hpp"

#include <Eigen/LU>

#include <vector>

#include "landergait/common/lu_solve.hpp"

namespace landergait {
namespace autodiff {
namespace {

// Node values: n, then A (column-major), then x; inputs: A's entries, then b's.
void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const auto n = static_cast<Eigen::Index>(values[0]);
  const Eigen::Map<const Eigen::MatrixXd> A(values + 1, n, n);
  const Eigen::Map<const Eigen::VectorXd> x(values + 1 + n * n, n);
  const Eigen::Map<const Eigen::VectorXd> x_bar(output_adjoint, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const Eigen::VectorXd b_bar = lu.transpose().solve(x_bar);  // A^T b_bar = x_bar
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::int32_t at = inputs[j * n + i];
      if (at >= 0) adjoint[at] -= b_bar(i) * x(j);
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::int32_t at = inputs[n * n + i];
    if (at >= 0) adjoint[at] += b_bar(i);
  }
}

}  // namespace

TapedVector dense_solve(const TapedMatrix& A, const TapedVector& b) {
  const Eigen::Index n = b.size();
  std::vector<double> values(static_cast<std::size_t>(1 + n * n + n));
  std::vector<std::int32_t> inputs(static_cast<std::size_t>(n * n + n));
  values[0] = static_cast<double>(n);
  bool on_tape = false;
  Eigen::MatrixXd Ad(n, n);
  Eigen::VectorXd bd(n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      Ad(i, j) = values[static_cast<std::size_t>(1 + j * n + i)] = A(i, j).a;
      inputs[static_cast<std::size_t>(j * n + i)] = A(i, j).index;
      on_tape = on_tape || !A(i, j).constant();
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    bd(i) = b(i).a;
    inputs[static_cast<std::size_t>(n * n + i)] = b(i).index;
    on_tape = on_tape || !b(i).constant();
  }
  // The double path's solve (QuinticSpline<double>: factorise, then lu_solve).
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Ad);
  const Eigen::VectorXd x = lu_solve(lu, bd);
  for (Eigen::Index i = 0; i < n; ++i) values[static_cast<std::size_t>(1 + n * n + i)] = x(i);
  const int first = on_tape ? Tape::active()->node(&reverse, nullptr, values.data(), values.size(), inputs.data(), inputs.size(),
                                                   static_cast<int>(n))
                            : -1;
  TapedVector out(n);
  for (Eigen::Index i = 0; i < n; ++i) out(i) = first < 0 ? Taped(x(i)) : Taped(x(i), first + static_cast<int>(i));
  return out;
}

}  // namespace autodiff
}  // namespace landergait
