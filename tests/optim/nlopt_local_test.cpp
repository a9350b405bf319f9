// NLopt local algorithms: HS071 on SLSQP, Rosenbrock, constraint routing.

#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {
Eigen::Map<const Eigen::VectorXd> as_vector(const lo::RunRecord& r) {
  return Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
}
}  // namespace

TEST(NloptLocal, Hs071OnSlsqp) {
  auto p = lo::testing::make_hs071();
  const lo::RunRecord r = lo::solve("nlopt:slsqp", *p, {});
  ASSERT_TRUE(lo::is_converged(r.status)) << lo::to_string(r.status) << ": " << r.message;
  EXPECT_EQ(r.constraint_handling, "native");
  EXPECT_EQ(r.algorithm, "LD_SLSQP");
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-5);
  EXPECT_NEAR(r.best_x[1], 4.7429996, 1e-4);
  EXPECT_DOUBLE_EQ(p->objective(as_vector(r)), r.best_objective);
}

class RosenbrockLocal : public ::testing::TestWithParam<std::string> {};

TEST_P(RosenbrockLocal, FindsMinimum) {
  auto p = lo::testing::make_rosenbrock(lo::Bounds::between(-5, 5));
  lo::SolverOptions o;
  o.run.max_evaluations = 20000;  // Nelder-Mead is slow; the cap keeps the test bounded
  const lo::RunRecord r = lo::solve(GetParam(), *p, o);
  ASSERT_TRUE(lo::is_converged(r.status)) << GetParam() << ": " << lo::to_string(r.status) << " " << r.message;
  EXPECT_EQ(r.constraint_handling, "none");
  // Minimum 0 at (1, 1); derivative-free methods stop on ftol, so allow 1e-4 in x.
  EXPECT_LT(r.best_objective, 1e-8);
  EXPECT_NEAR(r.best_x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.best_x[1], 1.0, 2e-4);
  const bool derivative_free =
      GetParam() == "nlopt:bobyqa" || GetParam() == "nlopt:neldermead" || GetParam() == "nlopt:sbplx";
  if (!derivative_free) {
    EXPECT_GT(r.gradient_evaluations, 0);
  } else {
    EXPECT_EQ(r.gradient_evaluations, 0) << "derivative-free must not ask for gradients";
  }
}

INSTANTIATE_TEST_SUITE_P(Algorithms, RosenbrockLocal,
                         ::testing::Values("nlopt:lbfgs", "nlopt:bobyqa", "nlopt:neldermead", "nlopt:sbplx",
                                           "nlopt:slsqp", "nlopt:mma", "nlopt:ccsaq"),
                         [](const auto& info) { return info.param.substr(6); });

struct ConstrainedCase {
  std::string solver;
  std::string handling;  // expected RunRecord::constraint_handling
  std::string algorithm;
  double tolerance;
};
void PrintTo(const ConstrainedCase& c, std::ostream* os) { *os << c.solver; }

class BrackenConstrained : public ::testing::TestWithParam<ConstrainedCase> {};

