// Your own C++ against the installed LanderGait package: the actuator energy
// of the reference lander's front-left leg along the paper's swing step, and
// its exact gradient with respect to the step's via points; then a whole
// crawl-gait cycle of the lander, its gait written in C++.
#include <landergait/energy/energy_evaluator.hpp>
#include <landergait/gait/gait_cycle.hpp>
#include <landergait/model/lander_io.hpp>

#include <cstdio>

int main() {
  using namespace landergait;
  const LanderModel lander = default_lander();              // or load_lander("my_lander.yaml")
  EnergyOptions options;
  options.metric = EnergyMetric::Electrical;                // battery energy of the three motors
  options.gradient = true;
  const LegEnergyEvaluator energy(lander, LegNumber(1), options);
  const FootPath<double> step = paper_swing_step();          // 100 s, 0.1 m forward, 0.05 m up
  const EnergyReport r = energy.evaluate(parametrize_in_leg(step, step_frame(lander, LegNumber(1)), 400));
  std::printf("energy %.6f J (exact %.6f J), feasible %s\n", r.total, r.total_exact, r.feasible() ? "yes" : "no");
  for (std::size_t j = 0; j < 3; ++j)
    std::printf("  actuator b%zu: %.4f J, peak force %.3f N, rms current %.4f A\n", j + 1, r.actuators[j].energy,
                r.actuators[j].peak_force, r.actuators[j].rms_current);
  for (int k = 0; k < r.gradient.size(); ++k)
    std::printf("  dE/d%s = %.6g\n", step.parameter_names()[static_cast<std::size_t>(k)].c_str(), r.gradient(k));

  // A crawl: shift the body off the diagonal, swing each leg 0.1 m forward.
  GaitSpec gait;
  gait.name = "outside crawl";
  gait.step_length = 0.1;
  gait.start_sideways = -0.15;
  gait.swing_via_points = {GaitViaPoint::at(0.5).with_forward(0.5).with_height(0.05)};  // mid-swing: half way, 5 cm up
  const LegNumber order[4] = {LegNumber(3), LegNumber(4), LegNumber(2), LegNumber(1)};  // rear_right, front_right, rear_left, front_left
  const double sideways[4] = {0.3, 0.0, -0.3, 0.0};
  for (int k = 0; k < 4; ++k) gait.steps[static_cast<std::size_t>(k)] = {order[k], 0.025, sideways[k], 3.0, 8.0};
  const GaitCycleResult cycle = GaitCycleEvaluator(lander, gait).evaluate();
  const CycleEnergy& walk = cycle.energy_of(EnergyMetric::Electrical);
  std::printf("gait cycle: %.3f J per cycle, %.2f J/m, stability margin >= %.3f m\n", walk.total, walk.per_metre,
              cycle.min_stability_margin);
  std::printf("peak actuator force along the paper step: %.6f N\n", r.actuators[0].peak_force);
  return 0;
}
