#pragma once
// The prescribed motions of the whole-lander prototype: the body's pose with
// its derivatives (a ZYX-angle helper), the motion of each leg's base frame
// O0, the actuators' extensions, and the foot of a stance leg relative to O0.
// Plain rigid-body kinematics, no Simbody. See docs/virtual-prototype.md,
// "The whole lander", and docs/conventions.md, "Body pose".
#include <array>
#include <functional>

#include "landergait/dynamics/body_motion.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/virtual_prototype.hpp"

namespace landergait {

// The pose itself is the project's BodyPose<double> (a plain struct, all in W);
// the prototype computes every rate of it on its own.

/// A pose from ZYX angles (yaw psi about W's z, then pitch theta about the
/// new y, then roll phi about the newest x: R_WB = Rz(psi) Ry(theta) Rx(phi))
/// and their first and second time derivatives; the angular velocity and
/// acceleration follow exactly. `angles` = (roll phi, pitch theta, yaw psi),
/// so that angles = 0 is B parallel to W. Any quintic path of the six
/// numbers (position, angles) feeds this directly.
BodyPose<double> body_pose_from_zyx(const Vec3& position, const Vec3& velocity, const Vec3& acceleration,
                            const Vec3& angles, const Vec3& angle_rates, const Vec3& angle_accelerations);

/// The body's prescribed motion as a function of time (s).
using BodyPath = std::function<BodyPose<double>(double)>;

/// The motion of a leg's base frame O0 (origin U1) in W, rigidly attached to the body.
struct LegBaseFrame {
  Vec3 origin = Vec3::Zero();                ///< m, U1 in W
  Vec3 velocity = Vec3::Zero();              ///< m/s
  Vec3 acceleration = Vec3::Zero();          ///< m/s^2
  Mat3 rotation = Mat3::Identity();          ///< R_W,O0: columns X0, Y0, Z0 in W
  Vec3 angular_velocity = Vec3::Zero();      ///< rad/s, in W (the body's)
  Vec3 angular_acceleration = Vec3::Zero();  ///< rad/s^2, in W
};
/// Plain rigid-body kinematics of O0 from the body's pose.
LegBaseFrame leg_base_frame(const LegModel& leg, const BodyPose<double>& body);

/// The extensions of one leg's three actuators (main, aux left, aux right)
/// and their first and second time derivatives.
struct ActuatorMotionSample {
  std::array<double, 3> extension{{0, 0, 0}};     ///< m, b_j
  std::array<double, 3> rate{{0, 0, 0}};          ///< m/s, b_j'
  std::array<double, 3> acceleration{{0, 0, 0}};  ///< m/s^2, b_j''
};
/// One leg's prescribed actuator motion as a function of time (s).
using ActuatorMotion = std::function<ActuatorMotionSample(double)>;

/// The actuator motion that makes the foot follow `foot` (relative to O0),
/// from the project's exact inverse kinematics (the motion-driver input, as
/// in the swing prototype).
ActuatorMotion actuator_motion_from_foot(const LegModel& leg, FootMotion foot);

/// A stance foot: the foot stays at the world point `foot_in_world` while the
/// body follows `body`; its motion relative to O0 (position, derivatives in
/// O0 coordinates) by plain rigid-body kinematics.
FootMotion stance_foot_motion(const LegModel& leg, BodyPath body, const Vec3& foot_in_world);

}  // namespace landergait
