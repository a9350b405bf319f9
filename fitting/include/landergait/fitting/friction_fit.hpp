#pragma once
// Friction identification with Ceres: for each actuator, the friction
// parameters that explain measured force minus frictionless model force,
// with their uncertainty and identifiability flags. The residual runs
// ceres::Jet parameters through core's friction_force (energy_model.hpp),
// the same code the energy evaluator uses. docs/friction-fit.md.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/model/actuator_model.hpp"
#include "landergait/fitting/friction_data.hpp"

namespace landergait::fitting {

/// Which terms of F = [Fc + (Fs - Fc) exp(-|v/vs|^delta) + mu |F_perp|] sgn(v) + c v are fitted.
enum class FrictionForm {
  CoulombViscous,        ///< Fc, c (Fs = Fc)
  Stribeck,              ///< Fc, Fs, vs, c; delta fixed at FrictionFitOptions::stribeck_exponent
  StribeckFreeExponent,  ///< Fc, Fs, vs, delta, c
};

enum class RobustLoss { Squared, Huber, Cauchy };

struct FrictionFitOptions {
  FrictionForm form = FrictionForm::Stribeck;
  bool load_dependent = false;       ///< also fit mu (needs the transverse_force column)
  /// Separate extension (v > 0) and retraction (v < 0) values of Fc, Fs, vs
  /// and c (docs/energy.md, eq. F1a); delta and mu stay shared, as in the model.
  bool asymmetric = false;
  double stribeck_exponent = 2.0;    ///< delta when the form does not fit it
  RobustLoss loss = RobustLoss::Squared;
  double loss_scale = 20.0;          ///< N: residuals beyond it count less (Huber: linearly, Cauchy: logarithmically)
  std::vector<std::string> holdout;  ///< motions left out of the fit and reported separately

  // Physical bounds (Fc, Fs - Fc, c, mu >= 0 always).
  double min_stribeck_velocity = 1e-5, max_stribeck_velocity = 1.0;  ///< m/s
  double min_stribeck_exponent = 0.25, max_stribeck_exponent = 10.0;
  double max_load_coefficient = 1.0;

  // Ceres trust-region (Levenberg-Marquardt) stopping rules.
  int max_iterations = 200;
  double function_tolerance = 1e-15;
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-14;

