#include "landergait/fitting/friction_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "landergait/energy/energy_model.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait::fitting {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The fit sees friction with the exact sign (the data are not smoothed).
Smoothing exact_terms() {
  Smoothing sm;
  sm.enabled = false;
  return sm;
}

/// Ceres' variables, one per parameter of the set (friction_parameter_set):
/// Fs enters as Fc + (Fs - Fc) with Fs - Fc >= 0, so the physical bound
/// Fs >= Fc holds by construction (per direction). Each is divided by a
/// scale (its starting magnitude) so that the Jacobian's columns, and with
/// them the trust region and ceres::Covariance's conditioning, are balanced.
struct VariableLayout {
  std::vector<FrictionParameterInfo> set;
  std::vector<double> scale;
  bool asymmetric = false;
  std::size_t size() const { return set.size(); }
};

template <class T> FrictionParameters<T> physical(const T* const* x, const VariableLayout& v) {
  FrictionParameters<T> m;
  m.asymmetric = v.asymmetric;
  for (std::size_t i = 0; i < v.size(); ++i) friction_parameter(m, v.set[i].term, v.set[i].direction) = x[i][0] * v.scale[i];
  m.static_force += m.coulomb;  // the peaks Fs - Fc
  if (v.asymmetric) m.retraction.static_force += m.retraction.coulomb;
  return m;
}

/// measured force - frictionless model force - friction(v, |F_perp|), for
/// ceres::DynamicAutoDiffCostFunction (one parameter block per variable).
struct FrictionResidual {
  double velocity, transverse, target;
  const VariableLayout* layout;
  template <class T> bool operator()(T const* const* x, T* r) const {
    r[0] = T(target) - friction_force(physical(x, *layout), T(velocity), T(transverse), exact_terms());
    return true;
  }
};

bool per_direction(FrictionTerm t) { return t != FrictionTerm::StribeckExponent && t != FrictionTerm::LoadCoefficient; }

/// The index in `set` of (term, direction), or -1.
int find(const std::vector<FrictionParameterInfo>& set, FrictionTerm term, FrictionDirection direction) {
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set[i].term == term && set[i].direction == direction) return static_cast<int>(i);
  return -1;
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

/// One direction's start: the linear terms for one Stribeck velocity.
struct SideStart {
  double cost = 0.0, coulomb = 0.0, peak = 0.0, stribeck_velocity = 1e-3, viscous = 0.0, load = 0.0;
};

/// Starting points by variable projection: for fixed vs and delta the model
/// is linear in (Fc, Fs - Fc, c, mu); solve that on a grid of vs (by
/// iteratively reweighted least squares under the robust loss, so outliers
/// do not pick the start). Returns the grid's local minima of the robust
/// cost, best first (at most `count`).
std::vector<SideStart> grid_minima(const std::vector<const FrictionSample*>& s, const FrictionFitOptions& o, bool stribeck, bool load,
                                   std::size_t count) {
  const auto n = static_cast<Eigen::Index>(s.size());
  std::vector<SideStart> grid_points;
  const int grid = stribeck ? 41 : 1;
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
      if (stribeck) A(i, 1) = sgn * std::exp(-std::pow(std::abs(x.velocity) / vs, o.stribeck_exponent));
      A(i, 2) = x.velocity;
      if (load) A(i, 3) = sgn * x.transverse_force;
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
    grid_points.push_back({cost, y(0), y(1), vs, y(2), y(3)});
  }
  std::vector<SideStart> minima;
  for (std::size_t g = 0; g < grid_points.size(); ++g) {
    const double c = grid_points[g].cost;
    if ((g == 0 || c <= grid_points[g - 1].cost) && (g + 1 == grid_points.size() || c <= grid_points[g + 1].cost))
      minima.push_back(grid_points[g]);
  }
  std::sort(minima.begin(), minima.end(), [](const SideStart& x, const SideStart& y) { return x.cost < y.cost; });
  if (minima.size() > count) minima.resize(count);
  return minima;
}

