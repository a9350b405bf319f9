#include "landergait/problems/gait_timing_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/optim/constraint_set.hpp"
#include "landergait/optim/cost_term.hpp"

namespace landergait::problems {

namespace {

/// Sideways side of a leg's home foot: +1 left (W +y), -1 right.
double leg_side(const LanderModel& lander, LegNumber leg) {
  const LegModel& model = lander.legs[static_cast<std::size_t>(leg.index())];
  const LegBase<double> b = leg_base(model, BodyPose<double>(), lander.gravity_world);
  return (b.origin + b.rotation * model.home_foot).y() >= 0.0 ? 1.0 : -1.0;
}

std::string phase_label(const GaitSpec& g, const std::vector<std::string>& legs, int phase) {
  const int step = phase / 2;
  if (phase % 2 == 0) return "shift " + std::to_string(step + 1);
  return "swing " + std::to_string(step + 1) + " (" + legs[static_cast<std::size_t>(g.steps[static_cast<std::size_t>(step)].leg.index())] + ")";
}

std::string phase_key(int phase) { return std::string(phase % 2 ? "swing_" : "shift_") + std::to_string(phase / 2 + 1); }

}  // namespace

GaitTimingSetup::GaitTimingSetup(const LanderModel& lander, const GaitSpec& gait, GaitTimingOptions options)
    : lander_(lander), options_(std::move(options)), baseline_(gait) {
  const GaitTimingOptions& o = options_;
  auto bad = [](const std::string& key, const std::string& what) { throw InputError("gait timing problem: '" + key + "': " + what); };
  auto range = [&](const std::string& key, double lo, double hi) {
    if (!(lo > 0.0 && lo < hi && std::isfinite(hi)))
      bad(key, "need 0 < min < max, got [" + format_number(lo) + ", " + format_number(hi) + "] s");
  };
  range("shift_duration_bounds", o.shift_duration_min, o.shift_duration_max);
  range("swing_duration_bounds", o.swing_duration_min, o.swing_duration_max);
  const double d = o.baseline_phase_duration;
  if (!(d >= o.shift_duration_min && d <= o.shift_duration_max && d >= o.swing_duration_min && d <= o.swing_duration_max))
    bad("baseline_phase_duration", "must lie inside both the shift and the swing duration bounds, got " + format_number(d) + " s");
  if (!(o.shift_forward_range >= 0.0) || !(o.shift_sideways_range >= 0.0)) bad("shift_range", "must not be negative");
  if (!(o.via_time_gap > 0.0 && o.via_time_gap < 0.5)) bad("via_time_gap", "must lie in (0, 0.5), got " + format_number(o.via_time_gap));
  if (!(o.via_height_max > 0.0)) bad("via_height_max", "must be positive, got " + format_number(o.via_height_max) + " m");
  if (!(o.max_cycle_time >= 0.0)) bad("max_cycle_time", "must not be negative (0: no limit), got " + format_number(o.max_cycle_time) + " s");
  if (!(o.min_speed >= 0.0)) bad("min_speed", "must not be negative (0: no limit), got " + format_number(o.min_speed) + " m/s");
  if (o.max_cycle_time > 0.0 && o.min_speed > 0.0) bad("max_cycle_time", "give max_cycle_time or min_speed, not both");
  if (!(o.cycle_time >= 0.0) || !std::isfinite(o.cycle_time))
    bad("cycle_time", "must be a positive time (0: free), got " + format_number(o.cycle_time) + " s");
  if (o.cycle_time > 0.0 && (o.max_cycle_time > 0.0 || o.min_speed > 0.0))
    bad("cycle_time", "a fixed cycle time excludes max_cycle_time and min_speed: give one of the three");
  if (!(o.min_stability_margin >= 0.0)) bad("min_stability_margin", "must not be negative, got " + format_number(o.min_stability_margin) + " m");
  if (!(o.min_normal_force >= 0.0)) bad("min_normal_force", "must not be negative, got " + format_number(o.min_normal_force) + " N");
  if (!std::isfinite(o.min_friction_margin)) bad("min_friction_margin", "must be finite");
  if (!(o.stroke_margin >= 0.0) || !(o.angle_margin >= 0.0)) bad("margins", "stroke and angle margins must not be negative");
  if (!(o.clearance >= 0.0)) bad("clearance", "must not be negative, got " + format_number(o.clearance) + " m");
  if (o.samples_per_phase != 0 && (o.samples_per_phase < 2 || o.samples_per_phase > 1000))
    bad("samples_per_phase", "must be 0 (the gait's) or 2..1000, got " + std::to_string(o.samples_per_phase));
  const std::string step_bounds = "[" + format_number(o.step_length_min) + ", " + format_number(o.step_length_max) + "] m";
  if (o.optimise_step_length) {
    if (!(o.step_length_min > 0.0 && o.step_length_min < o.step_length_max && std::isfinite(o.step_length_max)))
      bad("step_length_bounds", "need 0 < min < max, got " + step_bounds);
    if (!(gait.step_length >= o.step_length_min && gait.step_length <= o.step_length_max))
      bad("step_length_bounds", step_bounds + " must hold the gait's step_length " + format_number(gait.step_length) + " m (the baseline's)");
  } else if (o.step_length_min != 0.0 || o.step_length_max != 0.0) {
    bad("step_length_bounds", "given (" + step_bounds + ") but the step length is not a variable (optimise_step_length: true)");
  }

  // The baseline: the gait's order, shifts and via points; equal phases.
  if (o.samples_per_phase) baseline_.samples_per_phase = o.samples_per_phase;
  for (GaitStep& s : baseline_.steps) {
    s.shift_duration = s.swing_duration = d;
    if (o.optimise_via_points && !s.own_via_points) {  // every leg its own via points
      s.own_via_points = true;
      s.via_points = baseline_.swing_via_points;
    }
  }
  if (o.optimise_via_points) baseline_.swing_via_points.clear();
  evaluator_ = std::make_shared<const GaitCycleEvaluator>(lander_, baseline_);
  lander_ = evaluator_->lander();  // with the gait's gravity

  CycleRowOptions ro;
  ro.clearance_height = o.clearance;
  ro.conditioning = o.conditioning;
  ro.leg_margins.clear();
  for (int m = 0; m < kMarginsPerSample; ++m) {
    if (m >= kForceMargin && m < kPowerMargin && !o.force_limits) continue;
    if (m >= kPowerMargin && m < kHookeMargin && !o.power_limits) continue;
    ro.leg_margins.push_back(m);
  }
  layout_ = evaluator_->row_layout(ro);

  // Variables.
  const Eigen::VectorXd theta = gait_parameters(baseline_);
  const std::vector<std::string> names = gait_parameter_names(baseline_);
  const auto index_of = [&](const std::string& n) {
    const auto at = std::find(names.begin(), names.end(), n);
    if (at == names.end()) throw InputError("gait timing problem: no gait parameter '" + n + "'");
    return static_cast<int>(at - names.begin());
  };
  const auto add = [&](GaitVariableSet& set, const std::string& component, const std::string& unit, const std::string& parameter,
                       optim::Bounds b) {
    set.components.push_back(component);
    set.units.push_back(unit);
    set.parameters.push_back(index_of(parameter));
    set.bounds.push_back(b);
  };
  GaitVariableSet shift_d{"shift_durations", {}, {}, {}, {}}, swing_d{"swing_durations", {}, {}, {}, {}}, shifts{"shifts", {}, {}, {}, {}};
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    add(shift_d, "shift_duration" + n, "s", "shift_duration" + n, optim::Bounds::between(o.shift_duration_min, o.shift_duration_max));
    add(swing_d, "swing_duration" + n, "s", "swing_duration" + n, optim::Bounds::between(o.swing_duration_min, o.swing_duration_max));
  }
  for (const std::string& n : {std::string("start_forward"), std::string("shift_forward1"), std::string("shift_forward2"), std::string("shift_forward3")}) {
    const double v = theta(index_of(n));
    add(shifts, n, "m", n, optim::Bounds::between(v - o.shift_forward_range, v + o.shift_forward_range));
  }
  for (const std::string& n : {std::string("start_sideways"), std::string("shift_sideways1"), std::string("shift_sideways2"), std::string("shift_sideways3")}) {
    const double v = theta(index_of(n));
    add(shifts, n, "m", n, optim::Bounds::between(v - o.shift_sideways_range, v + o.shift_sideways_range));
  }
  sets_ = {shift_d, swing_d, shifts};
  if (o.optimise_step_length) {
    GaitVariableSet step{"step_length", {}, {}, {}, {}};
    add(step, "step_length", "m", "step_length", optim::Bounds::between(o.step_length_min, o.step_length_max));
    step_length_variable_ = static_cast<int>(shift_d.components.size() + swing_d.components.size() + shifts.components.size());
    step_length_parameter_ = index_of("step_length");
    sets_.push_back(step);
  }
  if (o.optimise_via_points)
    for (int k = 0; k < 4; ++k) {
      const GaitStep& s = baseline_.steps[static_cast<std::size_t>(k)];
      GaitVariableSet v{"via_points.leg_" + to_string(s.leg), {}, {}, {}, {}};
      const std::string step = "step" + std::to_string(k + 1) + "_";
      const std::size_t K = s.via_points.size();
      for (std::size_t i = 0; i < K; ++i) {
        // Disjoint time bounds (half-way to the neighbours, less half a gap) keep every candidate's via times ordered.
        const double before = i == 0 ? 0.0 : s.via_points[i - 1].time_fraction, t = s.via_points[i].time_fraction;
        const double after = i + 1 == K ? 1.0 : s.via_points[i + 1].time_fraction;
        const double lo = i == 0 ? o.via_time_gap : (before + t) / 2 + o.via_time_gap / 2;
        const double hi = i + 1 == K ? 1.0 - o.via_time_gap : (t + after) / 2 - o.via_time_gap / 2;
        if (!(lo < t && t < hi))
          bad("via_time_gap", "leaves no room for via point " + std::to_string(i + 1) + " of step " + std::to_string(k + 1) + " at time " + format_number(t));
        add(v, "time" + std::to_string(i + 1), "1", step + "via_time" + std::to_string(i + 1), optim::Bounds::between(lo, hi));
      }
      for (std::size_t i = 0; i < K; ++i)
        add(v, "forward" + std::to_string(i + 1), "1", step + "via_forward" + std::to_string(i + 1), optim::Bounds::between(0.0, 1.0));
      for (std::size_t i = 0; i < K; ++i)
        add(v, "height" + std::to_string(i + 1), "m", step + "via_height" + std::to_string(i + 1), optim::Bounds::between(0.0, o.via_height_max));
      if (K) sets_.push_back(v);
    }
  wanted_.assign(static_cast<std::size_t>(theta.size()), false);
  for (const auto& s : sets_) {
    variable_count_ += static_cast<int>(s.components.size());
    for (int p : s.parameters) wanted_[static_cast<std::size_t>(p)] = true;
  }