  // Identifiability flags.
  double max_relative_std_error = 0.25;  ///< std error / |value| above this: flagged
  double bound_tolerance = 1e-8;         ///< relative distance to a bound that counts as on it
  double rank_tolerance = 1e-8;          ///< singular value of the column-scaled Jacobian, relative to the largest
  double confidence_z = 1.959963984540054;  ///< 95 % two-sided, normal
};

/// A friction parameter is one term of one direction of motion.
enum class FrictionTerm { Coulomb, StaticForce, StribeckVelocity, StribeckExponent, Viscous, LoadCoefficient };
enum class FrictionDirection {
  Both,        ///< a symmetric fit's term, or delta and mu (shared by the two directions)
  Extension,   ///< v > 0 (the friction map's own keys)
  Retraction,  ///< v < 0 (the friction map's retraction block)
};

/// One parameter of the fit, as the fit describes it to its users.
struct FrictionParameterInfo {
  FrictionTerm term = FrictionTerm::Coulomb;
  FrictionDirection direction = FrictionDirection::Both;
  std::string name;          ///< key path in the lander file's friction map: "coulomb", "retraction.coulomb"
  std::string unit;
  /// Physical bounds; for static_force those of Fs - Fc (so Fs >= Fc by parametrisation).
  double lower = 0.0, upper = 0.0;
  bool estimated = false;    ///< false: held at its fixed value by the form
};

/// The parameter set of a fit: the six of FrictionModel's order (symmetric),
/// then, asymmetric, the retraction Fc, Fs, vs, c (10 in all). Indices below.
std::vector<FrictionParameterInfo> friction_parameter_set(const FrictionFitOptions& options);
enum FrictionParameterIndex {
  kCoulomb, kStaticForce, kStribeckVelocity, kStribeckExponent, kViscous, kLoadCoefficient,
  kRetractionCoulomb, kRetractionStaticForce, kRetractionStribeckVelocity, kRetractionViscous,
};
inline constexpr int kSymmetricParameterCount = 6, kAsymmetricParameterCount = 10;

/// The model's value of one parameter (a symmetric model's retraction is its extension).
template <class P> P& friction_parameter(FrictionParameters<P>& m, FrictionTerm term, FrictionDirection direction) {
  const bool retraction = direction == FrictionDirection::Retraction;
  switch (term) {
    case FrictionTerm::Coulomb: return retraction ? m.retraction.coulomb : m.coulomb;
    case FrictionTerm::StaticForce: return retraction ? m.retraction.static_force : m.static_force;
    case FrictionTerm::StribeckVelocity: return retraction ? m.retraction.stribeck_velocity : m.stribeck_velocity;
    case FrictionTerm::Viscous: return retraction ? m.retraction.viscous : m.viscous;
    case FrictionTerm::StribeckExponent: return m.stribeck_exponent;
    case FrictionTerm::LoadCoefficient: break;
  }
  return m.load_coefficient;
}
double friction_parameter(const FrictionModel& m, const FrictionParameterInfo& p);

struct ParameterEstimate {
  FrictionParameterInfo info;   ///< what the parameter is (name, unit, bounds, direction)
  std::string name, unit;       ///< copies of info's, the common look-ups
  bool estimated = false;       ///< = info.estimated; false: held fixed by the form
  double value = 0.0;
  double std_error = 0.0;       ///< 1 sigma; NaN when no covariance
  double lower_95 = 0.0, upper_95 = 0.0;
  double truth = 0.0;           ///< NaN unless the truth is known (FrictionFitSummary::set_truth)
  bool on_bound = false;        ///< at a physical bound (Fs on Fc, a term at 0, vs or delta at a limit)
  bool large_error = false;     ///< relative std error above max_relative_std_error
  bool rank_deficient = false;  ///< in the numerical null space of the Jacobian
  bool no_covariance = false;   ///< the covariance could not be computed
  bool identifiable() const { return !estimated || !(on_bound || large_error || rank_deficient || no_covariance); }
  std::string flags() const;    ///< comma-separated, "" when identifiable
};

struct ActuatorFrictionFit {
  int actuator = 1;                      ///< 1 main, 2 aux left, 3 aux right (all legs pooled)
  std::size_t fit_samples = 0, holdout_samples = 0;
  FrictionModel parameters;              ///< the fitted model (asymmetric when the fit is)
  std::vector<ParameterEstimate> estimates;  ///< in friction_parameter_set's order (6 or 10)
  Eigen::MatrixXd correlation;           ///< n x n over the estimates, NaN where not estimated
  bool covariance_available = false;     ///< for the parameters not flagged no_covariance
  std::string covariance_message;        ///< why not, or why only in part
  int estimated_count = 0, jacobian_rank = 0;
  double residual_std = 0.0;             ///< N, sqrt(2 cost / (n - p)); robust loss: 1.4826 MAD sqrt(n / (n - p))
  double rms_fit = 0.0, max_fit = 0.0;   ///< N, plain residuals on the fitting data
  double rms_holdout = 0.0, max_holdout = 0.0;  ///< N, on the held-out motions (NaN without)
  // Ceres
  std::string termination;               ///< CONVERGENCE, NO_CONVERGENCE, ...
  bool usable = false;                   ///< Ceres' IsSolutionUsable()
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  std::string ceres_report;              ///< Ceres' FullReport()
  bool identifiable() const;
  /// The estimate named `name` (FrictionParameterInfo::name); InputError if the fit has none.
  const ParameterEstimate& estimate(const std::string& name) const;
};

struct FrictionFitSummary {
  FrictionFitOptions options;
  std::string source;
  std::vector<ActuatorFrictionFit> actuators;  ///< those the data have, ascending
  std::vector<std::string> notes;              ///< what the reader should know (e.g. no model_force column)
  bool identifiable() const;
  /// Fills ParameterEstimate::truth (NaN for a symmetric fit's per-direction
  /// terms when the truth is asymmetric: no single true value exists).
  void set_truth(const FrictionTruth& truth);
};

/// Fits every actuator the data have. Throws InputError for data that
/// cannot be fitted (too few samples, a velocity that never changes sign,
/// load_dependent without transverse force, an unknown holdout motion).
FrictionFitSummary fit_friction(const FrictionData& data, const FrictionFitOptions& options = {});
/// The checks fit_friction makes before it fits (the loss scale, the holdout
/// motions): InputError for the first that fails. For `fit-friction --check`.
void check_friction_fit(const FrictionData& data, const FrictionFitOptions& options);

/// The friction force of `m` on one sample (exact sign), as the fit sees it.
double friction_of(const FrictionModel& m, const FrictionSample& s);

/// "coulomb-viscous", "stribeck", "stribeck-free-exponent"; InputError otherwise.
FrictionForm parse_friction_form(const std::string& text);
std::string to_string(FrictionForm form);
/// "squared", "huber:SCALE", "cauchy:SCALE" (SCALE in N, > 0); InputError otherwise.
void parse_robust_loss(const std::string& text, FrictionFitOptions& options);
std::string to_string(RobustLoss loss);

}  // namespace landergait::fitting
