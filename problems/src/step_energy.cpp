// The energy of one given swing step: inputs (named via points, a YAML
// file, a study's results folder), the per-actuator split, and its text
// and JSON forms (step_energy.hpp).
#include "landergait/problems/step_energy.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "landergait/energy/friction_label.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/kinematics/step_frame.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"

namespace landergait::problems {

namespace {

constexpr double kMaxDistance = 100.0;   // m, a via coordinate
constexpr double kMaxDuration = 1e5;     // s, a step

}  // namespace

StepEnergy evaluate_step_energy(const LanderModel& lander, LegNumber leg, const FootTrajectory& trajectory, EnergyOptions options,
                                const std::string& source) {
  options.time_series = true;
  options.gradient = options.margins = options.margin_jacobian = false;
  const LegEnergyEvaluator evaluator(lander, leg, options);
  const EnergyReport r = evaluator.evaluate(trajectory);
  const LegModel& model = evaluator.leg().model();

  StepEnergy e;
  e.leg = leg;
  e.leg_name = model.name;
  e.source = source;
  e.friction = friction_label(model);
  e.kernel = evaluator.instruction_set();
  e.metric = r.metric;
  e.energy = r.total_exact;
  e.samples = trajectory.size();
  e.start_time = trajectory.front().time;
  e.end_time = trajectory.back().time;
  e.violations = r.violations;

  // The split needs each strut's rate, from the kinematics (the report's
  // series have forces and powers, not rates); the weights are the evaluator's.
  const std::size_t n = trajectory.size();
  LegKinematics<double> k;
  std::array<double, 3> terminal{{0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = trajectory[i].time;
    const double w = 0.5 * ((i + 1 < n ? trajectory[i + 1].time : t) - (i > 0 ? trajectory[i - 1].time : t));
    solve_leg_kinematics(model, trajectory[i], k);
    for (std::size_t j = 0; j < 3; ++j) {
      const double v = k.struts[j].extension_rate;
      const double friction = r.series.friction[i][j];
      const double drive = r.series.force[i][j] - friction;
      const double current = r.series.current[i][j];
      ActuatorStepEnergy& a = e.actuators[j];
      a.drive_work += w * drive * v;
      a.drive_positive_work += w * std::max(drive * v, 0.0);
      a.friction_loss += w * friction * v;
      a.mechanical_work += w * r.series.power[i][j];
      a.copper_loss += w * model.struts[j].actuator.drive.resistance * current * current;
      terminal[j] += w * r.series.electrical[i][j];
    }
  }
  for (std::size_t j = 0; j < 3; ++j) {
    const ActuatorEnergyReport& ar = r.actuators[j];
    ActuatorStepEnergy& a = e.actuators[j];
    a.positive_work = ar.positive_work;
    a.negative_work = ar.negative_work;
    a.electrical = ar.electrical;
    a.drive_train_loss = terminal[j] - a.mechanical_work - a.copper_loss;
    a.unrecovered_generation = ar.electrical - terminal[j];
    a.peak_force = ar.peak_force;
    a.peak_power = ar.peak_power;
    a.rms_current = ar.rms_current;
    e.positive_work += ar.positive_work;
    e.absolute_work += ar.positive_work - ar.negative_work;
    e.net_work += ar.positive_work + ar.negative_work;
    e.electrical += ar.electrical;
    e.drive_positive_work += a.drive_positive_work;
  }
  return e;
}

FootViaPoint<double> parse_via_point(const std::string& text) {
  const std::string where = "--via '" + text + "'";
  double time = NAN, forward = NAN, height = NAN, lateral = 0.0;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(where + ": '" + item + "' is not key=value (keys: t, forward, height, lateral)");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    double* slot = key == "t" || key == "time" ? &time
                   : key == "forward"          ? &forward
                   : key == "height"           ? &height
                   : key == "lateral"          ? &lateral
                                               : nullptr;
    if (!slot) throw InputError(where + ": unknown key '" + key + "' (keys: t, forward, height, lateral)");
    std::size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty() || !std::isfinite(v))
      throw InputError(where + ": " + key + " = '" + value + "' is not a finite number");
    *slot = v;
  }
  if (std::isnan(time)) throw InputError(where + ": missing t (s)");
  if (std::isnan(forward)) throw InputError(where + ": missing forward (m)");
  if (std::isnan(height)) throw InputError(where + ": missing height (m)");
  return FootViaPoint<double>::at(time).with_forward(forward).with_height(height).with_lateral(lateral);
}