/// The starts of the minimiser (unscaled Ceres variables, best first, at
/// most `count`). Asymmetric: each direction's samples get their own grid
/// (the directions share only mu, started at the mean of theirs), and the
/// pairs of their minima are ranked by their summed cost.
std::vector<std::vector<double>> initial_guesses(const std::vector<const FrictionSample*>& s, const FrictionFitOptions& o,
                                                 const VariableLayout& layout, std::size_t count) {
  const bool stribeck = o.form != FrictionForm::CoulombViscous;
  std::vector<std::pair<SideStart, SideStart>> pairs;  // (extension, retraction)
  if (!layout.asymmetric) {
    for (const SideStart& x : grid_minima(s, o, stribeck, o.load_dependent, count)) pairs.push_back({x, x});
  } else {
    std::vector<const FrictionSample*> ext, ret;
    for (const FrictionSample* x : s) (x->velocity > 0.0 ? ext : ret).push_back(x);
    const std::vector<SideStart> e = grid_minima(ext, o, stribeck, o.load_dependent, count);
    const std::vector<SideStart> r = grid_minima(ret, o, stribeck, o.load_dependent, count);
    for (const SideStart& x : e)
      for (const SideStart& y : r) pairs.push_back({x, y});
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const auto& p, const auto& q) { return p.first.cost + p.second.cost < q.first.cost + q.second.cost; });
    if (pairs.size() > count) pairs.resize(count);
  }
  std::vector<std::vector<double>> out;
  for (const auto& [e, r] : pairs) {
    std::vector<double> x(layout.size());
    for (std::size_t i = 0; i < layout.size(); ++i) {
      const SideStart& side = layout.set[i].direction == FrictionDirection::Retraction ? r : e;
      switch (layout.set[i].term) {
        case FrictionTerm::Coulomb: x[i] = side.coulomb; break;
        case FrictionTerm::StaticForce: x[i] = side.peak; break;
        case FrictionTerm::StribeckVelocity: x[i] = side.stribeck_velocity; break;
        case FrictionTerm::StribeckExponent: x[i] = o.stribeck_exponent; break;
        case FrictionTerm::Viscous: x[i] = side.viscous; break;
        case FrictionTerm::LoadCoefficient: x[i] = 0.5 * (e.load + r.load); break;
      }
    }
    out.push_back(std::move(x));
  }
  return out;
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

/// Scale floors of the Ceres variables (where a term starts at zero).
double scale_floor(FrictionTerm t) {
  switch (t) {
    case FrictionTerm::StribeckVelocity: return 1e-3;
    case FrictionTerm::LoadCoefficient: return 0.01;
    default: return 1.0;
  }
}

const char* direction_word(FrictionDirection d) { return d == FrictionDirection::Retraction ? "retraction" : "extension"; }

/// Data that cannot be fitted: too few samples, one sign of velocity only,
/// a load-dependent model without transverse forces.
void check_fittable(const std::string& who, const std::vector<const FrictionSample*>& fit, const FrictionFitOptions& o,
                    const std::vector<FrictionParameterInfo>& set) {
  const int p = static_cast<int>(std::count_if(set.begin(), set.end(), [](const FrictionParameterInfo& x) { return x.estimated; }));
  if (static_cast<int>(fit.size()) < 3 * p)
    throw InputError(who + ": too few samples for the model: " + std::to_string(fit.size()) + " to fit " + std::to_string(p) +
                     " parameters (need at least " + std::to_string(3 * p) + ")");
  const auto positive = std::count_if(fit.begin(), fit.end(), [](const FrictionSample* s) { return s->velocity > 0.0; });
  const auto negative = std::count_if(fit.begin(), fit.end(), [](const FrictionSample* s) { return s->velocity < 0.0; });
  if (!positive || !negative)
    throw InputError(who + ": the stroke velocity never changes sign (all " + (positive ? "positive" : "non-positive") +
                     "), so friction cannot be told from a force offset: add motions in both directions");
  if (o.asymmetric)
    for (FrictionDirection d : {FrictionDirection::Extension, FrictionDirection::Retraction}) {
      const int pd = static_cast<int>(std::count_if(set.begin(), set.end(), [d](const FrictionParameterInfo& x) { return x.estimated && x.direction == d; }));
      const auto nd = d == FrictionDirection::Extension ? positive : negative;
      if (nd < 3 * pd)
        throw InputError(who + ": too few " + direction_word(d) + " samples for the asymmetric model: " + std::to_string(nd) + " to fit " +
                         std::to_string(pd) + " " + direction_word(d) + " parameters (need at least " + std::to_string(3 * pd) + ")");
    }
  if (o.load_dependent && std::none_of(fit.begin(), fit.end(), [](const FrictionSample* s) { return s->transverse_force != 0.0; }))
    throw InputError(who + ": the load-dependent model needs a transverse_force column with non-zero values");
}