  // Distance per cycle and the cycle-time limit.
  const GaitCycleResult base = evaluator_->evaluate();  // checks the baseline (workspace, ground, stability)
  distance_ = base.distance;
  max_cycle_time_ = o.cycle_time > 0.0     ? o.cycle_time
                    : o.max_cycle_time > 0.0 ? o.max_cycle_time
                    : o.min_speed > 0.0      ? distance_ / o.min_speed
                                             : optim::kInfinity;
  const std::string limit_key = o.cycle_time > 0.0 ? "cycle_time" : o.min_speed > 0.0 ? "min_speed" : "max_cycle_time";
  // With min_speed the longest step allows the longest cycle.
  const double longest_limit = o.min_speed > 0.0 && o.optimise_step_length ? max_cycle_time_ * o.step_length_max / baseline_.step_length
                                                                           : max_cycle_time_;
  if (longest_limit < 4 * (o.shift_duration_min + o.swing_duration_min))
    bad(limit_key, "the cycle time " + std::string(o.cycle_time > 0.0 ? "" : "limit ") + format_number(longest_limit) +
                       " s is below the shortest cycle the duration bounds allow (" +
                       format_number(4 * (o.shift_duration_min + o.swing_duration_min)) + " s)");
  if (o.cycle_time > 4 * (o.shift_duration_max + o.swing_duration_max))
    bad(limit_key, "the cycle time " + format_number(o.cycle_time) + " s is above the longest cycle the duration bounds allow (" +
                       format_number(4 * (o.shift_duration_max + o.swing_duration_max)) + " s)");

