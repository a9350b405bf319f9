// One leg's inverse kinematics and Newton-Euler on a recorded pass as a
// single tape node (dynamics/leg_solve_node.hpp): the forward is
// solve_leg<double> on the inputs' values, the reverse the Newton-Euler
// node's reverse and then the kinematics node's, in one call. The node keeps
// the inputs' values, the kinematics' result (which both reverses read) and
// the few values of the Newton-Euler's result its reverse reads (the
// inertial wrenches and ball forces).
#include "landergait/dynamics/leg_solve_node.hpp"

#include <limits>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

struct Primal {
  FootSample<double> foot;
  BaseMotion<double> base;
  Vec3 force = Vec3::Zero();
};

/// What leg_dynamics_reverse reads of the Newton-Euler's result (after the
/// inputs and the kinematics in the node's values).
template <class F, class D> void for_each_kept_dynamics(F&& f, D& d) {
  for (auto& w : d.inertial) {
    node_layout::vec3(f, w.force);
    node_layout::vec3(f, w.moment);
  }
  for (auto& v : d.ball_force) node_layout::vec3(f, v);
}
constexpr int kKeptCount = kinematics_node::kOutputCount + kBodyCount * 6 + 6;

/// A thread's structs for the reverse, made once instead of per call: each
/// call sets what the two reverses read (the inputs, the kept values, the
/// outputs' adjoints) and zeroes all they add to.
struct ReverseScratch {
  Primal p, bar;
  LegKinematics<double> k, k_bar;
  LegDynamics<double> d, seed;
};

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  thread_local ReverseScratch s;
  Primal &p = s.p, &bar = s.bar;
  node_layout::PrimalReader read{values};
  leg_node_detail::for_each_input_of(read, p, bar);
  LegKinematics<double> &k = s.k, &k_bar = s.k_bar;
  kinematics_node::for_each_output(k, [&](double& x) { x = *read.value++; });
  kinematics_node::set_copies(leg, p.foot, k);
  for_each_kept_dynamics([&](double& x) { x = *read.value++; }, s.d);
  // The kinematics' adjoints: its outputs' seeds, then what the Newton-Euler adds.
  kinematics_node::zero(k_bar);
  leg_node_detail::for_each_kinematics_output_of([&](double& x) { x = *output_adjoint++; }, k_bar);
  node_detail::for_each_output(s.seed, [&](double& x) { x = *output_adjoint++; });
  leg_dynamics_reverse(leg, k, p.base, p.force, s.d, s.seed, k_bar, bar.base, bar.force);
  // The end points' adjoints in k_bar (copies of the foot and the ball
  // centres) reach the foot and the balls in strut_reverse.
  leg_kinematics_reverse(leg, p.foot, k, k_bar, bar.foot);
  leg_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

void solve_leg(const LegModel& leg, const FootSample<Taped>& foot, const BaseMotion<Taped>& base,
               const Vec3T<Taped>& foot_force, LegSample<Taped>& out) {
  // One walk of the inputs: their values and indices for the node, and the double primal.
  std::array<double, leg_node_detail::kInputCount + kKeptCount> values;
  std::array<std::int32_t, leg_node_detail::kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  const leg_node_detail::InputRefs<const FootSample<Taped>, const BaseMotion<Taped>, const Vec3T<Taped>> taped{
      foot, base, foot_force};
  Primal p;
  leg_node_detail::for_each_input_of(record, taped, p);
  p.foot.time = foot.time.a;
  thread_local LegSample<double> solved;  // made once: the solve writes every field it reads back
  landergait::solve_leg(leg, p.foot, p.base, p.force, solved);
  const LegKinematics<double>& k = solved.kinematics;
  const LegDynamics<double>& d = solved.dynamics;
  node_layout::OutputIndices index;
  if (record.on_tape()) {
    kinematics_node::for_each_output(k, [&](const double& x) { *record.value++ = x; });
    for_each_kept_dynamics([&](double x) { *record.value++ = x; }, d);
    index.start(Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(),
                                     leg_node_detail::kOutputCount));
  }
  const auto make = [&](double x, Taped& to) { to = Taped(x, index.next()); };
  const auto nan = [](Taped& x) { x = Taped(std::numeric_limits<double>::quiet_NaN()); };
  LegKinematics<Taped>& ko = out.kinematics;
  leg_node_detail::for_each_kinematics_output_of(make, k, ko);
  leg_node_detail::for_each_kinematics_unmade(ko, nan);
  kinematics_node::set_copies(leg, foot, ko);
  LegDynamics<Taped>& dout = out.dynamics;
  node_detail::for_each_output_of(make, d, dout);
  node_detail::for_each_unmade(dout, nan);
  dout.foot_force = foot_force;
  dout.solve_conditioning = Taped(d.solve_conditioning);  // a diagnostic: its value, no derivative
  dout.base_at_rest = base_at_rest(base);
}

}  // namespace autodiff
}  // namespace landergait
