// The body's inertial-minus-gravity wrench (lander_dynamics.hpp,
// body_inertial_wrench) on a recorded pass as one tape node: the forward is
// the template on the values, the reverse written out. Inputs the pose's
// position p, acceleration a, rotation R (every entry independent),
// angular velocity w and acceleration al (all in W); with c = R c_b,
// x = p + c, a_c = a + al x c + w x (w x c), F = m (a_c - g),
// e = I R^T al + (R^T w) x (I R^T w) and M = R e + x x F, the reverse is
//   R_bar += M_bar e^T,  e_bar = R^T M_bar,  x_bar = F x M_bar,  F_bar += M_bar x x,
//   (R^T al)_bar = I^T e_bar,  (R^T w)_bar = (I R^T w) x e_bar + I^T (e_bar x R^T w),
//   and back through a_c, c = R c_b and the two R^T products.
// The node keeps the 21 inputs' values and gravity; the inertia is its context.
#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {
namespace autodiff {
namespace {

constexpr int kInputs = 21;  // p, a, R (column-major), w, al
constexpr int kValues = kInputs + 3;  // and gravity
constexpr int kOutputs = 6;  // force, moment

template <class F, class P> void for_each_input(P& pose, F&& f) {
  for (int i = 0; i < 3; ++i) f(pose.position(i));
  for (int i = 0; i < 3; ++i) f(pose.acceleration(i));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) f(pose.rotation(r, c));
  for (int i = 0; i < 3; ++i) f(pose.angular_velocity(i));
  for (int i = 0; i < 3; ++i) f(pose.angular_acceleration(i));
}

void reverse(const void* context, const double* v, const std::int32_t* inputs, const double* out_bar, double* adjoint) {
  const RigidBodyInertia& m = *static_cast<const RigidBodyInertia*>(context);
  BodyPose<double> pose;
  const double* at = v;
  for_each_input(pose, [&](double& x) { x = *at++; });
  const Vec3 g(at[0], at[1], at[2]);
  const Mat3& R = pose.rotation;
  const Vec3 &w = pose.angular_velocity, &al = pose.angular_acceleration;
  // The forward's intermediates.
  const Vec3 c = R * m.com;
  const Vec3 x = pose.position + c;
  const Vec3 u = w.cross(c);
  const Vec3 F = m.mass * (pose.acceleration + al.cross(c) + w.cross(u) - g);
  const Vec3 wl = R.transpose() * w, all = R.transpose() * al;
  const Vec3 Iwl = m.inertia * wl;
  const Vec3 e = m.inertia * all + wl.cross(Iwl);
  // Outputs' adjoints.
  const Vec3 F_seed(out_bar[0], out_bar[1], out_bar[2]);
  const Vec3 M_bar(out_bar[3], out_bar[4], out_bar[5]);
  BodyPose<double> bar;
  bar.rotation.setZero();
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
  int k = 0;
  for_each_input(bar, [&](double b) {
    const std::int32_t to = inputs[k++];
    if (to >= 0) adjoint[to] += b;
  });
}

}  // namespace

Wrench<Taped> body_inertial_wrench(const RigidBodyInertia& m, const BodyPose<Taped>& pose, const Vec3& gravity_world) {
  std::array<double, kValues> values;
  std::array<std::int32_t, kInputs> inputs;
  BodyPose<double> p;
  int k = 0;
  bool on_tape = false;
  for_each_input(pose, [&](const Taped& x) {
    values[static_cast<std::size_t>(k)] = x.a;
    inputs[static_cast<std::size_t>(k++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  k = 0;
  for_each_input(p, [&](double& x) { x = values[static_cast<std::size_t>(k++)]; });
  for (int i = 0; i < 3; ++i) values[static_cast<std::size_t>(kInputs + i)] = gravity_world(i);
  const Wrench<double> d = landergait::body_inertial_wrench<double>(m, p, gravity_world);
  const std::array<double, kOutputs> y{{d.force(0), d.force(1), d.force(2), d.moment(0), d.moment(1), d.moment(2)}};
  const int first = on_tape ? Tape::active()->node(&reverse, &m, values.data(), kValues, inputs.data(), kInputs, kOutputs) : -1;
  std::array<Taped, kOutputs> out;
  for (int i = 0; i < kOutputs; ++i) out[static_cast<std::size_t>(i)] = Taped(y[static_cast<std::size_t>(i)], on_tape ? first + i : -1);
  Wrench<Taped> w;
  w.force = Vec3T<Taped>(out[0], out[1], out[2]);
  w.moment = Vec3T<Taped>(out[3], out[4], out[5]);
  return w;
}

}  // namespace autodiff
}  // namespace landergait
