// The program's getrusage (optim/src/ipopt_clock.cpp): libipopt's per-task
// timing calls come from a per-thread cache, everybody else's from the
// kernel, exactly; Ipopt's own CPU budget still stops it.

#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {
double seconds(const rusage& u) {
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double thread_cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void burn_cpu(double s) {
  const double until = thread_cpu() + s;
  while (thread_cpu() < until) {
  }
}
}  // namespace

TEST(IpoptClock, IpoptsCallsAreCachedAndEveryOtherCallerGetsTheKernelsValue) {
  // An Ipopt solve arms the cache; its own calls must then mostly be cached.
  const lo::IpoptClockCalls before = lo::ipopt_clock_calls();
  auto p = lo::testing::make_hs071();
  const lo::RunRecord r = lo::solve("ipopt", *p, {});
  ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
  const lo::IpoptClockCalls after = lo::ipopt_clock_calls();
  const long cached = after.cached - before.cached, kernel = after.kernel - before.kernel;
  EXPECT_GT(cached + kernel, 100);  // Ipopt times every task
  EXPECT_GT(cached, 5 * kernel) << cached << " cached, " << kernel << " from the kernel";

  // Our calls: the kernel's value, read just before and just after, with
  // CPU burnt in between (a cached value would lag by up to a tick, ms).
  for (int k = 0; k < 50; ++k) {
    burn_cpu(2e-4);
    rusage lo_bound{}, ours{}, hi_bound{};
    ASSERT_EQ(syscall(SYS_getrusage, RUSAGE_SELF, &lo_bound), 0);
    ASSERT_EQ(getrusage(RUSAGE_SELF, &ours), 0);
    ASSERT_EQ(syscall(SYS_getrusage, RUSAGE_SELF, &hi_bound), 0);
    EXPECT_LE(seconds(lo_bound), seconds(ours));
    EXPECT_LE(seconds(ours), seconds(hi_bound));
    EXPECT_EQ(ours.ru_maxrss >= lo_bound.ru_maxrss && ours.ru_maxrss <= hi_bound.ru_maxrss, true);
  }
  // Other `who` and errors pass through unchanged.
  rusage thread_usage{};
  EXPECT_EQ(getrusage(RUSAGE_THREAD, &thread_usage), 0);
  EXPECT_GT(seconds(thread_usage), 0.0);
  EXPECT_EQ(getrusage(12345, &thread_usage), -1);
  EXPECT_EQ(lo::ipopt_clock_calls().cached, after.cached);  // none of ours was cached
}

TEST(IpoptClock, IpoptsMaxCpuTimeStillStopsIt) {
  // Rosenbrock needs dozens of iterations; at 5 ms of CPU per objective
  // evaluation, Ipopt's max_cpu_time of 0.05 s stops it after about ten.
  auto p = lo::testing::make_rosenbrock();
  p->add_cost_term(lo::testing::make_hook_cost([](long) { burn_cpu(5e-3); }));
  lo::SolverOptions o;
  o.ipopt.numeric_options["max_cpu_time"] = 0.05;
  const lo::RunRecord r = lo::solve("ipopt", *p, o);
  EXPECT_EQ(r.solver_status, "Maximum_CpuTime_Exceeded") << r.message;
  EXPECT_EQ(r.status, lo::Status::MaxTime);
  EXPECT_GE(r.cpu_time_s, 0.05);
  EXPECT_LT(r.cpu_time_s, 0.2);  // it stopped within a few evaluations of the budget
  EXPECT_LT(r.objective_evaluations, 40);
}