  // Row scales: the largest |value| of each kind (and margin) on the baseline, with a floor.
  const CycleRowsResult rows = evaluator_->evaluate_rows(o.energy.metric, o.energy.smoothing, layout_, false);
  std::map<std::pair<int, int>, double> largest;
  for (std::size_t r = 0; r < layout_.rows.size(); ++r) {
    const CycleRow& row = layout_.rows[r];
    const auto key = std::make_pair(static_cast<int>(row.kind), row.kind == CycleRowKind::LegMargin ? row.index : 0);
    largest[key] = std::max(largest[key], std::abs(rows.values(static_cast<Eigen::Index>(r))));
  }
  for (const CycleRow& row : layout_.rows) {
    const auto key = std::make_pair(static_cast<int>(row.kind), row.kind == CycleRowKind::LegMargin ? row.index : 0);
    const double v = largest[key];
    row_scales_.push_back(std::isfinite(v) && v > 1e-9 ? v : 1.0);
  }
}

std::vector<std::string> GaitTimingSetup::leg_names() const {
  std::vector<std::string> n;
  for (const auto& l : lander_.legs) n.push_back(l.name);
  return n;
}

std::vector<optim::VariableSet> GaitTimingSetup::variable_sets() const {
  std::vector<optim::VariableSet> out;
  const Eigen::VectorXd theta = gait_parameters(baseline_);
  for (const auto& s : sets_) {
    Eigen::VectorXd start(static_cast<Eigen::Index>(s.parameters.size()));
    for (std::size_t i = 0; i < s.parameters.size(); ++i) start(static_cast<Eigen::Index>(i)) = theta(s.parameters[i]);
    out.emplace_back(s.name, s.components, s.bounds, start);
  }
  return out;
}

