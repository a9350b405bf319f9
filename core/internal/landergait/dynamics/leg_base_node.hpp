#pragma once
// One leg's base frame and its foot seen from it (leg_base_and_foot,
// body_motion.hpp) as a single node of a recorded pass
// (autodiff/tape_scalar.hpp, Tape::node): the forward runs leg_base<double>
// and foot_relative_to_base<double> on the inputs' values, the reverse below
// is their hand-written vector-Jacobian product with respect to every input
// they read: the body's pose (rotation entries independent) and world
// gravity, and the foot's motion in W. Right for any moving, rotating body.
// Templated on the scalar, branch-free, allocation-free. docs/dynamics.md,
// "A leg's base frame and its foot as a tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/body_motion.hpp"

namespace landergait {
namespace base_node_detail {

/// References to leg_base_and_foot's inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them.
template <class P, class V> struct InputRefs {
  P& pose;
  V& gravity;
  V& p;
  V& v;
  V& a;
};

/// Calls f(x, y, ...) for every scalar leg_base_and_foot reads, in a fixed
/// order (the node's input layout), on the same entry of each of the
/// same-shaped inputs in (members pose, gravity, p, v, a): the pose, gravity
/// (a constant of the model, kept for the reverse), then the foot's
/// position, velocity and acceleration in W.
template <class F, class... I> void for_each_input_of(F&& f, I&... in) {
  node_layout::vec3(f, in.pose.position...);
  node_layout::vec3(f, in.pose.velocity...);
  node_layout::vec3(f, in.pose.acceleration...);
  node_layout::mat3(f, in.pose.rotation...);
  node_layout::vec3(f, in.pose.angular_velocity...);
  node_layout::vec3(f, in.pose.angular_acceleration...);
  node_layout::vec3(f, in.gravity...);
  node_layout::vec3(f, in.p...);
  node_layout::vec3(f, in.v...);
  node_layout::vec3(f, in.a...);
}
/// Calls f(x) for every scalar leg_base_and_foot reads (for_each_input_of on one set).
template <class P, class V, class F> void for_each_input(P& pose, V& gravity, V& p, V& v, V& a, F&& f) {
  InputRefs<P, V> in{pose, gravity, p, v, a};
  for_each_input_of(f, in);
}
inline constexpr int kInputCount = 24 + 3 + 9;  ///< the pose, gravity, the foot

/// Calls f(x, y, ...) for every scalar of the LegBases `base`, on the same
/// entry of each: the first part of the node's output layout. Always
/// inlined: GCC 12 made it a call, ~120 instructions a node more.
template <class F, class... B> LANDERGAIT_ALWAYS_INLINE void for_each_base_output_of(F&& f, B&... base) {
  node_layout::mat3(f, base.rotation...);
  node_layout::vec3(f, base.origin...);
  node_layout::vec3(f, base.motion.angular_velocity...);
  node_layout::vec3(f, base.motion.angular_acceleration...);
  node_layout::vec3(f, base.motion.velocity...);
  node_layout::vec3(f, base.motion.acceleration...);
  node_layout::vec3(f, base.motion.gravity...);
}
/// Calls f(x, y, ...) for the foot's motion in O0 of the FootSamples `foot`
/// (its time is the sample's, copied): the output layout's second part.
template <class F, class... Fo> void for_each_foot_output_of(F&& f, Fo&... foot) {
  node_layout::vec3(f, foot.position...);
  node_layout::vec3(f, foot.velocity...);
  node_layout::vec3(f, foot.acceleration...);
}
/// Calls f(x) for every LegBase scalar, then the foot's motion in O0: the
/// node's output layout (always inlined, as for_each_base_output_of).
template <class B, class Fo, class F> LANDERGAIT_ALWAYS_INLINE void for_each_output(B& base, Fo& foot, F&& f) {
  for_each_base_output_of(f, base);
  for_each_foot_output_of(f, foot);
}
inline constexpr int kOutputCount = 9 + 18 + 9;

}  // namespace base_node_detail

/// The adjoints of leg_base_and_foot's inputs (pose_bar, gravity_bar and
/// p_bar, v_bar, a_bar, added to) from the adjoints of its outputs
/// (base_bar, foot_bar), at the primal inputs. With T = R_b^T, R_b = R M,
/// r = R m, forward:
///   o = P + r, w0 = T w, al0 = T al, v0 = T h, h = V + w x r,
///   a0 = T e, e = A + al x r + w x (w x r), g0 = T g;
///   p0 = T (p - o), vf = T v - v0 - w0 x p0,
///   af = T a - a0 - al0 x p0 - w0 x (w0 x p0) - 2 w0 x vf;
/// reversed from the foot's acceleration back to the pose (for y = b x c:
/// b_bar += c x y_bar, c_bar += y_bar x b).
template <class S>
void leg_base_and_foot_reverse(const LegModel& leg, const BodyPose<S>& pose, const Vec3T<S>& gravity, const Vec3T<S>& p,
                               const Vec3T<S>& v, const Vec3T<S>& a, const LegBase<S>& base_bar,
                               const FootSample<S>& foot_bar, BodyPose<S>& pose_bar, Vec3T<S>& gravity_bar,
                               Vec3T<S>& p_bar, Vec3T<S>& v_bar, Vec3T<S>& a_bar) {
  // The primal intermediates, as leg_base and foot_relative_to_base make them.
  const Mat3T<S> mount = leg.mount_rotation.template cast<S>();
  const Vec3T<S> m = leg.mount_position.template cast<S>();
  const Mat3T<S> Rb = pose.rotation * mount;
  const Mat3T<S> T = Rb.transpose();
  const Vec3T<S> r = pose.rotation * m;
  const Vec3T<S> o = pose.position + r;
  const Vec3T<S>& w = pose.angular_velocity;
  const Vec3T<S>& al = pose.angular_acceleration;
  const Vec3T<S> wr = w.cross(r);
  const Vec3T<S> h = pose.velocity + wr;
  const Vec3T<S> e = pose.acceleration + al.cross(r) + w.cross(wr);
  const Vec3T<S> w0 = T * w, al0 = T * al, v0 = T * h;
  const Vec3T<S> d = p - o;
  const Vec3T<S> p0 = T * d;
  const Vec3T<S> q = w0.cross(p0);
  const Vec3T<S> vf = T * v - v0 - q;

  const BaseMotion<S>& mb = base_bar.motion;
  Mat3T<S> Rb_bar = base_bar.rotation;
  Vec3T<S> w0_bar = mb.angular_velocity, al0_bar = mb.angular_acceleration, v0_bar = mb.velocity;
  Vec3T<S> p0_bar = foot_bar.position;
  // af = T a - a0 - al0 x p0 - w0 x q - 2 w0 x vf
  const Vec3T<S>& u = foot_bar.acceleration;
  Rb_bar += a * u.transpose();
  a_bar += Rb * u;
  const Vec3T<S> a0_bar = mb.acceleration - u;
  al0_bar -= p0.cross(u);
  p0_bar -= u.cross(al0);
  w0_bar -= q.cross(u) + S(2) * vf.cross(u);
  const Vec3T<S> vf_bar = foot_bar.velocity - S(2) * u.cross(w0);
  // vf = T v - v0 - q
  Rb_bar += v * vf_bar.transpose();
  v_bar += Rb * vf_bar;
  v0_bar -= vf_bar;
  const Vec3T<S> q_bar = -u.cross(w0) - vf_bar;
  // q = w0 x p0
  w0_bar += p0.cross(q_bar);
  p0_bar += q_bar.cross(w0);
  // p0 = T d, d = p - o
  Rb_bar += d * p0_bar.transpose();
  const Vec3T<S> d_bar = Rb * p0_bar;
  p_bar += d_bar;
  const Vec3T<S> o_bar = base_bar.origin - d_bar;
  // g0 = T g, a0 = T e, v0 = T h, al0 = T al, w0 = T w
  Rb_bar += gravity * mb.gravity.transpose() + e * a0_bar.transpose() + h * v0_bar.transpose() +
            al * al0_bar.transpose() + w * w0_bar.transpose();
  gravity_bar += Rb * mb.gravity;
  const Vec3T<S> e_bar = Rb * a0_bar, h_bar = Rb * v0_bar;
  // e = A + al x r + w x wr, h = V + wr, wr = w x r
  pose_bar.acceleration += e_bar;
  pose_bar.velocity += h_bar;
  const Vec3T<S> wr_bar = e_bar.cross(w) + h_bar;
  pose_bar.angular_acceleration += r.cross(e_bar) + Rb * al0_bar;
  pose_bar.angular_velocity += wr.cross(e_bar) + r.cross(wr_bar) + Rb * w0_bar;
  // o = P + r, r = R m, R_b = R M
  const Vec3T<S> r_bar = e_bar.cross(al) + wr_bar.cross(w) + o_bar;
  pose_bar.position += o_bar;
  pose_bar.rotation += r_bar * m.transpose() + Rb_bar * mount.transpose();
}

}  // namespace landergait
