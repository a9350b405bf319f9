// A leg's base frame and its foot seen from it, on a recorded pass, as a
// single tape node (dynamics/leg_base_node.hpp): the forward is leg_base
// and foot_relative_to_base in double on the inputs' values, the reverse
// their hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/leg_base_node.hpp"

namespace landergait {
namespace autodiff {
namespace {

using base_node_detail::kInputCount;
using base_node_detail::kOutputCount;

/// A thread's inputs for the double forward and the reverse (the members
/// for_each_input_of walks).
struct Primal {
  BodyPose<double> pose;
  Vec3 gravity, p, v, a;
};

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  Primal& x = node_layout::thread_scratch<Primal>(0);
  Primal& bar = node_layout::thread_scratch<Primal>(1);
  base_node_detail::for_each_input_of(node_layout::PrimalReader{values}, x, bar);
  LegBase<double> base_bar;
  FootSample<double> foot_bar;
  base_node_detail::for_each_output(base_bar, foot_bar, node_layout::ValueReader{output_adjoint});
  leg_base_and_foot_reverse(leg, x.pose, x.gravity, x.p, x.v, x.a, base_bar, foot_bar, bar.pose, bar.gravity, bar.p,
                            bar.v, bar.a);
  base_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

void leg_base_and_foot(const LegModel& leg, const BodyPose<Taped>& pose, const Vec3& gravity_world, const Taped& time,
                       const Vec3T<Taped>& p, const Vec3T<Taped>& v, const Vec3T<Taped>& a, LegBase<Taped>& base,
                       FootSample<Taped>& foot) {
  const Vec3T<Taped> gravity = gravity_world.cast<Taped>();  // constants: index -1, no adjoint
  const base_node_detail::InputRefs<const BodyPose<Taped>, const Vec3T<Taped>> taped{pose, gravity, p, v, a};
  node_layout::NodeInputs<kInputCount> in;
  Primal& x = node_layout::thread_scratch<Primal>(0);
  base_node_detail::for_each_input_of(in.recorder(), taped, x);
  const LegBase<double> b = landergait::leg_base(leg, x.pose, gravity_world);
  const FootSample<double> fo = landergait::foot_relative_to_base(b, time.a, x.p, x.v, x.a);
  node_layout::OutputWriter write{in.make(&reverse, &leg, kOutputCount)};  // the base's outputs, then the foot's
  base_node_detail::for_each_base_output_of(write, b, base);
  base_node_detail::for_each_foot_output_of(write, fo, foot);
  foot.time = time;
}

}  // namespace autodiff
}  // namespace landergait