ViaPointStep read_via_point_step(const std::string& file) {
  YamlReader y = YamlReader::from_file(file);
  if (!y.is_map()) y.fail("expected a map with duration, step_length and via_points");
  ViaPointStep step;
  step.duration = y.number_in("duration", 0.0, kMaxDuration, "s", true);
  step.step_length = y.number_in("step_length", -kMaxDistance, kMaxDistance, "m");
  YamlReader list = y.child("via_points");
  if (!list.is_sequence()) list.fail("expected a list of {time: s, forward: m, height: m, lateral: m (optional)}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlReader v = list.at(i);
    if (!v.is_map()) v.fail("expected {time: s, forward: m, height: m, lateral: m (optional)}");
    FootViaPoint<double> p;
    p.time = v.number_in("time", 0.0, step.duration, "s", true);
    p.forward = v.number_in("forward", -kMaxDistance, kMaxDistance, "m");
    p.height = v.number_in("height", -kMaxDistance, kMaxDistance, "m");
    p.lateral = v.has("lateral") ? v.number_in("lateral", -kMaxDistance, kMaxDistance, "m") : 0.0;
    v.reject_unknown_keys();
    step.via_points.push_back(p);
  }
  y.reject_unknown_keys();
  try {
    FootPath<double>(step.duration, Vec3(step.step_length, 0.0, 0.0), step.via_points);
  } catch (const InputError& e) {
    list.fail(e.what());
  }
  return step;
}

FootTrajectory via_point_trajectory(const LanderModel& lander, LegNumber leg, const ViaPointStep& step, int samples) {
  if (samples < 2) throw InputError("samples: must be at least 2, got " + std::to_string(samples));
  const FootPath<double> path(step.duration, Vec3(step.step_length, 0.0, 0.0), step.via_points);
  return sample_in_leg(path, step_frame(lander, leg), samples);
}

StudyStep read_study_step(const std::string& folder, const std::string& run, int point) {
  const std::string runs_file = (std::filesystem::path(folder) / "runs.json").string();
  std::ifstream in(runs_file);
  if (!in) throw InputError(runs_file + ": cannot open file (is " + folder + " a study's results folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(runs_file + ": not valid JSON: " + e.what());
  }
  const auto text = [&](const nlohmann::json& node, const char* key) {
    if (!node.contains(key) || !node[key].is_string()) throw InputError(runs_file + ": no text '" + key + "'");
    return node[key].get<std::string>();
  };
  const std::string study_file = text(j, "study"), reference = text(j, "reference_name");
  Study study;
  try {
    study = load_study(study_file);
  } catch (const InputError& e) {
    throw InputError(runs_file + ": the study file it names cannot be read: " + e.what());
  }
  const std::vector<SweepPoint> points = expand_sweeps(study);
  if (point < 1 || point > static_cast<int>(points.size()))
    throw InputError("--point: must be 1.." + std::to_string(points.size()) + " (the study's sweep points), got " + std::to_string(point));
  const SweepPoint& sweep_point = points[static_cast<std::size_t>(point - 1)];
  const std::shared_ptr<const StudyProblem> problem = problem_at(study, sweep_point);
  const auto* swing = dynamic_cast<const SwingStudyProblem*>(problem.get());
  if (!swing)
    throw InputError(folder + ": the study's problem type is '" + problem->type() +
                     "'; `energy` evaluates one swing step (swing_via_points); use `gait` for a whole cycle");

  StudyStep s;
  std::vector<double> x;
  const std::string where = folder + ", sweep point " + std::to_string(point);
  if (run == reference) {
    if (!j.contains("reference_runs") || !j["reference_runs"].is_array())
      throw InputError(runs_file + ": no 'reference_runs' (a folder written before the paper's step was called 'paper' has "
                       "'seed_reference'): rerun the study");  // old spelling
    for (const nlohmann::json& r : j.at("reference_runs"))
      if (r.at("sweep_point").get<int>() == point) {
        x = r.at("x").get<std::vector<double>>();
        s.study_exact_energy = r.at("exact_energy").is_number() ? r.at("exact_energy").get<double>() : NAN;
      }
    if (x.empty()) throw InputError(runs_file + ": no " + reference + " step at sweep point " + std::to_string(point));
    s.source = where + ", the " + reference + " step";
  } else {
    double best = std::numeric_limits<double>::infinity();
    std::string label;
    int index = -1;
    bool label_seen = false;
    for (const nlohmann::json& r : j.at("runs")) {
      const std::string l = r.at("label").get<std::string>();
      label_seen = label_seen || l == run;
      if (r.at("sweep_point").get<int>() != point || (!run.empty() && l != run)) continue;
      const nlohmann::json& rec = r.at("record");
      if (!rec.at("feasible").get<bool>() || !rec.at("best_objective").is_number()) continue;
      const double f = rec.at("best_objective").get<double>();
      if (f < best) {
        best = f;
        label = l;
        index = rec.at("run_index").get<int>();
        x = rec.at("best_x").get<std::vector<double>>();
      }
    }
    if (!run.empty() && !label_seen) {
      if (run == "seed" && reference == "paper")  // old spelling
        throw InputError("--run: 'seed' is now called 'paper' (the paper's via points): use --run paper");
      std::string labels = reference;
      for (const nlohmann::json& v : j.at("solvers")) labels += ", " + v.at("label").get<std::string>();
      throw InputError("--run: '" + run + "' is not a solver label of the study in " + folder + " (labels: " + labels + ")");
    }
    if (x.empty())
      throw InputError(where + ": no feasible run" + (run.empty() ? std::string() : " of '" + run + "'") + " to evaluate");
    s.source = where + ", " + label + " run " + std::to_string(index) + " (best" + (run.empty() ? "" : " of " + label) + ")";
    // The study reports (and writes the trajectory of) the smoothing
    // continuation's final point when one ran from this best run.
    if (j.contains("batches"))
      for (const nlohmann::json& b : j.at("batches"))
        if (b.at("sweep_point").get<int>() == point && b.at("label").get<std::string>() == label && b.contains("continuation") &&
            b.at("continuation").contains("x")) {
          x = b.at("continuation").at("x").get<std::vector<double>>();
          s.source += ", after the smoothing continuation";
        }
    s.study_exact_energy = problem->exact_objective(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())));
  }
  const SwingSetup& setup = *swing->setup();
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
  if (xv.size() != setup.variable_count())
    throw InputError(runs_file + ": the point has " + std::to_string(xv.size()) + " values, the study's problem " +
                     std::to_string(setup.variable_count()) + " (was the study file changed since?)");
  s.lander = setup.lander();
  s.leg = setup.options().leg;
  s.energy = setup.evaluator().options();
  s.trajectory = setup.trajectory(xv).samples;
  return s;
}

