#pragma once
// The foot-force distribution's solution with its derivatives in ceres::Jet
// lanes by the implicit-function theorem: the values from the double solve,
// the lanes by back-substitution with the KKT matrix factorised once in
// double, instead of Gaussian elimination on a Jet matrix (several times the
// cost per lane). The cycle gradient (gait_cycle_gradient.cpp) runs it; a test
// holds it to the Jet elimination (solve_distribution<Jet>) at round-off.
#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include "landergait/common/input_error.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"

namespace landergait {

/// The distribution's constraint rows and active set (double): none for
/// least squares; for the friction-aware QP, the active set its search finds.
inline void distribution_active_set(const DistributionProblem& problem, const DistributionOptions& options, ConeRows& cones,
                                    ActiveSet& active) {
  active = ActiveSet();
  cones = no_cone_rows();
  if (options.method != DistributionMethod::FrictionAware) return;
  cones = cone_rows(problem.stance_count, options);
  const ActiveSetSearch search = find_active_set(problem, cones, options);
  if (!search.feasible)
    throw InputError("friction-aware foot-force distribution: no foot forces hold the lander inside the friction cones");
  active = search.active;
}

/// The distribution's foot forces (double): least squares, or the
/// friction-aware QP's KKT system solved with its active set.
inline Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const DistributionProblem& problem, const DistributionOptions& options) {
  ConeRows cones;
  ActiveSet active;
  distribution_active_set(problem, options, cones, active);
  if (options.method != DistributionMethod::FrictionAware) return solve_distribution(problem);
  return solve_distribution(problem, cones, active).forces;
}

/// The double side of a distribution in a derivative scalar (Jet or tape):
/// its values' problem, the active set, K factorised once by
/// solve_distribution's own elimination (detail::DenseLu, so the KKT solution
/// is the double path's to the last bit) for the solution and the derivative
/// solves, with the pieces both derivative forms read.
struct DistributionAtValues {
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;
  DistributionProblem values;
  ConeRows cones;
  ActiveSet active;
  detail::DenseLu<double, 30> lu;         ///< K
  double scale = 1.0;                     ///< of H and g (their largest diagonal), held constant: F does not depend on it
  int n = 0;                              ///< unknowns: 3 per stance foot
  Vector forces;                          ///< F
  Vector weights;                         ///< w
  Vector drive;                           ///< f = J F + f0
  Eigen::Matrix<double, 6, 1> balance_scaled;  ///< y: the balance rows of the solution (-lambda / scale)
  /// J, the stance blocks of the drive Jacobian.
  auto jacobian() const { return values.drive_jacobian.topLeftCorner(n, n); }
  int kkt_size() const { return static_cast<int>(lu.rows()); }
};
/// The distribution of the problem `values` (a derivative scalar's problem at its values).
inline DistributionAtValues distribution_at_values(const DistributionProblem& values, const DistributionOptions& options) {
  DistributionAtValues d;
  d.values = values;
  distribution_active_set(d.values, options, d.cones, d.active);
  detail::KktMatrix<double> K;
  detail::KktVector<double> rhs;
  d.scale = detail::distribution_kkt(d.values, d.cones, d.active, K, rhs);
  detail::KktVector<double> x = rhs;
  d.lu = detail::DenseLu<double, 30>(K, x);
  d.n = 3 * values.stance_count;
  d.forces = x.head(d.n);
  d.weights = d.values.weights.head(d.n);
  d.drive = d.jacobian() * d.forces + d.values.drive_at_zero.head(d.n);
  d.balance_scaled = x.segment(d.n, 6);
  return d;
}
template <class S, class Value>
DistributionAtValues distribution_at_values(const DistributionProblemT<S>& problem, const DistributionOptions& options, const Value& value) {
  DistributionProblem values;
  values.stance_count = problem.stance_count;
  values.stance_legs = problem.stance_legs;
  values.drive_at_zero = problem.drive_at_zero.unaryExpr(value);
  values.drive_jacobian = problem.drive_jacobian.unaryExpr(value);
  values.weights = problem.weights;
  values.moment_point = problem.moment_point.unaryExpr(value);
  values.balance = problem.balance.unaryExpr(value);
  values.required = problem.required.unaryExpr(value);
  return distribution_at_values(values, options);
}

/// The same foot forces with their derivatives, by the implicit-function
/// theorem instead of elimination in Jets: the values are the double solve's
/// (the same functions on the Jets' values), and with the active set held
/// fixed the KKT system K x = rhs gives K dx = drhs - dK x, one
/// back-substitution per lane with K factorised once in double. The scale of
/// H and g (their largest diagonal) is held constant: F does not depend on it.
/// With f = J F + f0 (drive forces) and y the scaled balance multipliers:
///   K dx = [-(2 dJ^T W f + 2 J^T W (dJ F + df0)) / scale - dA^T y;  db - dA F;  0].
/// Exact wherever the active set does not change (as the Jet solve was).
template <int L>
Eigen::Matrix<ceres::Jet<double, L>, Eigen::Dynamic, 1, 0, 12, 1> distributed_forces(const DistributionProblemT<ceres::Jet<double, L>>& problem,
                                                                                     const DistributionOptions& options) {
  using Jet = ceres::Jet<double, L>;
  const DistributionAtValues d = distribution_at_values(problem, options, [](const Jet& x) { return x.a; });
  using Vector = DistributionAtValues::Vector;
  const int n = d.n, m = d.kkt_size();
  const auto J = d.jacobian();
  const Vector& w = d.weights;
  const Vector& F = d.forces;
  const Vector& f = d.drive;
  const Eigen::Matrix<double, 6, 1>& y = d.balance_scaled;
  Eigen::Matrix<double, Eigen::Dynamic, L, 0, 30, L> R = Eigen::Matrix<double, Eigen::Dynamic, L, 0, 30, L>::Zero(m, L);
  Eigen::Matrix<double, 12, 12> dJ;
  Eigen::Matrix<double, 6, 12> dA;
  for (int l = 0; l < L; ++l) {
    const auto lane = [l](const Jet& v) { return v.v(l); };
    dJ.topLeftCorner(n, n) = problem.drive_jacobian.topLeftCorner(n, n).unaryExpr(lane);
    dA.leftCols(n) = problem.balance.leftCols(n).unaryExpr(lane);
    const Vector df = dJ.topLeftCorner(n, n) * F + problem.drive_at_zero.head(n).unaryExpr(lane);
    R.col(l).head(n) = -(2.0 * (dJ.topLeftCorner(n, n).transpose() * w.cwiseProduct(f) + J.transpose() * w.cwiseProduct(df))) / d.scale -
                       dA.leftCols(n).transpose() * y;
    R.col(l).segment(n, 6) = problem.required.unaryExpr(lane) - dA.leftCols(n) * F;
  }
  const Eigen::Matrix<double, Eigen::Dynamic, L, 0, 30, L> dx = d.lu.solve(R);
  Eigen::Matrix<Jet, Eigen::Dynamic, 1, 0, 12, 1> out(n);
  for (int i = 0; i < n; ++i) {
    out(i).a = F(i);
    out(i).v = dx.row(i).transpose();
  }
  return out;
}

}  // namespace landergait