ActuatorFrictionFit fit_actuator(int actuator, const std::vector<const FrictionSample*>& fit,
                                 const std::vector<const FrictionSample*>& holdout, const FrictionFitOptions& o,
                                 const std::string& source) {
  const std::string who = source + ": actuator " + std::to_string(actuator);
  VariableLayout layout;
  layout.set = friction_parameter_set(o);
  layout.asymmetric = o.asymmetric;
  const std::vector<FrictionParameterInfo>& set = layout.set;
  const std::size_t n = set.size();
  const auto N = static_cast<Eigen::Index>(n);
  check_fittable(who, fit, o, set);
  const int p = static_cast<int>(std::count_if(set.begin(), set.end(), [](const FrictionParameterInfo& x) { return x.estimated; }));

  ActuatorFrictionFit out;
  out.actuator = actuator;
  out.fit_samples = fit.size();
  out.holdout_samples = holdout.size();
  out.estimated_count = p;
  // Starts: the best local minima of the variable-projection grid (the
  // Stribeck velocity makes the cost multi-modal); the best result is kept.
  std::vector<std::vector<double>> starts = initial_guesses(fit, o, layout, 3);
  for (std::vector<double>& x0 : starts)
    for (std::size_t k = 0; k < n; ++k) x0[k] = std::clamp(x0[k], set[k].lower, set[k].upper);
  // Scales from the best start; x is the scaled variable.
  layout.scale.resize(n);
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) {
    layout.scale[k] = std::max(std::abs(starts[0][k]), scale_floor(set[k].term));
    x[k] = starts[0][k] / layout.scale[k];
  }
  const std::vector<double>& scale = layout.scale;
  std::vector<double*> blocks(n);
  for (std::size_t k = 0; k < n; ++k) blocks[k] = &x[k];

  ceres::Problem problem;
  for (const FrictionSample* s : fit) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<FrictionResidual, kAsymmetricParameterCount>(
        new FrictionResidual{s->velocity, s->transverse_force, s->force - s->model_force, &layout});
    for (std::size_t k = 0; k < n; ++k) cost->AddParameterBlock(1);
    cost->SetNumResiduals(1);
    ceres::LossFunction* loss = nullptr;
    if (o.loss == RobustLoss::Huber) loss = new ceres::HuberLoss(o.loss_scale);
    if (o.loss == RobustLoss::Cauchy) loss = new ceres::CauchyLoss(o.loss_scale);
    problem.AddResidualBlock(cost, loss, blocks);
  }
  std::vector<double*> free_blocks;
  for (std::size_t k = 0; k < n; ++k) {
    if (!set[k].estimated) {
      problem.SetParameterBlockConstant(&x[k]);
      continue;
    }
    free_blocks.push_back(&x[k]);
    problem.SetParameterLowerBound(&x[k], 0, set[k].lower / scale[k]);
    if (std::isfinite(set[k].upper)) problem.SetParameterUpperBound(&x[k], 0, set[k].upper / scale[k]);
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
  std::vector<double> best_x = x;
  for (std::size_t start = 0; start < starts.size(); ++start) {
    for (std::size_t k = 0; k < n; ++k) x[k] = starts[start][k] / scale[k];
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
    std::vector<const double*> xp(n);
    for (std::size_t k = 0; k < n; ++k) xp[k] = &x[k];
    out.parameters = physical(xp.data(), layout);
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
    std::transform(r_fit.begin(), r_fit.end(), a.begin(), [](double v) { return std::abs(v); });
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
  std::vector<bool> null_space(n, false);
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
    for (Eigen::Index c = 0; static_cast<std::size_t>(c) < free_blocks.size(); ++c) {
      const std::size_t k = static_cast<std::size_t>(free_blocks[static_cast<std::size_t>(c)] - x.data());
      for (Eigen::Index i = rank; i < p; ++i)
        if (std::abs(svd.matrixV()(c, i)) > 0.1) null_space[k] = true;
      if (J.col(c).norm() == 0.0) null_space[k] = true;
    }
  }

  // Covariance of the free variables, scaled by the residual variance, then
  // mapped to the physical parameters (Fs = Fc + (Fs - Fc) per direction).
  // With a rank-deficient Jacobian the variables in its null space are held
  // fixed and the others get their covariance (exact when the held ones have
  // no effect, as Stribeck terms on fast data).
  Eigen::MatrixXd Cv = Eigen::MatrixXd::Constant(N, N, kNaN);
  std::vector<bool> in_covariance(n, false);
  {
    std::vector<double*> cov_blocks;
    for (std::size_t k = 0; k < n; ++k) {
      if (!set[k].estimated) continue;
      if (null_space[k]) {
        problem.SetParameterBlockConstant(&x[k]);
      } else {
        cov_blocks.push_back(&x[k]);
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
    for (double* a : cov_blocks)
      for (double* c : cov_blocks) pairs.emplace_back(a, c);
    if (cov_blocks.empty()) {
      out.covariance_message += out.covariance_message.empty() ? "no parameter left to estimate" : "";
    } else if (!cov.Compute(pairs, &problem)) {
      out.covariance_message = "ceres::Covariance::Compute failed (the Jacobian is numerically rank-deficient)";
      std::fill(in_covariance.begin(), in_covariance.end(), false);
    } else {
      out.covariance_available = true;
      const double variance = out.residual_std * out.residual_std;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          if (!in_covariance[i] || !in_covariance[j]) continue;
          double c = 0.0;
          cov.GetCovarianceBlock(&x[i], &x[j], &c);
          Cv(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = variance * scale[i] * scale[j] * c;
        }
    }
  }
  // Fs = Fc + peak: the static force's row adds its direction's Coulomb variable.
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(N, N);
  std::vector<int> coulomb_of(n, -1);  // for each static force, its direction's Coulomb index
  for (std::size_t k = 0; k < n; ++k)
    if (set[k].term == FrictionTerm::StaticForce) {
      coulomb_of[k] = find(set, FrictionTerm::Coulomb, set[k].direction);
      T(static_cast<Eigen::Index>(k), coulomb_of[k]) = 1.0;
    }
  // Fixed variables carry no uncertainty: zero them for the product, NaN after.
  const Eigen::MatrixXd Cz = Cv.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; });
  const Eigen::MatrixXd C = T * Cz * T.transpose();
  std::vector<bool> phys_cov(n, false);  // has a variance
  out.correlation = Eigen::MatrixXd::Constant(N, N, kNaN);
  out.estimates.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    ParameterEstimate& e = out.estimates[k];
    e.info = set[k];
    e.name = set[k].name;
    e.unit = set[k].unit;
    e.estimated = set[k].estimated;
    e.value = friction_parameter(out.parameters, set[k]);
    e.truth = kNaN;
    if (!e.estimated) {
      e.std_error = 0.0;
      e.lower_95 = e.upper_95 = e.value;
      continue;
    }
    // Fs has a variance when both its Fc and its peak have one.
    const bool has_var = in_covariance[k] && (coulomb_of[k] < 0 || in_covariance[static_cast<std::size_t>(coulomb_of[k])]);
    phys_cov[k] = has_var;
    e.no_covariance = !has_var;
    e.std_error = has_var ? std::sqrt(std::max(C(K, K), 0.0)) : kNaN;
    e.lower_95 = e.value - o.confidence_z * e.std_error;
    e.upper_95 = e.value + o.confidence_z * e.std_error;
    const double var = x[k] * scale[k];  // the unscaled Ceres variable
    const double lo = set[k].lower, hi = set[k].upper;
    e.on_bound = std::abs(var - lo) <= o.bound_tolerance * std::max(1.0, std::abs(lo)) ||
                 (std::isfinite(hi) && std::abs(var - hi) <= o.bound_tolerance * std::max(1.0, std::abs(hi)));
    e.rank_deficient = null_space[k];
    e.large_error = has_var && e.std_error > o.max_relative_std_error * std::abs(e.value);
  }
  for (Eigen::Index k = 0; k < N; ++k)
    for (Eigen::Index j = 0; j < N; ++j)
      if (phys_cov[static_cast<std::size_t>(k)] && phys_cov[static_cast<std::size_t>(j)]) out.correlation(k, j) = C(k, j) / std::sqrt(C(k, k) * C(j, j));
  // Without a Stribeck peak, vs has no effect on the force, and delta none
  // when no direction has a peak.
  bool any_peak = false, peaks = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (set[k].term != FrictionTerm::StaticForce || !set[k].estimated) continue;
    peaks = true;
    if (!out.estimates[k].on_bound) {
      any_peak = true;
      continue;
    }
    const int v = find(set, FrictionTerm::StribeckVelocity, set[k].direction);
    if (v >= 0) out.estimates[static_cast<std::size_t>(v)].rank_deficient = true;
  }
  const int delta = find(set, FrictionTerm::StribeckExponent, FrictionDirection::Both);
  if (peaks && !any_peak && set[static_cast<std::size_t>(delta)].estimated) out.estimates[static_cast<std::size_t>(delta)].rank_deficient = true;
  return out;
}

}  // namespace

