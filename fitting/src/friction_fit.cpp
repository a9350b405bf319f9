#include "landergait/fitting/friction_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "landergait/energy_model.hpp"
#include "landergait/format.hpp"
#include "landergait/input_error.hpp"

namespace landergait::fitting {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The fit sees friction with the exact sign (the data are not smoothed).
Smoothing exact_terms() {
  Smoothing sm;
  sm.enabled = false;
  return sm;
}

/// Ceres' variables: Fs enters as Fc + (Fs - Fc) with Fs - Fc >= 0, so the
/// physical bound Fs >= Fc holds by construction. Each is divided by a scale
/// (its starting magnitude) so that the Jacobian's columns, and with them the
/// trust region and ceres::Covariance's conditioning, are balanced.
using Scales = std::array<double, 6>;
enum Variable { kVarCoulomb, kVarStribeckPeak, kVarStribeckVelocity, kVarStribeckExponent, kVarViscous, kVarLoad };

template <class T> FrictionParameters<T> physical(const T* const* x, const Scales& k) {
  FrictionParameters<T> m;
  m.coulomb = x[kVarCoulomb][0] * k[kVarCoulomb];
  m.static_force = m.coulomb + x[kVarStribeckPeak][0] * k[kVarStribeckPeak];
  m.stribeck_velocity = x[kVarStribeckVelocity][0] * k[kVarStribeckVelocity];
  m.stribeck_exponent = x[kVarStribeckExponent][0] * k[kVarStribeckExponent];
  m.viscous = x[kVarViscous][0] * k[kVarViscous];
  m.load_coefficient = x[kVarLoad][0] * k[kVarLoad];
  return m;
}

/// measured force - frictionless model force - friction(v, |F_perp|).
struct FrictionResidual {
  double velocity, transverse, target;
  Scales scale;
  template <class T>
  bool operator()(const T* fc, const T* peak, const T* vs, const T* delta, const T* c, const T* mu, T* r) const {
    const T* const x[6] = {fc, peak, vs, delta, c, mu};
    r[0] = T(target) - friction_force(physical(x, scale), T(velocity), T(transverse), exact_terms());
    return true;
  }
};

std::array<bool, 6> estimated_variables(const FrictionFitOptions& o) {
  const bool stribeck = o.form != FrictionForm::CoulombViscous;
  return {true, stribeck, stribeck, o.form == FrictionForm::StribeckFreeExponent, true, o.load_dependent};
}

/// rho(s) of Ceres' loss at s = r^2, and its derivative (the IRLS weight).
double loss_rho(const FrictionFitOptions& o, double s, double* weight) {
  const double a2 = o.loss_scale * o.loss_scale;
  switch (o.loss) {
    case RobustLoss::Huber:
      if (s <= a2) {
        *weight = 1.0;
        return s;
      }
      *weight = o.loss_scale / std::sqrt(s);
      return 2.0 * o.loss_scale * std::sqrt(s) - a2;
    case RobustLoss::Cauchy:
      *weight = 1.0 / (1.0 + s / a2);
      return a2 * std::log1p(s / a2);
    case RobustLoss::Squared: break;
  }
  *weight = 1.0;
  return s;
}

/// Starting point by variable projection: for fixed vs and delta the model is
/// linear in (Fc, Fs - Fc, c, mu); solve that on a grid of vs (by
/// iteratively reweighted least squares under the robust loss, so outliers
/// do not pick the start). Returns the grid's local minima of the robust
/// cost, best first (at most `count`): the starts of the minimiser.
std::vector<std::array<double, 6>> initial_guesses(const std::vector<const FrictionSample*>& s, const FrictionFitOptions& o,
                                                   const std::array<bool, 6>& est, std::size_t count) {
  const auto n = static_cast<Eigen::Index>(s.size());
  std::vector<std::pair<double, std::array<double, 6>>> grid_points;
  const int grid = est[kVarStribeckVelocity] ? 41 : 1;
  const int reweightings = o.loss == RobustLoss::Squared ? 1 : 8;
  const double lo = std::log(std::max(o.min_stribeck_velocity, 1e-4)), hi = std::log(std::min(o.max_stribeck_velocity, 0.5));
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd b(n), w(n), r(n);
  for (int g = 0; g < grid; ++g) {
    const double vs = grid == 1 ? 1e-3 : std::exp(lo + (hi - lo) * g / (grid - 1));
    A.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const FrictionSample& x = *s[static_cast<std::size_t>(i)];
      const double sgn = x.velocity > 0 ? 1.0 : (x.velocity < 0 ? -1.0 : 0.0);
      A(i, 0) = sgn;
      if (est[kVarStribeckPeak]) A(i, 1) = sgn * std::exp(-std::pow(std::abs(x.velocity) / vs, o.stribeck_exponent));
      A(i, 2) = x.velocity;
      if (est[kVarLoad]) A(i, 3) = sgn * x.transverse_force;
      b(i) = x.force - x.model_force;
    }
    w.setOnes();
    Eigen::VectorXd y = Eigen::VectorXd::Zero(4);
    double cost = 0.0;
    for (int it = 0; it < reweightings; ++it) {
      const Eigen::VectorXd sw = w.cwiseSqrt();
      y = (sw.asDiagonal() * A).colPivHouseholderQr().solve(sw.asDiagonal() * b);
      for (Eigen::Index k = 0; k < 4; ++k) y(k) = std::max(y(k), 0.0);  // the bounds
      y(3) = std::min(y(3), o.max_load_coefficient);
      r = A * y - b;
      cost = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) cost += loss_rho(o, r(i) * r(i), &w(i));
    }
    grid_points.push_back({cost, {y(0), y(1), vs, o.stribeck_exponent, y(2), y(3)}});
  }
  std::vector<std::pair<double, std::array<double, 6>>> minima;
  for (std::size_t g = 0; g < grid_points.size(); ++g) {
    const double c = grid_points[g].first;
    if ((g == 0 || c <= grid_points[g - 1].first) && (g + 1 == grid_points.size() || c <= grid_points[g + 1].first))
      minima.push_back(grid_points[g]);
  }
  std::sort(minima.begin(), minima.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::array<double, 6>> out;
  for (std::size_t i = 0; i < minima.size() && i < count; ++i) out.push_back(minima[i].second);
  return out;
}

