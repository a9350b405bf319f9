#include "landergait/dynamics/foot_force_distribution.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait {

const char* distribution_method_name(DistributionMethod m) {
  return m == DistributionMethod::FrictionAware ? "friction-aware" : "least-squares";
}

bool parse_distribution_method(const std::string& name, DistributionMethod& m) {
  for (DistributionMethod c : {DistributionMethod::LeastSquares, DistributionMethod::FrictionAware})
    if (name == distribution_method_name(c)) {
      m = c;
      return true;
    }
  return false;
}

ConeRows cone_rows(int stance_count, const DistributionOptions& options) {
  const int facets = options.friction_facets;
  ConeRows r;
  r.per_foot = facets + 1;
  const int n = 3 * stance_count;
  r.C = decltype(r.C)::Zero(stance_count * r.per_foot, n);
  r.d = decltype(r.d)::Zero(stance_count * r.per_foot);
  // Tangent basis: W's x (the walking direction) projected onto the ground, then n x t1.
  const Vec3 normal = options.ground.normal.normalized();
  Vec3 t1 = Vec3::UnitX() - Vec3::UnitX().dot(normal) * normal;
  if (t1.norm() < 1e-6) t1 = Vec3::UnitY() - Vec3::UnitY().dot(normal) * normal;
  t1.normalize();
  const Vec3 t2 = normal.cross(t1);
  // Inscribed pyramid: vertices on the cone at phi = 2 pi j / m, so each facet
  // lies mu F_n cos(pi / m) from the axis, along its normal at 2 pi (j + 1/2) / m.
  const double reach = options.ground.friction_coefficient * std::cos(M_PI / facets);
  for (int k = 0; k < stance_count; ++k) {
    const int row = k * r.per_foot;
    r.C.block<1, 3>(row, 3 * k) = normal.transpose();
    r.d(row) = options.min_normal_force;
    for (int j = 0; j < facets; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / facets;
      r.C.block<1, 3>(row + 1 + j, 3 * k) = (reach * normal - std::cos(phi) * t1 - std::sin(phi) * t2).transpose();
    }
  }
  return r;
}

ActiveSetSearch find_active_set(const DistributionProblem& p, const ConeRows& cones, const DistributionOptions& options) {
  // Goldfarb & Idnani (1983) with the balance as equalities, on the scaled
  // problem of solve_distribution: x is the optimum of the current active
  // set; adding row q, its multiplier rises by t while x moves along z and
  // the active multipliers along -r, where [H N; N^T 0] [z; r] = [c_q; 0].
  // Every solve is a fresh factorisation of the (at most 30 x 30) KKT matrix.
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 30, 1>;
  const int n = 3 * p.stance_count, rows = static_cast<int>(cones.C.rows());
  ActiveSetSearch out;
  ActiveSet& set = out.active;
  std::array<double, 12> u{};  // multipliers of the active rows (scaled, >= 0)
  detail::KktMatrix<double> K;
  detail::KktVector<double> rhs;
  Eigen::PartialPivLU<detail::KktMatrix<double>> lu;
  Vector x;
  const auto optimum_of_set = [&] {
    detail::distribution_kkt(p, cones, set, K, rhs);
    lu.compute(K);
    const Vector sol = lu.solve(rhs);
    x = sol.head(n);
    for (int j = 0; j < set.count; ++j) u[static_cast<std::size_t>(j)] = -sol(n + 6 + j);
  };
  const auto is_active = [&](int row) {
    return std::find(set.rows.begin(), set.rows.begin() + set.count, row) != set.rows.begin() + set.count;
  };
  // Violations below this are round-off (N).
  const double tol = 1e-10 * std::max({1.0, p.required.head<3>().norm(), options.min_normal_force});
  optimum_of_set();
  for (;;) {
    int q = -1;
    double sq = -tol;
    for (int row = 0; row < rows; ++row) {
      const double s = cones.C.row(row).head(n).dot(x.head(n)) - cones.d(row);
      if (s < sq && !is_active(row)) {
        sq = s;
        q = row;
      }
    }
    if (q < 0) return out;
    for (;;) {
      if (++out.iterations > options.max_iterations)
        throw ResultError("friction-aware foot-force distribution: no optimal active set after " +
                          std::to_string(options.max_iterations) + " steps");
      Vector e = Vector::Zero(n + 6 + set.count);
      e.head(n) = cones.C.row(q).head(n).transpose();
      const Vector zr = lu.solve(e);
      const Vector z = zr.head(n);
      // Largest dual step: an active row whose multiplier reaches zero.
      double t_dual = std::numeric_limits<double>::infinity();
      int drop = -1;
      for (int j = 0; j < set.count; ++j) {
        const double rj = zr(n + 6 + j);
        if (rj > 1e-12 && u[static_cast<std::size_t>(j)] / rj < t_dual) {
          t_dual = u[static_cast<std::size_t>(j)] / rj;
          drop = j;
        }
      }
      // Full step: row q becomes active (z = 0: q depends on the active rows).
      const double cz = e.head(n).dot(z);
      const double t_full = cz > 1e-12 ? -sq / cz : std::numeric_limits<double>::infinity();
      if (!std::isfinite(t_dual) && !std::isfinite(t_full)) {
        out.feasible = false;
        return out;
      }
      const double t = std::min(t_dual, t_full);
      if (std::isfinite(t_full)) x += t * z;
      for (int j = 0; j < set.count; ++j) u[static_cast<std::size_t>(j)] -= t * zr(n + 6 + j);
      if (t_full <= t_dual) {
        if (set.count == static_cast<int>(set.rows.size()))
          throw ResultError("friction-aware foot-force distribution: more than 12 active cone rows");
        set.rows[static_cast<std::size_t>(set.count++)] = q;
        optimum_of_set();  // x and u afresh, free of the steps' round-off
        break;
      }
      for (int j = drop; j + 1 < set.count; ++j) {
        set.rows[static_cast<std::size_t>(j)] = set.rows[static_cast<std::size_t>(j + 1)];
        u[static_cast<std::size_t>(j)] = u[static_cast<std::size_t>(j + 1)];
      }
      --set.count;
      detail::distribution_kkt(p, cones, set, K, rhs);
      lu.compute(K);
      sq = e.head(n).dot(x) - cones.d(q);
    }
  }
}

