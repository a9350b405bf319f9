// One stance leg's load by its foot force, on a recorded pass, as a single
// tape node (dynamics/foot_load_node.hpp): the forward is
// add_foot_force_to_leg<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/foot_load_node.hpp"

namespace landergait {
namespace autodiff {
namespace {

using foot_load_node_detail::kInputCount;
using foot_load_node_detail::kOutputCount;

/// A thread's inputs for the double forward and the reverse (the members
/// for_each_input_of walks): only the entries add_foot_force_to_leg reads
/// are set, and only those read.
struct Primal {
  Vec3 f0;
  Mat3 J;
  Vec3 force;
  Mat3 rotation;
  LegSample<double> leg;
};

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  Primal& p = node_layout::thread_scratch<Primal>(0);
  Primal& bar = node_layout::thread_scratch<Primal>(1);
  foot_load_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);
  LegDynamics<double>& seed = node_layout::thread_scratch<LegDynamics<double>>(0);
  foot_load_node_detail::for_each_output(seed, node_layout::ValueReader{output_adjoint});
  add_foot_force_to_leg_reverse(p.J, p.force, p.rotation, p.leg, seed, bar.f0, bar.J, bar.force, bar.rotation, bar.leg);
  foot_load_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

void add_foot_force_to_leg(const Vec3T<Taped>& f0, const Mat3T<Taped>& J, const Vec3T<Taped>& force, const Mat3T<Taped>& rotation,
                           LegSample<Taped>& leg) {
  const foot_load_node_detail::InputRefs<const Vec3T<Taped>, const Mat3T<Taped>, const LegSample<Taped>> taped{
      f0, J, force, rotation, leg};
  node_layout::NodeInputs<kInputCount> in;
  Primal& p = node_layout::thread_scratch<Primal>(0);
  foot_load_node_detail::for_each_input_of(in.recorder(), taped, p);
  landergait::add_foot_force_to_leg(p.f0, p.J, p.force, p.rotation, p.leg);
  foot_load_node_detail::for_each_output_of(node_layout::OutputWriter{in.make(&reverse, nullptr, kOutputCount)},
                                            p.leg.dynamics, leg.dynamics);
}

}  // namespace autodiff
}  // namespace landergait