struct Bounds {
  std::array<double, 6> lower, upper;
};
Bounds bounds(const FrictionFitOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  return {{0.0, 0.0, o.min_stribeck_velocity, o.min_stribeck_exponent, 0.0, 0.0},
          {inf, inf, o.max_stribeck_velocity, o.max_stribeck_exponent, inf, o.max_load_coefficient}};
}

double rms(const std::vector<double>& r) {
  double s = 0.0;
  for (double x : r) s += x * x;
  return r.empty() ? kNaN : std::sqrt(s / static_cast<double>(r.size()));
}
double max_abs(const std::vector<double>& r) {
  double m = r.empty() ? kNaN : 0.0;
  for (double x : r) m = std::max(m, std::abs(x));
  return m;
}

const char* const kParameterNames[6] = {"coulomb", "static_force", "stribeck_velocity", "stribeck_exponent", "viscous", "load_coefficient"};
const char* const kParameterUnits[6] = {"N", "N", "m/s", "-", "N s/m", "-"};

double parameter(const FrictionModel& m, int k) {
  const double v[6] = {m.coulomb, m.static_force, m.stribeck_velocity, m.stribeck_exponent, m.viscous, m.load_coefficient};
  return v[k];
}

ActuatorFrictionFit fit_actuator(int actuator, const std::vector<const FrictionSample*>& fit,
                                 const std::vector<const FrictionSample*>& holdout, const FrictionFitOptions& o,
                                 const std::string& source) {
  const std::string who = source + ": actuator " + std::to_string(actuator);
  const std::array<bool, 6> est = estimated_variables(o);
  const int p = static_cast<int>(std::count(est.begin(), est.end(), true));
  if (static_cast<int>(fit.size()) < 3 * p)
    throw InputError(who + ": too few samples for the model: " + std::to_string(fit.size()) + " to fit " + std::to_string(p) +
                     " parameters (need at least " + std::to_string(3 * p) + ")");
  bool positive = false, negative = false;
  for (const FrictionSample* s : fit) {
    positive = positive || s->velocity > 0.0;
    negative = negative || s->velocity < 0.0;
  }
  if (!positive || !negative)
    throw InputError(who + ": the stroke velocity never changes sign (all " + (positive ? "positive" : "non-positive") +
                     "), so friction cannot be told from a force offset: add motions in both directions");
  if (o.load_dependent && std::none_of(fit.begin(), fit.end(), [](const FrictionSample* s) { return s->transverse_force != 0.0; }))
    throw InputError(who + ": the load-dependent model needs a transverse_force column with non-zero values");

  ActuatorFrictionFit out;
  out.actuator = actuator;
  out.fit_samples = fit.size();
  out.holdout_samples = holdout.size();
  out.estimated_count = p;
  // Starts: the best local minima of the variable-projection grid (the
  // Stribeck velocity makes the cost multi-modal); the best result is kept.
  std::vector<std::array<double, 6>> starts = initial_guesses(fit, o, est, 3);
  const Bounds b = bounds(o);
  for (std::array<double, 6>& x0 : starts)
    for (std::size_t k = 0; k < 6; ++k) x0[k] = std::clamp(x0[k], b.lower[k], b.upper[k]);
  // Scales from the best start (floors where a term starts at zero); x is the scaled variable.
  const Scales floor{1.0, 1.0, 1e-3, 1.0, 1.0, 0.01};
  Scales scale;
  std::array<double, 6> x;
  for (std::size_t k = 0; k < 6; ++k) {
    scale[k] = std::max(std::abs(starts[0][k]), floor[k]);
    x[k] = starts[0][k] / scale[k];
  }

  ceres::Problem problem;
  for (const FrictionSample* s : fit) {
    auto* cost = new ceres::AutoDiffCostFunction<FrictionResidual, 1, 1, 1, 1, 1, 1, 1>(
        new FrictionResidual{s->velocity, s->transverse_force, s->force - s->model_force, scale});
    ceres::LossFunction* loss = nullptr;
    if (o.loss == RobustLoss::Huber) loss = new ceres::HuberLoss(o.loss_scale);
    if (o.loss == RobustLoss::Cauchy) loss = new ceres::CauchyLoss(o.loss_scale);
    problem.AddResidualBlock(cost, loss, &x[0], &x[1], &x[2], &x[3], &x[4], &x[5]);
  }
  std::vector<double*> free_blocks;
  for (std::size_t k = 0; k < 6; ++k) {
    if (!est[k]) {
      problem.SetParameterBlockConstant(&x[k]);
      continue;
    }
    free_blocks.push_back(&x[k]);
    problem.SetParameterLowerBound(&x[k], 0, b.lower[k] / scale[k]);
    if (std::isfinite(b.upper[k])) problem.SetParameterUpperBound(&x[k], 0, b.upper[k] / scale[k]);
  }

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = o.function_tolerance;
  so.gradient_tolerance = o.gradient_tolerance;
  so.parameter_tolerance = o.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  std::array<double, 6> best_x = x;
  for (std::size_t start = 0; start < starts.size(); ++start) {
    for (std::size_t k = 0; k < 6; ++k) x[k] = starts[start][k] / scale[k];
    ceres::Solver::Summary trial;
    ceres::Solve(so, &problem, &trial);
    if (start == 0 || (trial.IsSolutionUsable() && trial.final_cost < summary.final_cost)) {
      summary = trial;
      best_x = x;
    }
  }
  x = best_x;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  out.usable = summary.IsSolutionUsable();
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.ceres_report = summary.FullReport();
  {
    const double* const xp[6] = {&x[0], &x[1], &x[2], &x[3], &x[4], &x[5]};
    out.parameters = physical(xp, scale);
  }

  // Residuals, plain (not robustified).
  std::vector<double> r_fit, r_hold;
  for (const FrictionSample* s : fit) r_fit.push_back(s->force - s->model_force - friction_of(out.parameters, *s));
  for (const FrictionSample* s : holdout) r_hold.push_back(s->force - s->model_force - friction_of(out.parameters, *s));
  out.rms_fit = rms(r_fit);
  out.max_fit = max_abs(r_fit);
  out.rms_holdout = rms(r_hold);
  out.max_holdout = max_abs(r_hold);
  const double dof = static_cast<double>(fit.size()) - p;
  if (o.loss == RobustLoss::Squared) {
    out.residual_std = std::sqrt(2.0 * summary.final_cost / dof);
  } else {
    // A robust loss: the outliers must not inflate the scale either, so the
    // normal-consistent median absolute deviation, with the same dof factor.
    std::vector<double> a(r_fit.size());
    std::transform(r_fit.begin(), r_fit.end(), a.begin(), [](double x) { return std::abs(x); });
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2), a.end());
    out.residual_std = 1.482602218505602 * a[a.size() / 2] * std::sqrt(static_cast<double>(fit.size()) / dof);
  }

  // Rank of the column-scaled Jacobian at the solution (free variables only).
  Eigen::MatrixXd J(static_cast<Eigen::Index>(fit.size()), p);
  {
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = free_blocks;
    eo.apply_loss_function = true;
    ceres::CRSMatrix crs;
    problem.Evaluate(eo, nullptr, nullptr, nullptr, &crs);
    J.setZero();
    for (int row = 0; row < crs.num_rows; ++row)
      for (int i = crs.rows[static_cast<std::size_t>(row)]; i < crs.rows[static_cast<std::size_t>(row) + 1]; ++i)
        J(row, crs.cols[static_cast<std::size_t>(i)]) = crs.values[static_cast<std::size_t>(i)];
  }
  std::array<bool, 6> null_space{};
  {
    Eigen::MatrixXd Js = J;
    for (Eigen::Index c = 0; c < p; ++c) {
      const double nrm = Js.col(c).norm();
      if (nrm > 0.0) Js.col(c) /= nrm;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    int rank = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i)
      if (sv(i) > o.rank_tolerance * sv(0)) ++rank;
    out.jacobian_rank = rank;
    for (Eigen::Index c = 0, k = 0; k < 6; ++k) {
      if (!est[static_cast<std::size_t>(k)]) continue;
      const bool zero_column = J.col(c).norm() == 0.0;
      for (Eigen::Index i = rank; i < p; ++i)
        if (std::abs(svd.matrixV()(c, i)) > 0.1) null_space[static_cast<std::size_t>(k)] = true;
      if (zero_column) null_space[static_cast<std::size_t>(k)] = true;
      ++c;
    }
  }

  // Covariance of the free variables, scaled by the residual variance, then
  // mapped to the physical parameters (Fs = Fc + (Fs - Fc)). With a
  // rank-deficient Jacobian the variables in its null space are held fixed
  // and the others get their covariance (exact when the held ones have no
  // effect, as Stribeck terms on fast data).
  Eigen::MatrixXd Cv = Eigen::MatrixXd::Constant(6, 6, kNaN);
  std::array<bool, 6> in_covariance{};
  {
    std::vector<double*> blocks;
    for (std::size_t k = 0; k < 6; ++k) {
      if (!est[k]) continue;
      if (null_space[k]) {
        problem.SetParameterBlockConstant(&x[k]);
      } else {
        blocks.push_back(&x[k]);
        in_covariance[k] = true;
      }
    }
    if (out.jacobian_rank < p)
      out.covariance_message = "the Jacobian is rank-deficient (rank " + std::to_string(out.jacobian_rank) + " of " + std::to_string(p) +
                               "): these data cannot identify every parameter; the others' covariance holds those fixed";
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = 0;  // still rank-deficient: no covariance, reported
    co.min_reciprocal_condition_number = o.rank_tolerance * o.rank_tolerance;  // of J^T J: as the rank test on J
    co.apply_loss_function = true;
    co.num_threads = 1;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (double* a : blocks)
      for (double* c : blocks) pairs.emplace_back(a, c);
    if (blocks.empty()) {
      out.covariance_message += out.covariance_message.empty() ? "no parameter left to estimate" : "";
    } else if (!cov.Compute(pairs, &problem)) {
      out.covariance_message = "ceres::Covariance::Compute failed (the Jacobian is numerically rank-deficient)";
      in_covariance.fill(false);
    } else {
      out.covariance_available = true;
      const double variance = out.residual_std * out.residual_std;
      for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t j = 0; j < 6; ++j) {
          if (!in_covariance[i] || !in_covariance[j]) continue;
          double c = 0.0;
          cov.GetCovarianceBlock(&x[i], &x[j], &c);
          Cv(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = variance * scale[i] * scale[j] * c;
        }
    }
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(6, 6);
  T(kStaticForce, kVarStribeckPeak) = 1.0;  // Fs = Fc + peak
  T(kStaticForce, kVarCoulomb) = 1.0;
  // Fixed variables carry no uncertainty: zero them for the product, NaN after.
  Eigen::MatrixXd Cz = Cv.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; });
  const Eigen::MatrixXd C = T * Cz * T.transpose();
  std::array<bool, 6> phys_est = est;  // Fs is estimated when the peak is
  std::array<bool, 6> phys_cov{};       // has a variance
  out.correlation = Eigen::MatrixXd::Constant(6, 6, kNaN);
  for (int k = 0; k < 6; ++k) {
    ParameterEstimate& e = out.estimates[static_cast<std::size_t>(k)];
    e.name = kParameterNames[k];
    e.unit = kParameterUnits[k];
    e.estimated = phys_est[static_cast<std::size_t>(k)];
    e.value = parameter(out.parameters, k);
    e.truth = kNaN;
    if (!e.estimated) {
      e.std_error = 0.0;
      e.lower_95 = e.upper_95 = e.value;
      continue;
    }
    // Fs has a variance when both Fc and the peak have one.
    const bool has_var = k == kStaticForce ? in_covariance[kVarCoulomb] && in_covariance[kVarStribeckPeak] : in_covariance[static_cast<std::size_t>(k)];
    phys_cov[static_cast<std::size_t>(k)] = has_var;
    e.no_covariance = !has_var;
    e.std_error = has_var ? std::sqrt(std::max(C(k, k), 0.0)) : kNaN;
    e.lower_95 = e.value - o.confidence_z * e.std_error;
    e.upper_95 = e.value + o.confidence_z * e.std_error;
    const double var = x[static_cast<std::size_t>(k)] * scale[static_cast<std::size_t>(k)];  // the unscaled Ceres variable
    const double lo = b.lower[static_cast<std::size_t>(k)], hi = b.upper[static_cast<std::size_t>(k)];
    e.on_bound = std::abs(var - lo) <= o.bound_tolerance * std::max(1.0, std::abs(lo)) ||
                 (std::isfinite(hi) && std::abs(var - hi) <= o.bound_tolerance * std::max(1.0, std::abs(hi)));
    e.rank_deficient = null_space[static_cast<std::size_t>(k)];
    e.large_error = has_var && e.std_error > o.max_relative_std_error * std::abs(e.value);
  }
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      if (phys_cov[static_cast<std::size_t>(k)] && phys_cov[static_cast<std::size_t>(j)])
        out.correlation(k, j) = C(k, j) / std::sqrt(C(k, k) * C(j, j));
  // Without a Stribeck peak, vs and delta have no effect on the force.
  if (est[kVarStribeckPeak] && out.estimates[kStaticForce].on_bound) {
    out.estimates[kStribeckVelocity].rank_deficient = true;
    if (est[kVarStribeckExponent]) out.estimates[kStribeckExponent].rank_deficient = true;
  }
  return out;
}

}  // namespace

