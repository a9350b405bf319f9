// Evaluation allocates nothing per sample: counted with a replaced global
// operator new (this executable only), and with Eigen's own guard.
//
// Eigen allocates with std::malloc, which the operator new count cannot see.
// EIGEN_RUNTIME_NO_MALLOC (as Pinocchio's tests use it) makes every Eigen
// heap allocation check is_malloc_allowed() through eigen_assert; here that
// assert counts refusals instead of aborting, so a test can report them. It
// must come before the first Eigen include. The algorithms are templates in
// the core headers, instantiated in this file, so the guard is compiled into
// the very code these tests run.
#include <atomic>

namespace {
std::atomic<long> g_eigen_refusals{0};
}  // namespace

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? static_cast<void>(0) : static_cast<void>(++g_eigen_refusals))

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/model/lander_io.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace landergait;

namespace {
/// Refusals of Eigen heap allocations while `f` runs with them forbidden.
template <class F>
long eigen_refusals_during(F&& f) {
  const long before = g_eigen_refusals.load();
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return g_eigen_refusals.load() - before;
}
}  // namespace

TEST(Allocations, EigenGuardSeesEigenHeapAllocations) {
  // The guard itself: a dynamic-size vector under it is refused (counted),
  // so a zero below means no Eigen allocation, not a guard that is off.
  const long refusals = eigen_refusals_during([] {
    Eigen::VectorXd v(64);
    v.setOnes();
    EXPECT_EQ(v.sum(), 64.0);
  });
  EXPECT_GE(refusals, 1);
}

TEST(Allocations, LegEvaluationAllocatesNothing) {
  const LanderModel m = default_lander();
  const Leg leg(m, LegNumber(1));
  const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(1)), 200);
  LegSample<double> s;
  const long before = g_allocations.load();
  const long eigen = eigen_refusals_during([&] {
    for (const auto& f : tr) leg.evaluate(f, s);
  });
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(eigen, 0) << "Eigen heap allocations in Leg::evaluate";
}

TEST(Allocations, LegEvaluationOnAMovingBaseWithFootForceAllocatesNothing) {
  // The stance legs' path: a moving base and a foot force (the gait cycle's
  // per-sample call), under both counters.
  const LanderModel m = default_lander();
  const Leg leg(m, LegNumber(2));
  const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(2)), 50);
  BaseMotion<double> base;
  base.gravity = Vec3(0.0, 0.0, -1.62);
  base.angular_velocity = Vec3(0.01, -0.02, 0.03);
  base.angular_acceleration = Vec3(0.001, 0.002, -0.001);
  base.velocity = Vec3(0.005, 0.0, 0.0);
  base.acceleration = Vec3(0.02, 0.0, -0.01);
  const Vec3 foot_force(5.0, -3.0, 200.0);
  LegSample<double> s;
  const long before = g_allocations.load();
  const long eigen = eigen_refusals_during([&] {
    for (const auto& f : tr) leg.evaluate(f, base, foot_force, s);
  });
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(eigen, 0) << "Eigen heap allocations in Leg::evaluate on a moving base";
}

TEST(Allocations, EvaluatorAllocationsDoNotGrowWithSamples) {
  const LanderModel m = default_lander();
  for (bool gradient : {false, true}) {
    EnergyOptions o;
    o.gradient = gradient;
    o.margin_jacobian = gradient;
    o.time_series = true;
    const LegEnergyEvaluator ev(m, LegNumber(1), o);
    long count[2];
    int k = 0;
    for (int n : {100, 400}) {
      const ParametrizedTrajectory tr = parametrize_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(1)), n);
      const long before = g_allocations.load();
      const EnergyReport r = gradient ? ev.evaluate(tr) : ev.evaluate(tr.samples);
      count[k++] = g_allocations.load() - before;
      ASSERT_TRUE(std::isfinite(r.total));
    }
    EXPECT_EQ(count[0], count[1]) << (gradient ? "with" : "without") << " gradient";
  }
}
