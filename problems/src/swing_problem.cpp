#include "landergait/problems/swing_problem.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <numeric>
#include <sstream>

#include "landergait/common/input_error.hpp"
#include "landergait/optim/constraint_set.hpp"
#include "landergait/optim/cost_term.hpp"
#include "landergait/common/format.hpp"

namespace landergait::problems {

namespace {


double min_jerk_slope(double u) { return 30.0 * u * u * (1.0 - u) * (1.0 - u); }

/// The paper's via points scaled to `duration`, or K points sampled from it.
std::vector<FootViaPoint<double>> default_start(const SwingProblemOptions& o) {
  if (o.via_points == 3) return paper_swing_via_points<double>(o.duration);
  const FootPath<double> paper(o.duration, Vec3(o.step_length, 0.0, 0.0), paper_swing_via_points<double>(o.duration));
  std::vector<FootViaPoint<double>> v;
  for (int k = 1; k <= o.via_points; ++k) {
    FootViaPoint<double> p;
    p.time = o.duration * k / (o.via_points + 1);
    p.forward = o.step_length * minimum_jerk_progress(p.time / o.duration);
    p.height = paper.evaluate(p.time).position.z();
    v.push_back(p);
  }
  return v;
}

/// Evenly spaced sample indices, or all of them.
std::vector<int> spread_samples(int samples, int wanted) {
  std::vector<int> v;
  const int every = wanted <= 1 || wanted >= samples ? samples : wanted;  // 1 is rejected by the caller
  for (int k = 0; k < every && samples >= 2; ++k)
    v.push_back(every == samples ? k : static_cast<int>(std::lround(static_cast<double>(k) * (samples - 1) / (every - 1))));
  return v;
}

}  // namespace

SwingSetup::SwingSetup(const LanderModel& lander, SwingProblemOptions options)
    : lander_(lander), options_(std::move(options)),
      limit_samples_(spread_samples(options_.samples, options_.limit_samples)),
      evaluator_(lander_, options_.leg,
                 [&] {
                   EnergyOptions e = options_.energy;
                   e.gradient = true;
                   e.margin_jacobian = true;
                   e.jacobian_samples = limit_samples_;
                   return e;
                 }()),
      frame_(step_frame(lander_, options_.leg)) {
  const SwingProblemOptions& o = options_;
  auto bad = [](const std::string& key, const std::string& what) { throw InputError("swing problem: '" + key + "': " + what); };
  if (o.via_points < 1 || o.via_points > 20) bad("via_points", "must be 1..20, got " + std::to_string(o.via_points));
  if (!(o.duration > 0.0) || !std::isfinite(o.duration)) bad("duration", "must be positive, got " + format_number(o.duration) + " s");
  if (o.optimise_duration && !(o.duration_min > 0.0 && o.duration_min <= o.duration && o.duration <= o.duration_max))
    bad("duration_bounds", "need 0 < min <= duration <= max, got [" + format_number(o.duration_min) + ", " + format_number(o.duration_max) + "] s");
  if (!(o.step_length > 0.0) || !std::isfinite(o.step_length)) bad("step_length", "must be positive, got " + format_number(o.step_length) + " m");
  if (o.samples < 3) bad("samples", "must be at least 3, got " + std::to_string(o.samples));
  if (!(o.min_time_gap > 0.0 && o.min_time_gap * (o.via_points + 1) < 1.0))
    bad("min_time_gap", "must lie in (0, 1/(K+1)) of the duration, got " + format_number(o.min_time_gap));
  if (!(o.max_height > 0.0)) bad("max_height", "must be positive, got " + format_number(o.max_height) + " m");
  if (!(o.clearance >= 0.0)) bad("clearance", "must not be negative, got " + format_number(o.clearance) + " m");
  if (!(o.stroke_margin >= 0.0) || !(o.angle_margin >= 0.0)) bad("margins", "stroke and angle margins must not be negative");
  if (o.limit_samples == 1 || o.limit_samples < 0) bad("limit_samples", "must be 0 (every sample) or at least 2, got " + std::to_string(o.limit_samples));
  for (std::size_t i = 0; i < o.ground.obstacles().size(); ++i) {
    const Obstacle& ob = o.ground.obstacles()[i];
    if (!(ob.x.front() > 0.0 && ob.x.back() < o.step_length))
      bad("ground[" + std::to_string(i) + "]", "an obstacle must lie strictly between the start (0 m) and the end (" +
                                                    format_number(o.step_length) + " m) of the step, got [" + format_number(ob.x.front()) + ", " +
                                                    format_number(ob.x.back()) + "] m");
  }
  start_points_ = o.start.empty() ? default_start(o) : o.start;
  if (static_cast<int>(start_points_.size()) != o.via_points)
    bad("start", "has " + std::to_string(start_points_.size()) + " via points, expected " + std::to_string(o.via_points));
  for (const auto& set : variable_sets()) layout_.add(set.name(), set.size());
  // The start must be a valid path (throws naming the via point).
  try {
    FootPath<double>(o.duration, Vec3(o.step_length, 0.0, 0.0), start_points_);
  } catch (const InputError& e) {
    bad("start", e.what());
  }
}

int SwingSetup::variable_count() const {
  const int K = options_.via_points;
  return (K + 1) + K + (options_.optimise_forward ? K : 0);
}

int SwingSetup::column(const std::string& set, int k) const { return layout_.slice(set).offset + k; }

std::vector<optim::VariableSet> SwingSetup::variable_sets() const {
  const SwingProblemOptions& o = options_;
  const int K = o.via_points;
  const double t_min = o.optimise_duration ? o.duration_min : o.duration;
  const double t_max = o.optimise_duration ? o.duration_max : o.duration;
  const double gap = o.min_time_gap * t_min;
  // One set of n components named prefix + index, with one bound and per-component starts.
  auto make_set = [](const std::string& name, const std::string& prefix, int first_index, const optim::Bounds& b,
                     const Eigen::VectorXd& start) {
    std::vector<std::string> names;
    for (Eigen::Index k = 0; k < start.size(); ++k) names.push_back(prefix + std::to_string(first_index + k));
    return optim::VariableSet(name, names, std::vector<optim::Bounds>(static_cast<std::size_t>(start.size()), b), start);
  };
  Eigen::VectorXd gaps(K + 1), heights(K), forward(K);
  double previous = 0.0;
  for (int k = 0; k <= K; ++k) {
    const double t = k < K ? start_points_[static_cast<std::size_t>(k)].time : o.duration;
    gaps(k) = t - previous;
    previous = t;
    if (k < K) {
      heights(k) = start_points_[static_cast<std::size_t>(k)].height;
      forward(k) = start_points_[static_cast<std::size_t>(k)].forward;
    }
  }
  std::vector<optim::VariableSet> sets;
  sets.push_back(make_set("via_time_gaps", "dt", 0, optim::Bounds::between(gap, t_max - K * gap), gaps));
  sets.push_back(make_set("via_heights", "z", 1, optim::Bounds::between(0.0, o.max_height), heights));
  if (o.optimise_forward) sets.push_back(make_set("via_forward", "x", 1, optim::Bounds::between(0.0, o.step_length), forward));
  return sets;
}

Eigen::VectorXd SwingSetup::start() const {
  Eigen::VectorXd x(variable_count());
  int i = 0;
  for (const auto& s : variable_sets())
    for (int k = 0; k < s.size(); ++k) x(i++) = s.start()(k);
  return x;
}

SwingCandidate SwingSetup::decode(const Eigen::VectorXd& x) const {
  const SwingProblemOptions& o = options_;
  const int K = o.via_points;
  if (x.size() != variable_count()) throw InputError("swing problem: expected " + std::to_string(variable_count()) + " variables, got " + std::to_string(x.size()));
  const optim::VariableValues v(layout_, x);
  const auto gaps = v.at("via_time_gaps");
  const double T = gaps.sum();
  std::vector<FootViaPoint<double>> via(static_cast<std::size_t>(K));
  SwingCandidate c{FootPath<double>(1.0, Vec3(o.step_length, 0, 0), {}), T, {}, {}, {}};
  double t = 0.0;
  for (int k = 0; k < K; ++k) {
    t += gaps(k);
    FootViaPoint<double>& p = via[static_cast<std::size_t>(k)];
    p.time = t;
    p.height = v.at("via_heights")(k);
    p.forward = o.optimise_forward ? v.at("via_forward")(k) : o.step_length * minimum_jerk_progress(t / T);
    c.times.push_back(p.time);
    c.forward.push_back(p.forward);
    c.heights.push_back(p.height);
  }
  c.path = FootPath<double>(T, Vec3(o.step_length, 0.0, 0.0), via);
  return c;
}

ParametrizedTrajectory SwingSetup::trajectory(const Eigen::VectorXd& x, Eigen::MatrixXd* step_position,
                                              Eigen::MatrixXd* d_step_position) const {
  const SwingProblemOptions& o = options_;
  const int K = o.via_points, N = o.samples, V = variable_count();
  const SwingCandidate c = decode(x);
  const double T = c.duration;
  // Path parameters q = [t1..tK, x1..xK, z1..zK, T] as functions of the variables: C = dq/dv.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3 * K + 1, V);
  const auto gap = [&](int j) { return column("via_time_gaps", j); };
  for (int k = 0; k < K; ++k) {
    for (int j = 0; j < k + 1; ++j) C(k, gap(j)) = 1.0;  // t_k = dt0 + ... + dt(k-1) (1-based k)
    C(2 * K + k, column("via_heights", k)) = 1.0;        // z_k
    if (o.optimise_forward) {
      C(K + k, column("via_forward", k)) = 1.0;
    } else {
      // x_k = L s(t_k / T): d x_k = L s'(u) (d t_k / T - t_k d T / T^2).
      const double tk = c.times[static_cast<std::size_t>(k)], u = tk / T, ds = o.step_length * min_jerk_slope(u);
      for (int j = 0; j <= K; ++j) C(K + k, gap(j)) = ds * (C(k, gap(j)) / T - tk / (T * T));
    }
  }
  for (int j = 0; j <= K; ++j) C(3 * K, gap(j)) = 1.0;  // T = sum of gaps

  // d(samples)/dq from one knot Jacobian per axis (the interior times, the
  // values and the last knot, which is the duration: moving it moves the
  // samples too). The lateral axis is identically zero (via points in the
  // step's vertical plane), so are its derivatives: it is skipped.
  Eigen::MatrixXd Jp = Eigen::MatrixXd::Zero(3 * N, 3 * K + 1), Jv = Jp, Ja = Jp;
  for (int a : {0, 2}) {
    const auto all = c.path.axis(a).sample_jacobian_wrt_knots(N);  // columns [t_0..t_n, y_0..y_n]
    const int n = c.path.axis(a).segment_count();
    const int values = a == 0 ? K : 2 * K;
    for (int i = 0; i < N; ++i) {
      const auto put = [&](Eigen::MatrixXd& J, const Eigen::MatrixXd& d) {
        J.row(3 * i + a).head(K) = d.row(i).segment(1, K);
        J.row(3 * i + a).segment(values, K) = d.row(i).segment(n + 2, K);
        J(3 * i + a, 3 * K) = d(i, n);
      };
      put(Jp, all.dy);
      put(Jv, all.dydot);
      put(Ja, all.dyddot);
    }
  }
  const Eigen::MatrixXd Pp = Jp * C, Pv = Jv * C, Pa = Ja * C;

  ParametrizedTrajectory tr;
  tr.samples = sample_in_leg(c.path, frame_, N);
  for (const auto& s : variable_sets())
    for (const auto& n : s.component_names()) tr.parameter_names.push_back(s.name() + "." + n);
  tr.d_position.resize(3 * N, V);
  tr.d_velocity.resize(3 * N, V);
  tr.d_acceleration.resize(3 * N, V);
  tr.d_time.resize(N, V);
  for (int i = 0; i < N; ++i) {
    tr.d_position.middleRows<3>(3 * i) = frame_.rotation * Pp.middleRows<3>(3 * i);
    tr.d_velocity.middleRows<3>(3 * i) = frame_.rotation * Pv.middleRows<3>(3 * i);
    tr.d_acceleration.middleRows<3>(3 * i) = frame_.rotation * Pa.middleRows<3>(3 * i);
    tr.d_time.row(i) = (static_cast<double>(i) / (N - 1)) * C.row(3 * K);
  }
  if (step_position) {
    const FootSamples<double> s = c.path.sample(N);
    *step_position = s.position;
  }
  if (d_step_position) *d_step_position = Pp;
  return tr;
}

namespace {

/// The evaluations at the last point, shared by the cost and the constraint
/// sets of one problem instance (never between instances: every run, thread
/// or worker builds its own problem from the factory). A memo, documented as
/// such: its methods are const because every answer is a function of x
/// alone, whatever was asked before; the mutable members only remember the
/// last x. Values come from a values-only evaluation; the trajectory's
/// parameter derivatives and the gradient (together about three times
/// dearer) are built once per new point, when a solver first asks for a
/// derivative there, so line-search trials cost a plain evaluation. The
/// leg limits' margin Jacobian (at all 50 limit samples, about as dear again
/// as the gradient) is built only at the samples whose rows a solver has
/// asked for: a screened NLP pays for its own leg-limit rows' samples, none
/// if it holds no leg-limit row. Once asked for, a sample's rows come with
/// every later point's derivatives (one evaluation). The gradient is the
/// same, bit for bit, with or without them (test
/// SwingProblem.GradientIsTheSameWithAndWithoutTheMarginJacobian).
class SwingPointCache {
 public:
  struct Values {
    EnergyReport report;             ///< total, margins (values-only evaluator)
    Eigen::MatrixXd step_position;   ///< 3 x N, step frame
  };
  struct Derivatives {
    Eigen::VectorXd gradient;         ///< d total / d x
    Eigen::MatrixXd d_step_position;  ///< 3N x V
  };

