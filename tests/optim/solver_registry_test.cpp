// The solver registry: built-ins by name, a user's solver added from C++,
// and per-solver option validation before anything runs.
#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {

// A user's solver: evaluates the start point once and reports it.
class StartPointSolver : public lo::Solver {
 public:
  std::string name() const override { return "test:start_point"; }
  lo::SolverTraits traits() const override { return {false, false, false, true}; }
  std::vector<std::string> option_names() const override { return {}; }
  void apply_options(const nlohmann::json& settings, lo::SolverOptions&) const override {
    for (const auto& [key, v] : settings.items()) throw std::invalid_argument("does not accept the option '" + key + "'");
  }
  lo::RunRecord run(const lo::Problem& problem, const lo::SolverOptions& options) const override {
    lo::EvaluationTracker tracker(problem, options.run);
    double f = 0.0;
    Eigen::VectorXd g;
    tracker.objective(tracker.start(), f);
    tracker.constraints(tracker.start(), g);
    lo::RunRecord r;
    r.solver = name();
    r.status = lo::Status::Converged;
    tracker.fill(r);
    return r;
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SolverRegistry, BuiltinsByNameWithTraits) {
  const auto keys = lo::registered_solver_keys();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "ipopt"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "nlopt:slsqp"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "nlopt:mlsl"), keys.end());
  EXPECT_FALSE(lo::make_solver("ipopt")->traits().thread_safe);
  EXPECT_TRUE(lo::make_solver("nlopt:slsqp")->traits().uses_gradient);
  EXPECT_FALSE(lo::make_solver("nlopt:cobyla")->traits().uses_gradient);
  EXPECT_TRUE(lo::make_solver("nlopt:isres")->traits().stochastic);
  EXPECT_FALSE(lo::make_solver("nlopt:direct_l")->traits().stochastic);
  EXPECT_TRUE(lo::make_solver("nlopt:mlsl(slsqp)")->traits().global);
  EXPECT_EQ(lo::make_solver(" nlopt:auglag(mlsl(lbfgs)) ")->name(), "nlopt:auglag(mlsl(lbfgs))");
  for (const auto& name : lo::registered_solver_examples()) EXPECT_NO_THROW(lo::make_solver(name)) << name;
}

TEST(SolverRegistry, UnknownNamesAndArguments) {
  EXPECT_NE(error_of([] { lo::make_solver("snopt"); }).find("unknown solver 'snopt' (known: "), std::string::npos);
  EXPECT_NE(error_of([] { lo::make_solver("ipopt(mumps)"); }).find("takes no argument"), std::string::npos);
  EXPECT_NE(error_of([] { lo::make_solver("nlopt:mlsl"); }).find("needs a subsidiary"), std::string::npos);
  EXPECT_NE(error_of([] { lo::make_solver("nlopt:mlsl(isres)"); }).find("must be a local algorithm"), std::string::npos);
  EXPECT_NE(error_of([] { lo::make_solver("nlopt:slsqp(lbfgs"); }).find("unbalanced"), std::string::npos);
}

TEST(SolverRegistry, UserSolverRunsThroughSolveAndMultistart) {
  static const bool once = [] {
    lo::register_solver({"test:start_point", "evaluates the start point",
                         [](const std::string&, const std::string&) { return std::make_unique<StartPointSolver>(); }, ""});
    return true;
  }();
  (void)once;
  EXPECT_THROW(lo::register_solver({"test:start_point", "", [](const std::string&, const std::string&) {
                                      return std::make_unique<StartPointSolver>();
                                    }, ""}),
               std::invalid_argument);
  EXPECT_THROW(lo::register_solver({"bad key", "", nullptr, ""}), std::invalid_argument);
  const auto problem = lo::testing::make_hs071();
  const lo::RunRecord r = lo::solve("test:start_point", *problem, {});
  EXPECT_EQ(r.solver, "test:start_point");
  EXPECT_EQ(r.objective_evaluations, 1);
  EXPECT_DOUBLE_EQ(r.best_objective, problem->objective(problem->start()));
  lo::MultiStartOptions ms;
  ms.runs = 3;
  ms.jobs = 2;
  const lo::MultiStartResult m = lo::run_multistart([] { return lo::testing::make_hs071(); }, "test:start_point", {}, ms);
  ASSERT_EQ(m.runs.size(), 3u);
  for (const auto& run : m.runs) EXPECT_EQ(run.objective_evaluations, 1);
}

TEST(SolverRegistry, OptionsAreCheckedPerSolver) {
  lo::SolverOptions o;
  lo::make_solver("ipopt")->apply_options({{"tol", 1e-6}, {"max_iter", 50}, {"integer_options", {{"print_frequency_iter", 2}}}}, o);
  EXPECT_DOUBLE_EQ(o.ipopt.tol, 1e-6);
  EXPECT_EQ(o.ipopt.max_iter, 50);
  EXPECT_EQ(o.ipopt.integer_options.at("print_frequency_iter"), 2);
  // A key the solver does not know, a bad value, and a free-form option Ipopt itself rejects.
  EXPECT_NE(error_of([&] { lo::make_solver("ipopt")->apply_options({{"population", 5}}, o); })
                .find("solver 'ipopt' does not accept the option 'population'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { lo::make_solver("ipopt")->apply_options({{"max_iter", -3}}, o); }).find("'max_iter' must be at least 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] { lo::make_solver("ipopt")->apply_options({{"tol", "small"}}, o); }).find("must be a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { lo::make_solver("ipopt")->apply_options({{"string_options", {{"no_such_option", "yes"}}}}, o); })
                .find("Ipopt rejects the option no_such_option=yes"),
            std::string::npos);
  // NLopt: only what the algorithm uses.
  lo::make_solver("nlopt:isres")->apply_options({{"population", 40}, {"ftol_rel", 1e-9}}, o);
  EXPECT_EQ(o.nlopt.population, 40u);
  EXPECT_NE(error_of([&] { lo::make_solver("nlopt:slsqp")->apply_options({{"population", 5}}, o); }).find("no algorithm in it has a population"),
            std::string::npos);
  EXPECT_NE(error_of([&] { lo::make_solver("nlopt:slsqp")->apply_options({{"initial_step", 0.1}}, o); }).find("gradient-based"),
            std::string::npos);
  EXPECT_NO_THROW(lo::make_solver("nlopt:cobyla")->apply_options({{"initial_step", 0.1}}, o));
  EXPECT_NE(error_of([&] { lo::make_solver("nlopt:slsqp")->apply_options({{"subsidiary_max_evaluations", 5}}, o); })
                .find("runs no subsidiary"),
            std::string::npos);
  EXPECT_NO_THROW(lo::make_solver("nlopt:mlsl(slsqp)")->apply_options({{"subsidiary_max_evaluations", 50}}, o));
  EXPECT_NE(error_of([&] { lo::make_solver("nlopt:slsqp")->apply_options({{"screening", {{"far", 1}}}}, o); }).find("screening.far"),
            std::string::npos);
}
