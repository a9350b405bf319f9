// What a solver pays at a new point of the swing via-point problem
// (docs/swing-problem.md), through optim::Problem, on the default study's
// problem (leg 1, K = 3, 100 s, 400 samples, the 30 mm ridge, 5 mm
// clearance, positive work): the full call sequence of an Ipopt iteration
// (value, gradient, constraints, sparse Jacobian of every row), the
// gradient alone, the same on a first screening round's NLP, and, for comparison, the same setup's evaluator on a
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

// The same calls on the NLP of a first screening round (docs/optimisation.md
// §9): every row of the duration, and the ground and leg-limit rows near
// their bounds at the start (distance below 0.1 x the row's scale, the
// default `near`), their Jacobian through fill_jacobian_rows. Leg-limit rows
// cost their samples' margin Jacobian only.
void BM_SwingProblemNewPointScreened(benchmark::State& state) {
  Fixture& f = fixture();
  // Its own problem: the fixture's has been asked for every leg-limit row.
  const std::unique_ptr<optim::Problem> own = problems::make_swing_problem(f.setup);
  const optim::Problem& p = *own;
  const Eigen::VectorXd g0 = p.constraints(f.x), lo = p.constraint_lower_bounds(), up = p.constraint_upper_bounds(),
                        scale = p.constraint_scales();
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(p.num_constraint_sets()));
  int held = 0, leg_limit_rows = 0;
  for (int k = 0; k < p.num_constraint_sets(); ++k) {
    const optim::ConstraintSet& c = p.constraint_set(k);
    const int row0 = p.constraint_offset(c.name());
    for (int r = 0; r < c.rows(); ++r) {
      const int i = row0 + r;
      if (!c.screenable() || std::min(g0[i] - lo[i], up[i] - g0[i]) < 0.1 * scale[i]) rows[static_cast<std::size_t>(k)].push_back(r);
    }
    held += static_cast<int>(rows[static_cast<std::size_t>(k)].size());
    if (c.name() == "leg_limits") leg_limit_rows = static_cast<int>(rows[static_cast<std::size_t>(k)].size());
  }
  Eigen::VectorXd x = f.x;
  Eigen::MatrixXd block;
  for (auto _ : state) {
    next_point(x, *f.setup);
    benchmark::DoNotOptimize(p.objective(x));
    benchmark::DoNotOptimize(p.constraints(x).sum());
    benchmark::DoNotOptimize(p.gradient(x).sum());
    const optim::VariableValues values = p.values(x);
    for (int k = 0; k < p.num_constraint_sets(); ++k)
      for (const auto& v : p.variable_sets()) {
        block.setZero(static_cast<Eigen::Index>(rows[static_cast<std::size_t>(k)].size()), p.layout().slice(v.name()).size);
        p.constraint_set(k).fill_jacobian_rows(v.name(), values, rows[static_cast<std::size_t>(k)], block);
        benchmark::DoNotOptimize(block.sum());
      }
  }
  state.counters["rows"] = held;
  state.counters["leg_limit_rows"] = leg_limit_rows;
}
BENCHMARK(BM_SwingProblemNewPointScreened)->Unit(benchmark::kMicrosecond);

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
