// The prescribed motions of the whole-lander prototype. See
// include/landergait/whole_lander_motion.hpp.
#include "landergait/whole_lander_motion.hpp"

#include <stdexcept>
#include <utility>

#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {

BodyPose<double> body_pose_from_zyx(const Vec3& position, const Vec3& velocity, const Vec3& acceleration,
                            const Vec3& angles, const Vec3& angle_rates, const Vec3& angle_accelerations) {
  const double roll = angles.x(), pitch = angles.y(), yaw = angles.z();
  const double droll = angle_rates.x(), dpitch = angle_rates.y(), dyaw = angle_rates.z();
  const Mat3 Rz = rot_z(yaw), Rzy = Rz * rot_y(pitch);
  // The three rotation axes in W: W's z, the yawed y, the yawed-and-pitched x.
  const Vec3 a_yaw = Vec3::UnitZ(), a_pitch = Rz * Vec3::UnitY(), a_roll = Rzy * Vec3::UnitX();
  // a_pitch turns with the yaw rate, a_roll with yaw and pitch rates.
  const Vec3 da_pitch = (dyaw * a_yaw).cross(a_pitch);
  const Vec3 da_roll = (dyaw * a_yaw + dpitch * a_pitch).cross(a_roll);
  BodyPose<double> p;
  p.position = position;
  p.velocity = velocity;
  p.acceleration = acceleration;
  p.rotation = Rzy * rot_x(roll);
  p.angular_velocity = dyaw * a_yaw + dpitch * a_pitch + droll * a_roll;
  p.angular_acceleration = angle_accelerations.z() * a_yaw + angle_accelerations.y() * a_pitch +
                           angle_accelerations.x() * a_roll + dpitch * da_pitch + droll * da_roll;
  return p;
}

LegBaseFrame leg_base_frame(const LegModel& leg, const BodyPose<double>& body) {
  const Vec3 r = body.rotation * leg.mount_position;
  const Vec3& w = body.angular_velocity;
  LegBaseFrame f;
  f.origin = body.position + r;
  f.velocity = body.velocity + w.cross(r);
  f.acceleration = body.acceleration + body.angular_acceleration.cross(r) + w.cross(w.cross(r));
  f.rotation = body.rotation * leg.mount_rotation;
  f.angular_velocity = w;
  f.angular_acceleration = body.angular_acceleration;
  return f;
}

ActuatorMotion actuator_motion_from_foot(const LegModel& leg, FootMotion foot) {
  if (!foot) throw std::logic_error("actuator_motion_from_foot: empty foot motion");
  return [leg, foot = std::move(foot)](double t) {
    LegKinematics<double> k;
    solve_leg_kinematics(leg, foot(t), k);
    ActuatorMotionSample a;
    for (std::size_t j = 0; j < 3; ++j) {
      a.extension[j] = k.struts[j].extension;
      a.rate[j] = k.struts[j].extension_rate;
      a.acceleration[j] = k.struts[j].extension_acc;
    }
    return a;
  };
}

FootMotion stance_foot_motion(const LegModel& leg, BodyPath body, const Vec3& foot_in_world) {
  if (!body) throw std::logic_error("stance_foot_motion: empty body motion");
  return [leg, body = std::move(body), foot_in_world](double t) {
    // d = P - o = R r with P fixed: d' = -v_o = w x d + R r',
    // d'' = -a_o = al x d + w x (w x d) + 2 w x R r' + R r''.
    const LegBaseFrame f = leg_base_frame(leg, body(t));
    const Vec3& w = f.angular_velocity;
    const Vec3 d = foot_in_world - f.origin;
    const Vec3 Rv = -f.velocity - w.cross(d);
    const Vec3 Ra = -f.acceleration - f.angular_acceleration.cross(d) - w.cross(w.cross(d)) - 2.0 * w.cross(Rv);
    FootSample<double> s;
    s.time = t;
    s.position = f.rotation.transpose() * d;
    s.velocity = f.rotation.transpose() * Rv;
    s.acceleration = f.rotation.transpose() * Ra;
    return s;
  };
}

}  // namespace landergait
