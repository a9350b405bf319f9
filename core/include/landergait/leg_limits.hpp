#pragma once
// Joint limits and near-singular configurations of one leg at one sample.
#include <string>
#include <vector>

#include "landergait/lander_model.hpp"
#include "landergait/leg_kinematics.hpp"

namespace landergait {

/// One limit that a sample violates.
struct LimitViolation {
  int leg = 0;                 ///< leg index 0..3
  double time = 0.0;           ///< s
  std::string limit;           ///< e.g. "stroke b2", "hooke U1 theta_b", "condition number"
  double value = 0.0;          ///< the offending value (SI)
  double bound = 0.0;          ///< the bound it crossed
  std::string describe() const;
};

/// Margins to every limit at one sample (positive = inside).
struct LegMargins {
  std::array<double, 3> stroke_lower{{0, 0, 0}};   ///< m, b_i - b_min
  std::array<double, 3> stroke_upper{{0, 0, 0}};   ///< m, b_max - b_i
  std::array<double, 6> hooke{{0, 0, 0, 0, 0, 0}}; ///< rad, distance to the nearer angle limit (U1a, U1b, U2a, ...)
  double condition_number = 1.0;                   ///< of the actuator Jacobian db/dp
};

/// The actuator Jacobian db/dp (dimensionless) at a pose: rows b1, b2, b3.
Mat3 actuator_jacobian(const LegModel& leg, const LegKinematics<double>& k);

/// Condition number of the actuator Jacobian (from the eigenvalues of J^T J).
double actuator_condition_number(const LegModel& leg, const LegKinematics<double>& k);

/// Margins at a pose.
LegMargins leg_margins(const LegModel& leg, const LegKinematics<double>& k);

/// Violations at a pose (appends to `out`).
void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      int leg_index, double time, std::vector<LimitViolation>& out);
/// The same with the condition number already computed.
void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      double condition_number, int leg_index, double time, std::vector<LimitViolation>& out);

/// Forward kinematics in actuator space: the foot position for extensions
/// (b1, b2, b3), by Newton's method from `guess`. Throws InputError if it
/// does not converge (extensions outside the assembly range).
Vec3 foot_from_extensions(const LegModel& leg, const Vec3& extensions, const Vec3& guess,
                          double tolerance = 1e-13, int max_iterations = 50);

}  // namespace landergait