namespace {

void check_options(const LanderModel& lander, const DistributionOptions& options) {
  for (int i = 0; i < kLegCount; ++i)
    for (double w : options.weights[static_cast<std::size_t>(i)])
      if (!(w > 0.0) || !std::isfinite(w))
        throw InputError("foot-force distribution: actuator weights of leg '" + lander.legs[static_cast<std::size_t>(i)].name +
                         "' must be positive and finite");
  if (options.method != DistributionMethod::FrictionAware) return;
  if (options.friction_facets < 3 || options.friction_facets > 32)
    throw InputError("friction-aware foot-force distribution: friction_facets must lie in [3, 32], got " +
                     std::to_string(options.friction_facets));
  if (!(options.min_normal_force >= 0.0) || !std::isfinite(options.min_normal_force))
    throw InputError("friction-aware foot-force distribution: min_normal_force must be finite and >= 0 N, got " +
                     format_number(options.min_normal_force));
  if (!(options.ground.friction_coefficient > 0.0) || !std::isfinite(options.ground.friction_coefficient))
    throw InputError("friction-aware foot-force distribution: the friction coefficient must be positive, got " +
                     format_number(options.ground.friction_coefficient));
}

}  // namespace

DistributionSummary distribute_foot_forces(const LanderModel& lander, const DistributionOptions& options,
                                           LanderSample<double>& sample) {
  check_options(lander, options);
  const DistributionProblem p = distribution_problem<double>(lander, options, sample);
  const int n = 3 * p.stance_count;
  DistributionSummary summary;
  summary.stance_count = p.stance_count;
  // Conditioning of the support: singular values of A with the moment rows
  // divided by the feet's largest lever arm (both blocks in N).
  double lever = 0.0;
  for (int k = 0; k < p.stance_count; ++k)
    lever = std::max(lever, (sample.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].position - p.moment_point).norm());
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 12> A = p.balance.leftCols(n);
  if (lever > 0.0) A.bottomRows<3>() /= lever;
  if (n >= 6) {
    const Eigen::JacobiSVD<decltype(A)> svd(A);
    summary.conditioning = svd.singularValues()(5) / svd.singularValues()(0);
  }
  if (!(summary.conditioning >= options.min_conditioning))
    throw InputError("foot-force distribution at t = " + format_number(sample.time) + " s: " +
                     std::to_string(p.stance_count) +
                     " stance feet cannot balance the lander's wrench (need three or more feet not on a line; "
                     "conditioning " + format_number(summary.conditioning) + ")");
  ConeRows cones;
  ActiveSet active;
  if (options.method == DistributionMethod::FrictionAware) {
    cones = cone_rows(p.stance_count, options);
    const ActiveSetSearch search = find_active_set(p, cones, options);
    if (!search.feasible) {
      std::string legs;
      for (int k = 0; k < p.stance_count; ++k)
        legs += (k ? ", '" : "'") + lander.legs[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].name + "'";
      throw InputError("foot-force distribution at t = " + format_number(sample.time) + " s: no foot forces of the stance legs " +
                       legs + " hold the lander inside their friction cones (mu = " +
                       format_number(options.ground.friction_coefficient) + ", a " + std::to_string(options.friction_facets) +
                       "-facet pyramid, normal force >= " + format_number(options.min_normal_force) + " N)");
    }
    active = search.active;
    for (int j = 0; j < active.count; ++j)
      ++(active.rows[static_cast<std::size_t>(j)] % cones.per_foot == 0 ? summary.active_normals : summary.active_facets);
  }
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> F = solve_distribution(p, cones, active).forces;
  for (int k = 0; k < p.stance_count; ++k)
    sample.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].force = F.segment<3>(3 * k);
  solve_lander_dynamics(lander, sample);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> f = p.drive_at_zero.head(n) + p.drive_jacobian.topLeftCorner(n, n) * F;
  summary.cost = f.dot(p.weights.head(n).asDiagonal() * f);
  summary.wrench_residual = std::hypot(sample.body_required.force.norm(), sample.body_required.moment.norm());
  return summary;
}

}  // namespace landergait
