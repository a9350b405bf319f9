#include "landergait/energy/energy_evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "landergait/common/input_error.hpp"
#include "landergait/simd/sample_block.hpp"

namespace landergait {

namespace {

std::string at_time(LegNumber leg, double t) {
  std::ostringstream s;
  s << "leg " << leg << " at t = " << t << " s";
  return s.str();
}

}  // namespace

std::vector<std::string> margin_names() {
  std::vector<std::string> n;
  for (int j = 1; j <= 3; ++j) n.push_back("stroke_lower_b" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("stroke_upper_b" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("force_f" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("power_f" + std::to_string(j));
  for (int a = 1; a <= 6; ++a) {
    n.push_back("hooke_lower_theta" + std::to_string(a));
    n.push_back("hooke_upper_theta" + std::to_string(a));
  }
  return n;
}

std::string metric_name(EnergyMetric m) {
  switch (m) {
    case EnergyMetric::PositiveWork: return "positive_work";
    case EnergyMetric::AbsoluteWork: return "absolute_work";
    case EnergyMetric::NetWork: return "net_work";
    case EnergyMetric::Electrical: return "electrical";
  }
  return "?";
}

EnergyMetric metric_from_name(const std::string& name) {
  for (EnergyMetric m : {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical})
    if (metric_name(m) == name) return m;
  throw InputError("unknown energy metric '" + name + "' (positive_work, absolute_work, net_work, electrical)");
}

LegEnergyEvaluator::LegEnergyEvaluator(const LanderModel& lander, LegNumber leg, EnergyOptions options)
    : leg_(lander, leg), limits_(lander.limits), options_(options),
      kernel_(&detail::sample_kernel(options_.instruction_set)) {
  const Smoothing& s = options_.smoothing;
  if (!(s.velocity > 0.0) || !(s.power > 0.0) || !(s.force > 0.0) || !(s.brake > 0.0) ||
      !std::isfinite(s.velocity + s.power + s.force + s.brake))
    throw InputError("energy options: smoothing parameters must be positive and finite (velocity " +
                     std::to_string(s.velocity) + " m/s, power " + std::to_string(s.power) + " W, force " +
                     std::to_string(s.force) + " N, brake " + std::to_string(s.brake) + " m/s)");
  if (options_.phase.empty()) throw InputError("energy options: the phase name is empty");
}

const std::string& LegEnergyEvaluator::instruction_set() const { return kernel_->name; }

EnergyReport LegEnergyEvaluator::evaluate(const FootTrajectory& trajectory) const {
  if (options_.gradient) throw InputError("energy evaluator: a gradient needs a ParametrizedTrajectory");
  return run(trajectory, nullptr);
}

EnergyReport LegEnergyEvaluator::evaluate(const ParametrizedTrajectory& tr) const {
  const std::size_t n = tr.samples.size();
  const auto P = static_cast<Eigen::Index>(tr.parameter_names.size());
  const auto N3 = static_cast<Eigen::Index>(3 * n);
  if (tr.d_position.rows() != N3 || tr.d_velocity.rows() != N3 || tr.d_acceleration.rows() != N3 ||
      tr.d_time.rows() != static_cast<Eigen::Index>(n) || tr.d_position.cols() != P || tr.d_velocity.cols() != P ||
      tr.d_acceleration.cols() != P || tr.d_time.cols() != P)
    throw InputError("energy evaluator: parametrized trajectory Jacobians have the wrong shape for " +
                     std::to_string(n) + " samples and " + std::to_string(P) + " parameters");
  return run(tr.samples, &tr);
}

namespace {

/// What one run fills besides the totals and the per-actuator figures.
struct RunRequest {
  bool gradient = false, margin_jacobian = false, margins = false, time_series = false;
  Eigen::Index parameters = 0;
};

/// Trapezoidal weight of sample i on the (possibly non-uniform) sample times.
double trapezoid_weight(const FootTrajectory& samples, std::size_t i) {
  const std::size_t n = samples.size();
  const double t = samples[i].time;
  return 0.5 * ((i + 1 < n ? samples[i + 1].time : t) - (i > 0 ? samples[i - 1].time : t));
}

/// The report with its minima at +inf and its per-sample outputs sized.
/// Returns, per sample, its row block in the margin Jacobian (-1: none).
std::vector<int> start_report(const EnergyOptions& options, const RunRequest& want, LegNumber leg, std::size_t n,
                              EnergyReport& r) {
  r.leg = leg;
  r.metric = options.metric;
  r.min_stroke_margin = r.min_force_margin = r.min_power_margin = r.min_hooke_margin = std::numeric_limits<double>::infinity();
  if (want.gradient) r.gradient = Eigen::VectorXd::Zero(want.parameters);
  if (want.margins) r.margins.resize(static_cast<Eigen::Index>(kMarginsPerSample * n));
  if (want.time_series) {
    r.series.time.reserve(n);
    for (auto* v : {&r.series.force, &r.series.friction, &r.series.power, &r.series.current, &r.series.electrical}) v->reserve(n);
  }
  std::vector<int> jac_row;
  if (!want.margin_jacobian) return jac_row;
  jac_row.assign(n, -1);
  r.jacobian_samples.reserve(options.jacobian_samples.empty() ? n : options.jacobian_samples.size());
  if (options.jacobian_samples.empty()) {
    for (std::size_t i = 0; i < n; ++i) r.jacobian_samples.push_back(static_cast<int>(i));
  } else {
    for (int i : options.jacobian_samples) {
      if (i < 0 || static_cast<std::size_t>(i) >= n || (!r.jacobian_samples.empty() && i <= r.jacobian_samples.back()))
        throw InputError("energy evaluator: jacobian_samples must be ascending sample indices in [0, " +
                         std::to_string(n - 1) + "], got " + std::to_string(i));
      r.jacobian_samples.push_back(i);
    }
  }
  for (std::size_t k = 0; k < r.jacobian_samples.size(); ++k) jac_row[static_cast<std::size_t>(r.jacobian_samples[k])] = static_cast<int>(k);
  r.margin_jacobian.resize(static_cast<Eigen::Index>(kMarginsPerSample * r.jacobian_samples.size()), want.parameters);
  return jac_row;
}

/// Integration: adds the sample's cost and exact integrands (weight w) to the
/// totals and returns the cost integrand; a non-finite one is an InputError.
double integrate_sample(const SampleTerms<double>& cost, const SampleTerms<double>& exact, double w, LegNumber leg, double t,
                        EnergyReport& r) {
  double e_cost = 0.0, e_exact = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    e_cost += cost.actuators[j].integrand;
    e_exact += exact.actuators[j].integrand;
  }
  if (!std::isfinite(e_cost) || !std::isfinite(e_exact))
    throw InputError("energy evaluator, " + at_time(leg, t) +
                     ": the energy is not finite (a singular configuration or an unreachable foot position)");
  r.total += w * e_cost;
  r.total_exact += w * e_exact;
  return e_cost;
}

/// Reports: the per-actuator figures of one sample (exact terms, weight w);
/// the squared currents are integrated into current_sq for the RMS.
void report_sample(const LegModel& model, const SampleTerms<double>& exact, double w, EnergyReport& r,
                   std::array<double, 3>& current_sq) {
  for (std::size_t j = 0; j < 3; ++j) {
    const ActuatorSample<double>& a = exact.actuators[j];
    ActuatorEnergyReport& ar = r.actuators[j];
    ar.energy += w * a.integrand;
    ar.positive_work += w * std::max(a.power, 0.0);
    ar.negative_work += w * std::min(a.power, 0.0);
    const double drawn = std::max(a.electrical, 0.0);
    ar.electrical += w * battery_power(a.electrical, drawn, model.struts[j].actuator.drive.regeneration_efficiency);
    ar.peak_force = std::max(ar.peak_force, std::abs(a.force));
    ar.peak_power = std::max(ar.peak_power, std::abs(a.power));
    current_sq[j] += w * a.current * a.current;
  }
}

/// Limit checks: the smallest margins so far, and a violation for each force
/// and power limit, stroke, Hooke angle or singularity the sample breaks.
void check_sample_limits(const LegModel& model, const KinematicLimits& limits, const SampleTerms<double>& exact,
                         const JointLimitState& joints, LegNumber leg, double t, EnergyReport& r) {
  const auto& m = exact.margins;
  for (std::size_t j = 0; j < 3; ++j) {
    r.min_stroke_margin = std::min({r.min_stroke_margin, m[j], m[3 + j]});
    r.min_force_margin = std::min(r.min_force_margin, m[kForceMargin + j]);
    r.min_power_margin = std::min(r.min_power_margin, m[kPowerMargin + j]);
    const ActuatorSample<double>& a = exact.actuators[j];
    if (m[kForceMargin + j] < 0.0)
      r.violations.push_back({leg, t, "force limit f" + std::to_string(j + 1), a.force, model.struts[j].force_limit});
    if (m[kPowerMargin + j] < 0.0)
      r.violations.push_back({leg, t, "power limit f" + std::to_string(j + 1), a.power, model.struts[j].power_limit});
  }
  for (int k = kHookeMargin; k < kMarginsPerSample; ++k) r.min_hooke_margin = std::min(r.min_hooke_margin, m[static_cast<std::size_t>(k)]);
  check_leg_limits(model, limits, joints, leg, t, r.violations);
  r.max_condition_number = std::max(r.max_condition_number, joints.condition_number);
}

/// Time series: the sample's exact actuator values.
void append_series(const SampleTerms<double>& exact, double t, EnergySeries& series) {
  series.time.push_back(t);
  std::array<double, 3> f, fr, p, c, e;
  for (std::size_t j = 0; j < 3; ++j) {
    f[j] = exact.actuators[j].force;
    fr[j] = exact.actuators[j].friction;
    p[j] = exact.actuators[j].power;
    c[j] = exact.actuators[j].current;
    e[j] = exact.actuators[j].electrical;
  }
  series.force.push_back(f);
  series.friction.push_back(fr);
  series.power.push_back(p);
  series.current.push_back(c);
  series.electrical.push_back(e);
}

/// Chain rule for the cost: the sample's integrand gradient in its 9 foot
/// inputs (p, v, a), from the reverse sweep, through the trajectory's
/// parameter Jacobian, plus the motion of the weight with the sample times.
void chain_cost_gradient(const ParametrizedTrajectory& param, std::size_t i, double w, double e_cost,
                         const std::array<double, 9>& sample_gradient, Eigen::VectorXd& gradient) {
  const std::size_t n = param.samples.size();
  const auto row = static_cast<Eigen::Index>(3 * i);
  Eigen::Matrix<double, 9, 1> g;
  for (int k = 0; k < 9; ++k) g(k) = w * sample_gradient[static_cast<std::size_t>(k)];
  gradient.noalias() += param.d_position.middleRows<3>(row).transpose() * g.head<3>();
  gradient.noalias() += param.d_velocity.middleRows<3>(row).transpose() * g.segment<3>(3);
  gradient.noalias() += param.d_acceleration.middleRows<3>(row).transpose() * g.tail<3>();
  // Weights move with the sample times: w_i = (t_{i+1} - t_{i-1}) / 2
  // inside, (t_1 - t_0) / 2 and (t_{n-1} - t_{n-2}) / 2 at the ends.
  const auto ii = static_cast<Eigen::Index>(i);
  gradient += 0.5 * e_cost * param.d_time.row(i + 1 < n ? ii + 1 : ii).transpose();
  gradient -= 0.5 * e_cost * param.d_time.row(i > 0 ? ii - 1 : ii).transpose();
}

/// Chain rule for the margins: all margins of sample i at once (reverse
/// sweeps), (24 x 9) times the sample's (9 x P) input Jacobian, into its
/// row block of the margin Jacobian.
void chain_margin_jacobian(const ParametrizedTrajectory& param, std::size_t i,
                           const std::array<double, kMarginsPerSample * 9>& sample_jacobian, int block,
                           Eigen::MatrixXd& jacobian) {
  const auto row = static_cast<Eigen::Index>(3 * i);
  const Eigen::Map<const Eigen::Matrix<double, kMarginsPerSample, 9, Eigen::RowMajor>> G(sample_jacobian.data());
  auto rows = jacobian.middleRows<kMarginsPerSample>(static_cast<Eigen::Index>(kMarginsPerSample) * block);
  rows.noalias() = G.leftCols<3>() * param.d_position.middleRows<3>(row);
  rows.noalias() += G.middleCols<3>(3) * param.d_velocity.middleRows<3>(row);
  rows.noalias() += G.rightCols<3>() * param.d_acceleration.middleRows<3>(row);
}

}  // namespace

EnergyReport LegEnergyEvaluator::run(const FootTrajectory& samples, const ParametrizedTrajectory* param) const {
  validate_trajectory(samples, "energy evaluator, " + at_time(leg_.number(), samples.empty() ? 0.0 : samples[0].time));
  const std::size_t n = samples.size();
  RunRequest want;
  want.gradient = options_.gradient && param != nullptr;
  want.margin_jacobian = options_.margin_jacobian && param != nullptr;
  want.margins = options_.margins || want.margin_jacobian;
  want.time_series = options_.time_series;
  want.parameters = param != nullptr ? param->parameter_count() : 0;
  const LegModel& model = leg_.model();
  const LegNumber leg = leg_.number();

  EnergyReport r;
  const std::vector<int> jac_row = start_report(options_, want, leg, n, r);

  // Samples go through the model in blocks, in SIMD lanes (sample_block.hpp).
  detail::SampleBlockRequest request;
  request.leg = &leg_;
  request.metric = options_.metric;
  request.smoothing = options_.smoothing;
  request.gradient = want.gradient;
  detail::SampleBlockInput block;
  detail::SampleBlockOutput out;
  std::array<double, 3> current_sq{{0, 0, 0}};
  for (std::size_t i0 = 0; i0 < n; i0 += detail::kSampleBlock) {
    const int lanes = static_cast<int>(std::min<std::size_t>(detail::kSampleBlock, n - i0));
    block.count = lanes;
    for (int l = 0; l < lanes; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      block.feet[ul] = samples[i0 + ul];
      block.margin_jacobian[ul] = want.margin_jacobian && jac_row[i0 + ul] >= 0;
    }
    kernel_->kernel(request, block, out);

    for (int l = 0; l < lanes; ++l) {
      const std::size_t i = i0 + static_cast<std::size_t>(l);
      const auto ul = static_cast<std::size_t>(l);
      const double t = samples[i].time;
      const double w = trapezoid_weight(samples, i);
      const SampleTerms<double>& exact = out.exact[ul];
      const SampleTerms<double>& cost = out.cost[ul];
      const double e_cost = integrate_sample(cost, exact, w, leg, t, r);
      report_sample(model, exact, w, r, current_sq);
      check_sample_limits(model, limits_, exact, out.joints[ul], leg, t, r);
      if (want.margins) {
        for (int k = 0; k < kMarginsPerSample; ++k)
          r.margins(static_cast<Eigen::Index>(kMarginsPerSample * i) + k) = cost.margins[static_cast<std::size_t>(k)];
      }
      if (want.time_series) append_series(exact, t, r.series);
      if (want.gradient) chain_cost_gradient(*param, i, w, e_cost, out.gradient[ul], r.gradient);
      if (want.margin_jacobian && jac_row[i] >= 0)
        chain_margin_jacobian(*param, i, out.margin_jacobian[ul], jac_row[i], r.margin_jacobian);
    }
  }
  const double duration = samples.back().time - samples.front().time;
  for (std::size_t j = 0; j < 3; ++j) r.actuators[j].rms_current = std::sqrt(current_sq[j] / duration);
  r.phases.push_back({options_.phase, samples.front().time, samples.back().time, r.total_exact});
  return r;
}

}  // namespace landergait
