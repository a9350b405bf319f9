// The "gait_timing" study problem type: its 'problem' section, read
// strictly (docs/gait-timing.md), and the adapter of GaitTimingSetup to
// StudyProblem.
#include "gait_timing_study_problem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/problems/gait_report.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "study_reading.hpp"

namespace landergait::problems {

namespace {

using namespace detail;  // the shared checked reads and ranges

constexpr const char* kName = "gait_timing";

void read_bounds(YamlReader& p, const std::string& key, double& lo, double& hi, const std::string& unit = "s", double max = kMaxDuration) {
  if (!p.has(key)) return;
  const std::vector<double> b = p.numbers(key);
  if (b.size() != 2) p.fail_at(key, "expected [min, max] (" + unit + ")");
  if (!(b[0] > 0.0 && b[0] < b[1]))
    p.fail_at(key, "need 0 < min < max, got [" + format_number(b[0]) + ", " + format_number(b[1]) + "] " + unit);
  p.check_range(key, b[1], 0.0, max, unit + " (max)", true);
  lo = b[0];
  hi = b[1];
}

/// Every distinct crawl order (distinct_crawl_orders of leg 1), the
/// choices of the 'leg_order' sweep axis, as "1-3-2-4" (leg numbers).
std::vector<std::array<LegNumber, 4>> crawl_orders() { return distinct_crawl_orders(LegNumber(1)); }

std::vector<std::string> crawl_order_labels() {
  std::vector<std::string> labels;
  for (const auto& order : crawl_orders())
    labels.push_back(to_string(order[0]) + "-" + to_string(order[1]) + "-" + to_string(order[2]) + "-" + to_string(order[3]));
  return labels;
}

/// What 'leg_order' says: the gait file's order, one order by leg names, or every distinct order.
struct LegOrderOption {
  std::vector<std::string> names;  ///< one order; empty: fixed or all
  bool all = false;
};

/// The section onto the defaults in `o`; returns the gait file (as written).
std::string read_options(YamlReader& p, GaitTimingOptions& o, LegOrderOption& order) {
  const std::string gait = p.text("gait");
  const std::string objective = p.text_or("objective", "per_metre");
  if (objective == "per_metre") o.objective = GaitObjective::PerMetre;
  else if (objective == "per_cycle") o.objective = GaitObjective::PerCycle;
  else p.fail_at("objective", "expected per_metre or per_cycle, got '" + objective + "'");
  read_bounds(p, "shift_duration_bounds", o.shift_duration_min, o.shift_duration_max);
  read_bounds(p, "swing_duration_bounds", o.swing_duration_min, o.swing_duration_max);
  o.baseline_phase_duration = positive(p, "baseline_phase_duration", o.baseline_phase_duration, "s", kMaxDuration);
  o.shift_forward_range = non_negative(p, "shift_forward_range", o.shift_forward_range, "m", kMaxDistance);
  o.shift_sideways_range = non_negative(p, "shift_sideways_range", o.shift_sideways_range, "m", kMaxDistance);
  o.optimise_via_points = p.flag_or("optimise_via_points", o.optimise_via_points);
  o.via_time_gap = positive(p, "via_time_gap", o.via_time_gap, "", 0.5);
  o.via_height_max = positive(p, "via_height_max", o.via_height_max, "m", kMaxDistance);
  o.optimise_step_length = p.flag_or("optimise_step_length", o.optimise_step_length);
  if (p.has("step_length_bounds") && !o.optimise_step_length)
    p.fail_at("step_length_bounds", "the step length is not a variable: add 'optimise_step_length: true' or drop the bounds");
  if (o.optimise_step_length && !p.has("step_length_bounds"))
    p.fail_at("optimise_step_length", "needs 'step_length_bounds: [min, max]' (m)");
  read_bounds(p, "step_length_bounds", o.step_length_min, o.step_length_max, "m", kMaxDistance);
  o.max_cycle_time = non_negative(p, "max_cycle_time", o.max_cycle_time, "s", 8 * kMaxDuration);
  o.min_speed = non_negative(p, "min_speed", o.min_speed, "m/s", kMaxDistance);
  if (p.has("max_cycle_time") && p.has("min_speed")) p.fail_at("min_speed", "give max_cycle_time or min_speed, not both");
  if (p.has("cycle_time")) {
    o.cycle_time = positive(p, "cycle_time", o.cycle_time, "s", 8 * kMaxDuration);
    for (const char* other : {"max_cycle_time", "min_speed"})
      if (p.has(other))
        p.fail_at("cycle_time", std::string("a fixed cycle time excludes '") + other + "': give cycle_time, max_cycle_time or min_speed");
  }
  o.min_stability_margin = non_negative(p, "min_stability_margin", o.min_stability_margin, "m", kMaxDistance);
  o.min_normal_force = non_negative(p, "min_normal_force", o.min_normal_force, "N", 1e7);
  if (p.has("min_friction_margin")) o.min_friction_margin = p.number_in("min_friction_margin", -1e7, 1e7, "N");
  o.stroke_margin = non_negative(p, "stroke_margin", o.stroke_margin, "m", kMaxDistance);
  o.angle_margin = non_negative(p, "angle_margin", o.angle_margin, "rad", M_PI / 2);
  o.force_limits = p.flag_or("force_limits", o.force_limits);
  o.power_limits = p.flag_or("power_limits", o.power_limits);
  o.conditioning = p.flag_or("conditioning", o.conditioning);
  o.clearance = non_negative(p, "clearance", o.clearance, "m", kMaxDistance);
  if (p.has("samples_per_phase")) {
    o.samples_per_phase = p.integer_or("samples_per_phase", 0);
    p.check_range("samples_per_phase", o.samples_per_phase, 2, 1000, "");
  }
  if (p.has("leg_order")) {
    YamlReader l = p.child("leg_order");
    if (l.is_scalar()) {
      order.all = l.as_text() == "all";
      if (!order.all && l.as_text() != "fixed")
        l.fail("expected 'fixed', 'all' or a list of four leg names, got '" + l.as_text() + "'");
    } else {
      if (!l.is_sequence() || l.size() != 4) l.fail("expected 'fixed', 'all' or a list of four leg names");
      for (std::size_t i = 0; i < 4; ++i) order.names.push_back(l.at(i).as_text());
    }
  }
  return gait;
}

class GaitTimingType final : public StudyProblemType {
 public:
  std::string name() const override { return kName; }
  std::string description() const override {
    return "a whole crawl cycle of the walking lander: phase durations, body shifts (optionally every leg's via points) for the "
           "least energy per metre or per cycle, statically stable, within the leg and contact limits";
  }
  std::shared_ptr<const StudyProblem> build(YamlReader& p, const StudyProblemInputs& inputs) const override {
    GaitTimingOptions o;
    o.energy = inputs.energy;
    if (!p.is_map()) p.fail("expected a map with 'type: gait_timing', 'gait: FILE' and the problem's options");
    const std::string type = p.text("type");
    if (type != kName) p.fail_at("type", "expected the problem type '" + std::string(kName) + "', got '" + type + "'");
    LegOrderOption order;
    const std::string file = read_options(p, o, order);
    p.reject_unknown_keys();
    // The 'leg_order' sweep axis (or 'leg_order: all', which sweeps it): one of crawl_orders() here.
    int swept_order = 0;
    for (const auto& [axis, value] : inputs.axis_values)
      if (axis == "leg_order") swept_order = static_cast<int>(value);
    if (swept_order && !order.names.empty())
      p.fail_at("leg_order", "gives one order, and 'sweeps.leg_order' sweeps it: drop one (or write 'leg_order: all')");
    const std::filesystem::path path = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file)
                                                                                  : std::filesystem::path(inputs.base_dir) / file;
    std::shared_ptr<const GaitTimingSetup> setup;
    try {
      // Through open_yaml when the study gives it: key-path sweeps reach into the gait file.
      YamlReader file_reader = inputs.open_yaml ? inputs.open_yaml(file) : YamlReader::from_file(path.string());
      GaitSpec gait = read_gait(file_reader, inputs.lander);
      gait.has_gravity = false;  // the study's lander (and its sweeps) sets gravity
      if (!order.names.empty()) {
        std::array<LegNumber, 4> legs = all_legs();
        for (std::size_t i = 0; i < 4; ++i) {
          const auto at = std::find_if(inputs.lander.legs.begin(), inputs.lander.legs.end(), [&](const LegModel& l) { return l.name == order.names[i]; });
          if (at == inputs.lander.legs.end()) p.fail_at("leg_order", "unknown leg '" + order.names[i] + "'");
          legs[i] = LegNumber::from_index(static_cast<int>(at - inputs.lander.legs.begin()));
        }
        gait = with_leg_order(gait, inputs.lander, legs);
      } else if (swept_order) {
        gait = with_leg_order(gait, inputs.lander, crawl_orders()[static_cast<std::size_t>(swept_order - 1)]);
      }
      setup = std::make_shared<const GaitTimingSetup>(inputs.lander, gait, o);
      // No 'energy.smoothing' in the study: widths scaled to the baseline's own speeds and powers.
      if (inputs.smoothing_location.empty() && o.energy.smoothing.enabled)
        setup = std::make_shared<const GaitTimingSetup>(inputs.lander, gait, with_scaled_smoothing(*setup));
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind(p.file(), 0) == 0) throw;  // already located
      p.fail(what);
    }
    return std::make_shared<const GaitTimingStudyProblem>(std::move(setup), order.all);
  }
  std::vector<StudySweepAxis> sweep_axes() const override {
    StudySweepAxis orders{"leg_order", "", 0.0, static_cast<double>(crawl_orders().size()), crawl_order_labels()};
    return {orders};
  }
};

