// One leg's inverse kinematics on a recorded pass as a single tape node
// (kinematics/leg_kinematics_node.hpp): the forward is
// solve_leg_kinematics<double> on the foot's motion, the reverse its
// hand-written vector-Jacobian product. The node keeps only the 9 input
// values; its reverse recomputes the forward.
#include "landergait/kinematics/leg_kinematics_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

template <class F, class V> void for_each_input(F& foot, V&& f) {
  for (int i = 0; i < 3; ++i) f(foot.position[i]);
  for (int i = 0; i < 3; ++i) f(foot.velocity[i]);
  for (int i = 0; i < 3; ++i) f(foot.acceleration[i]);
}

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  FootSample<double> foot;
  int i = 0;
  for_each_input(foot, [&](double& x) { x = values[i++]; });
  LegKinematics<double> seed;
  kinematics_node::zero(seed);
  int o = 0;
  kinematics_node::for_each_output(seed, [&](double& x) { x = output_adjoint[o++]; });
  FootSample<double> bar;
  leg_kinematics_reverse(leg, foot, seed, bar);
  i = 0;
  for_each_input(bar, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

void solve_leg_kinematics(const LegModel& leg, const FootSample<Taped>& foot, LegKinematics<Taped>& out) {
  std::array<double, kinematics_node::kInputCount> values;
  std::array<std::int32_t, kinematics_node::kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  for_each_input(foot, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  FootSample<double> f;
  i = 0;
  for_each_input(f, [&](double& x) { x = values[static_cast<std::size_t>(i++)]; });
  f.time = foot.time.a;
  LegKinematics<double> k;
  landergait::solve_leg_kinematics(leg, f, k);
  const int first = on_tape ? Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(),
                                                   inputs.size(), kinematics_node::kOutputCount)
                            : -1;  // no input on the tape: constant outputs
  // Walk k and out in the same output order.
  std::array<double*, kinematics_node::kOutputCount> from;
  int n = 0;
  kinematics_node::for_each_output(k, [&](double& x) { from[static_cast<std::size_t>(n++)] = &x; });
  int o = 0;
  kinematics_node::for_each_output(out, [&](Taped& x) {
    const double v = *from[static_cast<std::size_t>(o)];
    x = first < 0 ? Taped(v) : Taped(v, first + o);
    ++o;
  });
  // The copies: the first Hooke axis is the model's, the end point's motion is the strut's input.
  for (std::size_t j = 0; j < 3; ++j) out.struts[j].axis_a = k.struts[j].axis_a.cast<Taped>();
  out.struts[kMain].tip = foot.position;
  out.struts[kMain].tip_velocity = foot.velocity;
  out.struts[kMain].tip_acceleration = foot.acceleration;
  for (std::size_t b = 0; b < 2; ++b) {
    out.struts[b + 1].tip = out.ball[b];
    out.struts[b + 1].tip_velocity = out.ball_velocity[b];
    out.struts[b + 1].tip_acceleration = out.ball_acceleration[b];
  }
}

}  // namespace autodiff
}  // namespace landergait
