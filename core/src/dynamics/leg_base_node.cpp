// A leg's base frame and its foot seen from it, on a recorded pass, as a
// single tape node (dynamics/leg_base_node.hpp): the forward is leg_base
// and foot_relative_to_base in double on the inputs' values, the reverse
// their hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/leg_base_node.hpp"

#include "landergait/autodiff/node_wiring.hpp"

namespace landergait {
namespace autodiff {
namespace {

using base_node_detail::kInputCount;
using base_node_detail::kOutputCount;

/// A thread's inputs for the double forward and the reverse.
struct Primal {
  BodyPose<double> pose;
  Vec3 gravity, p, v, a;
  template <class F> void visit(F&& f) { base_node_detail::for_each_input(pose, gravity, p, v, a, f); }
};

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  const NodeReverseScratch<Primal> scratch(values);
  Primal& x = scratch.primal;
  Primal& bar = scratch.bar;
  LegBase<double> base_bar;
  FootSample<double> foot_bar;
  unpack_node_values(output_adjoint, [&](auto&& f) { base_node_detail::for_each_output(base_bar, foot_bar, f); });
  leg_base_and_foot_reverse(leg, x.pose, x.gravity, x.p, x.v, x.a, base_bar, foot_bar, bar.pose, bar.gravity, bar.p, bar.v,
                            bar.a);
  scatter_input_adjoints(inputs, adjoint, [&](auto&& f) { bar.visit(f); });
}

}  // namespace

void leg_base_and_foot(const LegModel& leg, const BodyPose<Taped>& pose, const Vec3& gravity_world, const Taped& time,
                       const Vec3T<Taped>& p, const Vec3T<Taped>& v, const Vec3T<Taped>& a, LegBase<Taped>& base,
                       FootSample<Taped>& foot) {
  const Vec3T<Taped> gravity = gravity_world.cast<Taped>();  // constants: index -1, no adjoint
  const NodeInputs<kInputCount> in([&](auto&& f) { base_node_detail::for_each_input(pose, gravity, p, v, a, f); });
  Primal& x = node_scratch<Primal>(0);
  unpack_node_values(in.values.data(), [&](auto&& f) { x.visit(f); });
  LegBase<double> b = landergait::leg_base(leg, x.pose, gravity_world);
  FootSample<double> fo = landergait::foot_relative_to_base(b, time.a, x.p, x.v, x.a);
  set_node_outputs<kOutputCount>(in.record(&reverse, &leg, kOutputCount),
                                 [&](auto&& f) { base_node_detail::for_each_output(b, fo, f); },
                                 [&](auto&& f) { base_node_detail::for_each_output(base, foot, f); });
  foot.time = time;
}

}  // namespace autodiff
}  // namespace landergait
