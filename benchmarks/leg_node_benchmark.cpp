// One leg's Newton-Euler on a recorded pass (docs/gait.md, "Exact gradient
// of the cycle energy"): the tape node with its hand-written reverse
// (dynamics/leg_dynamics_node.hpp) against recording solve_leg_dynamics<Taped>
// operation by operation and sweeping it back, both seeded on every output the node makes,
// on a stance leg under a moving, turning body; and the double forward alone.
// The same three for the leg's inverse kinematics (kinematics/leg_kinematics_node.hpp),
// and the node for both (dynamics/leg_solve_node.hpp) against the two templates recorded.
#include <benchmark/benchmark.h>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_dynamics_node.hpp"
#include "landergait/dynamics/leg_solve_node.hpp"
#include "landergait/kinematics/leg_kinematics_node.hpp"
#include "landergait/model/lander_io.hpp"

namespace {

using namespace landergait;
using autodiff::Taped;

struct Case {
  LanderModel lander = default_lander();
  FootSample<double> f;
  LegKinematics<double> k;
  BaseMotion<double> base;
  Vec3 foot = Vec3(12.0, -7.0, 95.0);
  Case() {
    f.position = lander.legs[1].home_foot + Vec3(0.03, -0.02, 0.04);
    f.velocity = Vec3(-0.05, 0.02, 0.03);
    f.acceleration = Vec3(0.2, -0.15, 0.1);
    solve_leg_kinematics(lander.legs[1], f, k);
    base.angular_velocity = Vec3(0.11, -0.07, 0.19);
    base.angular_acceleration = Vec3(-0.4, 0.3, 0.25);
    base.velocity = Vec3(0.05, 0.02, -0.03);
    base.acceleration = Vec3(0.3, -0.2, 0.45);
    base.gravity = Vec3(0.1, -0.2, -1.62);
  }
};
const Case& leg_case() {
  static const Case c;
  return c;
}

/// Record one leg (by the node or the template), seed every output, sweep.
template <bool Node> void taped_leg(benchmark::State& state) {
  const Case& c = leg_case();
  const LegModel& leg = c.lander.legs[1];
  autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  LegKinematics<double> k = c.k;
  BaseMotion<double> base = c.base;
  Vec3 foot = c.foot;
  std::vector<double> values;
  node_detail::for_each_input(k, base, foot, [&](double& x) { values.push_back(x); });
  LegKinematics<Taped> kt;
  BaseMotion<Taped> bt;
  Vec3T<Taped> ft;
  LegDynamics<Taped> d;
  std::size_t statements = 0;
  for (auto _ : state) {
    tape.clear();
    std::size_t i = 0;
    node_detail::for_each_input(kt, bt, ft, [&](Taped& x) { x = Taped::variable(values[i++]); });
    if constexpr (Node)
      autodiff::solve_leg_dynamics(leg, kt, bt, ft, d);
    else
      landergait::solve_leg_dynamics<Taped>(leg, kt, bt, ft, d);
    tape.reset_adjoints();
    node_detail::for_each_output(d, [&](Taped& x) {
      if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += 1.0;
    });
    tape.sweep(0);
    benchmark::DoNotOptimize(tape.adjoint.data());
    statements = static_cast<std::size_t>(tape.size());
  }
  state.counters["statements"] = static_cast<double>(statements);
}
void BM_LegDynamicsRecordedTape(benchmark::State& state) { taped_leg<false>(state); }
BENCHMARK(BM_LegDynamicsRecordedTape)->Unit(benchmark::kMicrosecond);
void BM_LegDynamicsNode(benchmark::State& state) { taped_leg<true>(state); }
BENCHMARK(BM_LegDynamicsNode)->Unit(benchmark::kMicrosecond);

void BM_LegDynamicsDouble(benchmark::State& state) {
  const Case& c = leg_case();
  LegDynamics<double> d;
  for (auto _ : state) {
    solve_leg_dynamics(c.lander.legs[1], c.k, c.base, c.foot, d);
    benchmark::DoNotOptimize(d.drive_force.data());
  }
}
BENCHMARK(BM_LegDynamicsDouble)->Unit(benchmark::kMicrosecond);

/// One leg's inverse kinematics (the node, kinematics/leg_kinematics_node.hpp,
/// or the template solve_leg_kinematics<Taped>): record from the 9 foot inputs, seed every field, sweep.
template <bool Node> void taped_kinematics(benchmark::State& state) {
  const Case& c = leg_case();
  const LegModel& leg = c.lander.legs[1];
  autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  FootSample<Taped> ft;
  LegKinematics<Taped> k;
  std::size_t statements = 0;
  for (auto _ : state) {
    tape.clear();
    for (int i = 0; i < 3; ++i) {
      ft.position[i] = Taped::variable(c.f.position[i]);
      ft.velocity[i] = Taped::variable(c.f.velocity[i]);
      ft.acceleration[i] = Taped::variable(c.f.acceleration[i]);
    }
    if constexpr (Node)
      autodiff::solve_leg_kinematics(leg, ft, k);
    else
      landergait::solve_leg_kinematics<Taped>(leg, ft, k);
    tape.reset_adjoints();
    kinematics_node::for_each_output(k, [&](Taped& x) {
      if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += 1.0;
    });
    tape.sweep(0);
    benchmark::DoNotOptimize(tape.adjoint.data());
    statements = static_cast<std::size_t>(tape.size());
  }
  state.counters["statements"] = static_cast<double>(statements);
}
void BM_LegKinematicsRecordedTape(benchmark::State& state) { taped_kinematics<false>(state); }
BENCHMARK(BM_LegKinematicsRecordedTape)->Unit(benchmark::kMicrosecond);
void BM_LegKinematicsNode(benchmark::State& state) { taped_kinematics<true>(state); }
BENCHMARK(BM_LegKinematicsNode)->Unit(benchmark::kMicrosecond);

void BM_LegKinematicsDouble(benchmark::State& state) {
  const Case& c = leg_case();
  LegKinematics<double> k;
  for (auto _ : state) {
    solve_leg_kinematics(c.lander.legs[1], c.f, k);
    benchmark::DoNotOptimize(k.struts.data());
  }
}
BENCHMARK(BM_LegKinematicsDouble)->Unit(benchmark::kMicrosecond);

/// One leg's kinematics and Newton-Euler (the fused node, dynamics/leg_solve_node.hpp,
/// or the two templates recorded): record from the 27 inputs, seed every output the node makes, sweep.
template <bool Node> void taped_leg_solve(benchmark::State& state) {
  const Case& c = leg_case();
  const LegModel& leg = c.lander.legs[1];
  autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  struct Inputs {
    FootSample<double> foot;
    BaseMotion<double> base;
    Vec3 force;
  } in{c.f, c.base, c.foot};
  std::vector<double> values;
  leg_node_detail::for_each_input_of([&](double& x) { values.push_back(x); }, in);
  struct TapedInputs {
    FootSample<Taped> foot;
    BaseMotion<Taped> base;
    Vec3T<Taped> force;
  } t;
  LegSample<Taped> s;
  std::size_t statements = 0;
  for (auto _ : state) {
    tape.clear();
    std::size_t i = 0;
    leg_node_detail::for_each_input_of([&](Taped& x) { x = Taped::variable(values[i++]); }, t);
    if constexpr (Node) {
      autodiff::solve_leg(leg, t.foot, t.base, t.force, s);
    } else {
      landergait::solve_leg_kinematics<Taped>(leg, t.foot, s.kinematics);
      landergait::solve_leg_dynamics<Taped>(leg, s.kinematics, t.base, t.force, s.dynamics);
    }
    tape.reset_adjoints();
    const auto seed = [&](Taped& x) {
      if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += 1.0;
    };
    leg_node_detail::for_each_kinematics_output_of(seed, s.kinematics);
    node_detail::for_each_output(s.dynamics, seed);
    tape.sweep(0);
    benchmark::DoNotOptimize(tape.adjoint.data());
    statements = static_cast<std::size_t>(tape.size());
  }
  state.counters["statements"] = static_cast<double>(statements);
}
void BM_LegSolveRecordedTape(benchmark::State& state) { taped_leg_solve<false>(state); }
BENCHMARK(BM_LegSolveRecordedTape)->Unit(benchmark::kMicrosecond);
void BM_LegSolveNode(benchmark::State& state) { taped_leg_solve<true>(state); }
BENCHMARK(BM_LegSolveNode)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
