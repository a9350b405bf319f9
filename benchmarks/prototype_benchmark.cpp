// Cost of the Simbody virtual prototypes per sample (docs/virtual-prototype.md).
//   build/benchmarks/bench_prototype --benchmark_min_time=1
// Each sample assembles the loop closures from the previous sample's
// configuration, solves the velocities and realizes the accelerations.
#include <benchmark/benchmark.h>

#include <cmath>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/virtual_prototype.hpp"
#include "landergait/whole_lander_prototype.hpp"

using namespace landergait;

namespace {

const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}

constexpr int kSamples = 100;  // along a 2 s step
constexpr double kDuration = 2.0;

double sample_time(int i) { return kDuration * i / (kSamples - 1); }

}  // namespace

// One sample of the swing-leg prototype (9 bodies) along the fast paper step.
static void BM_SwingPrototypeSample(benchmark::State& state) {
  VirtualPrototype vp(lander(), 0);
  vp.set_foot_motion(step_foot_motion(lander(), 0, fast_paper_swing_step(kDuration)));
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vp.evaluate(sample_time(i)).drive_force[0]);
    i = (i + 1) % kSamples;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SwingPrototypeSample);

// One sample of the whole-lander prototype (37 bodies): the body sways and
// turns, legs 0-2 stand (feet fixed in W), leg 3 swings the fast paper step.
static void BM_WholeLanderSample(benchmark::State& state) {
  const LanderModel& l = lander();
  const double h = -(l.legs[0].mount_position + l.legs[0].mount_rotation * l.legs[0].home_foot).z();
  const BodyPath body = [h](double t) {
    const double w = 3.14159265358979323846;
    return body_pose_from_zyx(Vec3(0.04 * std::sin(w * t), 0.0, h), Vec3(0.04 * w * std::cos(w * t), 0, 0),
                              Vec3(-0.04 * w * w * std::sin(w * t), 0, 0), Vec3(0, 0, 0.05 * std::sin(w * t)),
                              Vec3(0, 0, 0.05 * w * std::cos(w * t)), Vec3(0, 0, -0.05 * w * w * std::sin(w * t)));
  };
  WholeLanderPrototype vp(l);
  vp.set_body_motion(body);
  for (int i = 0; i < 4; ++i) {
    const LegModel& leg = l.legs[static_cast<std::size_t>(i)];
    FootMotion foot;
    if (i == 3) {
      foot = step_foot_motion(l, i, fast_paper_swing_step(kDuration));
    } else {
      const LegBaseFrame f = leg_base_frame(leg, body(0.0));
      foot = stance_foot_motion(leg, body, f.origin + f.rotation * leg.home_foot);
    }
    vp.set_actuator_motion(i, actuator_motion_from_foot(leg, foot));
  }
  const double load = 600.0 / 3.0;
  const FootForces forces{Vec3(0, 0, load), Vec3(0, 0, load), Vec3(0, 0, load), Vec3::Zero()};
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(vp.evaluate(sample_time(i), forces).body_force);
    i = (i + 1) % kSamples;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WholeLanderSample);

BENCHMARK_MAIN();
