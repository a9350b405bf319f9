#pragma once
// The foot-force distribution's problem on a recorded pass
// (autodiff/tape_scalar.hpp) in the form it is made of: per stance block the
// drive Jacobian's 3x3 block J_k, f0_k and the foot's position p_k (A's
// moment rows are [p_k - m]x), the moment point m and b. DistributionProblemT
// <Taped> holds a 12x12 J and a 6x12 A of Taped values, mostly constant
// zeros, and its [r]x recorded entry by entry; this form fills and records
// neither. Its node (taped_distribution.hpp) takes these as inputs, and the
// double problem at its values (values()) is unloaded_distribution_problem
// <double>'s to the last bit, so the node's forces are the evaluation's.
#include <array>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"

namespace landergait {
namespace autodiff {

struct CompactDistributionProblem {
  int stance_count = 0;
  std::array<int, kLegCount> stance_legs{{-1, -1, -1, -1}};  ///< leg of unknown block k
  std::array<Vec3T<Taped>, kLegCount> drive_at_zero;          ///< f0_k, per stance block
  std::array<Mat3T<Taped>, kLegCount> drive_jacobian;         ///< J_k (N per N), per stance block
  Eigen::Matrix<double, 12, 1> weights = Eigen::Matrix<double, 12, 1>::Zero();
  Vec3T<Taped> moment_point;                          ///< m, W: the body's origin
  std::array<Vec3T<Taped>, kLegCount> foot_positions;  ///< p_k, W, per stance block
  Eigen::Matrix<Taped, 6, 1> required;                ///< b

  /// The problem at the values, entry for entry as unloaded_distribution_problem builds it.
  DistributionProblem values() const {
    const auto value = [](const Taped& x) { return x.a; };
    DistributionProblem p;
    p.stance_count = stance_count;
    p.stance_legs = stance_legs;
    p.weights = weights;
    p.moment_point = moment_point.unaryExpr(value);
    p.required = required.unaryExpr(value);
    for (int k = 0; k < stance_count; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      p.drive_jacobian.block<3, 3>(3 * k, 3 * k) = drive_jacobian[ku].unaryExpr(value);
      p.drive_at_zero.segment<3>(3 * k) = drive_at_zero[ku].unaryExpr(value);
      const Vec3 r = foot_positions[ku].unaryExpr(value) - p.moment_point;
      p.balance.block<3, 3>(0, 3 * k).setIdentity();
      Mat3 rx;
      rx << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
      p.balance.block<3, 3>(3, 3 * k) = rx;
    }
    return p;
  }
};

/// unloaded_distribution_problem on a recorded pass, in the compact form:
/// the stance forces of `s` set to zero and it solved, the same maps.
inline CompactDistributionProblem unloaded_compact_problem(const LanderModel& lander, const DistributionOptions& options,
                                                           LanderSample<Taped>& s) {
  CompactDistributionProblem p;
  for (auto& f : s.feet) f.force.setZero();
  solve_lander_dynamics(lander, s);
  p.moment_point = s.pose.position;
  p.required.head<3>() = s.body_required.force;
  p.required.tail<3>() = s.body_required.moment - p.moment_point.cross(s.body_required.force);
  for (std::size_t i = 0; i < kLegCount; ++i) {
    if (!s.feet[i].stance) continue;
    const auto k = static_cast<std::size_t>(p.stance_count++);
    p.stance_legs[k] = static_cast<int>(i);
    p.drive_jacobian[k] = foot_force_drive_jacobian(lander.legs[i], s.legs[i].kinematics, s.bases[i].rotation);  // the node
    for (std::size_t j = 0; j < 3; ++j) {
      p.drive_at_zero[k](static_cast<Eigen::Index>(j)) = s.legs[i].dynamics.drive_force[j];
      p.weights(static_cast<Eigen::Index>(3 * k + j)) = options.weights[i][j];
    }
    p.foot_positions[k] = s.feet[i].position;
  }
  return p;
}

/// add_foot_forces_to_drives for the compact problem (found by ADL).
template <class Forces> void add_foot_forces_to_drives(const CompactDistributionProblem& p, const Forces& F, LanderSample<Taped>& s) {
  for (int k = 0; k < p.stance_count; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const auto i = static_cast<std::size_t>(p.stance_legs[ku]);
    const Vec3T<Taped> force = F.template segment<3>(3 * k);
    s.feet[i].force = force;
    add_foot_force_to_leg(p.drive_at_zero[ku], p.drive_jacobian[ku], force, s.bases[i].rotation, s.legs[i]);  // the node
  }
}

}  // namespace autodiff
}  // namespace landergait
