#pragma once
// Exact inverse kinematics of one Hooke-prismatic strut (a U-P chain) from
// the position, velocity and acceleration of its end point. The same routine
// serves the main strut (end = foot, base frame = O0) and the auxiliary
// struts (end = ball centre S2/S3, base frame = the Hooke joint's own frame).
// Derivation: docs/kinematics.md.
#include <cmath>

#include "landergait/common/math_types.hpp"
#include "landergait/common/scalar_ops.hpp"

namespace landergait {

template <class S> struct StrutState {
  S angle_a{0}, angle_b{0}, extension{0};        ///< theta_a, theta_b (rad), b (m)
  S rate_a{0}, rate_b{0}, extension_rate{0};     ///< rad/s, m/s
  S acc_a{0}, acc_b{0}, extension_acc{0};        ///< rad/s^2, m/s^2
  S length{0};                                   ///< m, L = B + b
  S cos_b{1};                                    ///< cos(theta_b): Hooke gimbal lock at 0
  Mat3T<S> rotation = Mat3T<S>::Identity();      ///< strut frame in O0 (x along the strut)
  Mat3T<S> cross_rotation = Mat3T<S>::Identity(); ///< Hooke cross frame R_base Rz(theta_a) in O0
  Vec3T<S> axis_a = Vec3T<S>::UnitZ();           ///< first Hooke axis, O0
  Vec3T<S> axis_b = Vec3T<S>::UnitZ();           ///< second Hooke axis (strut z), O0
  Vec3T<S> omega = Vec3T<S>::Zero();             ///< strut angular velocity relative to O0
  Vec3T<S> alpha = Vec3T<S>::Zero();             ///< its derivative in O0
  Vec3T<S> tip = Vec3T<S>::Zero();               ///< end point, O0
  Vec3T<S> tip_velocity = Vec3T<S>::Zero();
  Vec3T<S> tip_acceleration = Vec3T<S>::Zero();
};

/// Solve a strut whose Hooke centre is `origin` with base axes `base` (columns,
/// in O0), fixed length B, for an end point at p with velocity v and
/// acceleration a (all relative to O0). Branch: cos(theta_b) > 0.
template <class S>
void solve_strut(const Mat3& base, const Vec3& origin, double fixed_length, const Vec3T<S>& p,
                 const Vec3T<S>& v, const Vec3T<S>& a, StrutState<S>& out) {
  using std::atan2;
  using std::sqrt;
  const Mat3T<S> Rb = base.template cast<S>();
  const Vec3T<S> d = p - origin.template cast<S>();
  const Vec3T<S> dl = Rb.transpose() * d;  // in the joint's base frame
  const S rho = sqrt(dl.x() * dl.x() + dl.y() * dl.y());
  const S L = d.norm();
  out.angle_a = atan2(dl.y(), dl.x());
  out.angle_b = atan2(-dl.z(), rho);
  out.length = L;
  out.extension = L - S(fixed_length);
  out.cos_b = rho / L;
  // Rz(theta_a) Rx(-pi/2) Rz(theta_b) from the direction cosines, without trigonometry.
  const auto off_axis = S(0) < rho;  // else gimbal lock: theta_a is arbitrary, take 0
  const S ca = select(off_axis, dl.x() / rho, S(1)), sa = select(off_axis, dl.y() / rho, S(0));
  const S cb = out.cos_b, sb = -dl.z() / L;
  Mat3T<S> local;
  local << ca * cb, -ca * sb, -sa, sa * cb, -sa * sb, ca, -sb, -cb, S(0);
  out.rotation = Rb * local;
  Mat3T<S> cross;
  cross << ca, -sa, S(0), sa, ca, S(0), S(0), S(0), S(1);
  out.cross_rotation = Rb * cross;
  const Vec3T<S> u = out.rotation.col(0);
  const Vec3T<S> y = out.rotation.col(1);
  out.axis_a = Rb.col(2);
  out.axis_b = out.rotation.col(2);
  const Vec3T<S>& za = out.axis_a;
  const Vec3T<S>& zb = out.axis_b;

  // Velocity: v = Ldot u + L cos_b theta_a' zb + L theta_b' y  ({u, y, zb} orthonormal).
  const S Lcb = L * out.cos_b;
  out.rate_a = zb.dot(v) / Lcb;
  out.rate_b = y.dot(v) / L;
  out.extension_rate = u.dot(v);
  out.omega = out.rate_a * za + out.rate_b * zb;

  // Acceleration: the same basis after removing the velocity-product terms.
  const Vec3T<S>& w = out.omega;
  const Vec3T<S> za_x_zb = za.cross(zb);
  const Vec3T<S> known = S(2) * out.extension_rate * w.cross(u) + L * w.cross(w.cross(u)) +
                         L * out.rate_a * out.rate_b * za_x_zb.cross(u);
  const Vec3T<S> r = a - known;
  out.acc_a = zb.dot(r) / Lcb;
  out.acc_b = y.dot(r) / L;
  out.extension_acc = u.dot(r);
  out.alpha = out.acc_a * za + out.acc_b * zb + out.rate_a * out.rate_b * za_x_zb;

  out.tip = p;
  out.tip_velocity = v;
  out.tip_acceleration = a;
}

/// Forward kinematics of one strut (paper eq. 3 generalised): the end point
/// for joint angles and extension.
template <class S>
Vec3T<S> strut_tip(const Mat3& base, const Vec3& origin, double fixed_length, const S& angle_a,
                   const S& angle_b, const S& extension) {
  using std::cos;
  using std::sin;
  const Vec3T<S> dir(cos(angle_a) * cos(angle_b), sin(angle_a) * cos(angle_b), -sin(angle_b));
  return origin.template cast<S>() + base.template cast<S>() * dir * (S(fixed_length) + extension);
}

}  // namespace landergait
