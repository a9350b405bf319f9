// The "swing_via_points" study problem type: its 'problem' section, read
// strictly (docs/studies.md), and the adapter of SwingSetup to StudyProblem.
#include "landergait/problems/swing_study_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/problems/swing_point_report.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "study_reading.hpp"

namespace landergait::problems {

namespace {

using namespace detail;  // the shared checked reads and ranges

constexpr const char* kName = "swing_via_points";

Obstacle read_obstacle(YamlReader o) {
  if (!o.is_map() || o.size() != 1) o.fail("expected one of {box: [x_start, x_end, height]} or {profile: {x: [...], h: [...]}}");
  try {
    if (o.has("box")) {
      const std::vector<double> b = o.numbers("box");
      if (b.size() != 3) o.fail_at("box", "expected [x_start, x_end, height] (m), got " + std::to_string(b.size()) + " numbers");
      if (!(b[1] > b[0])) o.fail_at("box", "x_end " + format_number(b[1]) + " m must exceed x_start " + format_number(b[0]) + " m");
      if (!(b[2] > 0.0)) o.fail_at("box", "height must be positive, got " + format_number(b[2]) + " m");
      for (double v : b) o.check_range("box", v, -kMaxDistance, kMaxDistance, "m");
      o.reject_unknown_keys();
      return Obstacle::box(b[0], b[1], b[2]);
    }
    if (o.has("profile")) {
      YamlReader p = o.child("profile");
      if (!p.is_map()) p.fail("expected {x: [...], h: [...]} (m)");
      const std::vector<double> x = p.numbers("x"), h = p.numbers("h");
      if (x.size() < 2) p.fail_at("x", "need at least 2 points, got " + std::to_string(x.size()));
      if (h.size() != x.size())
        p.fail_at("h", "has " + std::to_string(h.size()) + " heights for " + std::to_string(x.size()) + " x values");
      for (std::size_t i = 1; i < x.size(); ++i)
        if (!(x[i] > x[i - 1]))
          p.fail_at("x", "must increase strictly: x[" + std::to_string(i) + "] = " + format_number(x[i]) + " m after " + format_number(x[i - 1]) + " m");
      for (std::size_t i = 0; i < h.size(); ++i)
        if (h[i] < 0.0) p.fail_at("h", "h[" + std::to_string(i) + "] = " + format_number(h[i]) + " m is below the ground (0)");
      for (std::size_t i = 0; i < x.size(); ++i) {
        p.check_range("x", x[i], -kMaxDistance, kMaxDistance, "m");
        p.check_range("h", h[i], 0.0, kMaxDistance, "m");
      }
      p.reject_unknown_keys();
      o.reject_unknown_keys();
      return Obstacle::profile(x, h);
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(o.file(), 0) == 0) throw;  // already located
    o.fail(what);
  }
  const std::string key = o.node().begin()->first.as<std::string>();
  o.fail("unknown obstacle kind '" + key + "' (box or profile)");
}

std::vector<FootViaPoint<double>> read_start(YamlReader& p) {
  YamlReader l = list(p, "start", "via point {time: s, forward: m, height: m}");
  std::vector<FootViaPoint<double>> v;
  for (std::size_t i = 0; i < l.size(); ++i) {
    YamlReader e = l.at(i);
    if (!e.is_map()) e.fail("expected {time: s, forward: m, height: m}");
    // The problem keeps the via points in the step's vertical plane: a
    // lateral start value would be dropped by the first candidate.
    if (e.has("lateral"))
      e.fail_at("lateral", "not supported: the swing problem's via points lie in the step's vertical plane (lateral 0); remove the key");
    FootViaPoint<double> q;
    q.time = e.number_in("time", 0.0, kMaxDuration, "s");
    q.forward = e.number_in("forward", -kMaxDistance, kMaxDistance, "m");
    q.height = e.number_in("height", -kMaxDistance, kMaxDistance, "m");
    e.reject_unknown_keys();
    v.push_back(q);
  }
  return v;
}

/// The map form of the section onto the defaults in `o`.
void read_options(YamlReader& p, SwingProblemOptions& o) {
  const int leg = p.integer_or("leg", o.leg.number());
  if (leg < 1 || leg > 4) p.fail_at("leg", "must be 1..4, got " + std::to_string(leg));
  o.leg = LegNumber(leg);
  o.via_points = p.integer_or("via_points", o.via_points);
  if (o.via_points < 1 || o.via_points > 20) p.fail_at("via_points", "must be 1..20, got " + std::to_string(o.via_points));
  o.duration = positive(p, "duration", o.duration, "s", kMaxDuration);
  o.optimise_duration = p.flag_or("optimise_duration", o.optimise_duration);
  if (p.has("duration_bounds")) {
    const std::vector<double> b = p.numbers("duration_bounds");
    if (b.size() != 2) p.fail_at("duration_bounds", "expected [min, max] (s)");
    if (!(b[0] > 0.0 && b[0] < b[1])) p.fail_at("duration_bounds", "need 0 < min < max, got [" + format_number(b[0]) + ", " + format_number(b[1]) + "] s");
    p.check_range("duration_bounds", b[1], 0.0, kMaxDuration, "s (max)", true);
    o.duration_min = b[0];
    o.duration_max = b[1];
  }
  o.optimise_forward = p.flag_or("optimise_forward", o.optimise_forward);
  o.step_length = positive(p, "step_length", o.step_length, "m", kMaxDistance);
  o.samples = int_at_least(p, "samples", o.samples, 3);
  // Per sample: the trajectory and its derivatives with respect to every
  // variable (10 numbers each), the kinematics, forces and report rows.
  const double variables = 3.0 * o.via_points + 1.0;
  check_memory(p, "samples", o.samples, 8.0 * (10.0 * variables + 400.0), "samples");
  if (o.samples > kMaxSamples) p.check_range("samples", o.samples, 3, kMaxSamples, "");
  o.min_time_gap = positive(p, "min_time_gap", o.min_time_gap, "");
  if (!(o.min_time_gap * (o.via_points + 1) < 1.0))
    p.fail_at("min_time_gap", "must be below 1/(K+1) = " + format_number(1.0 / (o.via_points + 1)) + " of the duration, got " + format_number(o.min_time_gap));
  o.max_height = positive(p, "max_height", o.max_height, "m", kMaxDistance);
  if (p.has("obstacles")) {
    YamlReader l = p.child("obstacles");
    if (!l.is_sequence()) l.fail("expected a list of {box: [...]} or {profile: {...}}");
    std::vector<Obstacle> obstacles;
    for (std::size_t i = 0; i < l.size(); ++i) obstacles.push_back(read_obstacle(l.at(i)));
    o.ground = GroundProfile(std::move(obstacles));
  }
  o.clearance = non_negative(p, "clearance", o.clearance, "m", kMaxDistance);
  o.stroke_margin = non_negative(p, "stroke_margin", o.stroke_margin, "m", kMaxDistance);
  o.angle_margin = non_negative(p, "angle_margin", o.angle_margin, "rad", M_PI / 2);
  o.force_limits = p.flag_or("force_limits", o.force_limits);
  o.power_limits = p.flag_or("power_limits", o.power_limits);
  o.limit_samples = p.integer_or("limit_samples", o.limit_samples);
  if (o.limit_samples > o.samples)
    p.fail_at("limit_samples", "must not exceed samples (" + std::to_string(o.samples) + "), got " + std::to_string(o.limit_samples));
  if (o.limit_samples < 0 || o.limit_samples == 1)
    p.fail_at("limit_samples", "must be 0 (every sample) or at least 2, got " + std::to_string(o.limit_samples));
  if (p.has("start")) {
    o.start = read_start(p);
    if (static_cast<int>(o.start.size()) != o.via_points)
      p.fail_at("start", "has " + std::to_string(o.start.size()) + " via points, but via_points is " + std::to_string(o.via_points));
  }
}

double tallest_obstacle(const GroundProfile& g) {
  double tallest = 0.0;
  for (const Obstacle& o : g.obstacles())
    for (double h : o.h) tallest = std::max(tallest, h);
  return tallest;
}

/// A sweep point's axis values on the options read from the file.
void apply_axes(const std::vector<std::pair<std::string, double>>& axes, SwingProblemOptions& o) {
  const SwingProblemOptions file = o;
  for (const auto& [axis, value] : axes) {
    if (axis == "duration") {
      o.duration = value;
      for (std::size_t k = 0; k < o.start.size(); ++k) o.start[k].time = file.start[k].time * (value / file.duration);
    } else if (axis == "step_length") {
      o.step_length = value;
      for (std::size_t k = 0; k < o.start.size(); ++k) o.start[k].forward = file.start[k].forward * (value / file.step_length);
    } else if (axis == "obstacle_height") {
      const double tallest = tallest_obstacle(file.ground);
      if (!(tallest > 0.0)) throw InputError("'sweeps.obstacle_height': sweeps the obstacles' height, but the problem has no obstacle above the ground");
      if (value == tallest) continue;
      std::vector<Obstacle> scaled = file.ground.obstacles();
      for (Obstacle& ob : scaled)
        for (double& h : ob.h) h *= value / tallest;
      o.ground = GroundProfile(std::move(scaled));
    } else {
      throw InputError("'sweeps." + axis + "': not a sweep axis of " + std::string(kName));
    }
  }
}

class SwingType final : public StudyProblemType {
 public:
  std::string name() const override { return kName; }
  std::string description() const override {
    return "one swing step of one leg, body at rest: via-point times and heights (optionally forward positions and the "
           "duration) for the least actuator energy";
  }
  std::shared_ptr<const StudyProblem> build(YamlReader& p, const StudyProblemInputs& inputs) const override {
    SwingProblemOptions o;
    o.energy = inputs.energy;
    if (p.is_scalar()) {  // 'problem: swing_via_points': the defaults
      if (p.as_text() != kName) p.fail("expected the problem type '" + std::string(kName) + "', got '" + p.as_text() + "'");
    } else {
      if (!p.is_map()) p.fail("expected a map with 'type: swing_via_points' and the problem's options");
      const std::string type = p.text("type");
      if (type != kName) p.fail_at("type", "expected the problem type '" + std::string(kName) + "', got '" + type + "'");
      read_options(p, o);
      p.reject_unknown_keys();
    }
    apply_axes(inputs.axis_values, o);
    // Whatever is left (the start path itself, limits that need the lander):
    std::shared_ptr<const SwingSetup> setup;
    try {
      setup = std::make_shared<const SwingSetup>(inputs.lander, o);
      if (inputs.smoothing_location.empty() && o.energy.smoothing.enabled) {
        // No 'energy.smoothing' in the study: widths scaled to this problem's own speeds and powers.
        const SwingPeaks peaks = start_path_peaks(*setup);
        if (peaks.speed > 0.0) o.energy.smoothing.velocity = kDefaultVelocitySmoothing * peaks.speed;
        if (peaks.speed > 0.0) o.energy.smoothing.brake = kDefaultBrakeSmoothing * peaks.speed;
        if (peaks.power > 0.0) o.energy.smoothing.power = kDefaultPowerSmoothing * peaks.power;
        setup = std::make_shared<const SwingSetup>(inputs.lander, o);
      }
    } catch (const InputError& e) {
      p.fail(e.what());
    }
    return std::make_shared<const SwingStudyProblem>(std::move(setup), inputs.source, inputs.smoothing_location);
  }
  std::vector<StudySweepAxis> sweep_axes() const override {
    return {{"step_length", "m", 0.0, kMaxDistance, {}}, {"obstacle_height", "m", 0.0, kMaxDistance, {}}, {"duration", "s", 0.0, kMaxDuration, {}}};
  }
};

}  // namespace

SwingStudyProblem::SwingStudyProblem(std::shared_ptr<const SwingSetup> setup, std::string source, std::string smoothing_location)
    : setup_(std::move(setup)), source_(std::move(source)), smoothing_location_(std::move(smoothing_location)) {}

std::string SwingStudyProblem::type() const { return kName; }

std::unique_ptr<optim::Problem> SwingStudyProblem::make_problem() const { return make_swing_problem(setup_); }

Eigen::VectorXd SwingStudyProblem::reference_point() const { return setup_->start(); }

double SwingStudyProblem::exact_objective(const Eigen::VectorXd& x) const { return evaluate_swing(*setup_, x, false).total_exact; }

PointReport SwingStudyProblem::describe(const Eigen::VectorXd& x) const { return describe_swing_point(*setup_, x); }

void SwingStudyProblem::check(const std::string& context) const {
  const SwingSetup& setup = *setup_;
  EnergyReport report;
  try {
    report = evaluate_swing(setup, setup.start(), false);
  } catch (const InputError& e) {
    throw InputError(context + ": the start via points ('problem.start', or the paper's scaled): " + e.what());
  }
  if (!std::isfinite(report.total) || !std::isfinite(report.total_exact))
    throw InputError(context + ": the start via points give a non-finite energy");
  const Smoothing& sm = setup.evaluator().options().smoothing;
  if (!sm.enabled) return;
  const SwingPeaks peaks = start_path_peaks(setup);
  const double peak_power = peaks.power, peak_speed = peaks.speed;
  const std::string where = smoothing_location_.empty() ? source_ : smoothing_location_;
  // "study.yaml: sweep point 2 (...)" -> "sweep point 2 (...)": the file is named first already.
  const std::string point = !source_.empty() && context.rfind(source_ + ": ", 0) == 0 ? context.substr(source_.size() + 2) : context;
  const auto too_wide = [&](const char* key, double width, double peak, const char* unit, const char* smoothed) {
    const bool power = std::string(key) == "power";
    if (width > 0.5 * peak)
      throw InputError(where + ": 'energy.smoothing." + key + "'" + (smoothing_location_.empty() ? " (default)" : "") + ": " +
                       format_number(width) + " " + unit + " is not small against the start path's peak actuator " +
                       (power ? "power " : "speed ") + format_number(peak) + " " + unit + " at " + point + ": it would smooth the " +
                       smoothed + " away; use at most " + format_number(0.5 * peak) + " " + unit);
  };
  too_wide("velocity", sm.velocity, peak_speed, "m/s", "friction");
  too_wide("power", sm.power, peak_power, "W", "power rectifier");
  if (setup.lander().has_holding_brake()) too_wide("brake", sm.brake, peak_speed, "m/s", "holding brake");
}

const std::vector<std::string>& swing_trajectory_columns() {
  static const std::vector<std::string> columns{"t[s]",  "foot_x@step[m]", "foot_y@step[m]", "foot_z@step[m]", "ground_h@step[m]",
                                                "f1[N]", "f2[N]",          "f3[N]",          "P1[W]",          "P2[W]",
                                                "P3[W]", "I1[A]",          "I2[A]",          "I3[A]",
                                                // the foot in O0, read back by `forces` and `energy`
                                                "foot_x@O0[m]", "foot_y@O0[m]", "foot_z@O0[m]", "foot_vx@O0[m/s]",
                                                "foot_vy@O0[m/s]", "foot_vz@O0[m/s]", "foot_ax@O0[m/s^2]",
                                                "foot_ay@O0[m/s^2]", "foot_az@O0[m/s^2]"};
  return columns;
}

double SwingStudyProblem::write_solution(const std::filesystem::path& file, const Eigen::VectorXd& x) const {
  const SwingSetup& setup = *setup_;
  const EnergyReport report = evaluate_swing(setup, x, true);
  const SwingCandidate c = setup.decode(x);
  const int n = setup.options().samples;
  const FootSamples<double> samples = c.path.sample(n);
  const EnergySeries& e = report.series;
  if (static_cast<int>(e.time.size()) != n) throw InputError("trajectory: the energy report has " + std::to_string(e.time.size()) + " samples, expected " + std::to_string(n));
  // The foot in the leg's base frame O0 too, so that `forces` and `energy`
  // read the file back (foot_trajectory.hpp), in 17 digits: the same step
  // exactly (so is t). The step-frame columns are for plots and reading (10 digits).
  const FootTrajectory in_leg = setup.trajectory(x).samples;
  std::ostringstream out;
  const std::vector<std::string>& columns = swing_trajectory_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  char buf[64];
  const auto put = [&](double v, bool last = false, bool exact = false) {
    std::snprintf(buf, sizeof buf, exact ? "%.17g" : "%.10g", v);
    out << buf << (last ? '\n' : ',');
  };
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    put(samples.t(i), false, true);  // the time is the trajectory's too
    for (int a = 0; a < 3; ++a) put(samples.position(a, i));
    put(setup.options().ground.height(samples.position(0, i)));
    for (int a = 0; a < 3; ++a) put(e.force[k][static_cast<std::size_t>(a)]);
    for (int a = 0; a < 3; ++a) put(e.power[k][static_cast<std::size_t>(a)]);
    for (int a = 0; a < 3; ++a) put(e.current[k][static_cast<std::size_t>(a)]);
    const FootSample<double>& f = in_leg[k];
    for (const Vec3* v : {&f.position, &f.velocity, &f.acceleration})
      for (int a = 0; a < 3; ++a) put((*v)(a), v == &f.acceleration && a == 2, true);
  }
  write_file_atomically(file.string(), out.str());
  return report.total_exact;
}

