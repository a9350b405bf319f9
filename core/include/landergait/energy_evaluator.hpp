#pragma once
// The actuator-energy cost evaluator: what every optimiser minimises and
// what users call from their own C++. One evaluator per (lander, leg,
// energy options); it is immutable, so threads share it and evaluate
// concurrently, each call with its own stack workspace.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "landergait/energy_model.hpp"
#include "landergait/foot_trajectory.hpp"
#include "landergait/lander_model.hpp"
#include "landergait/leg.hpp"
#include "landergait/leg_limits.hpp"

namespace landergait {

struct EnergyOptions {
  EnergyMetric metric = EnergyMetric::Electrical;
  Smoothing smoothing;            ///< for the cost and its gradient; reports also give exact values
  bool time_series = false;       ///< fill EnergyReport::series
  bool gradient = false;          ///< fill gradient and margin Jacobian (needs a ParametrizedTrajectory)
  bool margins = false;           ///< fill per-sample margins (implied by gradient)
};

/// Per-actuator figures, always with the exact (unsmoothed) terms.
struct ActuatorEnergyReport {
  double energy = 0.0;          ///< J, by the metric
  double positive_work = 0.0;   ///< J, integral of max(P, 0)
  double negative_work = 0.0;   ///< J, integral of min(P, 0)
  double electrical = 0.0;      ///< J, battery energy with regeneration
  double peak_force = 0.0;      ///< N, max |F|
  double peak_power = 0.0;      ///< W, max |P|
  double rms_current = 0.0;     ///< A
};

struct PhaseEnergy {
  std::string name;
  double start = 0.0, end = 0.0;  ///< s
  double energy = 0.0;            ///< J, exact, by the metric
};

/// Time series of one evaluation (exact values).
struct EnergySeries {
  std::vector<double> time;
  std::vector<std::array<double, 3>> force, friction, power, current, electrical;
};

/// Per-sample margins (positive = inside the limit), in this order per sample:
/// stroke lower b1..b3 (m), stroke upper b1..b3 (m), force f1..f3 (N),
/// power f1..f3 (W), Hooke angle (theta1 lower, theta1 upper, theta2 lower,
/// ..., theta6 upper) (rad).
inline constexpr int kMarginsPerSample = 24;
enum MarginOffset : int { kStrokeLowerMargin = 0, kStrokeUpperMargin = 3, kForceMargin = 6, kPowerMargin = 9, kHookeMargin = 12 };
std::vector<std::string> margin_names();

struct EnergyReport {
  int leg = 0;
  EnergyMetric metric = EnergyMetric::Electrical;
  double total = 0.0;            ///< J, the cost (smoothed if smoothing is on)
  double total_exact = 0.0;      ///< J, the same with exact terms
  std::array<ActuatorEnergyReport, 3> actuators;
  std::vector<PhaseEnergy> phases;
  double min_stroke_margin = 0.0;   ///< m
  double min_force_margin = 0.0;    ///< N
  double min_power_margin = 0.0;    ///< W
  double min_hooke_margin = 0.0;    ///< rad
  double max_condition_number = 0.0;
  std::vector<LimitViolation> violations;  ///< strokes, Hooke angles, singularities, force limits
  bool feasible() const { return violations.empty(); }

  Eigen::VectorXd gradient;         ///< dtotal/dtheta (P)
  Eigen::VectorXd margins;          ///< kMarginsPerSample * N
  Eigen::MatrixXd margin_jacobian;  ///< (kMarginsPerSample * N) x P
  EnergySeries series;
};

class LegEnergyEvaluator {
 public:
  /// Throws InputError for an out-of-range option.
  LegEnergyEvaluator(const LanderModel& lander, int leg, EnergyOptions options = {});

  const EnergyOptions& options() const { return options_; }
  const Leg& leg() const { return leg_; }

  /// Energy of the swing leg along sampled foot motion (O0). Throws
  /// InputError naming the sample time for NaN input or a non-finite result.
  EnergyReport evaluate(const FootTrajectory& trajectory) const;

  /// The same, plus the exact gradient with respect to the trajectory's
  /// parameters when options().gradient is set.
  EnergyReport evaluate(const ParametrizedTrajectory& trajectory) const;

 private:
  EnergyReport run(const FootTrajectory& samples, const ParametrizedTrajectory* param) const;

  Leg leg_;
  KinematicLimits limits_;
  EnergyOptions options_;
};

/// Name of a metric, and the metric for a name ("positive_work",
/// "absolute_work", "net_work", "electrical"); throws InputError.
std::string metric_name(EnergyMetric m);
EnergyMetric metric_from_name(const std::string& name);

}  // namespace landergait