  explicit SwingPointCache(std::shared_ptr<const SwingSetup> s)
      : setup_(std::move(s)),
        values_only_(setup_->lander(), setup_->options().leg, [&] {
          EnergyOptions o = setup_->evaluator().options();
          o.gradient = false;
          o.margin_jacobian = false;
          o.margins = true;
          return o;
        }()),
        gradient_only_(setup_->lander(), setup_->options().leg, [&] {
          EnergyOptions o = setup_->evaluator().options();
          o.margin_jacobian = false;
          return o;
        }()),
        frame_(step_frame(setup_->lander(), setup_->options().leg)) {}

  const Values& values(const Eigen::VectorXd& point) const {
    select(point);
    if (!has_values_) {
      const SwingCandidate c = setup_->decode(point);
      values_.step_position = c.path.sample(setup_->options().samples).position;
      values_.report = values_only_.evaluate(sample_in_leg(c.path, frame_, setup_->options().samples));
      has_values_ = true;
    }
    return values_;
  }
  const Derivatives& derivatives(const Eigen::VectorXd& point) const {
    select(point);
    if (!has_derivatives_) evaluate_derivatives(margins_evaluator_ != nullptr);
    return derivatives_;
  }
  /// The margins' Jacobian at every sample asked for so far (EnergyReport::
  /// margin_jacobian; sample i's rows start at kMarginsPerSample *
  /// margin_block(i)). `samples` (ascending) join that set, which only grows,
  /// so each screening round adds its samples once.
  const Eigen::MatrixXd& margin_jacobian(const Eigen::VectorXd& point, const std::vector<int>& samples) const {
    select(point);
    std::vector<int> joined;
    std::set_union(margin_samples_.begin(), margin_samples_.end(), samples.begin(), samples.end(), std::back_inserter(joined));
    if (!margins_evaluator_ || joined != margin_samples_) {
      margin_samples_ = std::move(joined);
      EnergyOptions o = setup_->evaluator().options();
      o.jacobian_samples = margin_samples_;
      margins_evaluator_ = std::make_unique<LegEnergyEvaluator>(setup_->lander(), setup_->options().leg, o);
      has_margin_jacobian_ = false;
    }
    if (!has_margin_jacobian_) evaluate_derivatives(true);
    return margin_jacobian_;
  }
  int margin_block(int sample) const {
    return static_cast<int>(std::lower_bound(margin_samples_.begin(), margin_samples_.end(), sample) - margin_samples_.begin());
  }