void print_step_energy(std::ostream& out, const StepEnergy& e) {
  const auto j3 = [](double v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(6) << v;
    return s.str();
  };
  out << e.source << ": leg " << e.leg << " (" << e.leg_name << "), " << e.samples << " samples, t = " << format_number(e.start_time)
      << " .. " << format_number(e.end_time) << " s\n";
  out << "friction included: " << e.friction << "\n";
  out << "energy (" << metric_name(e.metric) << ", exact): " << format_number(e.energy, 12) << " J\n";
  out << "every metric, friction included:\n";
  out << "  positive_work " << format_number(e.positive_work, 12) << " J, absolute_work " << format_number(e.absolute_work, 12)
      << " J, net_work " << format_number(e.net_work, 12) << " J, electrical " << format_number(e.electrical, 12) << " J\n";
  out << "  positive work of the drive force alone (no friction, as `forces`): " << format_number(e.drive_positive_work, 12) << " J\n";
  out << "per actuator [J] (electrical = drive work + friction loss + copper loss + drive-train loss + unrecovered generation):\n";
  out << "  strut    drive work  friction loss  positive work  negative work    copper loss  drive-train loss  unrecovered gen.     electrical  peak |F| [N]  peak |P| [W]  rms I [A]\n";
  for (std::size_t j = 0; j < 3; ++j) {
    const ActuatorStepEnergy& a = e.actuators[j];
    out << "  b" << j + 1 << std::setw(15) << j3(a.drive_work) << std::setw(15) << j3(a.friction_loss) << std::setw(15) << j3(a.positive_work)
        << std::setw(15) << j3(a.negative_work) << std::setw(15) << j3(a.copper_loss) << std::setw(18) << j3(a.drive_train_loss)
        << std::setw(18) << j3(a.unrecovered_generation) << std::setw(15) << j3(a.electrical) << std::setw(14) << j3(a.peak_force)
        << std::setw(14) << j3(a.peak_power) << std::setw(11) << j3(a.rms_current) << "\n";
  }
  if (!e.violations.empty()) out << "warning: " << e.violations.size() << " limit violation(s); first: " << e.violations.front().describe() << "\n";
}

nlohmann::json step_energy_json(const StepEnergy& e) {
  nlohmann::json actuators = nlohmann::json::array();
  for (std::size_t j = 0; j < 3; ++j) {
    const ActuatorStepEnergy& a = e.actuators[j];
    actuators.push_back({{"strut", "b" + std::to_string(j + 1)},
                         {"drive_work", a.drive_work},
                         {"drive_positive_work", a.drive_positive_work},
                         {"friction_loss", a.friction_loss},
                         {"mechanical_work", a.mechanical_work},
                         {"positive_work", a.positive_work},
                         {"negative_work", a.negative_work},
                         {"copper_loss", a.copper_loss},
                         {"drive_train_loss", a.drive_train_loss},
                         {"unrecovered_generation", a.unrecovered_generation},
                         {"electrical", a.electrical},
                         {"peak_force", a.peak_force},
                         {"peak_power", a.peak_power},
                         {"rms_current", a.rms_current}});
  }
  nlohmann::json violations = nlohmann::json::array();
  for (const LimitViolation& v : e.violations) violations.push_back(v.describe());
  return {{"source", e.source},
          {"leg", e.leg.number()},
          {"leg_name", e.leg_name},
          {"friction_included", e.friction},
          {"kernel", e.kernel},
          {"samples", e.samples},
          {"start_time", e.start_time},
          {"end_time", e.end_time},
          {"metric", metric_name(e.metric)},
          {"energy", e.energy},
          {"metrics", {{"positive_work", e.positive_work}, {"absolute_work", e.absolute_work}, {"net_work", e.net_work}, {"electrical", e.electrical}}},
          {"drive_positive_work", e.drive_positive_work},
          {"actuators", actuators},
          {"violations", violations},
          {"units", "J, N, W, A, s"}};
}

}  // namespace landergait::problems
