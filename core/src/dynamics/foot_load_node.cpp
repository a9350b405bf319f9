// One stance leg's load by its foot force, on a recorded pass, as a single
// tape node (dynamics/foot_load_node.hpp): the forward is
// add_foot_force_to_leg<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/foot_load_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using foot_load_node_detail::kInputCount;
using foot_load_node_detail::kOutputCount;

/// A thread's inputs for the double forward and the reverse: only the
/// entries add_foot_force_to_leg reads are set, and only those read.
struct Primal {
  Vec3 f0, force;
  Mat3 J, rotation;
  LegSample<double> leg;
};
Primal& scratch(int which) {
  thread_local Primal p[2];
  return p[which];
}
template <class F> void for_each_input(Primal& p, F&& f) { foot_load_node_detail::for_each_input(p.f0, p.J, p.force, p.rotation, p.leg, f); }
void unpack(const double* values, Primal& p) {
  int i = 0;
  for_each_input(p, [&](double& x) { x = values[i++]; });
}

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  Primal& p = scratch(0);
  Primal& bar = scratch(1);
  unpack(values, p);
  for_each_input(bar, [](double& x) { x = 0.0; });
  thread_local LegDynamics<double> out_bar;
  int o = 0;
  foot_load_node_detail::for_each_output(out_bar, [&](double& x) { x = output_adjoint[o++]; });
  add_foot_force_to_leg_reverse(p.J, p.force, p.rotation, p.leg, out_bar, bar.f0, bar.J, bar.force, bar.rotation, bar.leg);
  int i = 0;
  for_each_input(bar, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

void add_foot_force_to_leg(const Vec3T<Taped>& f0, const Mat3T<Taped>& J, const Vec3T<Taped>& force, const Mat3T<Taped>& rotation,
                           LegSample<Taped>& leg) {
  std::array<double, kInputCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  foot_load_node_detail::for_each_input(f0, J, force, rotation, leg, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  Primal& p = scratch(0);
  unpack(values.data(), p);
  landergait::add_foot_force_to_leg(p.f0, p.J, p.force, p.rotation, p.leg);
  int first = -1;  // no input on the tape: constant outputs
  if (on_tape)
    first = Tape::active()->node(&reverse, nullptr, values.data(), values.size(), inputs.data(), inputs.size(), kOutputCount);
  std::array<double, kOutputCount> from;
  int n = 0;
  foot_load_node_detail::for_each_output(p.leg.dynamics, [&](double& y) { from[static_cast<std::size_t>(n++)] = y; });
  int o = 0;
  foot_load_node_detail::for_each_output(leg.dynamics, [&](Taped& y) {
    y = first < 0 ? Taped(from[static_cast<std::size_t>(o)]) : Taped(from[static_cast<std::size_t>(o)], first + o);
    ++o;
  });
}

}  // namespace autodiff
}  // namespace landergait
