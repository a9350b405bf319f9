// Budgets, stop flag and exceptions: every run ends with a record that keeps
// its best feasible point, for both backends.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {

Eigen::Map<const Eigen::VectorXd> as_vector(const lo::RunRecord& r) {
  return Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
}

// The record's best point really is feasible, with the objective reported.
// `p` is a clean copy of the problem (the hooks below count their calls).
void expect_consistent_best(const lo::Problem& p, const lo::RunRecord& r, double tol) {
  ASSERT_TRUE(r.feasible);
  const Eigen::VectorXd x = as_vector(r);
  EXPECT_LE(p.max_violation(x, p.constraints(x)), tol);
  EXPECT_DOUBLE_EQ(p.objective(x), r.best_objective);
  ASSERT_FALSE(r.history.empty());
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LT(r.history[i].best_feasible_objective, r.history[i - 1].best_feasible_objective);
    EXPECT_GT(r.history[i].evaluation, r.history[i - 1].evaluation);
  }
  EXPECT_EQ(r.history.back().best_feasible_objective, r.best_objective);
  EXPECT_LE(r.history.back().evaluation, r.objective_evaluations);
}

const double kBrackenStart = 2.3125;  // objective at the feasible start (0.5, 0.75)

}  // namespace

class Budget : public ::testing::TestWithParam<std::string> {};

TEST_P(Budget, ReturnsBestFeasiblePointWithMaxEvaluations) {
  auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  const auto& clean = p;
  lo::SolverOptions o;
  o.run.max_evaluations = 6;
  const lo::RunRecord r = lo::solve(GetParam(), *p, o);
  EXPECT_EQ(r.status, lo::Status::MaxEvaluations) << r.message;
  EXPECT_LE(r.objective_evaluations, 6);
  EXPECT_GE(r.objective_evaluations, 5);
  expect_consistent_best(*clean, r, o.run.feasibility_tolerance);
  EXPECT_LE(r.best_objective, kBrackenStart);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Budget, ::testing::Values("ipopt", "nlopt:slsqp", "nlopt:cobyla", "nlopt:auglag(lbfgs)"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == ':' || ch == '(' || ch == ')') ch = '_';
                           return name;
                         });

TEST(Budget, WallTimeReturnsBestPointWithMaxTime) {
  const auto clean = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  for (const std::string solver : {"ipopt", "nlopt:cobyla"}) {
    auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
    // The first two evaluations are instant (the feasible start is recorded);
    // the third outlasts the whole budget, so the run must stop right after
    // it however fast or loaded the machine is (a 5 ms sleep per evaluation
    // against a 20 ms budget failed under load: no point was paired in time).
    p->add_cost_term(lo::testing::make_hook_cost([](long n) {
      if (n >= 3) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }));
    lo::SolverOptions o;
    o.run.max_wall_time = 0.25;
    const lo::RunRecord r = lo::solve(solver, *p, o);
    EXPECT_EQ(r.status, lo::Status::MaxTime) << solver << ": " << r.message;
    EXPECT_LE(r.objective_evaluations, 4) << solver;
    expect_consistent_best(*clean, r, o.run.feasibility_tolerance);
  }
}

TEST(StopFlag, StopsWithBestFeasiblePoint) {
  const auto clean = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  for (const std::string solver : {"ipopt", "nlopt:slsqp", "nlopt:cobyla", "nlopt:mlsl(lbfgs)"}) {
    std::atomic<bool> stop{false};
    auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
    // Stands in for a Ctrl-C handler: raise the flag during evaluation 4.
    p->add_cost_term(lo::testing::make_hook_cost([&stop](long n) {
      if (n == 4) stop = true;
    }));
    lo::SolverOptions o;
    o.run.stop = &stop;
    o.run.max_evaluations = 10000;
    const lo::RunRecord r = lo::solve(solver, *p, o);
    EXPECT_EQ(r.status, lo::Status::Stopped) << solver << ": " << r.message;
    EXPECT_EQ(r.objective_evaluations, 4) << solver;
    expect_consistent_best(*clean, r, o.run.feasibility_tolerance);
  }
}

TEST(StopFlag, AlreadyRaisedMeansNoEvaluation) {
  std::atomic<bool> stop{true};
  auto p = lo::testing::make_hs071();
  lo::SolverOptions o;
  o.run.stop = &stop;
  for (const std::string solver : {"ipopt", "nlopt:slsqp"}) {
    const lo::RunRecord r = lo::solve(solver, *p, o);
    EXPECT_EQ(r.status, lo::Status::Stopped) << solver;
    EXPECT_EQ(r.objective_evaluations, 0);
    EXPECT_FALSE(r.feasible);
    EXPECT_EQ(r.best_x, (std::vector<double>{1, 5, 5, 1})) << "start point is reported";
  }
}