std::string ParameterEstimate::flags() const {
  std::string f;
  auto add = [&f](const char* s) { f += (f.empty() ? "" : ", ") + std::string(s); };
  if (!estimated) return f;
  if (on_bound) add("on a bound");
  if (large_error) add("large relative error");
  if (rank_deficient) add("rank-deficient");
  if (no_covariance) add("no covariance");
  return f;
}

bool ActuatorFrictionFit::identifiable() const {
  return std::all_of(estimates.begin(), estimates.end(), [](const ParameterEstimate& e) { return e.identifiable(); });
}

bool FrictionFitSummary::identifiable() const {
  return std::all_of(actuators.begin(), actuators.end(), [](const ActuatorFrictionFit& a) { return a.identifiable(); });
}

void FrictionFitSummary::set_truth(const FrictionTruth& truth) {
  for (ActuatorFrictionFit& a : actuators) {
    const auto& t = truth[static_cast<std::size_t>(a.actuator - 1)];
    if (!t) continue;
    for (int k = 0; k < kFrictionParameterCount; ++k) a.estimates[static_cast<std::size_t>(k)].truth = parameter(*t, k);
  }
}

double friction_of(const FrictionModel& m, const FrictionSample& s) {
  return friction_force(m, s.velocity, s.transverse_force, exact_terms());
}

