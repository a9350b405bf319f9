#pragma once
// Foot forces of a redundantly supported lander (three or four feet down):
// the distribution that minimises the weighted sum of squared actuator drive
// forces subject to the whole lander's wrench balance (docs/dynamics.md,
// section 6). For a given motion the leg model is linear in the foot force,
// so each stance leg's drive forces are exactly f_i = f0_i + J_i F_i; the
// balance is A F = b. The equality-constrained least-squares problem is
// solved in closed form from its KKT system.
#include <Eigen/Core>
#include <array>

#include "landergait/lander_dynamics.hpp"

namespace landergait {

struct DistributionOptions {
  /// Weight of each actuator's squared drive force (1/N^2), per leg (lander
  /// order) and strut (main, left, right). Default 1: the sum of squared forces.
  std::array<std::array<double, 3>, kLegCount> weights{{{{1, 1, 1}}, {{1, 1, 1}}, {{1, 1, 1}}, {{1, 1, 1}}}};
  /// Below this conditioning of the wrench balance (DistributionSummary) the
  /// support cannot balance the lander (fewer than three feet, or feet on a line).
  double min_conditioning = 1e-12;
};

/// The affine maps at one sample, for checks and for derivatives.
/// Unknowns: the stance feet's forces (W), three per stance foot in leg order.
struct DistributionProblem {
  int stance_count = 0;
  std::array<int, kLegCount> stance_legs{{-1, -1, -1, -1}};  ///< leg of unknown block k
  Eigen::Matrix<double, 12, 1> drive_at_zero = Eigen::Matrix<double, 12, 1>::Zero();  ///< f0: drive forces with no foot force, per stance block
  Eigen::Matrix<double, 12, 12> drive_jacobian = Eigen::Matrix<double, 12, 12>::Zero();  ///< block-diagonal J_i (N per N)
  Eigen::Matrix<double, 12, 1> weights = Eigen::Matrix<double, 12, 1>::Zero();
  Vec3 moment_point = Vec3::Zero();  ///< m, W: the body's origin, about which A and b take moments
  Eigen::Matrix<double, 6, 12> balance = Eigen::Matrix<double, 6, 12>::Zero();  ///< A: force and moment of the foot forces
  Eigen::Matrix<double, 6, 1> required = Eigen::Matrix<double, 6, 1>::Zero();  ///< b: the body's required wrench with no foot force
};

struct DistributionSummary {
  int stance_count = 0;
  double conditioning = 0.0;      ///< of the support: sigma_min / sigma_max of A (moment rows per largest lever arm), in [0, 1]
  double cost = 0.0;              ///< N^2, sum of weighted squared drive forces of the stance legs
  double wrench_residual = 0.0;   ///< |body_required| after the distribution (N and N m), ~round-off
};

/// The maps f0, J, A, b for `sample` (its pose and feet set; stance forces are ignored).
DistributionProblem distribution_problem(const LanderModel& lander, const DistributionOptions& options,
                                         LanderSample<double> sample);

/// Set the stance feet's forces of `sample` to the distribution and re-solve
/// it. Throws InputError naming the time when the support cannot balance the
/// lander.
DistributionSummary distribute_foot_forces(const LanderModel& lander, const DistributionOptions& options,
                                           LanderSample<double>& sample);

}  // namespace landergait
