// Evaluate the swing leg of the reference lander along the seed's step
// from your own C++ code, through the installed LanderGait package.
#include <landergait/foot_trajectory.hpp>
#include <landergait/lander_io.hpp>
#include <landergait/leg.hpp>

#include <cstdio>

int main() {
  using namespace landergait;
  const LanderModel lander = default_lander();
  const Leg leg(lander, 0);
  const FootTrajectory path = sample_in_leg(seed_swing_step(), step_frame(lander, 0), 400);
  LegSample<double> s;
  double peak = 0.0;
  for (const auto& foot : path) {
    leg.evaluate(foot, s);
    for (double f : s.dynamics.drive_force) peak = f * f > peak * peak ? f : peak;
  }
  std::printf("peak actuator force along the seed step: %.6f N\n", peak);
  return 0;
}