TEST(StopFlag, FromAnotherThread) {
  std::atomic<bool> stop{false};
  auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  // The stopper raises the flag once the solver has made 5 evaluations (it
  // is told so, not guessed with a sleep), and the solver never runs out of
  // budget first: the outcome does not depend on the machine's load.
  std::mutex m;
  std::condition_variable cv;
  bool five_done = false;
  p->add_cost_term(lo::testing::make_hook_cost([&](long n) {
    if (n == 5) {
      const std::lock_guard<std::mutex> lock(m);
      five_done = true;
      cv.notify_one();
    }
    if (n > 5) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // keeps it running until the flag lands
  }));
  lo::SolverOptions o;
  o.run.stop = &stop;
  o.run.max_evaluations = 1000000;
  std::thread stopper([&] {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return five_done; });
    stop = true;
  });
  const lo::RunRecord r = lo::solve("nlopt:isres", *p, o);
  stopper.join();
  EXPECT_EQ(r.status, lo::Status::Stopped) << r.message;
  EXPECT_GT(r.objective_evaluations, 0);
}

namespace {
// Throws from the objective, the gradient or the constraint Jacobian after a few calls.
enum class Where { Value, Gradient, Jacobian };

class Throwing : public lo::ConstraintSet {
 public:
  Throwing(Where where, long after) : ConstraintSet("throwing", {lo::Bounds::at_most(10.0)}), where_(where), after_(after) {}
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    if (where_ == Where::Value && ++calls_ > after_) throw std::runtime_error("boom in constraint");
    g[0] = v.at("p")[0];
  }
  bool fill_jacobian_block(const std::string&, const lo::VariableValues&, Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (where_ == Where::Jacobian && ++calls_ > after_) throw std::runtime_error("boom in jacobian");
    j << 1, 0;
    return true;
  }

 private:
  Where where_;
  long after_;
  mutable long calls_ = 0;
};
}  // namespace

TEST(Exceptions, BecomeFailedNotCrash) {
  const auto clean = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  for (const std::string solver : {"ipopt", "nlopt:slsqp", "nlopt:cobyla", "nlopt:auglag(lbfgs)", "nlopt:mlsl(slsqp)"}) {
    for (Where where : {Where::Value, Where::Jacobian}) {
      if (where == Where::Jacobian && solver == "nlopt:cobyla") continue;  // never asks for derivatives
      auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
      p->add_constraint_set(std::make_unique<Throwing>(where, 3));
      lo::SolverOptions o;
      o.run.max_evaluations = 5000;
      lo::RunRecord r;
      ASSERT_NO_THROW(r = lo::solve(solver, *p, o)) << solver;
      EXPECT_EQ(r.status, lo::Status::Failed) << solver;
      EXPECT_NE(r.message.find("boom"), std::string::npos) << solver << ": " << r.message;
      if (r.feasible) expect_consistent_best(*clean, r, o.run.feasibility_tolerance);
    }
    // Objective throws after three evaluations: the first points are kept.
    auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
    p->add_cost_term(lo::testing::make_hook_cost([](long n) {
      if (n > 3) throw std::runtime_error("boom in objective");
    }));
    lo::SolverOptions o;
    o.run.max_evaluations = 5000;
    const lo::RunRecord r = lo::solve(solver, *p, o);
    EXPECT_EQ(r.status, lo::Status::Failed) << solver;
    EXPECT_NE(r.message.find("boom in objective"), std::string::npos) << r.message;
    EXPECT_EQ(r.objective_evaluations, 4) << solver;
    expect_consistent_best(*clean, r, o.run.feasibility_tolerance);
  }
}

TEST(Exceptions, NonStandardExceptionIsCaughtToo) {
  for (const std::string solver : {"ipopt", "nlopt:lbfgs"}) {
    auto p = lo::testing::make_rosenbrock();
    p->add_cost_term(lo::testing::make_hook_cost([](long n) {
      if (n == 2) throw 42;
    }));
    const lo::RunRecord r = lo::solve(solver, *p, {});
    EXPECT_EQ(r.status, lo::Status::Failed) << solver;
    EXPECT_NE(r.message.find("unknown exception"), std::string::npos) << r.message;
  }
}

TEST(Feasibility, ConvergedButInfeasibleIsReportedAsInfeasible) {
  // x + y >= 3 and x + y <= 1 cannot both hold.
  class Contradiction : public lo::ConstraintSet {
   public:
    Contradiction() : ConstraintSet("contradiction", {lo::Bounds::at_least(3.0), lo::Bounds::at_most(1.0)}) {}
    void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
      g.setConstant(v.at("p").sum());
    }
  };
  auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
  p->add_constraint_set(std::make_unique<Contradiction>());
  for (const std::string solver : {"ipopt", "nlopt:slsqp"}) {
    const lo::RunRecord r = lo::solve(solver, *p, {});
    EXPECT_FALSE(r.feasible) << solver;
    EXPECT_FALSE(lo::is_converged(r.status)) << solver << ": " << lo::to_string(r.status);
    EXPECT_GT(r.max_violation, 0.5);
  }
}