GaitCycleResult cycle_at(const GaitTimingSetup& setup, const Eigen::VectorXd& x) {
  return GaitCycleEvaluator(setup.lander(), setup.decode(x)).evaluate();
}

}  // namespace

GaitTimingStudyProblem::GaitTimingStudyProblem(std::shared_ptr<const GaitTimingSetup> setup, bool every_leg_order)
    : setup_(std::move(setup)), every_leg_order_(every_leg_order) {}

std::vector<std::string> GaitTimingStudyProblem::implied_sweeps() const {
  if (every_leg_order_) return {"leg_order"};
  return {};
}

std::string GaitTimingStudyProblem::type() const { return kName; }

std::string GaitTimingStudyProblem::summary() const {
  const GaitTimingSetup& s = *setup_;
  return std::string(kName) + ", gait '" + s.baseline_gait().name + "', energy " + s.objective_unit() + ", " +
         std::to_string(s.variable_count()) + " variables" + (s.options().optimise_via_points ? " (with every leg's via points)" : "") +
         (s.step_length_variable() >= 0 ? " (with the step length in [" + format_number(s.options().step_length_min) + ", " +
                                              format_number(s.options().step_length_max) + "] m)"
                                        : "") +
         (s.step_length_variable() >= 0 && s.options().min_speed > 0.0 ? ", speed at least " + format_number(s.options().min_speed) + " m/s"
          : std::isfinite(s.max_cycle_time())
              ? std::string(s.cycle_time_fixed() ? ", cycle of " : ", cycle at most ") + format_number(s.max_cycle_time()) + " s"
              : "") +
         (every_leg_order_ ? ", every distinct leg order (swept)" : "") + ", " +
         std::to_string(s.baseline_gait().samples_per_phase) + " samples per phase";
}

