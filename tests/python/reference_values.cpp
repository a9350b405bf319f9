// The C++ side of the Python tests: the evaluator's figures for the paper's
// step and its 2 s version on the reference lander, printed as JSON, so
// test_bindings.py checks that Python gets exactly what C++ computes.
// `python_reference_values cycle GAIT.yaml`: the same for a gait cycle
// (test_cycle.py): every metric's energy, the per-sample report, the
// contact flags and the electrical energy's gradient.
#include <nlohmann/json.hpp>

#include <iostream>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/kinematics/step_frame.hpp"

namespace {

using namespace landergait;

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// The cycle's figures, named as in the Python module.
nlohmann::json cycle_values(const std::string& gait_file) {
  const LanderModel lander = default_lander();
  const GaitCycleEvaluator cycle(lander, load_gait(gait_file, lander));
  const GaitCycleResult r = cycle.evaluate();
  nlohmann::json energy = nlohmann::json::object();
  for (const CycleEnergy& e : r.energy)
    energy[metric_name(e.metric)] = {{"total", e.total}, {"per_phase", e.per_phase}, {"per_leg", e.per_leg},
                                     {"per_actuator", e.per_actuator}, {"per_metre", e.per_metre}, {"dimensionless", e.dimensionless}};
  nlohmann::json samples = {{"time", nlohmann::json::array()}, {"stance", nlohmann::json::array()},
                            {"foot_force", nlohmann::json::array()}, {"normal_force", nlohmann::json::array()},
                            {"friction_margin", nlohmann::json::array()}, {"actuator_force", nlohmann::json::array()},
                            {"stability_margin", nlohmann::json::array()}};
  for (const CycleSample& c : r.samples) {
    nlohmann::json stance, force, normal, margin, actuator;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      stance.push_back(c.lander.feet[i].stance);
      force.push_back(vec(c.lander.feet[i].force));
      normal.push_back(c.contacts[i].normal_force);
      margin.push_back(c.contacts[i].friction_margin);
      actuator.push_back({c.terms[i].actuators[0].force, c.terms[i].actuators[1].force, c.terms[i].actuators[2].force});
    }
    samples["time"].push_back(c.lander.time);
    samples["stance"].push_back(stance);
    samples["foot_force"].push_back(force);
    samples["normal_force"].push_back(normal);
    samples["friction_margin"].push_back(margin);
    samples["actuator_force"].push_back(actuator);
    samples["stability_margin"].push_back(c.stability_margin);
  }
  nlohmann::json flags = nlohmann::json::array();
  for (const ContactFlag& f : r.contact_flags)
    flags.push_back({{"leg", f.leg.number()}, {"time", f.time}, {"friction_margin", f.margins.friction_margin}, {"pulling", f.pulling}, {"slipping", f.slipping}});
  const CycleEnergyGradient g = cycle.energy_gradient(EnergyMetric::Electrical, Smoothing{});
  return {{"duration", r.duration}, {"distance", r.distance}, {"mass", r.mass}, {"min_stability_margin", r.min_stability_margin},
          {"phases", r.phases.size()}, {"energy", energy}, {"samples", samples}, {"contact_flags", flags},
          {"gradient", {{"value", g.value}, {"names", g.names}, {"gradient", std::vector<double>(g.gradient.data(), g.gradient.data() + g.gradient.size())}}}};
}

}  // namespace

int main(int argc, char** argv) {
  std::cout.precision(17);
  if (argc == 3 && std::string(argv[1]) == "cycle") {
    std::cout << cycle_values(argv[2]).dump() << "\n";
    return 0;
  }
  const LanderModel lander = default_lander();
  nlohmann::json out = nlohmann::json::array();
  struct Case {
    const char* path;
    int leg, samples;  // leg 1..4
    FootPath<double> step;
  };
  const Case cases[] = {{"paper", 1, kPaperSampleCount, paper_swing_step()},
                        {"fast_paper", 3, 101, fast_paper_swing_step(2.0)}};
  for (const Case& c : cases) {
    for (const char* metric : {"positive_work", "absolute_work", "net_work", "electrical"}) {
      EnergyOptions options;
      options.metric = metric_from_name(metric);
      options.gradient = true;
      const LegEnergyEvaluator evaluator(lander, LegNumber(c.leg), options);
      const EnergyReport r = evaluator.evaluate(parametrize_in_leg(c.step, step_frame(lander, LegNumber(c.leg)), c.samples));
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
  std::cout << out.dump() << "\n";
  return 0;
}