TEST_P(BrackenConstrained, EqualityAndInequality) {
  const ConstrainedCase& c = GetParam();
  auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  lo::SolverOptions o;
  o.run.max_evaluations = 20000;
  const lo::RunRecord r = lo::solve(c.solver, *p, o);
  EXPECT_EQ(r.constraint_handling, c.handling);
  EXPECT_EQ(r.algorithm, c.algorithm);
  ASSERT_TRUE(r.feasible) << c.solver << ": " << lo::to_string(r.status) << " " << r.message;
  EXPECT_LE(r.max_violation, 1e-6);
  EXPECT_NEAR(r.best_objective, lo::testing::kBrackenOptimum, c.tolerance) << c.solver;
  EXPECT_NEAR(r.best_x[0], 0.8228757, 100 * c.tolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Routing, BrackenConstrained,
    ::testing::Values(ConstrainedCase{"nlopt:slsqp", "native", "LD_SLSQP", 1e-6},
                      ConstrainedCase{"nlopt:cobyla", "native", "LN_COBYLA", 1e-5},
                      ConstrainedCase{"nlopt:lbfgs", "auglag", "AUGLAG(LD_LBFGS)", 1e-5},
                      ConstrainedCase{"nlopt:mma", "auglag_eq", "AUGLAG_EQ(LD_MMA)", 1e-5},
                      ConstrainedCase{"nlopt:ccsaq", "auglag_eq", "AUGLAG_EQ(LD_CCSAQ)", 1e-5},
                      ConstrainedCase{"nlopt:bobyqa", "auglag", "AUGLAG(LN_BOBYQA)", 1e-5},
                      ConstrainedCase{"nlopt:sbplx", "auglag", "AUGLAG(LN_SBPLX)", 1e-4},
                      ConstrainedCase{"nlopt:auglag(slsqp)", "auglag", "AUGLAG(LD_SLSQP)", 1e-5},
                      ConstrainedCase{"nlopt:auglag_eq(slsqp)", "auglag_eq", "AUGLAG_EQ(LD_SLSQP)", 1e-5},
                      ConstrainedCase{"nlopt:auglag(cobyla)", "auglag", "AUGLAG(LN_COBYLA)", 1e-5}),
    [](const auto& info) {
      std::string name = info.param.solver.substr(6);
      for (char& ch : name)
        if (ch == '(' || ch == ')') ch = '_';
      return name;
    });

namespace {
// min (x - cx)^2 + (y - cx)^2  s.t.  0.5 <= x + y <= 1: one two-sided row.
class Pull : public lo::CostTerm {
 public:
  explicit Pull(double c) : CostTerm("pull"), c_(c) {}
  double value(const lo::VariableValues& v) const override { return (v.at("p").array() - c_).square().sum(); }
  bool fill_gradient_block(const std::string&, const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = 2 * (v.at("p").array() - c_).matrix();
    return true;
  }

 private:
  double c_;
};
class Band : public lo::ConstraintSet {
 public:
  Band() : ConstraintSet("band", {lo::Bounds::between(0.5, 1.0)}) {}
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override { g[0] = v.at("p").sum(); }
  bool fill_jacobian_block(const std::string&, const lo::VariableValues&, Eigen::Ref<Eigen::MatrixXd> j) const override {
    j.setOnes();
    return true;
  }
};
std::unique_ptr<lo::Problem> band_problem(double c) {
  auto p = std::make_unique<lo::Problem>("band");
  p->add_variable_set(lo::VariableSet("p", 2, {}, 0.3));
  p->add_cost_term(std::make_unique<Pull>(c));
  p->add_constraint_set(std::make_unique<Band>());
  return p;
}
}  // namespace

TEST(NloptLocal, TwoSidedRowBecomesTwoInequalities) {
  for (const std::string solver : {"nlopt:slsqp", "nlopt:cobyla", "ipopt"}) {
    auto upper = band_problem(1.0);  // optimum on x + y = 1: (0.5, 0.5), f = 0.5
    const lo::RunRecord ru = lo::solve(solver, *upper, {});
    ASSERT_TRUE(ru.feasible) << solver << " " << ru.message;
    EXPECT_NEAR(ru.best_objective, 0.5, 1e-5) << solver;
    auto lower = band_problem(-1.0);  // optimum on x + y = 0.5: (0.25, 0.25), f = 3.125
    const lo::RunRecord rl = lo::solve(solver, *lower, {});
    ASSERT_TRUE(rl.feasible) << solver << " " << rl.message;
    EXPECT_NEAR(rl.best_objective, 3.125, 1e-5) << solver;
  }
}

TEST(NloptLocal, UnknownNamesThrowBeforeRunning) {
  auto p = lo::testing::make_rosenbrock();
  EXPECT_THROW(lo::solve("nlopt:fancy", *p, {}), std::invalid_argument);
  EXPECT_THROW(lo::solve("snopt", *p, {}), std::invalid_argument);
  EXPECT_THROW(lo::solve("nlopt:mlsl", *p, {}), std::invalid_argument);             // needs a local solver
  EXPECT_THROW(lo::solve("nlopt:mlsl(direct_l)", *p, {}), std::invalid_argument);   // local must be local
  EXPECT_THROW(lo::solve("nlopt:slsqp(lbfgs)", *p, {}), std::invalid_argument);     // takes no subsidiary
  EXPECT_THROW(lo::solve("nlopt:auglag(lbfgs", *p, {}), std::invalid_argument);     // unbalanced
  EXPECT_NO_THROW(lo::validate_solver_name("nlopt:auglag(mlsl(lbfgs))"));
  for (const auto& name : lo::available_solvers()) EXPECT_NO_THROW(lo::validate_solver_name(name)) << name;
}

TEST(NloptLocal, AuglagEqRejectsInequalitiesItsSubsidiaryCannotTake) {
  auto p = lo::testing::make_bracken();
  const lo::RunRecord r = lo::solve("nlopt:auglag_eq(lbfgs)", *p, {});
  EXPECT_EQ(r.status, lo::Status::InvalidInput);
  EXPECT_NE(r.message.find("lbfgs"), std::string::npos) << r.message;
}