 private:
  /// A new point forgets the old one's results.
  void select(const Eigen::VectorXd& point) const {
    if (x_.size() == point.size() && x_ == point) return;
    x_ = point;
    has_values_ = has_derivatives_ = has_margin_jacobian_ = false;
  }
  void evaluate_derivatives(bool margins) const {
    const LegEnergyEvaluator& evaluator = margins ? *margins_evaluator_ : gradient_only_;
    EnergyReport r = evaluator.evaluate(setup_->trajectory(x_, nullptr, &derivatives_.d_step_position));
    derivatives_.gradient = std::move(r.gradient);
    has_derivatives_ = true;
    if (margins) {
      margin_jacobian_ = std::move(r.margin_jacobian);
      has_margin_jacobian_ = true;
    }
  }

  std::shared_ptr<const SwingSetup> setup_;
  LegEnergyEvaluator values_only_, gradient_only_;
  StepFrame frame_;
  mutable Eigen::VectorXd x_;
  mutable bool has_values_ = false, has_derivatives_ = false, has_margin_jacobian_ = false;
  mutable std::vector<int> margin_samples_;  ///< ascending: the samples whose margin rows were asked for
  mutable std::unique_ptr<LegEnergyEvaluator> margins_evaluator_;  ///< gradient and those samples' margin Jacobian
  mutable Values values_;
  mutable Derivatives derivatives_;
  mutable Eigen::MatrixXd margin_jacobian_;
};

/// Split a flat-variable gradient row into one variable set's block.
void copy_block(const optim::VariableValues& x, const std::string& set, const Eigen::Ref<const Eigen::RowVectorXd>& row,
                Eigen::Ref<Eigen::VectorXd> out) {
  const optim::VariableSlice s = x.layout().slice(set);
  out = row.segment(s.offset, s.size).transpose();
}

class EnergyCost : public optim::CostTerm {
 public:
  explicit EnergyCost(std::shared_ptr<const SwingPointCache> c) : CostTerm("energy"), cache_(std::move(c)) {}
  double value(const optim::VariableValues& x) const override {
    return cache_->values(x.flat()).report.total;
  }
  bool fill_gradient_block(const std::string& set, const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    copy_block(x, set, cache_->derivatives(x.flat()).gradient.transpose(), g);
    return true;
  }

