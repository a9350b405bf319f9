// One leg's energy terms on a recorded pass (docs/energy.md, "The energy
// terms as a tape node"): the tape node with its hand-written reverse
// (energy/sample_terms_node.hpp) against recording sample_terms<Taped>
// operation by operation and sweeping it back, both seeded on every output
// (only the integrands: the cycle gradient's use), for the Electrical
// metric (the longest) and PositiveWork, smoothing on; and the double
// forward alone. The counters give the statements and operands recorded.
#include <benchmark/benchmark.h>

#include "landergait/autodiff/tape_scalar.hpp"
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

/// Record one leg's terms (by the node or the template), seed the outputs, sweep.
template <bool Node, bool IntegrandsOnly> void taped_terms(benchmark::State& state, EnergyMetric metric) {
  const Case& c = terms_case();
  const Smoothing sm;
  autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  LegSample<double> s = c.s;
  std::vector<double> values;
  terms_node_detail::for_each_input(s, [&](double& x) { values.push_back(x); });
  LegSample<Taped> ws;
  SampleTerms<Taped> t;
  std::size_t statements = 0, operations = 0;
  for (auto _ : state) {
    tape.clear();
    std::size_t i = 0;
    terms_node_detail::for_each_input(ws, [&](Taped& x) { x = Taped::variable(values[i++]); });
    const int inputs = tape.size();
    if constexpr (Node)
      autodiff::sample_terms(c.leg, metric, sm, ws, t);
    else
      landergait::sample_terms<Taped>(c.leg, metric, sm, ws, t);
    tape.reset_adjoints();
    if constexpr (IntegrandsOnly) {
      for (const auto& a : t.actuators)
        if (!a.integrand.constant()) tape.adjoint[static_cast<std::size_t>(a.integrand.index)] += 1.0;
    } else {
      terms_node_detail::for_each_output(t, [&](Taped& x) {
        if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += 1.0;
      });
    }
    tape.sweep(0);
    benchmark::DoNotOptimize(tape.adjoint.data());
    statements = static_cast<std::size_t>(tape.size() - inputs);
    operations = tape.operation_count();
  }
  state.counters["statements"] = static_cast<double>(statements);
  state.counters["operands"] = static_cast<double>(operations);
}
void BM_EnergyTermsRecordedTape(benchmark::State& state, EnergyMetric metric) { taped_terms<false, false>(state, metric); }
void BM_EnergyTermsNode(benchmark::State& state, EnergyMetric metric) { taped_terms<true, false>(state, metric); }
void BM_EnergyTermsRecordedTapeIntegrands(benchmark::State& state, EnergyMetric metric) { taped_terms<false, true>(state, metric); }
void BM_EnergyTermsNodeIntegrands(benchmark::State& state, EnergyMetric metric) { taped_terms<true, true>(state, metric); }
BENCHMARK_CAPTURE(BM_EnergyTermsRecordedTape, Electrical, EnergyMetric::Electrical)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnergyTermsNode, Electrical, EnergyMetric::Electrical)->Unit(benchmark::kMicrosecond);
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

}  // namespace

BENCHMARK_MAIN();