std::unique_ptr<optim::Problem> GaitTimingStudyProblem::make_problem() const { return make_gait_timing_problem(setup_); }

std::shared_ptr<const StudyProblem> GaitTimingStudyProblem::with_smoothing(const Smoothing& smoothing) const {
  GaitTimingOptions o = setup_->options();
  o.energy.smoothing = smoothing;
  // The baseline gait keeps the leg order and shifts the setup was built from.
  return std::make_shared<const GaitTimingStudyProblem>(std::make_shared<const GaitTimingSetup>(setup_->lander(), setup_->baseline_gait(), o),
                                                        every_leg_order_);
}

double GaitTimingStudyProblem::exact_objective(const Eigen::VectorXd& x) const {
  return setup_->objective_of(cycle_at(*setup_, x).energy_of(setup_->options().energy.metric).total, x);
}

void GaitTimingStudyProblem::check(const std::string& context) const {
  GaitCycleResult r;
  try {
    r = cycle_at(*setup_, setup_->baseline());
  } catch (const InputError& e) {
    throw InputError(context + ": the baseline gait: " + e.what());
  }
  const double f = setup_->objective_of(r.energy_of(setup_->options().energy.metric).total, setup_->baseline());
  if (!std::isfinite(f)) throw InputError(context + ": the baseline gait gives a non-finite energy");
  const Smoothing& sm = setup_->options().energy.smoothing;
  if (!sm.enabled) return;
  const GaitPeaks peaks = baseline_peaks(*setup_);
  const double peak_speed = peaks.speed, peak_power = peaks.power;
  const auto too_wide = [&](const char* key, double width, double peak, const char* unit) {
    if (width > 0.5 * peak)
      throw InputError(context + ": 'energy.smoothing." + key + "': " + format_number(width) + " " + unit +
                       " is not small against the baseline gait's peak actuator " + (std::string(key) == "power" ? "power " : "speed ") +
                       format_number(peak) + " " + unit + "; use at most " + format_number(0.5 * peak) + " " + unit);
  };
  too_wide("velocity", sm.velocity, peak_speed, "m/s");
  too_wide("power", sm.power, peak_power, "W");
  if (setup_->lander().has_holding_brake()) too_wide("brake", sm.brake, peak_speed, "m/s");
}

