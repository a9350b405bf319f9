// One leg's Newton-Euler on a recorded pass as a single tape node
// (dynamics/leg_dynamics_node.hpp): the forward is solve_leg_dynamics<double>
// on the inputs' values, the reverse its hand-written vector-Jacobian
// product. The node keeps the inputs' values and recomputes the forward's
// intermediates in its reverse, except the few the reverse reads from the
// forward's result (the inertial wrenches and ball forces), which it keeps. It
// makes only the outputs a recorded pass reads (node_detail::for_each_output);
// the rest of LegDynamics<Taped> is NaN, no tape index.
#include "landergait/dynamics/leg_dynamics_node.hpp"

#include <limits>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

struct Primal {
  LegKinematics<double> k;
  BaseMotion<double> base;
  Vec3 foot = Vec3::Zero();
};

/// A thread's structs for the reverse, made once instead of per call: each
/// call sets what leg_dynamics_reverse reads (the inputs, the kept values,
/// the node's outputs' adjoints) and zeroes the inputs' adjoints, all it adds to.
struct ReverseScratch {
  Primal p, bar;
  LegDynamics<double> d, seed;
};

/// What leg_dynamics_reverse reads of the forward's result, after the inputs in the node's values.
template <class F, class D> void for_each_kept(F&& f, D& d) {
  for (auto& w : d.inertial) {
    node_layout::vec3(f, w.force);
    node_layout::vec3(f, w.moment);
  }
  for (auto& v : d.ball_force) node_layout::vec3(f, v);
}
constexpr int kKeptCount = kBodyCount * 6 + 6;

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  thread_local ReverseScratch s;
  Primal &p = s.p, &bar = s.bar;  // the inputs' values and adjoints, in one walk
  node_layout::PrimalReader read{values};
  node_detail::for_each_input_of(read, p, bar);
  LegDynamics<double>& d = s.d;
  for_each_kept([&](double& x) { x = *read.value++; }, d);
  LegDynamics<double>& seed = s.seed;
  node_detail::for_each_output(seed, [&](double& x) { x = *output_adjoint++; });
  leg_dynamics_reverse(leg, p.k, p.base, p.foot, d, seed, bar.k, bar.base, bar.foot);
  node_detail::for_each_input(bar.k, bar.base, bar.foot, node_layout::AdjointAdder{inputs, adjoint});
}

}  // namespace

void solve_leg_dynamics(const LegModel& leg, const LegKinematics<Taped>& k, const BaseMotion<Taped>& base,
                        const Vec3T<Taped>& foot_force, LegDynamics<Taped>& out) {
  // One walk of the inputs: their values and indices for the node, and the double primal.
  std::array<double, node_detail::kInputCount + kKeptCount> values;
  std::array<std::int32_t, node_detail::kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  const node_detail::InputRefs<const LegKinematics<Taped>, const BaseMotion<Taped>, const Vec3T<Taped>> taped{
      k, base, foot_force};
  Primal p;
  node_detail::for_each_input_of(record, taped, p);
  LegDynamics<double> d;
  landergait::solve_leg_dynamics(leg, p.k, p.base, p.foot, d);
  node_layout::OutputIndices index;
  if (record.on_tape()) {
    for_each_kept([&](double x) { *record.value++ = x; }, d);
    index.start(Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(),
                                     node_detail::kOutputCount));
  }
  node_detail::for_each_output_of([&](double x, Taped& to) { to = Taped(x, index.next()); }, d, out);
  node_detail::for_each_unmade(out, [](Taped& x) { x = Taped(std::numeric_limits<double>::quiet_NaN()); });
  out.foot_force = foot_force;
  out.solve_conditioning = Taped(d.solve_conditioning);  // a diagnostic: its value, no derivative
  out.base_at_rest = base_at_rest(base);
}

}  // namespace autodiff
}  // namespace landergait
