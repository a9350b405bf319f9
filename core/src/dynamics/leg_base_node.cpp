// A leg's base frame and its foot seen from it, on a recorded pass, as a
// single tape node (dynamics/leg_base_node.hpp): the forward is leg_base
// and foot_relative_to_base in double on the inputs' values, the reverse
// their hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/leg_base_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using base_node_detail::kInputCount;
using base_node_detail::kOutputCount;

/// A thread's inputs for the double forward and the reverse.
struct Primal {
  BodyPose<double> pose;
  Vec3 gravity, p, v, a;
};
Primal& scratch(int which) {
  thread_local Primal p[2];
  return p[which];
}
template <class F> void for_each_input(Primal& x, F&& f) { base_node_detail::for_each_input(x.pose, x.gravity, x.p, x.v, x.a, f); }
void unpack(const double* values, Primal& x) {
  int i = 0;
  for_each_input(x, [&](double& y) { y = values[i++]; });
}

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  Primal& x = scratch(0);
  Primal& bar = scratch(1);
  unpack(values, x);
  for_each_input(bar, [](double& y) { y = 0.0; });
  LegBase<double> base_bar;
  FootSample<double> foot_bar;
  int o = 0;
  base_node_detail::for_each_output(base_bar, foot_bar, [&](double& y) { y = output_adjoint[o++]; });
  leg_base_and_foot_reverse(leg, x.pose, x.gravity, x.p, x.v, x.a, base_bar, foot_bar, bar.pose, bar.gravity, bar.p, bar.v,
                            bar.a);
  int i = 0;
  for_each_input(bar, [&](double& y) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += y;
  });
}

}  // namespace

void leg_base_and_foot(const LegModel& leg, const BodyPose<Taped>& pose, const Vec3& gravity_world, const Taped& time,
                       const Vec3T<Taped>& p, const Vec3T<Taped>& v, const Vec3T<Taped>& a, LegBase<Taped>& base,
                       FootSample<Taped>& foot) {
  std::array<double, kInputCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  const Vec3T<Taped> gravity = gravity_world.cast<Taped>();  // constants: index -1, no adjoint
  int i = 0;
  bool on_tape = false;
  base_node_detail::for_each_input(pose, gravity, p, v, a, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  Primal& x = scratch(0);
  unpack(values.data(), x);
  const LegBase<double> b = landergait::leg_base(leg, x.pose, gravity_world);
  const FootSample<double> f = landergait::foot_relative_to_base(b, time.a, x.p, x.v, x.a);
  int first = -1;  // no input on the tape: constant outputs
  if (on_tape)
    first = Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(), kOutputCount);
  std::array<double, kOutputCount> from;
  int n = 0;
  base_node_detail::for_each_output(b, f, [&](const double& y) { from[static_cast<std::size_t>(n++)] = y; });
  int o = 0;
  base_node_detail::for_each_output(base, foot, [&](Taped& y) {
    y = first < 0 ? Taped(from[static_cast<std::size_t>(o)]) : Taped(from[static_cast<std::size_t>(o)], first + o);
    ++o;
  });
  foot.time = time;
}

}  // namespace autodiff
}  // namespace landergait
