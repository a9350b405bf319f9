// Speed of the crawl-gait cycle (docs/gait.md): one evaluation of the
// smoothed cycle energy against its exact gradient w.r.t. all 25 gait
// parameters (a reverse sweep of a recorded pass per phase), and the full
// report of evaluate(); and the 10 degree slope gait with each foot-force
// distribution (argument 0 least squares, 1 friction-aware: docs/dynamics.md, section 6).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "landergait/gait/gait_cycle.hpp"
#include "landergait/model/lander_io.hpp"

namespace {

using namespace landergait;

const GaitCycleEvaluator& cycle() {
  static const LanderModel lander = default_lander();
  static const GaitCycleEvaluator c(lander, load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", lander));
  return c;
}

/// data/gaits/slope10.yaml with the distribution of `friction_aware`.
const GaitCycleEvaluator& slope_cycle(bool friction_aware) {
  static const LanderModel lander = default_lander();
  static const auto make = [](DistributionMethod m) {
    GaitSpec g = load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/slope10.yaml", lander);
    g.distribution.method = m;
    return GaitCycleEvaluator(lander, g);
  };
  static const GaitCycleEvaluator ls = make(DistributionMethod::LeastSquares), fa = make(DistributionMethod::FrictionAware);
  return friction_aware ? fa : ls;
}

void BM_CycleEnergy(benchmark::State& state) {
  const Smoothing sm;
  for (auto _ : state) benchmark::DoNotOptimize(cycle().smoothed_energy(EnergyMetric::Electrical, sm));
}
BENCHMARK(BM_CycleEnergy)->Unit(benchmark::kMillisecond);

void BM_CycleEnergyGradient(benchmark::State& state) {
  const Smoothing sm;
  for (auto _ : state) benchmark::DoNotOptimize(cycle().energy_gradient(EnergyMetric::Electrical, sm).value);
}
BENCHMARK(BM_CycleEnergyGradient)->Unit(benchmark::kMillisecond);

void BM_CycleReport(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cycle().evaluate().duration);
}
BENCHMARK(BM_CycleReport)->Unit(benchmark::kMillisecond);

void BM_SlopeCycleEnergy(benchmark::State& state) {
  const Smoothing sm;
  for (auto _ : state) benchmark::DoNotOptimize(slope_cycle(state.range(0) == 1).smoothed_energy(EnergyMetric::Electrical, sm));
}
BENCHMARK(BM_SlopeCycleEnergy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SlopeCycleEnergyGradient(benchmark::State& state) {
  const Smoothing sm;
  for (auto _ : state) benchmark::DoNotOptimize(slope_cycle(state.range(0) == 1).energy_gradient(EnergyMetric::Electrical, sm).value);
}
BENCHMARK(BM_SlopeCycleEnergyGradient)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