std::vector<FrictionParameterInfo> friction_parameter_set(const FrictionFitOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  const bool stribeck = o.form != FrictionForm::CoulombViscous;
  const FrictionDirection side = o.asymmetric ? FrictionDirection::Extension : FrictionDirection::Both;
  auto direction_set = [&](FrictionDirection d, const std::string& prefix) {
    return std::vector<FrictionParameterInfo>{
        {FrictionTerm::Coulomb, d, prefix + "coulomb", "N", 0.0, inf, true},
        {FrictionTerm::StaticForce, d, prefix + "static_force", "N", 0.0, inf, stribeck},
        {FrictionTerm::StribeckVelocity, d, prefix + "stribeck_velocity", "m/s", o.min_stribeck_velocity, o.max_stribeck_velocity, stribeck},
        {FrictionTerm::Viscous, d, prefix + "viscous", "N s/m", 0.0, inf, true},
    };
  };
  const std::vector<FrictionParameterInfo> e = direction_set(side, "");
  std::vector<FrictionParameterInfo> set = {
      e[0], e[1], e[2],
      {FrictionTerm::StribeckExponent, FrictionDirection::Both, "stribeck_exponent", "-", o.min_stribeck_exponent, o.max_stribeck_exponent,
       o.form == FrictionForm::StribeckFreeExponent},
      e[3],
      {FrictionTerm::LoadCoefficient, FrictionDirection::Both, "load_coefficient", "-", 0.0, o.max_load_coefficient, o.load_dependent},
  };
  if (o.asymmetric)
    for (const FrictionParameterInfo& r : direction_set(FrictionDirection::Retraction, "retraction.")) set.push_back(r);
  return set;
}