Eigen::VectorXd GaitTimingSetup::baseline() const {
  const Eigen::VectorXd theta = gait_parameters(baseline_);
  Eigen::VectorXd x(variable_count_);
  int i = 0;
  for (const auto& s : sets_)
    for (int p : s.parameters) x(i++) = theta(p);
  return x;
}

Eigen::VectorXd GaitTimingSetup::parameters(const Eigen::VectorXd& x) const {
  if (x.size() != variable_count_)
    throw InputError("gait timing problem: expected " + std::to_string(variable_count_) + " variables, got " + std::to_string(x.size()));
  Eigen::VectorXd theta = gait_parameters(baseline_);
  int i = 0;
  for (const auto& s : sets_)
    for (int p : s.parameters) theta(p) = x(i++);
  return theta;
}

GaitSpec GaitTimingSetup::decode(const Eigen::VectorXd& x) const { return with_gait_parameters(baseline_, parameters(x)); }

std::string GaitTimingSetup::variable_name(int index) const {
  int at = 0;
  for (const auto& s : sets_) {
    const int n = static_cast<int>(s.components.size());
    if (index < at + n) {
      const std::string& c = s.components[static_cast<std::size_t>(index - at)];
      return s.name.rfind("via_points", 0) == 0 ? s.name + "." + c : c;
    }
    at += n;
  }
  return "x" + std::to_string(index);
}

std::string GaitTimingSetup::variable_unit(int index) const {
  int at = 0;
  for (const auto& s : sets_) {
    const int n = static_cast<int>(s.components.size());
    if (index < at + n) return s.units[static_cast<std::size_t>(index - at)];
    at += n;
  }
  return "";
}

double GaitTimingSetup::distance(const Eigen::VectorXd& x) const {
  // The cycle's body path is linear in the step length (the closing shift ends one step on): so is its length.
  return step_length_variable_ < 0 ? distance_ : distance_ * x(step_length_variable_) / baseline_.step_length;
}

double GaitTimingSetup::max_cycle_time(const Eigen::VectorXd& x) const {
  return options_.min_speed > 0.0 && step_length_variable_ >= 0 ? distance(x) / options_.min_speed : max_cycle_time_;
}

double GaitTimingSetup::objective_of(double e, const Eigen::VectorXd& x) const {
  return options_.objective == GaitObjective::PerMetre ? e / distance(x) : e;
}

Eigen::VectorXd GaitTimingSetup::objective_gradient(double e, const Eigen::VectorXd& de, const Eigen::VectorXd& x) const {
  if (options_.objective == GaitObjective::PerCycle) return de;
  // J = E / d with d proportional to the step length L: dJ/dL = (dE/dL - E / L) / d.
  const double d = distance(x);
  Eigen::VectorXd g = de / d;
  if (step_length_variable_ >= 0) {
    g(step_length_parameter_) -= e / x(step_length_variable_) / d;
  }
  return g;
}

