#pragma once
// The foot-force distribution on a recorded pass (autodiff/tape_scalar.hpp):
// one tape statement per foot-force component whose partials on the
// problem's entries (f0, J, A, b) come from the implicit-function theorem,
// the reverse-mode twin of foot_force_derivative.hpp's Jet version. With the
// active set held and the KKT system K x = rhs, K dx = dR (that file's
// formula), so dF_i = lambda_i^T dR with K^T lambda_i = e_i: one transposed
// solve per component with K factorised once, instead of taping the
// elimination. The values are the double solve's (the same functions).
#include <Eigen/LU>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_force_derivative.hpp"

namespace landergait {
namespace autodiff {

/// Found by ADL from phase_pass<Taped> (the problem's scalar is Taped).
inline Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const DistributionProblemT<Taped>& problem,
                                                                          const DistributionOptions& options) {
  const DistributionAtValues d = distribution_at_values(problem, options, [](const Taped& x) { return x.a; });
  using Vector = DistributionAtValues::Vector;
  const int n = d.n, m = d.kkt_size();
  const auto J = d.jacobian();
  const Vector& w = d.weights;
  const Vector& F = d.forces;
  const Vector wf = w.cwiseProduct(d.drive);
  const Eigen::Matrix<double, 6, 1>& y = d.balance_scaled;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 30, 12> E = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 30, 12>::Zero(m, n);
  E.topRows(n).setIdentity();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 30, 12> lambda = d.lu.transpose().solve(E);
  Tape& tape = *Tape::active();
  const double c = -2.0 / d.scale;
  Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> out(n);
  for (int i = 0; i < n; ++i) {
    const Vector l1 = lambda.col(i).head(n);
    const Eigen::Matrix<double, 6, 1> l2 = lambda.col(i).segment(n, 6);
    const Vector wJl = w.cwiseProduct(J * l1);
    const std::size_t before = tape.operation_count();
    // dF_i = c (l1^T dJ^T w f + (W J l1)^T (dJ F + df0)) - y^T dA l1 + l2^T (db - dA F)
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) tape.push(problem.drive_jacobian(b, a).index, c * (l1(a) * wf(b) + wJl(b) * F(a)));
      tape.push(problem.drive_at_zero(b).index, c * wJl(b));
    }
    for (int r = 0; r < 6; ++r) {
      for (int a = 0; a < n; ++a) tape.push(problem.balance(r, a).index, -y(r) * l1(a) - l2(r) * F(a));
      tape.push(problem.required(r).index, l2(r));
    }
    out(i) = tape.operation_count() == before ? Taped(F(i)) : Taped(F(i), tape.close());
  }
  return out;
}

}  // namespace autodiff
}  // namespace landergait
