// Multi-start: seeded start points, run 0 at the problem's start, and
// results independent of the number of jobs for every backend.

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {
void expect_same_runs(const lo::MultiStartResult& a, const lo::MultiStartResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  EXPECT_EQ(a.best_run, b.best_run);
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    const lo::RunRecord& x = a.runs[k];
    const lo::RunRecord& y = b.runs[k];
    EXPECT_EQ(x.run_index, static_cast<int>(k));
    EXPECT_EQ(y.run_index, static_cast<int>(k));
    EXPECT_EQ(x.seed, y.seed);
    EXPECT_EQ(x.status, y.status) << x.message << " | " << y.message;
    EXPECT_EQ(x.best_x, y.best_x) << "run " << k;
    EXPECT_EQ(x.best_objective, y.best_objective);
    EXPECT_EQ(x.objective_evaluations, y.objective_evaluations);
    EXPECT_EQ(x.constraint_evaluations, y.constraint_evaluations);
    EXPECT_EQ(x.history.size(), y.history.size());
    EXPECT_EQ(x.options, y.options);
  }
}
}  // namespace

TEST(StartPoints, SeededUniformWithinFiniteBounds) {
  auto p = lo::testing::make_camel(lo::Bounds::between(-3, 3), lo::Bounds::at_least(-2));
  const Eigen::VectorXd a = lo::draw_start_point(*p, 5), b = lo::draw_start_point(*p, 5);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, lo::draw_start_point(*p, 6));
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Eigen::VectorXd x = lo::draw_start_point(*p, seed);
    EXPECT_GE(x[0], -3);
    EXPECT_LE(x[0], 3);
    // y: lower bound -2, upper infinite, start 1 -> [max(-2, 1 - 1), 1 + 1] = [0, 2]
    EXPECT_GE(x[1], 0.0);
    EXPECT_LE(x[1], 2.0);
  }
  EXPECT_NE(lo::derive_run_seed(0, 1), lo::derive_run_seed(1, 0));
  EXPECT_NE(lo::derive_run_seed(0, 1), lo::derive_run_seed(0, 2));
}

TEST(MultiStart, RunZeroUsesProblemStart) {
  const lo::ProblemFactory factory = [] { return lo::testing::make_hs071(); };
  lo::SolverOptions o;
  o.run.max_evaluations = 1;  // one evaluation: best_x is where each run started
  lo::MultiStartOptions ms;
  ms.runs = 3;
  ms.base_seed = 11;
  const lo::MultiStartResult r = lo::run_multistart(factory, "nlopt:cobyla", o, ms);
  EXPECT_EQ(r.runs[0].best_x, (std::vector<double>{1, 5, 5, 1}));
  const Eigen::VectorXd s1 = lo::draw_start_point(*factory(), lo::derive_run_seed(11, 1));
  EXPECT_EQ(r.runs[1].best_x, std::vector<double>(s1.data(), s1.data() + 4));
  EXPECT_EQ(r.runs[1].seed, lo::derive_run_seed(11, 1));
}

class JobsIndependence : public ::testing::TestWithParam<std::string> {};

