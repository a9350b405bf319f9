// Your own C++ against the installed LanderGait package: the actuator energy
// of the reference lander's front-left leg along the seed's swing step, and
// its exact gradient with respect to the step's via points.
#include <landergait/energy_evaluator.hpp>
#include <landergait/lander_io.hpp>

#include <cstdio>

int main() {
  using namespace landergait;
  const LanderModel lander = default_lander();              // or load_lander("my_lander.yaml")
  EnergyOptions options;
  options.metric = EnergyMetric::Electrical;                // battery energy of the three motors
  options.gradient = true;
  const LegEnergyEvaluator energy(lander, /*leg=*/0, options);
  const FootPath<double> step = seed_swing_step();          // 100 s, 0.1 m forward, 0.05 m up
  const EnergyReport r = energy.evaluate(parametrize_in_leg(step, step_frame(lander, 0), 400));
  std::printf("energy %.6f J (exact %.6f J), feasible %s\n", r.total, r.total_exact, r.feasible() ? "yes" : "no");
  for (std::size_t j = 0; j < 3; ++j)
    std::printf("  actuator b%zu: %.4f J, peak force %.3f N, rms current %.4f A\n", j + 1, r.actuators[j].energy,
                r.actuators[j].peak_force, r.actuators[j].rms_current);
  for (int k = 0; k < r.gradient.size(); ++k)
    std::printf("  dE/d%s = %.6g\n", step.parameter_names()[static_cast<std::size_t>(k)].c_str(), r.gradient(k));
  std::printf("peak actuator force along the seed step: %.6f N\n", r.actuators[0].peak_force);
  return 0;
}
