#pragma once
// The lander description: an immutable set of parameters in SI units.
// Frames and sign conventions are defined once, in docs/conventions.md.
#include <array>
#include <string>

#include "landergait/model/actuator_model.hpp"
#include "landergait/common/math_types.hpp"
#include "landergait/model/leg_number.hpp"

namespace landergait {

/// Mass properties of one rigid body, expressed in that body's own frame.
struct RigidBodyInertia {
  double mass = 0.0;                      ///< kg
  Vec3 com = Vec3::Zero();                ///< m, centre of mass in the body frame
  Mat3 inertia = Mat3::Zero();            ///< kg m^2, about the centre of mass, body-frame axes
};

/// A Hooke (universal) joint on the body. Its base frame has the first
/// revolute axis along z; the second axis is the z axis of the strut frame
/// (R_base * Rz(theta_a) * Rx(-pi/2) * Rz(theta_b)), see docs/conventions.md.
struct HookeJointModel {
  Vec3 position = Vec3::Zero();           ///< m, cross centre in the leg base frame O0
  Mat3 rotation = Mat3::Identity();       ///< columns: the joint base frame's axes in O0
  std::array<double, 2> first_angle_limits{{-1.0, 1.0}};   ///< rad, theta_a
  std::array<double, 2> second_angle_limits{{-1.0, 1.0}};  ///< rad, theta_b
  double force_offset = 0.0;              ///< m, paper's c: bearing point offset along the second axis
  RigidBodyInertia cross;                 ///< in the cross frame R_base * Rz(theta_a)
};

/// A telescopic strut: fixed part on the Hooke joint, sliding part at the end.
struct StrutModel {
  double fixed_length = 0.0;              ///< m, B_i: Hooke centre to the fixed part's end
  std::array<double, 2> stroke_limits{{0.0, 0.0}};  ///< m, bounds on the extension b_i
  double force_limit = 1e4;              ///< N, |actuator force| limit
  double power_limit = 1e3;              ///< W, |actuator mechanical power| limit
  RigidBodyInertia fixed_part;            ///< link 1/3/5, frame origin at the Hooke centre
  RigidBodyInertia sliding_part;          ///< link 2/4/6, frame origin at the strut's end
  ActuatorModel actuator;                 ///< friction and drive of its prismatic joint
};

/// Which strut of a leg: the main strut and the two auxiliary struts.
enum StrutIndex : int { kMain = 0, kAuxLeft = 1, kAuxRight = 2 };

/// One leg: a main strut on U1 plus two auxiliary struts on U2, U3 whose
/// ends meet the main strut's fixed part at ball joints S2, S3.
struct LegModel {
  std::string name;
  Vec3 mount_position = Vec3::Zero();     ///< m, U1 in the body frame B
  Mat3 mount_rotation = Mat3::Identity(); ///< columns: X0, Y0, Z0 of frame O0 in B
  std::array<HookeJointModel, 3> hooke;   ///< U1 (origin of O0, rotation I), U2, U3
  std::array<StrutModel, 3> struts;       ///< main (B1,b1), left aux (B2,b2), right aux (B3,b3)
  std::array<Vec3, 2> ball_in_o3{{Vec3::Zero(), Vec3::Zero()}};  ///< S2, S3 in frame O3
  Vec3 home_foot = Vec3::Zero();          ///< m, standing foot position in O0
};

/// The body: a regular square frustum.
struct BodyModel {
  double top_half_width = 0.0;            ///< m
  double bottom_half_width = 0.0;         ///< m
  double height = 0.0;                    ///< m
  RigidBodyInertia inertia;               ///< in the body frame B (origin at the geometric centre)
};

/// Limits on near-singular configurations.
struct KinematicLimits {
  double max_condition_number = 1e3;      ///< of the actuator Jacobian db/dp
  double min_hooke_cos = 0.05;            ///< cos(theta_b) below this: Hooke gimbal lock
};

/// The whole lander.
struct LanderModel {
  std::string name;
  std::string source;                     ///< the file it came from (for messages)
  BodyModel body;
  std::array<LegModel, 4> legs;
  Vec3 gravity_world = Vec3(0.0, 0.0, -1.62);  ///< m/s^2, world frame W (z up)
  double frame_tilt = 0.0;                ///< rad, paper's theta0 (informational once legs are placed)
  KinematicLimits limits;

  /// Gravity in the base frame O0 of a leg, with the body level (swing phase).
  Vec3 gravity_in_leg(LegNumber leg) const {
    return legs[static_cast<std::size_t>(leg.index())].mount_rotation.transpose() * gravity_world;
  }
  /// Whether any drive has a holding brake (the brake's smoothing width matters).
  bool has_holding_brake() const {
    for (const LegModel& leg : legs)
      for (const StrutModel& s : leg.struts)
        if (s.actuator.drive.holding_brake) return true;
    return false;
  }
};

}  // namespace landergait