optim::Bounds GaitTimingSetup::row_bounds(const CycleRow& row) const {
  const GaitTimingOptions& o = options_;
  switch (row.kind) {
    case CycleRowKind::SupportEdge: return optim::Bounds::at_least(o.min_stability_margin);
    case CycleRowKind::NormalForce: return optim::Bounds::at_least(o.min_normal_force);
    case CycleRowKind::FrictionMargin: return optim::Bounds::at_least(o.min_friction_margin);
    case CycleRowKind::LegMargin:
      if (row.index < kForceMargin) return optim::Bounds::at_least(o.stroke_margin);
      if (row.index < kHookeMargin) return optim::Bounds::at_least(0.0);
      return optim::Bounds::at_least(o.angle_margin);
    case CycleRowKind::Conditioning: return optim::Bounds::at_least(0.0);
    case CycleRowKind::Clearance: return optim::Bounds::at_least(0.0);
  }
  return optim::Bounds::free();
}

namespace {

/// One evaluation per point, shared by the cost and the constraints of one
/// problem instance. Values first; derivatives (about 80 times dearer) only
/// when a solver asks for them at that point.
struct GaitCache {
  explicit GaitCache(std::shared_ptr<const GaitTimingSetup> s) : setup(std::move(s)) {}
  std::shared_ptr<const GaitTimingSetup> setup;
  Eigen::VectorXd x;
  bool has_derivatives = false;
  CycleRowsResult rows;
  void at(const Eigen::VectorXd& point, bool derivatives) {
    if (x.size() == point.size() && x == point && (has_derivatives || !derivatives)) return;
    const GaitCycleEvaluator cycle(setup->lander(), setup->decode(point));
    const EnergyOptions& e = setup->options().energy;
    rows = cycle.evaluate_rows(e.metric, e.smoothing, setup->layout(), derivatives, &setup->wanted_parameters());
    x.resize(0);  // invalid until checked
    if (!std::isfinite(rows.energy)) throw InputError("gait timing problem: the cycle's energy is not finite at this point");
    for (Eigen::Index r = 0; r < rows.values.size(); ++r)
      if (!std::isfinite(rows.values(r)))
        throw InputError("gait timing problem: " + setup->layout().row_what(static_cast<int>(r), setup->leg_names()) + " at t = " +
                         format_number(rows.times(r)) + " s is not finite (a pose outside the model)");
    x = point;
    has_derivatives = derivatives;
  }
};

class EnergyCost : public optim::CostTerm {
 public:
  explicit EnergyCost(std::shared_ptr<GaitCache> c) : CostTerm("energy"), cache_(std::move(c)) {}
  double value(const optim::VariableValues& x) const override {
    cache_->at(x.flat(), false);
    return cache_->setup->objective_of(cache_->rows.energy, x.flat());
  }
  bool fill_gradient_block(const std::string& set, const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    cache_->at(x.flat(), true);
    const Eigen::VectorXd dJ = cache_->setup->objective_gradient(cache_->rows.energy, cache_->rows.energy_gradient, x.flat());
    for (const auto& s : cache_->setup->sets())
      if (s.name == set)
        for (std::size_t i = 0; i < s.parameters.size(); ++i) g(static_cast<Eigen::Index>(i)) = dJ(s.parameters[i]);
    return true;
  }

 private:
  std::shared_ptr<GaitCache> cache_;
};

/// The cycle time: the sum of all eight durations, at most T (or exactly T).
/// With min_speed and a variable step length the limit moves with the
/// step: the row is T - L / (min_speed L0 / d0) (seconds per metre of step, `per_step`), at most 0.
class CycleTime : public optim::ConstraintSet {
 public:
  CycleTime(optim::Bounds bounds, double nominal, double per_step = 0.0)
      : ConstraintSet("cycle_time", {bounds}, {per_step != 0.0 ? "T - distance / min_speed" : "T"}), per_step_(per_step) {
    set_row_scales({nominal});
  }
  void evaluate(const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g(0) = x.at("shift_durations").sum() + x.at("swing_durations").sum();
    if (per_step_ != 0.0) g(0) -= per_step_ * x.at("step_length")(0);
  }
  bool fill_jacobian_block(const std::string& set, const optim::VariableValues&, Eigen::Ref<Eigen::MatrixXd> b) const override {
    if (set == "step_length") b.setConstant(-per_step_);
    else b.setOnes();
    return true;
  }
  bool depends_on(const std::string& set) const override {
    return set == "shift_durations" || set == "swing_durations" || (set == "step_length" && per_step_ != 0.0);
  }

