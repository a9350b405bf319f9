// One crawl-gait cycle of the reference lander from C++: load a gait file
// (default data/gaits/crawl.yaml), evaluate the cycle, print its energy per
// metric and phase, and read one sample's full state (what a comparison
// with another model needs: body pose, actuator motion, foot forces,
// actuator forces and Hooke reactions).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"

int main(int argc, char** argv) {
  using namespace landergait;
  CLI::App app("One crawl-gait cycle of the reference lander: energy per metric and phase, one sample's state");
  std::string file = std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml";
  app.add_option("GAIT", file, "gait file (YAML, docs/gait.md)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const LanderModel lander = default_lander();
    const GaitCycleEvaluator cycle(lander, load_gait(file, lander));
    const GaitCycleResult r = cycle.evaluate();
    std::printf("%s: %.1f s, %.3f m, %zu samples\n", r.gait.c_str(), r.duration, r.distance, r.samples.size());
    for (const CycleEnergy& e : r.energy)
      std::printf("  %-14s %9.3f J  %9.2f J/m  E/(m g d) = %.4f\n", metric_name(e.metric).c_str(), e.total, e.per_metre,
                  e.dimensionless);
    const CycleEnergy& el = r.energy_of(EnergyMetric::Electrical);
    for (std::size_t p = 0; p < r.phases.size(); ++p)
      std::printf("  %-22s %5.1f..%5.1f s  %8.3f J  stability margin >= %.3f m\n", r.phases[p].name.c_str(),
                  r.phases[p].start, r.phases[p].end, el.per_phase[p], r.phases[p].min_stability_margin);
    // One sample in the middle of the first swing, everything in it.
    const CycleSample& s = r.samples[static_cast<std::size_t>((r.phases[1].first_sample + r.phases[1].last_sample) / 2)];
    std::printf("t = %.2f s: body at (%.4f, %.4f, %.4f) m\n", s.lander.time, s.lander.pose.position.x(),
                s.lander.pose.position.y(), s.lander.pose.position.z());
    for (std::size_t i = 0; i < s.lander.legs.size(); ++i) {
      const LegSample<double>& leg = s.lander.legs[i];
      std::printf("  %-11s %s  b = (%.4f, %.4f, %.4f) m  f = (%8.2f, %8.2f, %8.2f) N  F_foot = (%7.2f, %7.2f, %7.2f) N  |F_J1| = %.2f N\n",
                  lander.legs[i].name.c_str(), s.lander.feet[i].stance ? "stance" : "swing ",
                  leg.kinematics.struts[0].extension, leg.kinematics.struts[1].extension, leg.kinematics.struts[2].extension,
                  leg.dynamics.drive_force[0], leg.dynamics.drive_force[1], leg.dynamics.drive_force[2],
                  s.lander.feet[i].force.x(), s.lander.feet[i].force.y(), s.lander.feet[i].force.z(),
                  leg.dynamics.hooke_force[0].norm());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "walk_cycle: %s\n", e.what());
    return 2;
  }
  return 0;
}
