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

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  Primal& p = scratch(0);
  Primal& bar = scratch(1);
  wrench_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);
  Wrench<double> seed;
  wrench_node_detail::for_each_output(seed, [&](double& x) { x = *output_adjoint++; });
  leg_wrench_reverse(leg, p.base, p.d, seed, bar.base, bar.d);
  wrench_node_detail::for_each_input(bar.base, bar.d, node_layout::AdjointAdder{inputs, adjoint});
}

}  // namespace

Wrench<Taped> leg_wrench_on_body(const LegModel& leg, const LegBase<Taped>& base, const LegDynamics<Taped>& d) {
  std::array<double, kInputCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  const wrench_node_detail::InputRefs<const LegBase<Taped>, const LegDynamics<Taped>> taped{base, d};
  Primal& p = scratch(0);
  wrench_node_detail::for_each_input_of(record, taped, p);
  const Wrench<double> w = landergait::leg_wrench_on_body(leg, p.base, p.d);
  node_layout::OutputIndices index;
  if (record.on_tape())
    index.start(Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(),
                                     kOutputCount));
  Wrench<Taped> out;
  wrench_node_detail::for_each_output_of([&](double x, Taped& to) { to = Taped(x, index.next()); }, w, out);
  return out;
}

}  // namespace autodiff
}  // namespace landergait
