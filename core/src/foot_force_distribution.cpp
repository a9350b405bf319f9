#include "landergait/foot_force_distribution.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "landergait/format.hpp"
#include "landergait/input_error.hpp"

namespace landergait {

namespace {

Mat3 cross_matrix(const Vec3& p) {
  Mat3 m;
  m << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return m;
}

}  // namespace

DistributionProblem distribution_problem(const LanderModel& lander, const DistributionOptions& options,
                                         LanderSample<double> s) {
  DistributionProblem p;
  for (auto& f : s.feet) f.force.setZero();
  solve_lander_dynamics(lander, s);
  // Moments about the body's origin: lever arms of the order of the lander's
  // size wherever it walks, so the balance rows are well scaled.
  p.moment_point = s.pose.position;
  p.required.head<3>() = s.body_required.force;
  p.required.tail<3>() = s.body_required.moment - p.moment_point.cross(s.body_required.force);
  for (int i = 0; i < kLegCount; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (!s.feet[iu].stance) continue;
    const int k = p.stance_count++;
    p.stance_legs[static_cast<std::size_t>(k)] = i;
    const LegModel& leg = lander.legs[iu];
    const LegSample<double>& ls = s.legs[iu];
    // The leg is linear in its foot force for a given motion: unit forces give J_i exactly.
    LegDynamics<double> d;
    for (int c = 0; c < 3; ++c) {
      solve_leg_dynamics(leg, ls.kinematics, s.bases[iu].motion, Vec3(s.bases[iu].rotation.row(c).transpose()), d);
      for (int j = 0; j < 3; ++j)
        p.drive_jacobian(3 * k + j, 3 * k + c) = d.drive_force[static_cast<std::size_t>(j)] - ls.dynamics.drive_force[static_cast<std::size_t>(j)];
    }
    for (int j = 0; j < 3; ++j) {
      p.drive_at_zero(3 * k + j) = ls.dynamics.drive_force[static_cast<std::size_t>(j)];
      p.weights(3 * k + j) = options.weights[iu][static_cast<std::size_t>(j)];
    }
    p.balance.block<3, 3>(0, 3 * k) = Mat3::Identity();
    p.balance.block<3, 3>(3, 3 * k) = cross_matrix(s.feet[iu].position - p.moment_point);
  }
  return p;
}

DistributionSummary distribute_foot_forces(const LanderModel& lander, const DistributionOptions& options,
                                           LanderSample<double>& sample) {
  for (int i = 0; i < kLegCount; ++i)
    for (double w : options.weights[static_cast<std::size_t>(i)])
      if (!(w > 0.0) || !std::isfinite(w))
        throw InputError("foot-force distribution: actuator weights of leg '" + lander.legs[static_cast<std::size_t>(i)].name +
                         "' must be positive and finite");
  const DistributionProblem p = distribution_problem(lander, options, sample);
  const int n = 3 * p.stance_count;
  DistributionSummary summary;
  summary.stance_count = p.stance_count;
  // KKT of min (f0 + J F)^T W (f0 + J F) s.t. A F = b:
  //   [H A^T; A 0] [F; lambda] = [-g; b],  H = 2 J^T W J,  g = 2 J^T W f0.
  // H and g are scaled by the largest diagonal of H so both blocks are O(1).
  using Kkt = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 18, 18>;
  using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 18, 1>;
  const auto J = p.drive_jacobian.topLeftCorner(n, n);
  const auto W = p.weights.head(n).asDiagonal();
  Kkt H = 2.0 * J.transpose() * W * J;
  KktVector g = 2.0 * J.transpose() * (W * p.drive_at_zero.head(n));
  const double scale = n > 0 ? H.diagonal().maxCoeff() : 1.0;
  Kkt K = Kkt::Zero(n + 6, n + 6);
  K.topLeftCorner(n, n) = H / scale;
  K.topRightCorner(n, 6) = p.balance.leftCols(n).transpose();
  K.bottomLeftCorner(6, n) = p.balance.leftCols(n);
  KktVector rhs(n + 6);
  rhs.head(n) = -g / scale;
  rhs.tail(6) = p.required;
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
  const KktVector x = Eigen::FullPivLU<Kkt>(K).solve(rhs);
  for (int k = 0; k < p.stance_count; ++k)
    sample.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].force = x.segment<3>(3 * k);
  solve_lander_dynamics(lander, sample);
  const KktVector f = p.drive_at_zero.head(n) + J * x.head(n);
  summary.cost = f.dot(W * f);
  summary.wrench_residual = std::hypot(sample.body_required.force.norm(), sample.body_required.moment.norm());
  return summary;
}

}  // namespace landergait