 private:
  double per_step_;
};

/// Sampled rows of the cycle layout (a subset, in layout order).
class CycleRows : public optim::ConstraintSet {
 public:
  struct Entry {
    int row, col, phase, local_row, local_col;
  };
  CycleRows(std::string name, std::shared_ptr<GaitCache> c, std::vector<int> rows, std::vector<optim::Bounds> bounds,
            std::vector<std::string> names, std::vector<double> scales)
      : ConstraintSet(std::move(name), std::move(bounds), std::move(names)), cache_(std::move(c)), rows_(std::move(rows)) {
    set_row_scales(std::move(scales));
    const GaitTimingSetup& setup = *cache_->setup;
    const CycleRowLayout& layout = setup.layout();
    for (const auto& s : setup.sets()) {
      std::vector<Entry>& e = entries_[s.name];
      for (std::size_t i = 0; i < rows_.size(); ++i) {
        const CycleRow& row = layout.rows[static_cast<std::size_t>(rows_[i])];
        const CyclePhaseRows& ph = layout.phases[static_cast<std::size_t>(row.phase)];
        for (std::size_t c = 0; c < s.parameters.size(); ++c) {
          const auto at = std::find(ph.parameters.begin(), ph.parameters.end(), s.parameters[c]);
          if (at == ph.parameters.end()) continue;
          e.push_back({static_cast<int>(i), static_cast<int>(c), row.phase, rows_[i] - ph.first_row, static_cast<int>(at - ph.parameters.begin())});
        }
      }
    }
  }
  bool screenable() const override { return true; }
  void evaluate(const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    cache_->at(x.flat(), false);
    for (std::size_t i = 0; i < rows_.size(); ++i) g(static_cast<Eigen::Index>(i)) = cache_->rows.values(rows_[i]);
  }
  bool depends_on(const std::string& set) const override {
    const auto at = entries_.find(set);
    return at != entries_.end() && !at->second.empty();
  }
  std::optional<optim::SparsityPattern> jacobian_pattern(const std::string& set) const override {
    optim::SparsityPattern p;
    for (const Entry& e : entries_.at(set)) p.push_back({e.row, e.col});
    return p;
  }
  bool fill_jacobian_block(const std::string& set, const optim::VariableValues& x, Eigen::Ref<Eigen::MatrixXd> b) const override {
    cache_->at(x.flat(), true);
    for (const Entry& e : entries_.at(set))
      b(e.row, e.col) = cache_->rows.phase_jacobians[static_cast<std::size_t>(e.phase)](e.local_row, e.local_col);
    return true;
  }

 private:
  std::shared_ptr<GaitCache> cache_;
  std::vector<int> rows_;
  std::map<std::string, std::vector<Entry>> entries_;
};

}  // namespace