FrictionFitSummary fit_friction(const FrictionData& data, const FrictionFitOptions& options) {
  if (!(options.loss_scale > 0.0) || !std::isfinite(options.loss_scale))
    throw InputError("friction fit: the loss scale must be a positive number of newtons, got " + format_number(options.loss_scale));
  const std::vector<std::string> motions = data.motions();
  for (const std::string& h : options.holdout)
    if (std::find(motions.begin(), motions.end(), h) == motions.end())
      throw InputError(data.source + ": holdout motion '" + h + "' is not in the data");
  FrictionFitSummary out;
  out.options = options;
  out.source = data.source;
  if (!data.has_model_force)
    out.notes.push_back("the data have no model_force column: the measured force is taken as friction alone (an unloaded rig)");
  if (data.from_current) out.notes.push_back("forces converted from motor current with the lander's drive constants");
  for (int j = 1; j <= 3; ++j) {
    std::vector<const FrictionSample*> fit, hold;
    for (const FrictionSample& s : data.samples) {
      if (s.actuator != j) continue;
      const bool held = std::find(options.holdout.begin(), options.holdout.end(), s.motion) != options.holdout.end();
      (held ? hold : fit).push_back(&s);
    }
    if (fit.empty() && hold.empty()) continue;
    out.actuators.push_back(fit_actuator(j, fit, hold, options, data.source));
  }
  return out;
}