double friction_parameter(const FrictionModel& m, const FrictionParameterInfo& p) {
  FrictionModel copy = m;
  return friction_parameter(copy, p.term, p.direction);
}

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

const ParameterEstimate& ActuatorFrictionFit::estimate(const std::string& name) const {
  for (const ParameterEstimate& e : estimates)
    if (e.name == name) return e;
  throw InputError("friction fit of actuator " + std::to_string(actuator) + ": no parameter '" + name + "'");
}

bool FrictionFitSummary::identifiable() const {
  return std::all_of(actuators.begin(), actuators.end(), [](const ActuatorFrictionFit& a) { return a.identifiable(); });
}

void FrictionFitSummary::set_truth(const FrictionTruth& truth) {
  for (ActuatorFrictionFit& a : actuators) {
    const auto& t = truth[static_cast<std::size_t>(a.actuator - 1)];
    if (!t) continue;
    for (ParameterEstimate& e : a.estimates) {
      // A symmetric fit of an asymmetric truth: its per-direction terms have no single true value.
      const bool undefined = t->asymmetric && e.info.direction == FrictionDirection::Both && per_direction(e.info.term);
      FrictionModel m = *t;
      if (!m.asymmetric) m.retraction = m.extension();  // a symmetric truth's retraction is its extension
      e.truth = undefined ? kNaN : friction_parameter(m, e.info);
    }
  }
}

double friction_of(const FrictionModel& m, const FrictionSample& s) {
  return friction_force(m, s.velocity, s.transverse_force, exact_terms());
}

void check_friction_fit(const FrictionData& data, const FrictionFitOptions& options) {
  if (!(options.loss_scale > 0.0) || !std::isfinite(options.loss_scale))
    throw InputError("friction fit: the loss scale must be a positive number of newtons, got " + format_number(options.loss_scale));
  const std::vector<std::string> motions = data.motions();
  for (const std::string& h : options.holdout)
    if (std::find(motions.begin(), motions.end(), h) == motions.end())
      throw InputError(data.source + ": holdout motion '" + h + "' is not in the data" +
                       (h == "seed" || h == "fast-seed" ? std::string(  // old spelling
                           " (the paper's steps are now called 'paper' and 'fast-paper')") : std::string()));
}

FrictionFitSummary fit_friction(const FrictionData& data, const FrictionFitOptions& options) {
  check_friction_fit(data, options);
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
