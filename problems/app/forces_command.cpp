// lander-gait forces: every joint coordinate and force of one swing leg
// along a foot trajectory, written to CSV, with a summary of peaks.
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "landergait/foot_trajectory.hpp"
#include "landergait/input_error.hpp"
#include "landergait/lander_io.hpp"
#include "landergait/leg.hpp"
#include "landergait/leg_limits.hpp"
#include "landergait/leg_report.hpp"

namespace landergait::app {

namespace {
struct ForcesOptions {
  std::string lander;
  int leg = 1;
  std::string trajectory = "seed";
  int samples = kSeedSampleCount;
  double duration = 2.0;
  std::string differentiation = "exact";
  std::string output = "forces.csv";
  bool strict = false;
};

void run_forces(const ForcesOptions& o) {
  const LanderModel lander = o.lander.empty() ? default_lander() : load_lander(o.lander);
  if (o.leg < 1 || o.leg > 4) throw InputError("--leg: must be 1..4, got " + std::to_string(o.leg));
  const int li = o.leg - 1;
  if (o.samples < 2) throw InputError("--samples: must be at least 2, got " + std::to_string(o.samples));
  FootTrajectory tr;
  std::string what;
  if (o.trajectory == "seed" || o.trajectory == "fast-seed") {
    const FootPath<double> path = o.trajectory == "seed" ? seed_swing_step() : fast_seed_swing_step(o.duration);
    tr = sample_in_leg(path, step_frame(lander, li), o.samples);
    what = o.trajectory == "seed" ? "seed swing step" : "fast seed swing step";
  } else {
    tr = read_foot_trajectory_csv(o.trajectory);
    what = o.trajectory;
  }
  if (o.differentiation == "numerical") {
    differentiate_numerically(tr);
  } else if (o.differentiation != "exact") {
    throw InputError("--differentiation: expected 'exact' or 'numerical', got '" + o.differentiation + "'");
  }
  const Leg leg(lander, li);
  std::vector<LegSample<double>> samples(tr.size());
  std::vector<LimitViolation> violations;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    leg.evaluate(tr[i], samples[i]);
    check_leg_limits(leg.model(), lander.limits, samples[i].kinematics, li, tr[i].time, violations);
  }
  std::ofstream out(o.output);
  if (!out) throw InputError(o.output + ": cannot write file");
  write_leg_csv(out, samples);
  print_leg_summary(std::cout, lander.name + ", leg " + std::to_string(o.leg) + " (" + leg.model().name + "), " + what, samples);
  if (!violations.empty()) {
    std::cerr << "warning: " << violations.size() << " limit violation(s); first ones:\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(violations.size(), 10); ++i)
      std::cerr << "  " << violations[i].describe() << "\n";
    if (o.strict) throw InputError("limits violated (--strict)");
  }
  std::cout << "wrote " << samples.size() << " samples x " << leg_csv_columns().size() << " columns to " << o.output << "\n";
}
}  // namespace

void add_forces_command(CLI::App& app) {
  auto o = std::make_shared<ForcesOptions>();
  CLI::App* c = app.add_subcommand("forces", "Joint coordinates and forces of a swing leg along a foot trajectory (CSV)");
  c->add_option("--lander", o->lander, "Lander file (YAML); default: the embedded reference lander");
  c->add_option("--leg", o->leg, "Leg number 1..4")->capture_default_str();
  c->add_option("--trajectory", o->trajectory,
                "'seed' (the seed's 100 s step), 'fast-seed' (same path, --duration), or a CSV file "
                "t,px,py,pz,vx,vy,vz,ax,ay,az in O0")->capture_default_str();
  c->add_option("--samples", o->samples, "Samples of a built-in trajectory")->capture_default_str();
  c->add_option("--duration", o->duration, "Duration of 'fast-seed' (s)")->capture_default_str();
  c->add_option("--differentiation", o->differentiation,
                "'exact' (default) or 'numerical' (finite differences of positions, as the seed)")->capture_default_str();
  c->add_option("-o,--output", o->output, "CSV output file")->capture_default_str();
  c->add_flag("--strict", o->strict, "Fail when a joint limit or singularity is hit");
  c->callback([o] { run_forces(*o); });
}

}  // namespace landergait::app
