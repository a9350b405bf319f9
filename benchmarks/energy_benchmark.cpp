// Speed of the energy evaluator (docs: benchmarks/README.md).
//   build/benchmarks/bench_energy --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include "landergait/energy_evaluator.hpp"
#include "landergait/lander_io.hpp"

using namespace landergait;

namespace {
const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}
}  // namespace

// One leg-sample: kinematics + Newton-Euler + energy of the three actuators.
static void BM_LegSample(benchmark::State& state) {
  const Leg leg(lander(), 0);
  const FootTrajectory tr = sample_in_leg(seed_swing_step(), step_frame(lander(), 0), 400);
  LegSample<double> s;
  std::size_t i = 0;
  const ActuatorModel& a = leg.model().struts[0].actuator;
  Smoothing sm;
  for (auto _ : state) {
    leg.evaluate(tr[i], s);
    double e = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const Vec3 F = s.kinematics.struts[j].rotation.transpose() * s.dynamics.prismatic_force[j];
      e += actuator_sample(a, EnergyMetric::Electrical, sm, s.dynamics.drive_force[j], s.kinematics.struts[j].extension_rate, F.y(), F.z()).integrand;
    }
    benchmark::DoNotOptimize(e);
    i = (i + 1) % tr.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegSample);

// Kinematics and Newton-Euler only.
static void BM_LegDynamicsOnly(benchmark::State& state) {
  const Leg leg(lander(), 0);
  const FootTrajectory tr = sample_in_leg(seed_swing_step(), step_frame(lander(), 0), 400);
  LegSample<double> s;
  std::size_t i = 0;
  for (auto _ : state) {
    leg.evaluate(tr[i], s);
    benchmark::DoNotOptimize(s.dynamics.drive_force[0]);
    i = (i + 1) % tr.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegDynamicsOnly);

// The full evaluator on the seed's 400-sample swing step (cost only).
static void BM_SwingStepEnergy(benchmark::State& state) {
  const LegEnergyEvaluator ev(lander(), 0);
  const FootTrajectory tr = sample_in_leg(seed_swing_step(), step_frame(lander(), 0), 400);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(tr).total);
}
BENCHMARK(BM_SwingStepEnergy)->Unit(benchmark::kMicrosecond);

// The same with the exact gradient with respect to all via points (and all margins).
static void BM_SwingStepGradient(benchmark::State& state) {
  EnergyOptions o;
  o.gradient = true;
  const LegEnergyEvaluator ev(lander(), 0, o);
  const ParametrizedTrajectory tr = parametrize_in_leg(seed_swing_step(), step_frame(lander(), 0), 400);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(tr).gradient(0));
}
BENCHMARK(BM_SwingStepGradient)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
