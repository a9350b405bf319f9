// One leg's Newton-Euler on a recorded pass as a single tape node
// (dynamics/leg_dynamics_node.hpp): the forward is solve_leg_dynamics<double>
// on the inputs' values, the reverse its hand-written vector-Jacobian
// product. The node keeps the inputs' values and recomputes the forward's
// intermediates in its reverse, except the few the reverse reads from the
// forward's result (the inertial wrenches, ball and Hooke forces), which it keeps.
#include "landergait/dynamics/leg_dynamics_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

struct Primal {
  LegKinematics<double> k;
  BaseMotion<double> base;
  Vec3 foot = Vec3::Zero();
};

void unpack(const double* values, Primal& p) {
  int i = 0;
  node_detail::for_each_input(p.k, p.base, p.foot, [&](double& x) { x = values[i++]; });
}

/// What leg_dynamics_reverse reads of the forward's result, after the inputs in the node's values.
template <class D, class F> void for_each_kept(D& d, F&& f) {
  for (auto& w : d.inertial)
    for (int i = 0; i < 3; ++i) {
      f(w.force[i]);
      f(w.moment[i]);
    }
  for (auto& v : d.ball_force)
    for (int i = 0; i < 3; ++i) f(v[i]);
  for (auto& v : d.hooke_force)
    for (int i = 0; i < 3; ++i) f(v[i]);
}
constexpr int kKeptCount = kBodyCount * 6 + 6 + 9;

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  Primal p;
  unpack(values, p);
  LegDynamics<double> d;
  int kept = node_detail::kInputCount;
  for_each_kept(d, [&](double& x) { x = values[kept++]; });
  LegDynamics<double> seed;
  int o = 0;
  node_detail::for_each_output(seed, [&](double& x) { x = output_adjoint[o++]; });
  Primal bar;
  zero_inputs(bar.k, bar.base, bar.foot);
  leg_dynamics_reverse(leg, p.k, p.base, p.foot, d, seed, bar.k, bar.base, bar.foot);
  int i = 0;
  node_detail::for_each_input(bar.k, bar.base, bar.foot, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

void solve_leg_dynamics(const LegModel& leg, const LegKinematics<Taped>& k, const BaseMotion<Taped>& base,
                        const Vec3T<Taped>& foot_force, LegDynamics<Taped>& out) {
  std::array<double, node_detail::kInputCount + kKeptCount> values;
  std::array<std::int32_t, node_detail::kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  node_detail::for_each_input(k, base, foot_force, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  Primal p;
  unpack(values.data(), p);
  LegDynamics<double> d;
  landergait::solve_leg_dynamics(leg, p.k, p.base, p.foot, d);
  int first = -1;  // no input on the tape: constant outputs
  if (on_tape) {
    for_each_kept(d, [&](double& x) { values[static_cast<std::size_t>(i++)] = x; });
    first = Tape::active()->node(&reverse, &leg, values.data(), values.size(), inputs.data(), inputs.size(),
                                 node_detail::kOutputCount);
  }
  int o = 0;
  const auto put = [&](double& from, Taped& to) {
    to = first < 0 ? Taped(from) : Taped(from, first + o);
    ++o;
  };
  // Walk d and out in the same output order.
  std::array<double*, node_detail::kOutputCount> from;
  int n = 0;
  node_detail::for_each_output(d, [&](double& x) { from[static_cast<std::size_t>(n++)] = &x; });
  node_detail::for_each_output(out, [&](Taped& x) { put(*from[static_cast<std::size_t>(o)], x); });
  for (std::size_t j = 0; j < 3; ++j) {
    out.bodies[cross_body(j)].rotation = k.struts[j].cross_rotation;
    out.bodies[fixed_body(j)].rotation = k.struts[j].rotation;
    out.bodies[sliding_body(j)].rotation = k.struts[j].rotation;
  }
  out.foot_force = foot_force;
  out.solve_conditioning = Taped(d.solve_conditioning);  // a diagnostic: its value, no derivative
  out.base_at_rest = base_at_rest(base);
}

}  // namespace autodiff
}  // namespace landergait
