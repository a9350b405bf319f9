// The C++ side of the Python tests: the evaluator's figures for the seed's
// step and its 2 s version on the reference lander, printed as JSON, so
// test_bindings.py checks that Python gets exactly what C++ computes.
#include <nlohmann/json.hpp>

#include <iostream>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/kinematics/step_frame.hpp"

int main() {
  using namespace landergait;
  const LanderModel lander = default_lander();
  nlohmann::json out = nlohmann::json::array();
  struct Case {
    const char* path;
    int leg, samples;  // leg 1..4
    FootPath<double> step;
  };
  const Case cases[] = {{"seed", 1, kSeedSampleCount, seed_swing_step()},
                        {"fast_seed", 3, 101, fast_seed_swing_step(2.0)}};
  for (const Case& c : cases) {
    for (const char* metric : {"positive_work", "absolute_work", "net_work", "electrical"}) {
      EnergyOptions options;
      options.metric = metric_from_name(metric);
      options.gradient = true;
      const LegEnergyEvaluator evaluator(lander, LegNumber(c.leg), options);
      const EnergyReport r = evaluator.evaluate(parametrize_in_leg(c.step, step_frame(lander, c.leg - 1), c.samples));
      nlohmann::json actuators = nlohmann::json::array();
      for (const ActuatorEnergyReport& a : r.actuators)
        actuators.push_back({{"energy", a.energy}, {"positive_work", a.positive_work}, {"negative_work", a.negative_work},
                             {"electrical", a.electrical}, {"peak_force", a.peak_force}, {"peak_power", a.peak_power},
                             {"rms_current", a.rms_current}});
      out.push_back({{"path", c.path}, {"leg", c.leg}, {"samples", c.samples}, {"metric", metric},
                     {"total", r.total}, {"total_exact", r.total_exact}, {"actuators", actuators},
                     {"min_stroke_margin", r.min_stroke_margin}, {"min_force_margin", r.min_force_margin},
                     {"max_condition_number", r.max_condition_number}, {"feasible", r.feasible()},
                     {"gradient", std::vector<double>(r.gradient.data(), r.gradient.data() + r.gradient.size())}});
    }
  }
  std::cout.precision(17);
  std::cout << out.dump() << "\n";
  return 0;
}
