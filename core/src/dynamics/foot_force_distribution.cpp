#include "landergait/dynamics/foot_force_distribution.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait {

DistributionSummary distribute_foot_forces(const LanderModel& lander, const DistributionOptions& options,
                                           LanderSample<double>& sample) {
  for (int i = 0; i < kLegCount; ++i)
    for (double w : options.weights[static_cast<std::size_t>(i)])
      if (!(w > 0.0) || !std::isfinite(w))
        throw InputError("foot-force distribution: actuator weights of leg '" + lander.legs[static_cast<std::size_t>(i)].name +
                         "' must be positive and finite");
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
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> F = solve_distribution(p);
  for (int k = 0; k < p.stance_count; ++k)
    sample.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].force = F.segment<3>(3 * k);
  solve_lander_dynamics(lander, sample);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> f = p.drive_at_zero.head(n) + p.drive_jacobian.topLeftCorner(n, n) * F;
  summary.cost = f.dot(p.weights.head(n).asDiagonal() * f);
  summary.wrench_residual = std::hypot(sample.body_required.force.norm(), sample.body_required.moment.norm());
  return summary;
}

}  // namespace landergait