 private:
  std::shared_ptr<const SwingPointCache> cache_;
};

/// Sum of the gaps: the duration, pinned or within its bounds.
class DurationConstraint : public optim::ConstraintSet {
 public:
  DurationConstraint(optim::Bounds b, double nominal) : ConstraintSet("duration", {b}, {"T"}) { set_row_scales({nominal}); }
  void evaluate(const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override { g(0) = x.at("via_time_gaps").sum(); }
  bool fill_jacobian_block(const std::string& set, const optim::VariableValues&, Eigen::Ref<Eigen::MatrixXd> b) const override {
    if (set == "via_time_gaps") b.setOnes();
    return true;
  }
  bool depends_on(const std::string& set) const override { return set == "via_time_gaps"; }
};

/// Foot above the clearance envelope (ground_profile.hpp) at every interior sample.
class GroundClearance : public optim::ConstraintSet {
 public:
  GroundClearance(std::shared_ptr<const SwingPointCache> c, int samples, const SwingProblemOptions& o)
      : ConstraintSet("ground_clearance", std::vector<optim::Bounds>(static_cast<std::size_t>(samples - 2), optim::Bounds::at_least(0.0)),
                      names(samples)),
        cache_(std::move(c)), envelope_(o.ground, o.clearance) {
    // Nominal gap: the height range the via points may use (m).
    set_row_scales(std::vector<double>(static_cast<std::size_t>(rows()), o.max_height));
  }
  static std::vector<std::string> names(int n) {
    std::vector<std::string> v;
    for (int i = 1; i < n - 1; ++i) v.push_back("sample" + std::to_string(i));
    return v;
  }
  bool screenable() const override { return true; }
  void evaluate(const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    const Eigen::MatrixXd& p = cache_->values(x.flat()).step_position;
    for (Eigen::Index i = 1; i + 1 < p.cols(); ++i) {
      g(i - 1) = p(2, i) - envelope_.height(p(0, i));
    }
  }
  bool fill_jacobian_block(const std::string& set, const optim::VariableValues& x, Eigen::Ref<Eigen::MatrixXd> b) const override {
    const Eigen::MatrixXd& p = cache_->values(x.flat()).step_position;
    const optim::VariableSlice s = x.layout().slice(set);
    const Eigen::MatrixXd& D = cache_->derivatives(x.flat()).d_step_position;
    for (Eigen::Index i = 1; i + 1 < p.cols(); ++i) {
      const double slope = envelope_.slope(p(0, i));
      b.row(i - 1) = D.block(3 * i + 2, s.offset, 1, s.size) - slope * D.block(3 * i, s.offset, 1, s.size);
    }
    return true;
  }