std::unique_ptr<optim::Problem> make_gait_timing_problem(std::shared_ptr<const GaitTimingSetup> setup) {
  auto problem = std::make_unique<optim::Problem>("gait_timing");
  for (auto& s : setup->variable_sets()) problem->add_variable_set(std::move(s));
  auto cache = std::make_shared<GaitCache>(setup);
  problem->add_cost_term(std::make_unique<EnergyCost>(cache));
  const GaitSpec& g = setup->baseline_gait();
  double base_cycle = 0.0;
  for (const GaitStep& s : g.steps) base_cycle += s.shift_duration + s.swing_duration;
  const GaitTimingOptions& o = setup->options();
  if (o.min_speed > 0.0 && setup->step_length_variable() >= 0)
    problem->add_constraint_set(std::make_unique<CycleTime>(optim::Bounds::at_most(0.0), base_cycle,
                                                            setup->distance() / g.step_length / o.min_speed));
  else if (std::isfinite(setup->max_cycle_time()))
    problem->add_constraint_set(std::make_unique<CycleTime>(
        setup->cycle_time_fixed() ? optim::Bounds::equal_to(setup->max_cycle_time()) : optim::Bounds::at_most(setup->max_cycle_time()), base_cycle));
  const CycleRowLayout& layout = setup->layout();
  const std::vector<std::string> legs = setup->leg_names();
  // Rows grouped into the named sets.
  std::map<std::string, std::vector<int>> groups;
  std::vector<std::string> order;
  for (std::size_t r = 0; r < layout.rows.size(); ++r) {
    const CycleRow& row = layout.rows[r];
    std::string set;
    switch (row.kind) {
      case CycleRowKind::SupportEdge: set = "stability." + phase_key(row.phase); break;
      case CycleRowKind::NormalForce:
      case CycleRowKind::FrictionMargin: set = "contact"; break;
      case CycleRowKind::LegMargin:
      case CycleRowKind::Conditioning: set = "leg_limits"; break;
      case CycleRowKind::Clearance: set = "clearance"; break;
    }
    if (!groups.count(set)) order.push_back(set);
    groups[set].push_back(static_cast<int>(r));
  }
  for (const std::string& set : order) {
    const std::vector<int>& rows = groups[set];
    std::vector<optim::Bounds> bounds;
    std::vector<std::string> names;
    std::vector<double> scales;
    for (int r : rows) {
      const CycleRow& row = layout.rows[static_cast<std::size_t>(r)];
      bounds.push_back(setup->row_bounds(row));
      names.push_back(layout.row_what(r, legs) + " @" + phase_key(row.phase) + ":" + std::to_string(row.sample));
      scales.push_back(setup->row_scales()[static_cast<std::size_t>(r)]);
    }
    problem->add_constraint_set(std::make_unique<CycleRows>(set, cache, rows, std::move(bounds), std::move(names), std::move(scales)));
  }
  const CycleRowsResult base = setup->baseline_evaluator().evaluate_rows(setup->options().energy.metric, setup->options().energy.smoothing, layout, false);
  problem->set_objective_scale(std::max(std::abs(setup->objective_of(base.energy, setup->baseline())), 1e-6));
  return problem;
}

GaitPeaks baseline_peaks(const GaitTimingSetup& setup) {
  GaitPeaks peaks;
  const GaitCycleResult r = GaitCycleEvaluator(setup.lander(), setup.decode(setup.baseline())).evaluate();
  for (const CycleSample& s : r.samples)
    for (std::size_t i = 0; i < kLegCount; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        peaks.speed = std::max(peaks.speed, std::abs(s.lander.legs[i].kinematics.struts[j].extension_rate));
        peaks.power = std::max(peaks.power, std::abs(s.terms[i].actuators[j].power));
      }
  return peaks;
}

GaitTimingOptions with_scaled_smoothing(const GaitTimingSetup& setup) {
  GaitTimingOptions o = setup.options();
  const GaitPeaks peaks = baseline_peaks(setup);
  if (peaks.speed > 0.0) o.energy.smoothing.velocity = kDefaultGaitVelocitySmoothing * peaks.speed;
  if (peaks.speed > 0.0) o.energy.smoothing.brake = kDefaultGaitBrakeSmoothing * peaks.speed;
  if (peaks.power > 0.0) o.energy.smoothing.power = kDefaultGaitPowerSmoothing * peaks.power;
  return o;
}

GaitEnergySplit gait_energy_split(const GaitCycleResult& r, const LanderModel& lander, EnergyMetric metric) {
  GaitEnergySplit s;
  s.total = r.energy_of(metric).total;
  for (const CyclePhase& p : r.phases) {
    const int n = p.last_sample - p.first_sample;
    const double h = (p.end - p.start) / n;
    for (int k = 0; k <= n; ++k) {
      const CycleSample& cs = r.samples[static_cast<std::size_t>(p.first_sample + k)];
      const double w = (k == 0 || k == n ? 0.5 : 1.0) * h;
      for (std::size_t i = 0; i < kLegCount; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
          const ActuatorSample<double>& a = cs.terms[i].actuators[j];
          if (metric == EnergyMetric::Electrical) s.holding += w * lander.legs[i].struts[j].actuator.drive.resistance * a.current * a.current;
          s.friction += w * std::abs(a.friction * cs.lander.legs[i].kinematics.struts[j].extension_rate);
        }
    }
  }
  s.motion = s.total - s.holding - s.friction;
  return s;
}