PointReport GaitTimingStudyProblem::describe(const Eigen::VectorXd& x) const {
  const GaitTimingSetup& setup = *setup_;
  PointReport rep;
  const auto problem = make_problem();
  for (int i = 0; i < problem->num_variables(); ++i) {
    rep.raw_names.push_back(problem->variable_name(i));
    rep.via.push_back({setup.variable_name(i), setup.variable_unit(i), x(i)});
  }
  const GaitCycleResult r = cycle_at(setup, x);
  const GaitEnergySplit split = gait_energy_split(r, setup.lander(), setup.options().energy.metric);
  rep.via.push_back({"cycle_time", "s", r.duration});
  rep.via.push_back({"energy_per_metre", "J/m", split.total / r.distance});
  rep.via.push_back({"energy", "J", split.total});
  rep.via.push_back({"energy_holding", "J", split.holding});
  rep.via.push_back({"energy_friction", "J", split.friction});
  rep.via.push_back({"energy_motion", "J", split.motion});
  rep.via.push_back({"min_stability_margin", "m", r.min_stability_margin});
  // Active bounds.
  const Eigen::VectorXd lo = problem->lower_bounds(), hi = problem->upper_bounds();
  for (int i = 0; i < problem->num_variables(); ++i) {
    const double span = hi(i) - lo(i), tol = kActiveTolerance * (span > 0 ? span : 1.0);
    const std::string v = setup.variable_name(i) + " = " + format_number(x(i)) + " " + setup.variable_unit(i);
    if (x(i) - lo(i) <= tol) rep.active_bounds.push_back(v + ": at its lower bound " + format_number(lo(i)));
    if (hi(i) - x(i) <= tol) rep.active_bounds.push_back(v + ": at its upper bound " + format_number(hi(i)));
  }
  // Active rows, named by phase, leg and time.
  const double limit = setup.max_cycle_time(x);
  const double off = r.duration - limit, tolerance = kActiveTolerance * limit;
  if (setup.cycle_time_fixed())
    rep.active_constraints.push_back("cycle time " + format_number(r.duration) + " s: " +
                                     (std::abs(off) > tolerance ? "violates its fixed value " : "at its fixed value ") +
                                     format_number(limit) + " s");
  else if (std::isfinite(limit) && -off <= tolerance)
    rep.active_constraints.push_back("cycle time " + format_number(r.duration) + " s: " +
                                     (off > 0.0 ? "violates its limit " : "at its limit ") + format_number(limit) + " s");
  const GaitCycleEvaluator cycle(setup.lander(), setup.decode(x));
  const EnergyOptions& e = setup.options().energy;
  const CycleRowsResult rows = cycle.evaluate_rows(e.metric, e.smoothing, setup.layout(), false);
  const std::vector<std::string> legs = setup.leg_names();
  for (std::size_t k = 0; k < setup.layout().rows.size(); ++k) {
    const CycleRow& row = setup.layout().rows[k];
    const double v = rows.values(static_cast<Eigen::Index>(k)), b = setup.row_bounds(row).lower;
    if (v - b > kActiveTolerance * setup.row_scales()[k]) continue;
    rep.active_constraints.push_back(setup.layout().row_what(static_cast<int>(k), legs) + " in phase '" +
                                     r.phases[static_cast<std::size_t>(row.phase)].name + "' at t = " +
                                     format_number(rows.times(static_cast<Eigen::Index>(k))) + " s: " + format_number(v) +
                                     (v < b ? " (violates its bound " : " (at its bound ") + format_number(b) + ")");
  }
  return rep;
}

double GaitTimingStudyProblem::write_solution(const std::filesystem::path& file, const Eigen::VectorXd& x) const {
  const GaitCycleResult r = cycle_at(*setup_, x);
  write_file_atomically(file.string(), gait_series_csv(r));
  return setup_->objective_of(r.energy_of(setup_->options().energy.metric).total, x);
}

std::shared_ptr<const StudyProblemType> gait_timing_study_problem_type() { return std::make_shared<const GaitTimingType>(); }

}  // namespace landergait::problems