TEST_P(JobsIndependence, SameResultsForOneAndTwoJobs) {
  const lo::ProblemFactory factory = [] { return lo::testing::make_hs071(); };
  lo::SolverOptions o;
  o.run.max_evaluations = 400;
  lo::MultiStartOptions ms;
  ms.runs = 6;
  ms.base_seed = 2024;
  ms.jobs = 1;
  const lo::MultiStartResult serial = lo::run_multistart(factory, GetParam(), o, ms);
  ms.jobs = 2;
  const lo::MultiStartResult parallel = lo::run_multistart(factory, GetParam(), o, ms);
  expect_same_runs(serial, parallel);
  ASSERT_NE(serial.best(), nullptr);
  if (GetParam() != "nlopt:isres") {  // 400 evaluations are far too few for ISRES to meet the equality
    EXPECT_TRUE(serial.best()->feasible);
    EXPECT_NEAR(serial.best()->best_objective, lo::testing::kHs071Optimum, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, JobsIndependence,
                         ::testing::Values("ipopt", "nlopt:slsqp", "nlopt:cobyla", "nlopt:isres"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == ':') ch = '_';
                           return name;
                         });

TEST(MultiStart, IpoptThreadsModeIsSerialisedAndStillIdentical) {
  const lo::ProblemFactory factory = [] { return lo::testing::make_hs071(); };
  lo::MultiStartOptions ms;
  ms.runs = 4;
  ms.jobs = 1;
  const lo::MultiStartResult serial = lo::run_multistart(factory, "ipopt", {}, ms);
  ms.jobs = 3;
  ms.ipopt_parallelism = lo::IpoptParallelism::Threads;
  const lo::MultiStartResult threads = lo::run_multistart(factory, "ipopt", {}, ms);
  expect_same_runs(serial, threads);
}

TEST(MultiStart, StopFlagReachesWorkerProcesses) {
  std::atomic<bool> stop{false};
  // A worker announces its second evaluation by creating a file; the flag is
  // raised only then, so the runs are known to be under way whatever the
  // machine's load (a fixed 120 ms sleep raced the workers' start).
  const std::filesystem::path started =
      std::filesystem::temp_directory_path() / ("landergait_stop_flag_" + std::to_string(::getpid()));
  std::filesystem::remove(started);
  const lo::ProblemFactory factory = [started] {
    auto p = lo::testing::make_bracken(lo::Bounds::between(-3, 3));
    p->add_cost_term(lo::testing::make_hook_cost([started](long n) {
      if (n == 2) std::ofstream(started) << "running\n";
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }));
    return p;
  };
  lo::SolverOptions o;
  o.run.stop = &stop;
  lo::MultiStartOptions ms;
  ms.runs = 4;
  ms.jobs = 2;
  std::thread stopper([&stop, started] {
    for (int waited = 0; !std::filesystem::exists(started) && waited < 600000; waited += 2)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    stop = true;
  });
  const lo::MultiStartResult r = lo::run_multistart(factory, "ipopt", o, ms);
  stopper.join();
  ASSERT_TRUE(std::filesystem::exists(started)) << "no worker reached its second evaluation";
  std::filesystem::remove(started);
  // Stopped early, counted in evaluations rather than seconds: fewer than the
  // same run takes to its end without the flag.
  const long to_the_end = lo::solve("ipopt", *factory(), {}).objective_evaluations;
  ASSERT_EQ(r.runs.size(), 4u);
  for (const auto& run : r.runs) EXPECT_LT(run.objective_evaluations, to_the_end) << run.message;
  for (const auto& run : r.runs) EXPECT_EQ(run.status, lo::Status::Stopped) << run.message;
  // The first two were running: they come back with the feasible start or better.
  EXPECT_TRUE(r.runs[0].feasible);
  EXPECT_GT(r.runs[0].objective_evaluations, 0);
  EXPECT_EQ(r.runs[3].objective_evaluations, 0) << "never started";
}

TEST(MultiStart, CrashedWorkerBecomesFailedRecord) {
  const lo::ProblemFactory factory = [] {
    auto p = lo::testing::make_hs071();
    p->add_cost_term(lo::testing::make_hook_cost([](long n) {
      if (n == 3) std::abort();  // simulates a segfault inside the solver
    }));
    return p;
  };
  lo::MultiStartOptions ms;
  ms.runs = 2;
  ms.jobs = 2;
  const lo::MultiStartResult r = lo::run_multistart(factory, "ipopt", {}, ms);
  for (const auto& run : r.runs) {
    EXPECT_EQ(run.status, lo::Status::Failed);
    EXPECT_NE(run.message.find("signal"), std::string::npos) << run.message;
    EXPECT_EQ(run.solver, "ipopt");
  }
  EXPECT_EQ(r.best(), nullptr);
}

// Basins: sorted, grouped while within the relative tolerance of the basin's lowest value.
TEST(MultiStart, ClusterBasinsByRelativeTolerance) {
  const std::vector<lo::Basin> b = lo::cluster_basins({1.80204, 1.77768, 1.777681, 1.80204, 1.7776805, 2.5}, 1e-4);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_DOUBLE_EQ(b[0].objective, 1.77768);
  EXPECT_EQ(b[0].runs, 3);
  EXPECT_DOUBLE_EQ(b[1].objective, 1.80204);
  EXPECT_EQ(b[1].runs, 2);
  EXPECT_EQ(b[2].runs, 1);
  EXPECT_TRUE(lo::cluster_basins({}, 1e-4).empty());
  // A chain of close values does not drift: each joins only within tol of the basin's lowest.
  const std::vector<lo::Basin> chain = lo::cluster_basins({1.0, 1.00008, 1.00016}, 1e-4);
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].runs, 2);
}