std::string SwingStudyProblem::summary() const {
  const SwingProblemOptions& o = setup_->options();
  return std::string(kName) + ", leg " + to_string(o.leg) + ", K = " + std::to_string(o.via_points) + " via points, duration " +
         format_number(o.duration) + " s" + (o.optimise_duration ? " (optimised)" : "") + ", step " + format_number(o.step_length) +
         " m, " + std::to_string(o.samples) + " samples, " + std::to_string(o.ground.obstacles().size()) + " obstacle(s), clearance " +
         format_number(o.clearance) + " m";
}

SwingPeaks start_path_peaks(const SwingSetup& setup) {
  SwingPeaks peaks;
  const EnergyReport report = evaluate_swing(setup, setup.start(), false);
  for (const ActuatorEnergyReport& a : report.actuators) peaks.power = std::max(peaks.power, a.peak_power);
  const SwingCandidate c = setup.decode(setup.start());
  LegKinematics<double> k;
  for (const FootSample<double>& f : sample_in_leg(c.path, step_frame(setup.lander(), setup.options().leg), setup.options().samples)) {
    solve_leg_kinematics(setup.evaluator().leg().model(), f, k);
    for (const StrutState<double>& st : k.struts) peaks.speed = std::max(peaks.speed, std::abs(st.extension_rate));
  }
  return peaks;
}

std::shared_ptr<const StudyProblem> SwingStudyProblem::with_smoothing(const Smoothing& smoothing) const {
  SwingProblemOptions o = setup_->options();
  o.energy.smoothing = smoothing;
  return std::make_shared<const SwingStudyProblem>(std::make_shared<const SwingSetup>(setup_->lander(), std::move(o)), source_,
                                                   smoothing_location_);
}

std::shared_ptr<const StudyProblemType> swing_study_problem_type() { return std::make_shared<const SwingType>(); }

const SwingProblemOptions& swing_options(const StudyProblem& problem) {
  const auto* swing = dynamic_cast<const SwingStudyProblem*>(&problem);
  if (!swing) throw std::invalid_argument("swing_options: the problem is of type '" + problem.type() + "', not " + kName);
  return swing->setup()->options();
}

}  // namespace landergait::problems
