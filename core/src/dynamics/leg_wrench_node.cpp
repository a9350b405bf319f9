// What one leg puts on the body, on a recorded pass, as a single tape node
// (dynamics/leg_wrench_node.hpp): the forward is leg_wrench_on_body<double>
// on the inputs' values, the reverse its hand-written vector-Jacobian
// product from the kept inputs.
#include "landergait/dynamics/leg_wrench_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using wrench_node_detail::kInputCount;
using wrench_node_detail::kOutputCount;

/// A thread's base and dynamics for the double forward and the reverse:
/// only the entries leg_wrench_on_body reads are set, and only those read.
struct Primal {
  LegBase<double> base;
  LegDynamics<double> d;
};
Primal& scratch(int which) {
  thread_local Primal p[2];
  return p[which];
}
void unpack(const double* values, Primal& p) {
  int i = 0;
  wrench_node_detail::for_each_input(p.base, p.d, [&](double& x) { x = values[i++]; });
}

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  Primal& p = scratch(0);
  Primal& bar = scratch(1);
  unpack(values, p);
  wrench_node_detail::for_each_input(bar.base, bar.d, [](double& x) { x = 0.0; });
  Wrench<double> seed;
  int o = 0;
  wrench_node_detail::for_each_output(seed, [&](double& x) { x = output_adjoint[o++]; });
  leg_wrench_reverse(leg, p.base, p.d, seed, bar.base, bar.d);
  int i = 0;
  wrench_node_detail::for_each_input(bar.base, bar.d, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

Wrench<Taped> leg_wrench_on_body(const LegModel& leg, const LegBase<Taped>& base, const LegDynamics<Taped>& d) {
  std::array<double, kInputCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  wrench_node_detail::for_each_input(base, d, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  Primal& p = scratch(0);
  unpack(values.data(), p);
  Wrench<double> w = landergait::leg_wrench_on_body(leg, p.base, p.d);
  int first = -1;  // no input on the tape: a constant wrench
  if (on_tape)
    first = Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(), kOutputCount);
  Wrench<Taped> out;
  std::array<double, kOutputCount> from;
  int n = 0;
  wrench_node_detail::for_each_output(w, [&](double& x) { from[static_cast<std::size_t>(n++)] = x; });
  int o = 0;
  wrench_node_detail::for_each_output(out, [&](Taped& x) {
    x = first < 0 ? Taped(from[static_cast<std::size_t>(o)]) : Taped(from[static_cast<std::size_t>(o)], first + o);
    ++o;
  });
  return out;
}

}  // namespace autodiff
}  // namespace landergait