 private:
  std::shared_ptr<const SwingPointCache> cache_;
  ClearanceEnvelope envelope_;
};

/// Stroke, force, power and Hooke angle margins at every sample.
class LegLimits : public optim::ConstraintSet {
 public:
  struct Row {
    int sample, margin;
  };
  LegLimits(std::shared_ptr<const SwingPointCache> c, std::vector<Row> rows, std::vector<optim::Bounds> b, std::vector<std::string> n,
            std::vector<double> scales)
      : ConstraintSet("leg_limits", std::move(b), std::move(n)), cache_(std::move(c)), rows_(std::move(rows)) {
    set_row_scales(std::move(scales));
  }
  void evaluate(const optim::VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    const Eigen::VectorXd& margins = cache_->values(x.flat()).report.margins;
    for (std::size_t r = 0; r < rows_.size(); ++r)
      g(static_cast<Eigen::Index>(r)) = margins(kMarginsPerSample * rows_[r].sample + rows_[r].margin);
  }
  bool screenable() const override { return true; }
  bool fill_jacobian_block(const std::string& set, const optim::VariableValues& x, Eigen::Ref<Eigen::MatrixXd> b) const override {
    std::vector<int> all(rows_.size());
    std::iota(all.begin(), all.end(), 0);
    return fill_jacobian_rows(set, x, all, b);
  }
  // Only the asked rows' samples get margin-Jacobian rows (none for none).
  bool fill_jacobian_rows(const std::string& set, const optim::VariableValues& x, const std::vector<int>& rows,
                          Eigen::Ref<Eigen::MatrixXd> b) const override {
    if (rows.empty()) return true;
    std::vector<int> samples;
    for (int r : rows) samples.push_back(rows_[static_cast<std::size_t>(r)].sample);
    std::sort(samples.begin(), samples.end());
    samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
    const Eigen::MatrixXd& jacobian = cache_->margin_jacobian(x.flat(), samples);
    const optim::VariableSlice s = x.layout().slice(set);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows_[static_cast<std::size_t>(rows[i])];
      b.row(static_cast<Eigen::Index>(i)) =
          jacobian.block(kMarginsPerSample * cache_->margin_block(r.sample) + r.margin, s.offset, 1, s.size);
    }
    return true;
  }

