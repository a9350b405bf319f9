#pragma once
// A sampled foot trajectory in a leg's base frame O0: what the dynamics
// consume. Built from a FootPath in the step frame, read from CSV, or
// differentiated numerically (only to reproduce the paper's method).
#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/kinematics/step_frame.hpp"

namespace landergait {

using FootTrajectory = std::vector<FootSample<double>>;

/// Samples in O0 and their derivatives with respect to P trajectory
/// parameters (via-point times and values, durations): row 3i + axis of the
/// position/velocity/acceleration blocks, row i of the time block.
struct ParametrizedTrajectory {
  FootTrajectory samples;
  std::vector<std::string> parameter_names;
  Eigen::MatrixXd d_position;      ///< 3N x P
  Eigen::MatrixXd d_velocity;      ///< 3N x P
  Eigen::MatrixXd d_acceleration;  ///< 3N x P
  Eigen::MatrixXd d_time;          ///< N x P (zero when times do not move)
  int parameter_count() const { return static_cast<int>(parameter_names.size()); }
};

/// Sample a step-frame path and its derivatives with respect to the path's
/// parameters (FootPath::parameter_names(): via times and values), in O0.
ParametrizedTrajectory parametrize_in_leg(const FootPath<double>& path, const StepFrame& frame, int count);

/// Sample a step-frame path at `count` uniform times and map it into O0.
FootTrajectory sample_in_leg(const FootPath<double>& path, const StepFrame& frame, int count);

/// Read a CSV whose header has the columns t,px,py,pz,vx,vy,vz,ax,ay,az or
/// t,foot_x@O0,...,foot_vx@O0,...,foot_az@O0 (s, m, m/s, m/s^2, in O0; units
/// in brackets allowed), found by name; other columns are ignored, so the
/// forces CSV and a study's trajectories read back. Throws InputError naming
/// the file, line, column and sample time.
FootTrajectory read_foot_trajectory_csv(const std::string& path);
/// The same from a stream; `source` names it in messages.
FootTrajectory read_foot_trajectory_csv(std::istream& in, const std::string& source);

/// Write the short format, 17 significant digits (reads back exactly).
void write_foot_trajectory_csv(const std::string& path, const FootTrajectory& trajectory);

/// Replace velocities and accelerations by second-order finite differences
/// of the sampled positions (one-sided at the ends), as the paper did. For
/// reproducing the paper only: the exact derivatives are the default.
void differentiate_numerically(FootTrajectory& trajectory);

/// Checks: at least 2 samples, strictly increasing finite times, finite values.
void validate_trajectory(const FootTrajectory& trajectory, const std::string& source);

}  // namespace landergait
