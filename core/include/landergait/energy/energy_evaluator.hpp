#pragma once
// The actuator-energy cost evaluator: what every optimiser minimises and
// what users call from their own C++. One evaluator per (lander, leg,
// energy options); it is immutable, so threads share it and evaluate
// concurrently, each call with its own stack workspace.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "landergait/energy/energy_model.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/model/leg_number.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/energy/sample_terms.hpp"

namespace landergait {

struct EnergyOptions {
  EnergyMetric metric = EnergyMetric::Electrical;
  Smoothing smoothing;            ///< for the cost and its gradient; reports also give exact values
  bool time_series = false;       ///< fill EnergyReport::series
  bool gradient = false;          ///< fill EnergyReport::gradient, by a reverse sweep (needs a ParametrizedTrajectory)
  bool margins = false;           ///< fill per-sample margins (implied by margin_jacobian)
  bool margin_jacobian = false;   ///< fill EnergyReport::margin_jacobian, by reverse sweeps (needs a ParametrizedTrajectory)
  /// Samples whose margins get Jacobian rows, ascending; empty = every
  /// sample. Optimisers constrain the limits at a subset of the samples.
  std::vector<int> jacobian_samples;
  /// Which build of the sample kernel runs: "auto" (the widest this CPU
  /// supports), "baseline" (x86-64 SSE2, 2 lanes) or "avx2" (AVX2 + FMA, 4
  /// lanes). Results agree to round-off (docs/energy.md).
  std::string instruction_set = "auto";
  /// Name of the one phase in EnergyReport::phases (non-empty): what the
  /// samples are, e.g. a swing or a stance phase.
  std::string phase = "swing";
};

namespace detail {
struct SampleKernelInfo;
}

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

/// Names of the kMarginsPerSample margins of one sample (sample_terms.hpp).
std::vector<std::string> margin_names();

struct EnergyReport {
  LegNumber leg{1};              ///< 1..4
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
  Eigen::VectorXd margins;          ///< kMarginsPerSample * N (smoothed force and power margins if smoothing is on)
  /// d margins / dtheta: (kMarginsPerSample * M) x P, the margins of
  /// jacobian_samples[k] in rows kMarginsPerSample * k ...
  Eigen::MatrixXd margin_jacobian;
  std::vector<int> jacobian_samples;  ///< the M samples of margin_jacobian, ascending
  EnergySeries series;
};

class LegEnergyEvaluator {
 public:
  /// The evaluator of leg `leg` (1..4). Throws InputError for an out-of-range option.
  LegEnergyEvaluator(const LanderModel& lander, LegNumber leg, EnergyOptions options = {});

  const EnergyOptions& options() const { return options_; }
  const Leg& leg() const { return leg_; }
  /// The instruction set the kernel runs with ("baseline", "avx2").
  const std::string& instruction_set() const;

  /// Energy of the swing leg along sampled foot motion (O0). Throws
  /// InputError naming the sample time for NaN input or a non-finite result.
  EnergyReport evaluate(const FootTrajectory& trajectory) const;

  /// The same, plus the exact gradient of the cost and the Jacobian of the
  /// margins with respect to the trajectory's parameters when
  /// options().gradient / options().margin_jacobian are set.
  EnergyReport evaluate(const ParametrizedTrajectory& trajectory) const;

 private:
  EnergyReport run(const FootTrajectory& samples, const ParametrizedTrajectory* param) const;

  Leg leg_;
  KinematicLimits limits_;
  EnergyOptions options_;
  const detail::SampleKernelInfo* kernel_;
};

/// The sample kernel instruction_set "auto" picks on this CPU ("avx2", "baseline").
std::string sample_kernel_in_use();
/// Every sample kernel compiled into this build, narrowest first.
std::vector<std::string> sample_kernels_built();

/// Name of a metric, and the metric for a name ("positive_work",
/// "absolute_work", "net_work", "electrical"); throws InputError.
std::string metric_name(EnergyMetric m);
EnergyMetric metric_from_name(const std::string& name);

}  // namespace landergait
