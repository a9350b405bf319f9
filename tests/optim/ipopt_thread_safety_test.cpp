// Is Debian's Ipopt 3.11.9 (+ sequential MUMPS 5.5) safe to run in several
// threads at once? The experiment runs in a forked child so that memory
// corruption kills the child, not this test binary. The library's answer
// (worker processes or a mutex, see docs/optimisation.md) is tested below it.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <iostream>
#include <mutex>
#include <thread>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {

// Big enough that MUMPS factorisations of different threads overlap in time:
// min sum (x_i - cos i)^2  s.t.  x_i^2 + x_{i+1}^2 <= 1,  sum x = 0,  |x| <= 2.
constexpr int kN = 60;

class Target : public lo::CostTerm {
 public:
  explicit Target(double shift) : CostTerm("target"), shift_(shift) {}
  double value(const lo::VariableValues& v) const override {
    double f = 0;
    const auto x = v.at("x");
    for (int i = 0; i < kN; ++i) f += std::pow(x[i] - std::cos(i + shift_), 2);
    return f;
  }
  bool fill_gradient_block(const std::string&, const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    for (int i = 0; i < kN; ++i) g[i] = 2 * (x[i] - std::cos(i + shift_));
    return true;
  }

 private:
  double shift_;
};

class Discs : public lo::ConstraintSet {
 public:
  Discs() : ConstraintSet("discs", rows()) {}
  static std::vector<lo::Bounds> rows() {
    std::vector<lo::Bounds> b(kN - 1, lo::Bounds::at_most(1.0));
    b.push_back(lo::Bounds::equal_to(0.0));
    return b;
  }
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    for (int i = 0; i + 1 < kN; ++i) g[i] = x[i] * x[i] + x[i + 1] * x[i + 1];
    g[kN - 1] = x.sum();
  }
  bool fill_jacobian_block(const std::string&, const lo::VariableValues& v, Eigen::Ref<Eigen::MatrixXd> j) const override {
    const auto x = v.at("x");
    for (int i = 0; i + 1 < kN; ++i) {
      j(i, i) = 2 * x[i];
      j(i, i + 1) = 2 * x[i + 1];
    }
    j.row(kN - 1).setOnes();
    return true;
  }
};

std::unique_ptr<lo::Problem> make_chain(int variant) {
  auto p = std::make_unique<lo::Problem>("chain");
  p->add_variable_set(lo::VariableSet("x", kN, lo::Bounds::between(-2, 2), 0.1));
  p->add_cost_term(std::make_unique<Target>(0.37 * variant));
  p->add_constraint_set(std::make_unique<Discs>());
  return p;
}

lo::RunRecord solve_chain(int variant, bool serialize) {
  lo::SolverOptions o;
  o.ipopt.serialize = serialize;
  return lo::solve("ipopt", *make_chain(variant), o);
}

bool same(const lo::RunRecord& a, const lo::RunRecord& b) {
  return a.status == b.status && a.best_x == b.best_x && a.objective_evaluations == b.objective_evaluations;
}

enum Outcome { kIdentical = 0, kDifferent = 1 };

}  // namespace

TEST(IpoptThreadSafety, ConcurrentUnserialisedSolvesVersusSerial) {
  constexpr int kThreads = 4, kRounds = 5;
  std::vector<lo::RunRecord> serial;
  for (int t = 0; t < kThreads; ++t) serial.push_back(solve_chain(t, true));
  for (const auto& r : serial) ASSERT_EQ(r.status, lo::Status::Converged) << r.message;

  // MUMPS reports through Fortran unit 6 (stdout), gfortran on stderr: keep both as evidence.
  std::FILE* child_stderr = std::tmpfile();
  ASSERT_NE(child_stderr, nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(fileno(child_stderr), 1);
    dup2(fileno(child_stderr), 2);
    int mismatches = 0;
    for (int round = 0; round < kRounds; ++round) {
      std::vector<lo::RunRecord> got(kThreads);
      std::vector<std::thread> threads;
      for (int t = 0; t < kThreads; ++t) threads.emplace_back([&got, t] { got[t] = solve_chain(t, false); });
      for (auto& th : threads) th.join();
      for (int t = 0; t < kThreads; ++t) mismatches += same(got[t], serial[t]) ? 0 : 1;
    }
    _exit(mismatches == 0 ? kIdentical : kDifferent);
  }

  int wstatus = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  pid_t done = 0;
  while ((done = waitpid(pid, &wstatus, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (done == 0) {  // a hang (e.g. a corrupted lock) is also an answer
    kill(pid, SIGKILL);
    waitpid(pid, &wstatus, 0);
  }
  std::string outcome;
  if (done == 0)
    outcome = "hung";
  else if (WIFSIGNALED(wstatus))
    outcome = "crashed (signal " + std::to_string(WTERMSIG(wstatus)) + ")";
  else if (WEXITSTATUS(wstatus) == kIdentical)
    outcome = "identical to serial";
  else if (WEXITSTATUS(wstatus) == kDifferent)
    outcome = "results differ from serial";
  else  // e.g. 2: gfortran runtime error inside MUMPS
    outcome = "aborted with exit status " + std::to_string(WEXITSTATUS(wstatus));
  std::rewind(child_stderr);
  char line[256];
  std::string first_message;
  if (std::fgets(line, sizeof line, child_stderr)) first_message = line;
  std::fclose(child_stderr);
  while (!first_message.empty() && (first_message.back() == '\n' || first_message.back() == ' '))
    first_message.pop_back();
  if (!first_message.empty()) outcome += "; first message: \"" + first_message.substr(first_message.find_first_not_of(' ')) + "\"";
  RecordProperty("unserialised_threads", outcome);
  std::cout << "[ipopt thread-safety] " << kThreads << " threads x " << kRounds
            << " rounds of unserialised Ipopt/MUMPS: " << outcome << "\n";
  SUCCEED() << outcome;  // evidence, not a requirement: the library never relies on it
}

TEST(IpoptThreadSafety, LibraryDefaultsMatchSerial) {
  // What run_multistart actually does with jobs > 1: worker processes, and
  // threads holding the Ipopt mutex. Both must reproduce serial results.
  constexpr int kRuns = 4;
  std::vector<lo::RunRecord> serial;
  for (int t = 0; t < kRuns; ++t) serial.push_back(solve_chain(t, true));

  std::vector<lo::RunRecord> locked(kRuns);
  std::vector<std::thread> threads;
  for (int t = 0; t < kRuns; ++t) threads.emplace_back([&locked, t] { locked[t] = solve_chain(t, true); });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kRuns; ++t) EXPECT_TRUE(same(locked[t], serial[t])) << "mutex-serialised run " << t;

  // Factories run inside the workers: they must not rely on state shared
  // with the parent. Runs differ by their seeded start points.
  const lo::ProblemFactory factory = [] { return make_chain(1); };
  lo::MultiStartOptions ms;
  ms.runs = kRuns;
  ms.jobs = 2;
  ms.ipopt_parallelism = lo::IpoptParallelism::Processes;
  const lo::MultiStartResult procs = lo::run_multistart(factory, "ipopt", {}, ms);
  ms.jobs = 1;
  const lo::MultiStartResult inproc = lo::run_multistart(factory, "ipopt", {}, ms);
  for (int k = 0; k < kRuns; ++k) EXPECT_TRUE(same(procs.runs[k], inproc.runs[k])) << "process run " << k;
}