 private:
  std::shared_ptr<const SwingPointCache> cache_;
  std::vector<Row> rows_;
};

}  // namespace

std::unique_ptr<optim::Problem> make_swing_problem(std::shared_ptr<const SwingSetup> setup) {
  const SwingProblemOptions& o = setup->options();
  auto problem = std::make_unique<optim::Problem>("swing_via_points");
  for (auto& s : setup->variable_sets()) problem->add_variable_set(std::move(s));
  auto cache = std::make_shared<const SwingPointCache>(setup);
  problem->add_cost_term(std::make_unique<EnergyCost>(cache));
  const optim::Bounds duration = o.optimise_duration ? optim::Bounds::between(o.duration_min, o.duration_max)
                                                     : optim::Bounds::equal_to(o.duration);
  problem->add_constraint_set(std::make_unique<DurationConstraint>(duration, o.duration));
  problem->add_constraint_set(std::make_unique<GroundClearance>(cache, o.samples, o));
  std::vector<LegLimits::Row> rows;
  std::vector<optim::Bounds> bounds;
  std::vector<std::string> names;
  const std::vector<std::string> margin = margin_names();
  const std::vector<int>& at = setup->limit_samples();
  // Nominal values in each margin's own units (m, N, W, rad): the largest
  // |margin| of that kind along the start path, so the scaled rows are O(1).
  const EnergyReport& at_start = cache->values(setup->start()).report;
  problem->set_objective_scale(std::max(std::abs(at_start.total), 1e-6));
  std::vector<double> nominal(kMarginsPerSample, 0.0);
  for (int i = 0; i < o.samples; ++i)
    for (int m = 0; m < kMarginsPerSample; ++m)
      nominal[static_cast<std::size_t>(m)] = std::max(nominal[static_cast<std::size_t>(m)], std::abs(at_start.margins(kMarginsPerSample * i + m)));
  std::vector<double> scales;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const int i = at[k];
    for (int m = 0; m < kMarginsPerSample; ++m) {
      double lower;
      if (m < kForceMargin) lower = o.stroke_margin;
      else if (m < kPowerMargin) { if (!o.force_limits) continue; lower = 0.0; }
      else if (m < kHookeMargin) { if (!o.power_limits) continue; lower = 0.0; }
      else lower = o.angle_margin;
      rows.push_back({i, m});
      bounds.push_back(optim::Bounds::at_least(lower));
      names.push_back(margin[static_cast<std::size_t>(m)] + "@" + std::to_string(i));
      scales.push_back(nominal[static_cast<std::size_t>(m)] > 0.0 ? nominal[static_cast<std::size_t>(m)] : 1.0);
    }
  }
  problem->add_constraint_set(std::make_unique<LegLimits>(cache, std::move(rows), std::move(bounds), std::move(names), std::move(scales)));
  return problem;
}

EnergyReport evaluate_swing(const SwingSetup& setup, const Eigen::VectorXd& x, bool time_series) {
  EnergyOptions o = setup.evaluator().options();
  o.gradient = false;
  o.margin_jacobian = false;
  o.time_series = time_series;
  const LegEnergyEvaluator ev(setup.lander(), setup.options().leg, o);
  return ev.evaluate(sample_in_leg(setup.decode(x).path, step_frame(setup.lander(), setup.options().leg), setup.options().samples));
}

}  // namespace landergait::problems
