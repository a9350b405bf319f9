// Speed of the crawl-gait cycle (docs/gait.md): one evaluation of the
// smoothed cycle energy against its exact gradient w.r.t. all 25 gait
// parameters (forward mode, ceres::Jet<double, 14> per phase), and the full
// report of evaluate().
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

}  // namespace

BENCHMARK_MAIN();
