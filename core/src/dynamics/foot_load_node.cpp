// One stance leg's load by its foot force, on a recorded pass, as a single
// tape node (dynamics/foot_load_node.hpp): the forward is
// add_foot_force_to_leg<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/foot_load_node.hpp"

#include "landergait/autodiff/node_wiring.hpp"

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
  template <class F> void visit(F&& f) { foot_load_node_detail::for_each_input(f0, J, force, rotation, leg, f); }
};

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const NodeReverseScratch<Primal> scratch(values);
  Primal& p = scratch.primal;
  Primal& bar = scratch.bar;
  thread_local LegDynamics<double> out_bar;
  unpack_node_values(output_adjoint, [&](auto&& f) { foot_load_node_detail::for_each_output(out_bar, f); });
  add_foot_force_to_leg_reverse(p.J, p.force, p.rotation, p.leg, out_bar, bar.f0, bar.J, bar.force, bar.rotation, bar.leg);
  scatter_input_adjoints(inputs, adjoint, [&](auto&& f) { bar.visit(f); });
}

}  // namespace

void add_foot_force_to_leg(const Vec3T<Taped>& f0, const Mat3T<Taped>& J, const Vec3T<Taped>& force, const Mat3T<Taped>& rotation,
                           LegSample<Taped>& leg) {
  const NodeInputs<kInputCount> in([&](auto&& f) { foot_load_node_detail::for_each_input(f0, J, force, rotation, leg, f); });
  Primal& p = node_scratch<Primal>(0);
  unpack_node_values(in.values.data(), [&](auto&& f) { p.visit(f); });
  landergait::add_foot_force_to_leg(p.f0, p.J, p.force, p.rotation, p.leg);
  set_node_outputs<kOutputCount>(in.record(&reverse, nullptr, kOutputCount),
                                 [&](auto&& f) { foot_load_node_detail::for_each_output(p.leg.dynamics, f); },
                                 [&](auto&& f) { foot_load_node_detail::for_each_output(leg.dynamics, f); });
}

}  // namespace autodiff
}  // namespace landergait
