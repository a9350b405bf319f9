// Ipopt backend: HS071, status mapping, options, derivative paths.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

TEST(Ipopt, Hs071ReachesKnownOptimum) {
  auto p = lo::testing::make_hs071();
  lo::SolverOptions o;
  // Ipopt's own L-BFGS: it ends within 1e-7 of the optimal point. The dense
  // BFGS default stops 1.3e-4 from it along the flat direction of the active
  // constraints (objective within 2e-7, KKT within tol): checked in
  // DampedBfgs.IpoptConvergesWithIt and
  // Ipopt.AutoHessianIsDenseBfgsForFewVariablesAndLimitedMemoryForMany.
  o.ipopt.hessian_approximation = "limited-memory";
  const lo::RunRecord r = lo::solve("ipopt", *p, o);
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  EXPECT_EQ(r.solver, "ipopt");
  EXPECT_EQ(r.constraint_handling, "ipopt");
  EXPECT_EQ(r.solver_status, "Solve_Succeeded");
  EXPECT_TRUE(r.feasible);
  // Best feasible point may sit up to feasibility_tolerance inside the
  // constraint boundary; with multipliers O(1) that moves f by ~1e-6.
  EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-5);
  ASSERT_EQ(r.best_x.size(), 4u);
  EXPECT_NEAR(r.best_x[0], 1.0, 1e-5);
  EXPECT_NEAR(r.best_x[1], 4.7429996, 1e-4);
  EXPECT_NEAR(r.best_x[2], 3.8211500, 1e-4);
  EXPECT_NEAR(r.best_x[3], 1.3794083, 1e-4);
  EXPECT_LE(r.max_violation, 1e-6);
  EXPECT_GT(r.objective_evaluations, 0);
  EXPECT_GT(r.gradient_evaluations, 0);
  EXPECT_GT(r.constraint_evaluations, 0);
  EXPECT_GT(r.jacobian_evaluations, 0);
  ASSERT_FALSE(r.history.empty());
  EXPECT_DOUBLE_EQ(r.history.back().best_feasible_objective, r.best_objective);
  EXPECT_EQ(r.options.at("ipopt").at("hessian_approximation"), "limited-memory");
  EXPECT_EQ(r.options.at("ipopt").at("bound_relax_factor"), 0.0);  // the default: bounds as stated
  EXPECT_EQ(r.options.at("ipopt").at("mu_strategy"), "adaptive");
  // The reported objective is the objective at the reported point.
  EXPECT_DOUBLE_EQ(p->objective(Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), 4)), r.best_objective);
}

TEST(Ipopt, FiniteDifferenceDerivativesAlsoConverge) {
  auto p = lo::testing::make_hs071(false);
  const lo::RunRecord r = lo::solve("ipopt", *p, {});
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-5);
}

TEST(Ipopt, IterationLimitMapsToMaxIterations) {
  auto p = lo::testing::make_hs071();
  lo::SolverOptions o;
  o.ipopt.max_iter = 2;
  const lo::RunRecord r = lo::solve("ipopt", *p, o);
  EXPECT_EQ(r.status, lo::Status::MaxIterations) << r.message;
  EXPECT_EQ(r.solver_status, "Maximum_Iterations_Exceeded");
}

TEST(Ipopt, RejectedOptionIsInvalidInput) {
  auto p = lo::testing::make_hs071();
  lo::SolverOptions o;
  o.ipopt.string_options["no_such_option"] = "yes";
  const lo::RunRecord r = lo::solve("ipopt", *p, o);
  EXPECT_EQ(r.status, lo::Status::InvalidInput);
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos) << r.message;

  lo::SolverOptions exact;
  exact.ipopt.hessian_approximation = "exact";
  EXPECT_EQ(lo::solve("ipopt", *p, exact).status, lo::Status::InvalidInput);

  lo::SolverOptions mu;
  mu.ipopt.mu_strategy = "probing";  // a mu_oracle value, not a mu_strategy
  const lo::RunRecord bad_mu = lo::solve("ipopt", *p, mu);
  EXPECT_EQ(bad_mu.status, lo::Status::InvalidInput);
  EXPECT_NE(bad_mu.message.find("mu_strategy"), std::string::npos) << bad_mu.message;
}

TEST(Ipopt, TwoSidedRowsAndEqualities) {
  auto p = lo::testing::make_bracken();
  const lo::RunRecord r = lo::solve("ipopt", *p, {});
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  EXPECT_NEAR(r.best_objective, lo::testing::kBrackenOptimum, 1e-5);
}

TEST(Ipopt, UnconstrainedRosenbrock) {
  auto p = lo::testing::make_rosenbrock();
  const lo::RunRecord r = lo::solve("ipopt", *p, {});
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  EXPECT_EQ(r.constraint_handling, "none");
  EXPECT_NEAR(r.best_x[0], 1.0, 1e-5);
  EXPECT_NEAR(r.best_x[1], 1.0, 1e-5);
}

TEST(Ipopt, AutoHessianIsDenseBfgsForFewVariablesAndLimitedMemoryForMany) {
  lo::IpoptOptions o;
  EXPECT_EQ(o.hessian_approximation, "auto");
  EXPECT_EQ(lo::resolved_hessian_approximation(o, lo::kDenseBfgsMaxVariables), "dense-bfgs");
  EXPECT_EQ(lo::resolved_hessian_approximation(o, lo::kDenseBfgsMaxVariables + 1), "limited-memory");
  o.hessian_approximation = "limited-memory";
  EXPECT_EQ(lo::resolved_hessian_approximation(o, 3), "limited-memory");
  EXPECT_EQ(lo::check_ipopt_options(lo::IpoptOptions{}), "");  // "auto" passes Ipopt's own check
  // With the defaults, HS071 (4 variables) runs the dense BFGS matrix.
  auto p = lo::testing::make_hs071();
  const lo::RunRecord r = lo::solve("ipopt", *p, lo::SolverOptions{});
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-5);
  EXPECT_EQ(r.options.at("ipopt").at("hessian_approximation"), "auto");
  EXPECT_NE(r.algorithm.find("dense-bfgs"), std::string::npos) << r.algorithm;
  EXPECT_NE(r.message.find("dense BFGS"), std::string::npos) << r.message;
}

TEST(Ipopt, BoundRelaxFactorMayBeZeroButNotNegative) {
  const auto& fields = lo::ipopt_option_fields();
  const auto f = std::find_if(fields.begin(), fields.end(), [](const lo::IpoptOptionField& x) {
    return std::string(x.name) == "bound_relax_factor";
  });
  ASSERT_NE(f, fields.end());
  lo::IpoptOptions o;
  EXPECT_EQ(lo::validate_ipopt_option(o, *f), "");  // the default, 0
  o.bound_relax_factor = 1e-8;
  EXPECT_EQ(lo::validate_ipopt_option(o, *f), "");
  o.bound_relax_factor = -1e-8;
  EXPECT_NE(lo::validate_ipopt_option(o, *f).find("zero or positive"), std::string::npos);
}
