// What a solver pays at a new point of the swing via-point problem
// (docs/swing-problem.md), through optim::Problem, on the default study's
// problem (leg 1, K = 3, 100 s, 400 samples, the 30 mm ridge, 5 mm
// clearance, positive work): the full call sequence of an Ipopt iteration
// (value, gradient, constraints, sparse Jacobian of every row), the
// gradient alone, and, for comparison, the same setup's evaluator on a
// prebuilt trajectory and the trajectory build on its own.
#include <benchmark/benchmark.h>

#include "landergait/model/lander_io.hpp"
#include "landergait/problems/swing_problem.hpp"

namespace {

using namespace landergait;

struct Fixture {
  std::shared_ptr<const problems::SwingSetup> setup;
  std::unique_ptr<optim::Problem> problem;
  optim::JacobianStructure structure;
  Eigen::VectorXd x;
  Fixture() {
    problems::SwingProblemOptions o;
    o.ground = problems::GroundProfile({problems::Obstacle::profile({0.01, 0.05, 0.09}, {0.0, 0.03, 0.0})});
    o.clearance = 0.005;
    setup = std::make_shared<const problems::SwingSetup>(default_lander(), o);
    problem = problems::make_swing_problem(setup);
    structure = problem->jacobian_structure();
    x = setup->start();
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// A new point each iteration (no cache hit): one via height moves by 1 nm.
void next_point(Eigen::VectorXd& x, const problems::SwingSetup& setup) { x(setup.column("via_heights", 1)) += 1e-9; }

void BM_SwingProblemNewPointAll(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd x = f.x, values(f.structure.nonzeros());
  for (auto _ : state) {
    next_point(x, *f.setup);
    benchmark::DoNotOptimize(f.problem->objective(x));
    benchmark::DoNotOptimize(f.problem->constraints(x).sum());
    benchmark::DoNotOptimize(f.problem->gradient(x).sum());
    f.problem->jacobian_values(x, f.structure, values);
    benchmark::DoNotOptimize(values.sum());
  }
  state.counters["rows"] = f.problem->num_constraints();
  state.counters["nonzeros"] = f.structure.nonzeros();
}
BENCHMARK(BM_SwingProblemNewPointAll)->Unit(benchmark::kMicrosecond);

void BM_SwingProblemNewPointGradient(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd x = f.x;
  for (auto _ : state) {
    next_point(x, *f.setup);
    benchmark::DoNotOptimize(f.problem->gradient(x).sum());
  }
}
BENCHMARK(BM_SwingProblemNewPointGradient)->Unit(benchmark::kMicrosecond);

// A line-search trial: value and constraints only.
void BM_SwingProblemNewPointValues(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd x = f.x;
  for (auto _ : state) {
    next_point(x, *f.setup);
    benchmark::DoNotOptimize(f.problem->objective(x));
    benchmark::DoNotOptimize(f.problem->constraints(x).sum());
  }
}
BENCHMARK(BM_SwingProblemNewPointValues)->Unit(benchmark::kMicrosecond);

// The reference: the setup's own evaluator (gradient and the margin
// Jacobian at the limit samples) on a trajectory built beforehand.
void BM_SwingEvaluatorGradient(benchmark::State& state) {
  Fixture& f = fixture();
  const ParametrizedTrajectory tr = f.setup->trajectory(f.x);
  for (auto _ : state) benchmark::DoNotOptimize(f.setup->evaluator().evaluate(tr).gradient(0));
}
BENCHMARK(BM_SwingEvaluatorGradient)->Unit(benchmark::kMicrosecond);

// The trajectory and its derivatives with respect to the variables alone.
void BM_SwingTrajectory(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd x = f.x;
  for (auto _ : state) {
    next_point(x, *f.setup);
    benchmark::DoNotOptimize(f.setup->trajectory(x).d_position(0, 0));
  }
}
BENCHMARK(BM_SwingTrajectory)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
