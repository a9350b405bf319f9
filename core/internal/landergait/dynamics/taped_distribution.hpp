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
// per component, the sweep makes one pass over the inputs. Two input forms:
// a DistributionProblemT<Taped> (any J and A), and the cycle's compact
// problem (compact_distribution_problem.hpp: J's stance blocks, A as the
// feet's positions and the moment point), whose reverse runs block by block.
#include <algorithm>
#include <array>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/compact_distribution_problem.hpp"
#include "landergait/dynamics/foot_force_derivative.hpp"

namespace landergait {
namespace autodiff {

namespace distribution_node {
/// Layout of the node's kept values: n, m, c, F (n), w f (n), y (6), K's
/// elimination (detail::DenseLu: its m x m factors, column-major, and its m
/// pivots), then W J: n x n (column-major) for the general problem, its
/// stance blocks' 3x3 (column-major, block after block) for the compact one.
/// The reverse solves with K^T once, for the forces' adjoints together;
/// keeping Lambda = K^-T [I; 0] instead cost n transposed solves in every
/// forward (a tenth of the gradient).
constexpr int kMaxKkt = 30;
constexpr int kMaxValues = 3 + 2 * 12 + 6 + kMaxKkt * kMaxKkt + kMaxKkt + 12 * 12;
constexpr int kMaxInputs = 12 * 12 + 12 + 6 * 12 + 6;

/// Keeps the solution's part of the node's values (all but W J) in `v`; returns the count.
inline std::size_t keep_solution(const DistributionAtValues& d, double* v) {
  const int n = d.n, m = d.kkt_size();
  std::size_t at = 0;
  v[at++] = n;
  v[at++] = m;
  v[at++] = -2.0 / d.scale;
  for (int i = 0; i < n; ++i) v[at++] = d.forces(i);
  for (int i = 0; i < n; ++i) v[at++] = d.weights(i) * d.drive(i);
  for (int r = 0; r < 6; ++r) v[at++] = d.balance_scaled(r);
  const double* factors = d.lu.factors().data();  // m x m, column-major, contiguous
  std::copy(factors, factors + m * m, v + at);
  at += static_cast<std::size_t>(m * m);
  for (int r = 0; r < m; ++r) v[at++] = d.lu.pivots()[r];
  return at;
}

/// The kept solution in a node's reverse, and l = K^-T [Fbar; 0] (l1: its
/// first n entries, l2: its next 6) from the kept elimination.
struct KeptSolution {
  using Lu = detail::DenseLu<double, kMaxKkt>;
  int n, m;
  double c;
  const double *F, *wf, *y;
  const double* WJ;  ///< the values after the solution's
  Lu::Vector l;
  KeptSolution(const double* v, const double* F_bar)
      : n(static_cast<int>(v[0])), m(static_cast<int>(v[1])), c(v[2]), F(v + 3), wf(F + n), y(wf + n) {
    const double* factors = y + 6;
    const double* pivot_values = factors + m * m;
    WJ = pivot_values + m;
    std::array<int, kMaxKkt> pivots{};
    for (int r = 0; r < m; ++r) pivots[static_cast<std::size_t>(r)] = static_cast<int>(pivot_values[r]);
    Lu::Vector e = Lu::Vector::Zero(m);
    for (int i = 0; i < n; ++i) e(i) = F_bar[i];
    l = Lu::solve_transposed(factors, pivots.data(), m, e);  // the kept factors in place
  }
};

/// dF^T Fbar for every input at once: with l = K^-T [Fbar; 0] the
/// per-component formula (distributed_forces), summed over the components,
/// is linear in l, so one pass over the inputs instead of one per component.
/// Inputs in the order of the formula: for each drive row b the row's
/// J(b, .) then f0(b); then for each balance row r, A(r, .) then b(r).
inline void reverse(const void* /*context*/, const double* v, const std::int32_t* inputs, const double* F_bar, double* adjoint) {
  const KeptSolution s(v, F_bar);
  const int n = s.n;
  const auto& l = s.l;
  std::array<double, 12> wJl{};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) wJl[static_cast<std::size_t>(b)] += s.WJ[b + n * a] * l(a);
  int k = 0;
  const auto add = [&](double partial) {
    const std::int32_t at = inputs[k++];
    if (at >= 0) adjoint[at] += partial;
  };
  for (int b = 0; b < n; ++b) {
    const double wjl = wJl[static_cast<std::size_t>(b)];
    for (int a = 0; a < n; ++a) add(s.c * (l(a) * s.wf[b] + wjl * s.F[a]));
    add(s.c * wjl);
  }
  for (int r = 0; r < 6; ++r) {
    const double l2 = l(n + r);
    for (int a = 0; a < n; ++a) add(-s.y[r] * l(a) - l2 * s.F[a]);
    add(l2);
  }
}

/// The compact problem's reverse (CompactDistributionProblem): the same
/// formula on its inputs, per stance block k: J_k's rows (each J_k(b, .) then
/// f0_k(b)), then each block's foot position p_k, the moment point m, b.
/// J is block-diagonal, so W J l1 and J's partials are per block; A's moment
/// rows [p_k - m]x have the partial vee(G - G^T) for A's G = -(y l1^T + l2 F^T)
/// there, which is y_m x l1_k + l2_m x F_k (y_m, l2_m: the moment rows').
inline void compact_reverse(const void* /*context*/, const double* v, const std::int32_t* inputs, const double* F_bar, double* adjoint) {
  const KeptSolution s(v, F_bar);
  const int n = s.n;
  const auto& l = s.l;
  int k = 0;
  const auto add = [&](double partial) {
    const std::int32_t at = inputs[k++];
    if (at >= 0) adjoint[at] += partial;
  };
  for (int o = 0; o < n; o += 3) {
    const double* WJ = s.WJ + 3 * o;  // 9 per block
    for (int b = 0; b < 3; ++b) {
      const double wjl = WJ[b] * l(o) + WJ[b + 3] * l(o + 1) + WJ[b + 6] * l(o + 2);
      for (int a = 0; a < 3; ++a) add(s.c * (l(o + a) * s.wf[o + b] + wjl * s.F[o + a]));
      add(s.c * wjl);
    }
  }
  const Eigen::Map<const Eigen::Vector3d> y_m(s.y + 3);
  const Eigen::Vector3d l2_m = l.segment<3>(n + 3);
  Eigen::Vector3d m_bar = Eigen::Vector3d::Zero();
  for (int o = 0; o < n; o += 3) {
    const Eigen::Vector3d r_bar = y_m.cross(l.segment<3>(o)) + l2_m.cross(Eigen::Map<const Eigen::Vector3d>(s.F + o));
    for (int j = 0; j < 3; ++j) add(r_bar(j));
    m_bar -= r_bar;
  }
  for (int j = 0; j < 3; ++j) add(m_bar(j));
  for (int r = 0; r < 6; ++r) add(l(n + r));
}
}  // namespace distribution_node

/// Found by ADL from code templated on the scalar (the problem's is Taped). The
/// foot forces are one node (Tape::node): per component i,
///   dF_i = c (l1^T dJ^T w f + (W J l1)^T (dJ F + df0)) - y^T dA l1 + l2^T (db - dA F)
/// with (l1, l2) the first n + 6 entries of K^-T e_i, c = -2 / scale; its
/// reverse (above) sums these over the components with the forces' adjoints
/// by one solve with K^T, from the elimination the forward made.
inline Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const DistributionProblemT<Taped>& problem,
                                                                          const DistributionOptions& options) {
  const DistributionAtValues d = distribution_at_values(problem, options, [](const Taped& x) { return x.a; });
  const int n = d.n;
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
  std::size_t at = distribution_node::keep_solution(d, v.data());
  const auto J = d.jacobian();
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) v[at++] = d.weights(b) * J(b, a);
  const int first = Tape::active()->node(&distribution_node::reverse, nullptr, v.data(), at, inputs.data(),
                                         static_cast<std::size_t>(k), n);
  for (int i = 0; i < n; ++i) out(i) = Taped(d.forces(i), first + i);
  return out;
}

