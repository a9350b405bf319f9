// NLopt global algorithms: finite bounds, budgets, seeded reproducibility.

#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {
struct GlobalCase {
  std::string solver;
  long budget;
  double tolerance;  // on the objective; budget-limited searches are approximate
};
void PrintTo(const GlobalCase& c, std::ostream* os) { *os << c.solver; }

// Everything except wall time must match exactly between two runs.
void expect_same_run(const lo::RunRecord& a, const lo::RunRecord& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_objective, b.best_objective);
  EXPECT_EQ(a.objective_evaluations, b.objective_evaluations);
  EXPECT_EQ(a.gradient_evaluations, b.gradient_evaluations);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].evaluation, b.history[i].evaluation);
    EXPECT_EQ(a.history[i].best_feasible_objective, b.history[i].best_feasible_objective);
  }
}
}  // namespace

class GlobalCamel : public ::testing::TestWithParam<GlobalCase> {};

TEST_P(GlobalCamel, FindsGlobalMinimumReproducibly) {
  const GlobalCase& c = GetParam();
  lo::SolverOptions o;
  o.run.max_evaluations = c.budget;
  o.run.seed = 12345;
  auto p1 = lo::testing::make_camel();
  const lo::RunRecord a = lo::solve(c.solver, *p1, o);
  ASSERT_TRUE(a.feasible) << c.solver << ": " << a.message;
  EXPECT_NEAR(a.best_objective, lo::testing::kCamelOptimum, c.tolerance) << c.solver;
  EXPECT_LE(a.objective_evaluations, c.budget);
  EXPECT_EQ(a.seed, 12345u);

  auto p2 = lo::testing::make_camel();  // fresh instance, same seed
  const lo::RunRecord b = lo::solve(c.solver, *p2, o);
  expect_same_run(a, b);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, GlobalCamel,
                         ::testing::Values(GlobalCase{"nlopt:direct_l", 2000, 1e-4},
                                           GlobalCase{"nlopt:crs2_lm", 3000, 1e-4},
                                           GlobalCase{"nlopt:isres", 6000, 1e-2},
                                           GlobalCase{"nlopt:esch", 6000, 5e-2},
                                           GlobalCase{"nlopt:mlsl(lbfgs)", 2000, 1e-8},
                                           GlobalCase{"nlopt:mlsl(slsqp)", 2000, 1e-8}),
                         [](const auto& info) {
                           std::string name = info.param.solver.substr(6);
                           for (char& ch : name)
                             if (ch == '(' || ch == ')') ch = '_';
                           return name;
                         });

TEST(NloptGlobal, DifferentSeedsDifferForStochasticAlgorithms) {
  lo::SolverOptions o;
  o.run.max_evaluations = 500;
  o.run.seed = 1;
  auto p = lo::testing::make_camel();
  const lo::RunRecord a = lo::solve("nlopt:crs2_lm", *p, o);
  o.run.seed = 2;
  const lo::RunRecord b = lo::solve("nlopt:crs2_lm", *p, o);
  EXPECT_NE(a.best_x, b.best_x) << "the seed must actually reach NLopt's RNG";
}

TEST(NloptGlobal, IsresHandlesConstraintsNatively) {
  auto p = lo::testing::make_bracken(lo::Bounds::between(-2, 2));
  lo::SolverOptions o;
  o.run.max_evaluations = 20000;
  o.run.seed = 3;
  o.run.feasibility_tolerance = 1e-4;  // ISRES treats equalities through its own tolerance
  o.nlopt.constraint_tolerance = 1e-5;
  const lo::RunRecord r = lo::solve("nlopt:isres", *p, o);
  EXPECT_EQ(r.constraint_handling, "native");
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.best_objective, lo::testing::kBrackenOptimum, 2e-2);
}

TEST(NloptGlobal, UnsupportedConstraintsGoThroughAuglag) {
  auto p = lo::testing::make_bracken(lo::Bounds::between(-2, 2));
  lo::SolverOptions o;
  o.run.max_evaluations = 4000;
  const lo::RunRecord r = lo::solve("nlopt:mlsl(lbfgs)", *p, o);
  EXPECT_EQ(r.constraint_handling, "auglag");
  EXPECT_EQ(r.algorithm, "AUGLAG(G_MLSL_LDS(LD_LBFGS))");
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.best_objective, lo::testing::kBrackenOptimum, 1e-4);
}

TEST(NloptGlobal, InfiniteBoundIsAClearError) {
  auto p = lo::testing::make_camel(lo::Bounds::between(-3, 3), lo::Bounds::at_least(-2));
  lo::SolverOptions o;
  o.run.max_evaluations = 100;
  for (const std::string solver : {"nlopt:direct_l", "nlopt:crs2_lm", "nlopt:isres", "nlopt:esch", "nlopt:mlsl(lbfgs)"}) {
    const lo::RunRecord r = lo::solve(solver, *p, o);
    EXPECT_EQ(r.status, lo::Status::InvalidInput) << solver;
    EXPECT_NE(r.message.find("'p.y'"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("upper bound inf"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(solver), std::string::npos) << r.message;
    EXPECT_EQ(r.objective_evaluations, 0);
  }
}

TEST(NloptGlobal, GlobalWithoutBudgetIsRejected) {
  auto p = lo::testing::make_camel();
  const lo::RunRecord r = lo::solve("nlopt:direct_l", *p, {});
  EXPECT_EQ(r.status, lo::Status::InvalidInput);
  EXPECT_NE(r.message.find("max_evaluations"), std::string::npos) << r.message;
}