GaitViolation most_violated(const GaitTimingSetup& setup, const Eigen::VectorXd& x) {
  GaitViolation v;
  const auto consider = [&](double amount, double scale, const std::string& what) {
    if (amount > 0.0 && amount / scale > v.scaled) {
      v.any = true;
      v.amount = amount;
      v.scaled = amount / scale;
      v.what = what;
    }
  };
  // Variable bounds.
  int i = 0;
  for (const auto& s : setup.sets())
    for (std::size_t c = 0; c < s.components.size(); ++c, ++i) {
      const optim::Bounds& b = s.bounds[c];
      const double scale = b.is_finite() && b.upper > b.lower ? b.upper - b.lower : 1.0;
      const std::string name = setup.variable_name(i) + " = " + format_number(x(i)) + " " + s.units[c];
      consider(b.lower - x(i), scale, name + " below its lower bound " + format_number(b.lower));
      consider(x(i) - b.upper, scale, name + " above its upper bound " + format_number(b.upper));
    }
  const GaitSpec g = setup.decode(x);
  double T = 0.0;
  for (const GaitStep& s : g.steps) T += s.shift_duration + s.swing_duration;
  const double limit = setup.max_cycle_time(x);
  consider(T - limit, limit,
           "cycle time " + format_number(T) + " s above its " + (setup.cycle_time_fixed() ? "fixed value " : "limit ") +
               format_number(limit) + " s");
  if (setup.cycle_time_fixed())
    consider(limit - T, limit, "cycle time " + format_number(T) + " s below its fixed value " + format_number(limit) + " s");
  const GaitCycleEvaluator cycle(setup.lander(), g);
  const EnergyOptions& e = setup.options().energy;
  const CycleRowsResult rows = cycle.evaluate_rows(e.metric, e.smoothing, setup.layout(), false);
  const std::vector<std::string> legs = setup.leg_names();
  for (std::size_t r = 0; r < setup.layout().rows.size(); ++r) {
    const CycleRow& row = setup.layout().rows[r];
    const optim::Bounds b = setup.row_bounds(row);
    const double value = rows.values(static_cast<Eigen::Index>(r));
    const std::string what = setup.layout().row_what(static_cast<int>(r), legs) + " in phase '" + phase_label(g, legs, row.phase) +
                             "' at t = " + format_number(rows.times(static_cast<Eigen::Index>(r))) + " s: " + format_number(value);
    if (!std::isfinite(value)) {
      consider(std::numeric_limits<double>::max(), 1.0, what + " (not finite)");
      continue;
    }
    consider(b.lower - value, setup.row_scales()[r], what + ", below its bound " + format_number(b.lower));
  }
  return v;
}

std::vector<std::array<LegNumber, 4>> distinct_crawl_orders(LegNumber first_leg) {
  std::array<int, 3> rest{};  // leg numbers, in increasing order for next_permutation
  int n = 0;
  for (const LegNumber l : all_legs())
    if (l != first_leg) rest[static_cast<std::size_t>(n++)] = l.number();
  std::vector<std::array<LegNumber, 4>> out;
  do out.push_back({{first_leg, LegNumber(rest[0]), LegNumber(rest[1]), LegNumber(rest[2])}});
  while (std::next_permutation(rest.begin(), rest.end()));
  return out;
}

GaitSpec with_leg_order(const GaitSpec& gait, const LanderModel& lander, const std::array<LegNumber, 4>& order) {
  GaitSpec g = gait;
  double a = std::abs(gait.start_sideways), y = gait.start_sideways;
  for (const GaitStep& s : gait.steps) a = std::max(a, std::abs(y += s.shift_sideways));
  std::array<double, 4> place{};
  for (std::size_t k = 0; k < 4; ++k) place[k] = -leg_side(lander, order[k]) * a;
  g.start_sideways = place[3];
  double previous = g.start_sideways;
  for (std::size_t k = 0; k < 4; ++k) {
    GaitStep& s = g.steps[k];
    // Keep a step's own via points with its leg.
    const auto from = std::find_if(gait.steps.begin(), gait.steps.end(), [&](const GaitStep& t) { return t.leg == order[k]; });
    s = *from;
    s.shift_forward = gait.step_length / 4;
    s.shift_sideways = place[k] - previous;
    previous = place[k];
  }
  g.name = gait.name + " (order " + to_string(order[0]) + to_string(order[1]) + to_string(order[2]) + to_string(order[3]) + ")";
  validate_gait(g, lander);
  return g;
}

}  // namespace landergait::problems
