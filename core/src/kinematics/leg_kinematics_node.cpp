// One leg's inverse kinematics on a recorded pass as a single tape node
// (kinematics/leg_kinematics_node.hpp): the forward is
// solve_leg_kinematics<double> on the foot's motion, the reverse its
// hand-written vector-Jacobian product. The node keeps the 9 input values
// and the forward's result (its outputs' values), which the reverse reads
// instead of solving again.
#include "landergait/kinematics/leg_kinematics_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

template <class V, class... F> void for_each_input_of(V&& f, F&... foot) {
  node_layout::vec3(f, foot.position...);
  node_layout::vec3(f, foot.velocity...);
  node_layout::vec3(f, foot.acceleration...);
}

/// A thread's structs for the reverse, made once instead of per call: each
/// call sets the inputs, the forward's result and the outputs' adjoints; the
/// seed's other fields (the copies) stay zero.
struct ReverseScratch {
  FootSample<double> foot, bar;
  LegKinematics<double> k, seed;
  ReverseScratch() { kinematics_node::zero(seed); }
};

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  thread_local ReverseScratch s;
  FootSample<double> &foot = s.foot, &bar = s.bar;
  node_layout::PrimalReader read{values};
  for_each_input_of(read, foot, bar);
  LegKinematics<double> &k = s.k, &seed = s.seed;
  kinematics_node::for_each_output_of(
      [&](double& x, double& x_bar) {
        x = *read.value++;
        x_bar = *output_adjoint++;
      },
      k, seed);
  kinematics_node::set_copies(leg, foot, k);
  leg_kinematics_reverse(leg, foot, k, seed, bar);
  for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

void solve_leg_kinematics(const LegModel& leg, const FootSample<Taped>& foot, LegKinematics<Taped>& out) {
  // The node's values: the inputs', then the forward's result.
  std::array<double, kinematics_node::kInputCount + kinematics_node::kOutputCount> values;
  std::array<std::int32_t, kinematics_node::kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  FootSample<double> f;
  for_each_input_of(record, foot, f);
  f.time = foot.time.a;
  LegKinematics<double> k;
  landergait::solve_leg_kinematics(leg, f, k);
  node_layout::OutputIndices index;
  if (record.on_tape()) {
    kinematics_node::for_each_output(k, [&](double x) { *record.value++ = x; });
    index.start(Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(),
                                     kinematics_node::kOutputCount));
  }
  kinematics_node::for_each_output_of([&](double x, Taped& to) { to = Taped(x, index.next()); }, k, out);
  kinematics_node::set_copies(leg, foot, out);
}

}  // namespace autodiff
}  // namespace landergait
