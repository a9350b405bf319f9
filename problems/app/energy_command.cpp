// lander-gait energy: the energy of one given swing step, every metric with
// friction included and named, and each actuator's split (step_energy.hpp).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/step_energy.hpp"

namespace landergait::app {

namespace {

struct EnergyCommandOptions {
  std::string lander;
  int leg = 1;
  std::vector<std::string> via;
  std::string via_file;
  std::string study;
  std::string run;
  int point = 1;
  std::string trajectory;
  double duration = kPaperStepDuration;
  double step_length = kPaperStepLength;
  int samples = kPaperSampleCount;
  std::string metric = "electrical";
  std::string json;
  bool quiet = false;
};

void run_energy(const EnergyCommandOptions& o, const CLI::App& c) {
  const auto given = [&c](const char* name) { return c.count(name) > 0; };
  const int sources = (given("--via") ? 1 : 0) + (given("--via-file") ? 1 : 0) + (given("--study") ? 1 : 0) + (given("--trajectory") ? 1 : 0);
  if (sources != 1)
    throw InputError("energy: give exactly one of --via (repeated), --via-file, --study or --trajectory, got " + std::to_string(sources));
  EnergyOptions energy;
  energy.metric = metric_from_name(o.metric);
  problems::StepEnergy result;
  if (given("--study")) {
    for (const char* own : {"--lander", "--leg", "--metric", "--duration", "--step-length", "--samples"})
      if (given(own))
        throw InputError(std::string("energy --study: ") + own + " is the study's; remove it (the lander, leg, samples and energy options come from the study file)");
    const problems::StudyStep s = problems::read_study_step(o.study, o.run, o.point);
    result = problems::evaluate_step_energy(s.lander, s.leg, s.trajectory, s.energy, s.source);
  } else {
    if (given("--run") || given("--point")) throw InputError("energy: --run and --point need --study");
    const LanderModel lander = o.lander.empty() ? default_lander() : load_lander(o.lander);
    FootTrajectory trajectory;
    std::string source;
    if (given("--trajectory")) {
      for (const char* path_only : {"--duration", "--step-length", "--samples"})
        if (given(path_only)) throw InputError(std::string("energy --trajectory: ") + path_only + " applies to via points only");
      trajectory = read_foot_trajectory_csv(o.trajectory);
      source = o.trajectory;
    } else {
      problems::ViaPointStep step;
      if (given("--via-file")) {
        for (const char* in_file : {"--duration", "--step-length"})
          if (given(in_file)) throw InputError(std::string("energy --via-file: ") + in_file + " is the file's; remove it");
        step = problems::read_via_point_step(o.via_file);
        source = o.via_file;
      } else {
        step.duration = o.duration;
        step.step_length = o.step_length;
        for (const std::string& v : o.via) step.via_points.push_back(problems::parse_via_point(v));
        source = "via points (command line)";
      }
      trajectory = problems::via_point_trajectory(lander, leg_option(o.leg), step, o.samples);
    }
    result = problems::evaluate_step_energy(lander, leg_option(o.leg), trajectory, energy, source);
  }
  std::ostream null_stream(nullptr);  // --quiet: nothing on stdout
  std::ostream& out = o.quiet ? null_stream : std::cout;
  problems::print_step_energy(out, result);
  if (!o.json.empty()) {
    write_file_atomically(o.json, problems::step_energy_json(result).dump(1) + "\n");
    out << "wrote " << o.json << "\n";
  }
}

}  // namespace

void add_energy_command(CLI::App& app) {
  auto o = std::make_shared<EnergyCommandOptions>();
  CLI::App* c = app.add_subcommand("energy", "Energy of one swing step: every metric with friction, the per-actuator split");
  c->add_option("--lander", o->lander, "Lander file (YAML); default: the embedded reference lander");
  c->add_option("--leg", o->leg, "Leg number 1..4")->capture_default_str();
  c->add_option("--via", o->via, "A via point t=S,forward=M,height=M[,lateral=M] (repeat, in time order)");
  c->add_option("--via-file", o->via_file, "YAML file: duration, step_length, via_points: [{time, forward, height[, lateral]}]");
  c->add_option("--study", o->study, "A study's results folder: evaluate its best run (or --run) at --point");
  c->add_option("--run", o->run, "With --study: a solver label (its best run) or the reference name (e.g. paper)");
  c->add_option("--point", o->point, "With --study: the sweep point 1..N")->capture_default_str();
  c->add_option("--trajectory", o->trajectory, "A trajectory CSV in O0 (t,px..az, or a forces CSV, or a study's trajectories/*.csv)");
  c->add_option("--duration", o->duration, "With --via: the step's duration (s)")->capture_default_str();
  c->add_option("--step-length", o->step_length, "With --via: the step's forward length (m)")->capture_default_str();
  c->add_option("--samples", o->samples, "With --via or --via-file: uniform samples of the step")->capture_default_str();
  c->add_option("--metric", o->metric, "The headline metric: positive_work, absolute_work, net_work, electrical")->capture_default_str();
  c->add_option("--json", o->json, "Also write the figures as JSON to this file");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->callback([o, c] { run_energy(*o, *c); });
}

}  // namespace landergait::app