FrictionForm parse_friction_form(const std::string& t) {
  if (t == "coulomb-viscous") return FrictionForm::CoulombViscous;
  if (t == "stribeck") return FrictionForm::Stribeck;
  if (t == "stribeck-free-exponent") return FrictionForm::StribeckFreeExponent;
  throw InputError("--model: expected coulomb-viscous, stribeck or stribeck-free-exponent, got '" + t + "'");
}

std::string to_string(FrictionForm f) {
  switch (f) {
    case FrictionForm::CoulombViscous: return "coulomb-viscous";
    case FrictionForm::Stribeck: return "stribeck";
    case FrictionForm::StribeckFreeExponent: return "stribeck-free-exponent";
  }
  return "?";
}

void parse_robust_loss(const std::string& t, FrictionFitOptions& o) {
  if (t == "squared") {
    o.loss = RobustLoss::Squared;
    return;
  }
  const std::size_t colon = t.find(':');
  const std::string kind = t.substr(0, colon);
  if ((kind != "huber" && kind != "cauchy") || colon == std::string::npos)
    throw InputError("--loss: expected squared, huber:SCALE or cauchy:SCALE (SCALE in N), got '" + t + "'");
  const std::string num = t.substr(colon + 1);
  char* end = nullptr;
  const double scale = std::strtod(num.c_str(), &end);
  if (num.empty() || end != num.c_str() + num.size() || !(scale > 0.0) || !std::isfinite(scale))
    throw InputError("--loss: the scale of '" + t + "' must be a positive number of newtons");
  o.loss = kind == "huber" ? RobustLoss::Huber : RobustLoss::Cauchy;
  o.loss_scale = scale;
}

std::string to_string(RobustLoss l) {
  switch (l) {
    case RobustLoss::Squared: return "squared";
    case RobustLoss::Huber: return "huber";
    case RobustLoss::Cauchy: return "cauchy";
  }
  return "?";
}

}  // namespace landergait::fitting
