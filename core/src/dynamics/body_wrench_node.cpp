// The body's inertial-minus-gravity wrench (lander_dynamics.hpp,
// body_inertial_wrench) on a recorded pass as one tape node: the forward is
// the template on the values, the reverse written out. Inputs the pose's
// position p, acceleration a, rotation R (every entry independent),
// angular velocity w and acceleration al (all in W), and gravity g; with c = R c_b,
// x = p + c, a_c = a + al x c + w x (w x c), F = m (a_c - g),
// e = I R^T al + (R^T w) x (I R^T w) and M = R e + x x F, the reverse is
//   R_bar += M_bar e^T,  e_bar = R^T M_bar,  x_bar = F x M_bar,  F_bar += M_bar x x,
//   (R^T al)_bar = I^T e_bar,  (R^T w)_bar = (I R^T w) x e_bar + I^T (e_bar x R^T w),
//   and back through a_c, c = R c_b and the two R^T products.
// The node keeps its inputs' values (gravity, a constant of the model, among
// them with no tape index); the inertia is its context. Its layout (the
// walks over inputs and outputs) is dynamics/body_wrench_node.hpp.
#include "landergait/dynamics/body_wrench_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using body_wrench_node_detail::kInputCount;
using body_wrench_node_detail::kOutputCount;

/// The inputs in double (the members for_each_input_of walks): their values
/// for the forward and the reverse, or their adjoints; only the pose's
/// entries body_inertial_wrench reads are set, and only those read. Locals,
/// not node_layout::thread_scratch: in thread storage the reverse's
/// arithmetic went through memory (159 instructions a call more).
struct Primal {
  BodyPose<double> pose;
  Vec3 gravity;
};

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const RigidBodyInertia& m = *static_cast<const RigidBodyInertia*>(context);
  Primal p, p_bar;
  body_wrench_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, p_bar);  // p_bar zeroed
  Wrench<double> seed;
  body_wrench_node_detail::for_each_output(seed, node_layout::ValueReader{output_adjoint});
  const BodyPose<double>& pose = p.pose;
  const Vec3& g = p.gravity;
  const Mat3& R = pose.rotation;
  const Vec3 &w = pose.angular_velocity, &al = pose.angular_acceleration;
  BodyPose<double>& bar = p_bar.pose;
  // The forward's intermediates.
  const Vec3 c = R * m.com;
  const Vec3 x = pose.position + c;
  const Vec3 u = w.cross(c);
  const Vec3 F = m.mass * (pose.acceleration + al.cross(c) + w.cross(u) - g);
  const Vec3 wl = R.transpose() * w, all = R.transpose() * al;
  const Vec3 Iwl = m.inertia * wl;
  const Vec3 e = m.inertia * all + wl.cross(Iwl);
  const Vec3& F_seed = seed.force;
  const Vec3& M_bar = seed.moment;
  // M = R e + x x F
  bar.rotation += M_bar * e.transpose();
  const Vec3 e_bar = R.transpose() * M_bar;
  const Vec3 x_bar = F.cross(M_bar);
  const Vec3 F_bar = F_seed + M_bar.cross(x);
  // e = I all + wl x (I wl)
  const Vec3 all_bar = m.inertia.transpose() * e_bar;
  const Vec3 wl_bar = Iwl.cross(e_bar) + m.inertia.transpose() * e_bar.cross(wl);
  // wl = R^T w, all = R^T al
  bar.angular_velocity = R * wl_bar;
  bar.angular_acceleration = R * all_bar;
  bar.rotation += w * wl_bar.transpose() + al * all_bar.transpose();
  // F = m (a + al x c + w x u - g), u = w x c
  const Vec3 ac_bar = m.mass * F_bar;
  bar.acceleration = ac_bar;
  bar.angular_acceleration += c.cross(ac_bar);
  Vec3 c_bar = ac_bar.cross(al);
  const Vec3 u_bar = ac_bar.cross(w);
  bar.angular_velocity += u.cross(ac_bar) + c.cross(u_bar);
  c_bar += u_bar.cross(w);
  // x = p + c, c = R c_b
  bar.position = x_bar;
  c_bar += x_bar;
  bar.rotation += c_bar * m.com.transpose();
  p_bar.gravity = -ac_bar;  // F = m (a_c - g); gravity is a constant on the tape (no index): not added
  body_wrench_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, p_bar);
}

}  // namespace

Wrench<Taped> body_inertial_wrench(const RigidBodyInertia& m, const BodyPose<Taped>& pose, const Vec3& gravity_world) {
  const Vec3T<Taped> gravity = gravity_world.cast<Taped>();  // constants: index -1, no adjoint
  const body_wrench_node_detail::InputRefs<const BodyPose<Taped>, const Vec3T<Taped>> taped{pose, gravity};
  node_layout::NodeInputs<kInputCount> in;
  Primal p;
  body_wrench_node_detail::for_each_input_of(in.recorder(), taped, p);
  const Wrench<double> d = landergait::body_inertial_wrench<double>(m, p.pose, gravity_world);
  Wrench<Taped> out;
  body_wrench_node_detail::for_each_output_of(node_layout::OutputWriter{in.make(&reverse, &m, kOutputCount)}, d, out);
  return out;
}

}  // namespace autodiff
}  // namespace landergait
