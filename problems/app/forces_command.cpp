// lander-gait forces: every joint coordinate and force of one swing leg
// along a foot trajectory, written to CSV, with a summary of peaks.
#include <fstream>
#include <iostream>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/energy/leg_report.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/friction_label.hpp"

namespace landergait::app {

namespace {
constexpr int kMaxSamples = 10000000;
constexpr double kMinDuration = 0.1, kMaxDuration = 3600.0;  // s, a swing step

struct ForcesOptions {
  std::string lander;
  int leg = 1;
  std::string trajectory = "paper";
  int samples = kPaperSampleCount;
  double duration = 2.0;
  std::string differentiation = "exact";
  std::string output = "forces.csv";
  bool strict = false;
  bool quiet = false;
};

void run_forces(const ForcesOptions& o) {
  const LanderModel lander = o.lander.empty() ? default_lander() : load_lander(o.lander);
  const LegNumber li = leg_option(o.leg);
  if (o.samples < 2 || o.samples > kMaxSamples)
    throw InputError("--samples: must lie in 2.." + std::to_string(kMaxSamples) + ", got " + std::to_string(o.samples));
  FootTrajectory tr;
  std::string what;
  // The names before the paper's step was called after the paper: an error naming the new one, not an alias.
  for (const auto& [old_name, name] : {std::pair<const char*, const char*>{"seed", "paper"}, {"fast-seed", "fast-paper"}})  // old spelling
    if (o.trajectory == old_name) throw InputError("--trajectory: '" + o.trajectory + "' is now called '" + name + "': use --trajectory " + name);
  if (o.trajectory == "paper" || o.trajectory == "fast-paper") {
    if (o.trajectory == "fast-paper" && !(o.duration >= kMinDuration && o.duration <= kMaxDuration))
      throw InputError("--duration: must lie in [" + format_number(kMinDuration) + ", " + format_number(kMaxDuration) + "] s, got " +
                       format_number(o.duration));
    const FootPath<double> path = o.trajectory == "paper" ? paper_swing_step() : fast_paper_swing_step(o.duration);
    tr = sample_in_leg(path, step_frame(lander, li), o.samples);
    what = o.trajectory == "paper" ? "paper swing step" : "fast paper swing step";
  } else {
    tr = read_foot_trajectory_csv(o.trajectory);
    what = o.trajectory;
  }
  if (o.differentiation == "numerical") {
    differentiate_numerically(tr);
  } else if (o.differentiation != "exact") {
    throw InputError("--differentiation: expected 'exact' or 'numerical', got '" + o.differentiation + "'");
  }
  // One sample at a time, straight into the file: memory does not grow
  // with the trajectory beyond its own samples. A sample that is not
  // finite, or a limit under --strict, stops the command and removes the
  // partial file.
  const Leg leg(lander, li);
  LegSample<double> sample;
  LegPeakTracker peaks;
  std::vector<LimitViolation> first_violations, at_sample;
  std::size_t violation_count = 0;
  write_file_atomically(o.output, [&](std::ostream& out) {
    write_leg_csv_header(out);
    for (std::size_t i = 0; i < tr.size(); ++i) {
      leg.evaluate(tr[i], sample);
      at_sample.clear();
      check_leg_limits(leg.model(), lander.limits, sample.kinematics, li, tr[i].time, at_sample);
      const std::string bad = first_non_finite_column(sample);
      if (!bad.empty())
        throw ResultError(what + ": sample " + std::to_string(i + 1) + " (t = " + format_number(tr[i].time) + " s): " + bad +
                          " is not finite" + (at_sample.empty() ? std::string(" (the pose or its rates are out of the model's range)")
                                                                 : ": " + at_sample.front().describe()) +
                          "; no file written");
      if (!at_sample.empty() && o.strict)
        throw ResultError(what + ": limits violated (--strict): " + at_sample.front().describe() + "; no file written");
      violation_count += at_sample.size();
      for (const LimitViolation& v : at_sample)
        if (first_violations.size() < 10) first_violations.push_back(v);
      peaks.add(sample);
      write_leg_csv_row(out, sample);
    }
  });
  std::ostream null_stream(nullptr);  // --quiet: nothing on stdout
  std::ostream& out = o.quiet ? null_stream : std::cout;
  print_leg_summary(out, lander.name + ", leg " + std::to_string(o.leg) + " (" + leg.model().name + "), " + what, peaks);
  if (violation_count > 0) {
    std::cerr << "warning: " << violation_count << " limit violation(s); first ones:\n";
    for (const LimitViolation& v : first_violations) std::cerr << "  " << v.describe() << "\n";
  }
  // The same step with friction, as `energy` and the studies count it (no
  // time series: memory stays that of the trajectory).
  try {
    const EnergyReport e = LegEnergyEvaluator(lander, li).evaluate(tr);
    double positive = 0.0, electrical = 0.0;
    for (const ActuatorEnergyReport& a : e.actuators) {
      positive += a.positive_work;
      electrical += a.electrical;
    }
    out << "  drive + friction (friction included: " << friction_label(leg.model()) << "):\n"
              << "    positive work [J]: b1 " << format_number(e.actuators[0].positive_work, 6) << ", b2 "
              << format_number(e.actuators[1].positive_work, 6) << ", b3 " << format_number(e.actuators[2].positive_work, 6)
              << ", total " << format_number(positive, 6) << "; electrical " << format_number(electrical, 6)
              << " J (`lander-gait energy` gives every metric and the split)\n";
  } catch (const InputError& e) {
    out << "  drive + friction: not evaluated: " << e.what() << "\n";
  }
  out << "wrote " << tr.size() << " samples x " << leg_csv_columns().size() << " columns to " << o.output << "\n";
}
}  // namespace

void add_forces_command(CLI::App& app) {
  auto o = std::make_shared<ForcesOptions>();
  CLI::App* c = app.add_subcommand("forces", "Joint coordinates and forces of a swing leg along a foot trajectory (CSV)");
  c->add_option("--lander", o->lander, "Lander file (YAML); default: the embedded reference lander");
  c->add_option("--leg", o->leg, "Leg number 1..4")->capture_default_str();
  c->add_option("--trajectory", o->trajectory,
                "'paper' (the paper's 100 s step), 'fast-paper' (same path, --duration), or a CSV file "
                "t,px,py,pz,vx,vy,vz,ax,ay,az in O0")->capture_default_str();
  c->add_option("--samples", o->samples, "Samples of a built-in trajectory")->capture_default_str();
  c->add_option("--duration", o->duration, "Duration of 'fast-paper' (s)")->capture_default_str();
  c->add_option("--differentiation", o->differentiation,
                "'exact' (default) or 'numerical' (finite differences of positions, as the paper)")->capture_default_str();
  c->add_option("-o,--output", o->output, "CSV output file")->capture_default_str();
  c->add_flag("--strict", o->strict, "Fail when a joint limit or singularity is hit");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->callback([o] { run_forces(*o); });
}

}  // namespace landergait::app
