// Evaluation allocates nothing per sample: counted with a replaced global
// operator new (this executable only).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "landergait/energy_evaluator.hpp"
#include "landergait/lander_io.hpp"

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

TEST(Allocations, LegEvaluationAllocatesNothing) {
  const LanderModel m = default_lander();
  const Leg leg(m, 0);
  const FootTrajectory tr = sample_in_leg(fast_seed_swing_step(2.0), step_frame(m, 0), 200);
  LegSample<double> s;
  const long before = g_allocations.load();
  for (const auto& f : tr) leg.evaluate(f, s);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(Allocations, EvaluatorAllocationsDoNotGrowWithSamples) {
  const LanderModel m = default_lander();
  for (bool gradient : {false, true}) {
    EnergyOptions o;
    o.gradient = gradient;
    o.margin_jacobian = gradient;
    o.time_series = true;
    const LegEnergyEvaluator ev(m, 0, o);
    long count[2];
    int k = 0;
    for (int n : {100, 400}) {
      const ParametrizedTrajectory tr = parametrize_in_leg(fast_seed_swing_step(2.0), step_frame(m, 0), n);
      const long before = g_allocations.load();
      const EnergyReport r = gradient ? ev.evaluate(tr) : ev.evaluate(tr.samples);
      count[k++] = g_allocations.load() - before;
      ASSERT_TRUE(std::isfinite(r.total));
    }
    EXPECT_EQ(count[0], count[1]) << (gradient ? "with" : "without") << " gradient";
  }
}
