// Speed of the gait timing problem (docs/gait-timing.md): what a solver pays
// per iterate through optim::Problem on the reference lander's crawl, 20
// samples per phase: the objective with every constraint row (values only),
// and the objective gradient with the whole sparse constraint Jacobian (one
// forward-mode pass per phase through the cycle evaluator), without and with
// every leg's via points as variables.
#include <benchmark/benchmark.h>

#include "landergait/model/lander_io.hpp"
#include "landergait/problems/gait_timing_problem.hpp"

namespace {

using namespace landergait;

struct Fixture {
  std::shared_ptr<const problems::GaitTimingSetup> setup;
  std::unique_ptr<optim::Problem> problem;
  optim::JacobianStructure structure;
  Eigen::VectorXd x;
  explicit Fixture(bool via) {
    const LanderModel lander = default_lander();
    problems::GaitTimingOptions o;
    o.samples_per_phase = 20;
    o.optimise_via_points = via;
    setup = std::make_shared<const problems::GaitTimingSetup>(lander, load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", lander), o);
    problem = problems::make_gait_timing_problem(setup);
    structure = problem->jacobian_structure();
    x = setup->baseline();
  }
};

Fixture& fixture(bool via) {
  static Fixture timing(false), with_via(true);
  return via ? with_via : timing;
}

void BM_GaitTimingValues(benchmark::State& state) {
  Fixture& f = fixture(state.range(0) != 0);
  Eigen::VectorXd x = f.x;
  for (auto _ : state) {
    x(0) += 1e-9;  // a new point each time: no cache hit
    benchmark::DoNotOptimize(f.problem->objective(x));
    benchmark::DoNotOptimize(f.problem->constraints(x).sum());
  }
  state.counters["rows"] = f.problem->num_constraints();
  state.counters["variables"] = f.problem->num_variables();
}
BENCHMARK(BM_GaitTimingValues)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_GaitTimingDerivatives(benchmark::State& state) {
  Fixture& f = fixture(state.range(0) != 0);
  Eigen::VectorXd x = f.x, values(f.structure.nonzeros());
  for (auto _ : state) {
    x(0) += 1e-9;
    benchmark::DoNotOptimize(f.problem->gradient(x).sum());
    f.problem->jacobian_values(x, f.structure, values);
    benchmark::DoNotOptimize(values.sum());
  }
  state.counters["nonzeros"] = f.structure.nonzeros();
}
BENCHMARK(BM_GaitTimingDerivatives)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
