#pragma once
// The foot-force distribution on a recorded pass (autodiff/tape_scalar.hpp):
// one tape node for the foot forces whose reverse takes the problem's
// entries (f0, J, A, b) from the implicit-function theorem,
// the reverse-mode twin of foot_force_derivative.hpp's Jet version. With the
// active set held and the KKT system K x = rhs, K dx = dR (that file's
// formula), so dF_i = lambda_i^T dR with K^T lambda_i = e_i, and for the
// forces' adjoints Fbar together sum_i Fbar_i lambda_i = K^-T [Fbar; 0]: one
// transposed solve in the reverse, with the forward's elimination of K
// (kept in the node), instead of taping the elimination. The values are the
// double solve's (the same functions and the same elimination,
// detail::DenseLu). As one node rather than one statement of ~230 operands
// per component, the sweep makes one pass over the inputs.
#include <array>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_force_derivative.hpp"

namespace landergait {
namespace autodiff {

namespace distribution_node {
/// Layout of the node's kept values: n, m, c, F (n), w f (n), W J (n x n,
/// column-major), y (6), then K's elimination (detail::DenseLu: its m x m
/// factors, column-major, and its m pivots). The reverse solves with K^T
/// once, for the forces' adjoints together; keeping Lambda = K^-T [I; 0]
/// instead cost n transposed solves in every forward (a tenth of the
/// gradient).
constexpr int kMaxKkt = 30;
constexpr int kMaxValues = 3 + 2 * 12 + 12 * 12 + 6 + kMaxKkt * kMaxKkt + kMaxKkt;
constexpr int kMaxInputs = 12 * 12 + 12 + 6 * 12 + 6;

/// dF^T Fbar for every input at once: with l the first n + 6 entries of
/// K^-T [Fbar; 0] (l1: its first n, l2: its next 6) the per-component formula
/// below, summed over the components, is linear in l, so one pass over the
/// inputs instead of one per component. Inputs in the order of the formula:
/// for each drive row b the row's J(b, .) then f0(b); then for each balance
/// row r, A(r, .) then b(r).
inline void reverse(const void* /*context*/, const double* v, const std::int32_t* inputs, const double* F_bar, double* adjoint) {
  using Lu = detail::DenseLu<double, kMaxKkt>;
  const int n = static_cast<int>(v[0]), m = static_cast<int>(v[1]);
  const double c = v[2];
  const double* F = v + 3;
  const double* wf = F + n;
  const double* WJ = wf + n;
  const double* y = WJ + n * n;
  const double* factors = y + 6;
  const double* pivot_values = factors + m * m;
  std::array<int, kMaxKkt> pivots{};
  for (int r = 0; r < m; ++r) pivots[static_cast<std::size_t>(r)] = static_cast<int>(pivot_values[r]);
  const Lu lu(Eigen::Map<const Eigen::MatrixXd>(factors, m, m), pivots.data());
  Lu::Vector e = Lu::Vector::Zero(m);
  for (int i = 0; i < n; ++i) e(i) = F_bar[i];
  const Lu::Vector l = lu.solve_transposed(e);
  std::array<double, 12> wJl{};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) wJl[static_cast<std::size_t>(b)] += WJ[b + n * a] * l(a);
  int k = 0;
  const auto add = [&](double partial) {
    const std::int32_t at = inputs[k++];
    if (at >= 0) adjoint[at] += partial;
  };
  for (int b = 0; b < n; ++b) {
    const double wjl = wJl[static_cast<std::size_t>(b)];
    for (int a = 0; a < n; ++a) add(c * (l(a) * wf[b] + wjl * F[a]));
    add(c * wjl);
  }
  for (int r = 0; r < 6; ++r) {
    const double l2 = l(n + r);
    for (int a = 0; a < n; ++a) add(-y[r] * l(a) - l2 * F[a]);
    add(l2);
  }
}
}  // namespace distribution_node

/// Found by ADL from phase_pass<Taped> (the problem's scalar is Taped). The
/// foot forces are one node (Tape::node): per component i,
///   dF_i = c (l1^T dJ^T w f + (W J l1)^T (dJ F + df0)) - y^T dA l1 + l2^T (db - dA F)
/// with (l1, l2) the first n + 6 entries of K^-T e_i, c = -2 / scale; its
/// reverse (above) sums these over the components with the forces' adjoints
/// by one solve with K^T, from the elimination the forward made.
inline Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const DistributionProblemT<Taped>& problem,
                                                                          const DistributionOptions& options) {
  const DistributionAtValues d = distribution_at_values(problem, options, [](const Taped& x) { return x.a; });
  const int n = d.n, m = d.kkt_size();
  Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> out(n);
  std::array<std::int32_t, distribution_node::kMaxInputs> inputs;
  int k = 0;
  bool on_tape = false;
  const auto input = [&](const Taped& x) {
    inputs[static_cast<std::size_t>(k++)] = x.index;
    on_tape = on_tape || !x.constant();
  };
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) input(problem.drive_jacobian(b, a));
    input(problem.drive_at_zero(b));
  }
  for (int r = 0; r < 6; ++r) {
    for (int a = 0; a < n; ++a) input(problem.balance(r, a));
    input(problem.required(r));
  }
  if (!on_tape) {
    for (int i = 0; i < n; ++i) out(i) = Taped(d.forces(i));
    return out;
  }
  std::array<double, distribution_node::kMaxValues> v;
  std::size_t at = 0;
  v[at++] = n;
  v[at++] = m;
  v[at++] = -2.0 / d.scale;
  for (int i = 0; i < n; ++i) v[at++] = d.forces(i);
  for (int i = 0; i < n; ++i) v[at++] = d.weights(i) * d.drive(i);
  const auto J = d.jacobian();
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) v[at++] = d.weights(b) * J(b, a);
  for (int r = 0; r < 6; ++r) v[at++] = d.balance_scaled(r);
  const auto& factors = d.lu.factors();
  for (int col = 0; col < m; ++col)
    for (int r = 0; r < m; ++r) v[at++] = factors(r, col);
  for (int r = 0; r < m; ++r) v[at++] = d.lu.pivots()[r];
  const int first = Tape::active()->node(&distribution_node::reverse, nullptr, v.data(), at, inputs.data(),
                                         static_cast<std::size_t>(k), n);
  for (int i = 0; i < n; ++i) out(i) = Taped(d.forces(i), first + i);
  return out;
}

}  // namespace autodiff
}  // namespace landergait
