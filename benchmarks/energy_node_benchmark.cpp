// One leg's energy terms on a recorded pass (docs/energy.md, "The energy
// terms as a tape node"): the tape node with its hand-written reverse
// (energy/sample_terms_node.hpp) against recording sample_terms<Taped>
// operation by operation and sweeping it back, both seeded on the three
// integrands (all the node makes: the cycle gradient's use), for the
// Electrical metric (the longest) and PositiveWork, smoothing on; and the
// double forward alone. The counters give the statements and operands recorded.
// Likewise what one leg puts on the body (leg_wrench_on_body,
// dynamics/leg_wrench_node.hpp), the next recorded stage of a sample.
#include <benchmark/benchmark.h>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_wrench_node.hpp"
#include "landergait/energy/sample_terms_node.hpp"
#include "landergait/model/lander_io.hpp"

namespace {

using namespace landergait;
using autodiff::Taped;

struct Case {
  LanderModel lander = default_lander();
  Leg leg{lander, LegNumber(2)};
  LegSample<double> s;
  Case() {
    FootSample<double> f;
    f.position = lander.legs[1].home_foot + Vec3(0.03, -0.02, 0.04);
    f.velocity = Vec3(-0.05, 0.02, 0.03);
    f.acceleration = Vec3(0.2, -0.15, 0.1);
    BaseMotion<double> base;
    base.angular_velocity = Vec3(0.11, -0.07, 0.19);
    base.velocity = Vec3(0.05, 0.02, -0.03);
    base.gravity = Vec3(0.1, -0.2, -1.62);
    leg.evaluate(f, base, Vec3(12.0, -7.0, 95.0), s);
  }
};
const Case& terms_case() {
  static const Case c;
  return c;
}

/// Per iteration: clear the tape, record(tape) (the inputs as variables, the
/// stage, then the adjoints reset and the outputs seeded; it returns the
/// stage's statements), sweep. The counters are the last iteration's.
template <class Record> void record_and_sweep(benchmark::State& state, Record&& record) {
  autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  int statements = 0;
  for (auto _ : state) {
    tape.clear();
    statements = record(tape);
    tape.sweep(0);
    benchmark::DoNotOptimize(tape.adjoint.data());
  }
  state.counters["statements"] = static_cast<double>(statements);
  state.counters["operands"] = static_cast<double>(tape.operation_count());
}
void seed(autodiff::Tape& tape, const Taped& x) {
  if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += 1.0;
}

/// One leg's terms (by the node or the template), the integrands seeded.
template <bool Node> void taped_terms(benchmark::State& state, EnergyMetric metric) {
  const Case& c = terms_case();
  const Smoothing sm;
  LegSample<double> s = c.s;
  std::vector<double> values;
  terms_node_detail::for_each_input(s, [&](double& x) { values.push_back(x); });
  LegSample<Taped> ws;
  SampleTerms<Taped> t;
  record_and_sweep(state, [&](autodiff::Tape& tape) {
    std::size_t i = 0;
    terms_node_detail::for_each_input(ws, [&](Taped& x) { x = Taped::variable(values[i++]); });
    const int inputs = tape.size();
    if constexpr (Node)
      autodiff::sample_terms(c.leg, metric, sm, ws, t);
    else
      landergait::sample_terms<Taped>(c.leg, metric, sm, ws, t);
    const int statements = tape.size() - inputs;
    tape.reset_adjoints();
    for (const auto& a : t.actuators) seed(tape, a.integrand);
    return statements;
  });
}
void BM_EnergyTermsRecordedTapeIntegrands(benchmark::State& state, EnergyMetric metric) { taped_terms<false>(state, metric); }
void BM_EnergyTermsNodeIntegrands(benchmark::State& state, EnergyMetric metric) { taped_terms<true>(state, metric); }
BENCHMARK_CAPTURE(BM_EnergyTermsRecordedTapeIntegrands, Electrical, EnergyMetric::Electrical)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnergyTermsNodeIntegrands, Electrical, EnergyMetric::Electrical)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnergyTermsRecordedTapeIntegrands, PositiveWork, EnergyMetric::PositiveWork)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnergyTermsNodeIntegrands, PositiveWork, EnergyMetric::PositiveWork)->Unit(benchmark::kMicrosecond);

void BM_EnergyTermsDouble(benchmark::State& state) {
  const Case& c = terms_case();
  const Smoothing sm;
  SampleTerms<double> t;
  for (auto _ : state) {
    sample_terms(c.leg, EnergyMetric::Electrical, sm, c.s, t);
    benchmark::DoNotOptimize(t.margins.data());
  }
}
BENCHMARK(BM_EnergyTermsDouble)->Unit(benchmark::kMicrosecond);

/// One leg's wrench on the body (node or template) under a turned body, all six outputs seeded.
/// The base frame's rotation is a constant, as on the cycle's pass (a fixed attitude); the rest are variables.
template <bool Node> void taped_wrench(benchmark::State& state) {
  const Case& c = terms_case();
  const LegModel& leg = c.lander.legs[1];
  BodyPose<double> pose;
  pose.rotation = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  LegBase<double> base = leg_base(leg, pose, c.lander.gravity_world);
  LegDynamics<double> d = c.s.dynamics;
  std::vector<double> values;
  wrench_node_detail::for_each_input(base, d, [&](double& x) { values.push_back(x); });
  LegBase<Taped> bt;
  LegDynamics<Taped> dt;
  record_and_sweep(state, [&](autodiff::Tape& tape) {
    std::size_t i = 0;
    wrench_node_detail::for_each_input(bt, dt, [&](Taped& x) {
      x = i < 9 ? Taped(values[i]) : Taped::variable(values[i]);
      ++i;
    });
    const int inputs = tape.size();
    const Wrench<Taped> w = Node ? autodiff::leg_wrench_on_body(leg, bt, dt) : landergait::leg_wrench_on_body<Taped>(leg, bt, dt);
    const int statements = tape.size() - inputs;
    tape.reset_adjoints();
    wrench_node_detail::for_each_output(w, [&](const Taped& x) { seed(tape, x); });
    return statements;
  });
}
void BM_LegWrenchRecordedTape(benchmark::State& state) { taped_wrench<false>(state); }
BENCHMARK(BM_LegWrenchRecordedTape)->Unit(benchmark::kMicrosecond);
void BM_LegWrenchNode(benchmark::State& state) { taped_wrench<true>(state); }
BENCHMARK(BM_LegWrenchNode)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
