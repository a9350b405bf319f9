#pragma once
// The body's prescribed motion (pose and its first and second derivatives,
// world frame W) and what it implies for every leg: the absolute motion of
// the leg base frame O0 (BaseMotion, in O0 coordinates) and a foot's motion
// relative to O0 from its motion in W. Exact derivatives, no differencing;
// templated on the scalar. Frames: docs/conventions.md, "World and body".
#include "landergait/model/lander_model.hpp"
#include "landergait/dynamics/leg_dynamics.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {

/// Pose of the body frame B in the world W with its derivatives, all in W
/// coordinates. The default is the body at rest, level, at W's origin.
template <class S> struct BodyPose {
  Vec3T<S> position = Vec3T<S>::Zero();              ///< m, origin of B in W
  Vec3T<S> velocity = Vec3T<S>::Zero();              ///< m/s
  Vec3T<S> acceleration = Vec3T<S>::Zero();          ///< m/s^2
  Mat3T<S> rotation = Mat3T<S>::Identity();          ///< columns: B's axes in W
  Vec3T<S> angular_velocity = Vec3T<S>::Zero();      ///< rad/s, in W
  Vec3T<S> angular_acceleration = Vec3T<S>::Zero();  ///< rad/s^2, in W
};

/// Attitude as Z-Y-X Euler angles (yaw psi, pitch theta, roll phi):
/// R = Rz(psi) Ry(theta) Rx(phi), with the angles' first and second time
/// derivatives. omega = psi' z + theta' (Rz y) + phi' (Rz Ry x), in W.
template <class S>
void set_attitude_zyx(const Vec3T<S>& angles, const Vec3T<S>& rates, const Vec3T<S>& accelerations,
                      BodyPose<S>& pose) {
  const Mat3T<S> Rz = rot_z(angles.x());
  const Mat3T<S> Rzy = Rz * rot_y(angles.y());
  pose.rotation = Rzy * rot_x(angles.z());
  const Vec3T<S> ez = Vec3T<S>::UnitZ();
  const Vec3T<S> ey = Rz.col(1);   // pitch axis after yaw
  const Vec3T<S> ex = Rzy.col(0);  // roll axis after yaw and pitch
  const Vec3T<S> w_zy = rates.x() * ez + rates.y() * ey;  // angular velocity of the frame Rz Ry
  pose.angular_velocity = w_zy + rates.z() * ex;
  // The axes ey, ex turn with Rz and Rz Ry: d(ey)/dt = psi' z x ey, d(ex)/dt = w_zy x ex.
  pose.angular_acceleration = accelerations.x() * ez + accelerations.y() * ey +
                              rates.y() * Vec3T<S>(rates.x() * ez).cross(ey) + accelerations.z() * ex +
                              rates.z() * w_zy.cross(ex);
}

/// Where leg i's base frame O0 is and how it moves.
template <class S> struct LegBase {
  Mat3T<S> rotation = Mat3T<S>::Identity();  ///< columns: O0's axes in W
  Vec3T<S> origin = Vec3T<S>::Zero();        ///< m, U1 in W
  BaseMotion<S> motion;                      ///< absolute motion and gravity, in O0 coordinates
};

/// The base frame of `leg` for the body's pose and world gravity.
template <class S>
LegBase<S> leg_base(const LegModel& leg, const BodyPose<S>& pose, const Vec3& gravity_world) {
  LegBase<S> b;
  b.rotation = pose.rotation * leg.mount_rotation.template cast<S>();
  const Vec3T<S> r = pose.rotation * leg.mount_position.template cast<S>();  // B origin -> U1, in W
  b.origin = pose.position + r;
  const Vec3T<S>& w = pose.angular_velocity;
  const Mat3T<S> to_o0 = b.rotation.transpose();
  b.motion.angular_velocity = to_o0 * w;
  b.motion.angular_acceleration = to_o0 * pose.angular_acceleration;
  b.motion.velocity = to_o0 * Vec3T<S>(pose.velocity + w.cross(r));
  b.motion.acceleration = to_o0 * Vec3T<S>(pose.acceleration + pose.angular_acceleration.cross(r) + w.cross(w.cross(r)));
  b.motion.gravity = to_o0 * gravity_world.template cast<S>();
  return b;
}

/// A foot moving with (p, v, a) in W, seen from the moving frame O0:
/// p0 = R^T (p - U1); its derivatives in O0 from a = a_U1 + al0 x p0 +
/// w0 x (w0 x p0) + 2 w0 x v0 + a0 (all in O0), the inverse of
/// detail::absolute_point. A stance foot is v = a = 0.
template <class S>
FootSample<S> foot_relative_to_base(const LegBase<S>& base, const S& time, const Vec3T<S>& p, const Vec3T<S>& v,
                                    const Vec3T<S>& a) {
  const Mat3T<S> to_o0 = base.rotation.transpose();
  const BaseMotion<S>& m = base.motion;
  FootSample<S> f;
  f.time = time;
  f.position = to_o0 * Vec3T<S>(p - base.origin);
  f.velocity = to_o0 * v - m.velocity - m.angular_velocity.cross(f.position);
  f.acceleration = to_o0 * a - m.acceleration - m.angular_acceleration.cross(f.position) -
                   m.angular_velocity.cross(m.angular_velocity.cross(f.position)) -
                   S(2) * m.angular_velocity.cross(f.velocity);
  return f;
}

/// Leg `leg`'s base frame (leg_base) and the foot moving with (p, v, a) in W
/// seen from it (foot_relative_to_base), what solve_lander_dynamics needs
/// of each leg before its kinematics.
template <class S>
void leg_base_and_foot(const LegModel& leg, const BodyPose<S>& pose, const Vec3& gravity_world, const S& time,
                       const Vec3T<S>& p, const Vec3T<S>& v, const Vec3T<S>& a, LegBase<S>& base, FootSample<S>& foot) {
  base = leg_base(leg, pose, gravity_world);
  foot = foot_relative_to_base(base, time, p, v, a);
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), a leg's base frame and its foot seen
/// from it are a single tape node with a hand-written reverse
/// (core/src/dynamics/leg_base_node.cpp): found by argument-dependent lookup
/// wherever leg_base_and_foot would run with Taped.
void leg_base_and_foot(const LegModel& leg, const BodyPose<Taped>& pose, const Vec3& gravity_world, const Taped& time,
                       const Vec3T<Taped>& p, const Vec3T<Taped>& v, const Vec3T<Taped>& a, LegBase<Taped>& base,
                       FootSample<Taped>& foot);
}  // namespace autodiff

}  // namespace landergait