/// The same node for the compact problem (the cycle's, found by ADL): its
/// inputs are J's stance blocks, the feet's positions and the moment point
/// instead of J's n x n and A's 6 x n, and it keeps W J's blocks alone.
/// The values are the double solve's of problem.values().
inline Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const CompactDistributionProblem& problem,
                                                                          const DistributionOptions& options) {
  const DistributionAtValues d = distribution_at_values(problem.values(), options);
  const int n = d.n;
  Eigen::Matrix<Taped, Eigen::Dynamic, 1, 0, 12, 1> out(n);
  constexpr int kInputs = kLegCount * (12 + 3) + 3 + 6;
  std::array<std::int32_t, kInputs> inputs;
  int k = 0;
  std::int32_t last = -1;  // the largest index: < 0 when every input is a constant
  const auto input = [&](const Taped& x) {
    inputs[static_cast<std::size_t>(k++)] = x.index;
    last = std::max(last, x.index);
  };
  for (std::size_t f = 0; f < static_cast<std::size_t>(problem.stance_count); ++f)
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) input(problem.drive_jacobian[f](b, a));
      input(problem.drive_at_zero[f](b));
    }
  for (std::size_t f = 0; f < static_cast<std::size_t>(problem.stance_count); ++f)
    for (int j = 0; j < 3; ++j) input(problem.foot_positions[f](j));
  for (int j = 0; j < 3; ++j) input(problem.moment_point(j));
  for (int r = 0; r < 6; ++r) input(problem.required(r));
  if (last < 0) {
    for (int i = 0; i < n; ++i) out(i) = Taped(d.forces(i));
    return out;
  }
  std::array<double, distribution_node::kMaxValues> v;
  std::size_t at = distribution_node::keep_solution(d, v.data());
  for (int o = 0; o < n; o += 3)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) v[at++] = d.weights(o + b) * d.values.drive_jacobian(o + b, o + a);
  const int first = Tape::active()->node(&distribution_node::compact_reverse, nullptr, v.data(), at, inputs.data(),
                                         static_cast<std::size_t>(k), n);
  for (int i = 0; i < n; ++i) out(i) = Taped(d.forces(i), first + i);
  return out;
}

}  // namespace autodiff
}  // namespace landergait
