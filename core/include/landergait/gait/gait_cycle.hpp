#pragma once
// One cycle of a static crawl gait, evaluated sample by sample: the body's
// pose, the twelve actuators, the foot forces (distribution or given), the
// contact and stability margins, and the energy of every metric per cycle,
// metre, phase, leg and actuator through the per-sample energy terms of the
// swing evaluator (sample_terms.hpp). The public API beside
// LegEnergyEvaluator; docs/gait.md.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/gait/gait.hpp"
#include "landergait/gait/gait_cycle_rows.hpp"
#include "landergait/gait/gait_motion.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"
#include "landergait/energy/sample_terms.hpp"

namespace landergait {

inline constexpr std::array<EnergyMetric, 4> kEnergyMetrics{
    {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical}};

struct CycleOptions {
  /// Foot forces given per leg and time (W, ground on foot), the paper's way;
  /// empty: the distribution of GaitSpec::distribution.
  std::function<Vec3(LegNumber leg, double time)> foot_forces;
};

/// One phase of the cycle.
struct CyclePhase {
  std::string name;                 ///< "shift 1", "swing 1 (rear_right)", ...
  std::optional<LegNumber> swing_leg;  ///< empty: four feet down
  double start = 0.0, end = 0.0;    ///< s
  int first_sample = 0, last_sample = 0;  ///< indices into GaitCycleResult::samples (inclusive)
  double min_stability_margin = 0.0;      ///< m
};

/// Everything at one sample. Per-leg data in lander order.
struct CycleSample {
  int phase = 0;
  LanderSample<double> lander;                    ///< pose, feet, legs (kinematics, all joint forces), wrenches
  std::array<SampleTerms<double>, kLegCount> terms;  ///< exact actuator terms (electrical metric) and 24 margins per leg
  std::array<ContactMargins, kLegCount> contacts; ///< stance feet only (zero for the swing foot)
  DistributionSummary distribution;               ///< when distributed
  Vec3 mass_centre = Vec3::Zero();                ///< m, W, all 37 bodies
  double stability_margin = 0.0;                  ///< m
};

/// Energy of one metric (exact terms, trapezoidal rule per phase).
struct CycleEnergy {
  EnergyMetric metric = EnergyMetric::Electrical;
  double total = 0.0;                             ///< J per cycle
  std::vector<double> per_phase;                  ///< J
  std::array<double, kLegCount> per_leg{{0, 0, 0, 0}};
  std::array<std::array<double, 3>, kLegCount> per_actuator{};
  double per_metre = 0.0;                         ///< J/m, cost of transport
  double dimensionless = 0.0;                     ///< E / (m g d)
};

struct GaitCycleResult {
  std::string gait;
  double duration = 0.0;                          ///< s
  double distance = 0.0;                          ///< m, the body's travel (one step length along the ground)
  double mass = 0.0;                              ///< kg, all 37 bodies
  double gravity = 0.0;                           ///< m/s^2, |g|
  std::vector<CyclePhase> phases;
  std::vector<CycleSample> samples;
  std::array<CycleEnergy, 4> energy;              ///< in kEnergyMetrics order
  std::vector<ContactFlag> contact_flags;         ///< stance feet that pull or slip
  double min_stability_margin = 0.0;              ///< m
  const CycleEnergy& energy_of(EnergyMetric m) const;
};

/// The gait's free parameters, in this order: start offset (forward,
/// sideways), the shifts of steps 1..3 (forward 1..3, sideways 1..3; step 4's
/// shift closes the cycle: forward step_length minus the others, sideways
/// minus their sum), shift durations 1..4, swing durations 1..4, the step
/// length (it moves every foot swung so far, each swing's step and the
/// closing shift; the cycle's distance is proportional to it), the shared
/// swing via points (time fractions, forward fractions, heights), then the
/// own via points of every step that has them, step by step in the same
/// grouping ("step2_via_height1").
std::vector<std::string> gait_parameter_names(const GaitSpec& gait);
Eigen::VectorXd gait_parameters(const GaitSpec& gait);
/// The gait with parameters `theta` (step 4's shift recomputed).
GaitSpec with_gait_parameters(GaitSpec gait, const Eigen::VectorXd& theta);

/// A cycle's energy of one metric with smoothed terms, and its exact gradient.
struct CycleEnergyGradient {
  double value = 0.0;                 ///< J per cycle
  Eigen::VectorXd gradient;           ///< dE/dtheta, gait_parameters order
  std::vector<std::string> names;
};

class GaitCycleEvaluator {
 public:
  /// Throws InputError for an invalid gait (validate_gait).
  GaitCycleEvaluator(const LanderModel& lander, GaitSpec gait, CycleOptions options = {});

  const LanderModel& lander() const { return lander_; }
  const GaitSpec& gait() const { return gait_; }
  double duration() const;

  /// The lander's motion at time t (pose and feet; forces not yet set).
  /// Throws InputError for t outside the cycle.
  LanderSample<double> motion_at(double t) const;

  /// One cycle. Throws InputError naming phase, leg and time for a foot
  /// outside its leg's workspace, a swing foot below the ground, a centre
  /// of mass outside the support polygon (when static stability is
  /// required) or a support that cannot balance the lander.
  GaitCycleResult evaluate() const;

  /// The cycle's energy with the smoothing's terms (trapezoidal rule, the
  /// distribution's foot forces, no checks): the function whose gradient
  /// energy_gradient gives, from the same templated code.
  double smoothed_energy(EnergyMetric metric, const Smoothing& smoothing) const;
  /// Its exact gradient w.r.t. gait_parameters() by forward-mode AD
  /// (ceres::Jet) through the motion, the legs on their moving bases, the
  /// distribution and the energy terms, phase by phase with the phase's own
  /// parameters only (several passes of 14 derivative lanes for a phase with
  /// more than 3 via points). Throws InputError.
  CycleEnergyGradient energy_gradient(EnergyMetric metric, const Smoothing& smoothing) const;

  /// The sampled constraint rows of this gait's cycle (gait_cycle_rows.hpp).
  /// Throws InputError when a support polygon has fewer edges than feet
  /// (a foot inside the others' hull, or feet on a line).
  CycleRowLayout row_layout(const CycleRowOptions& options) const;
  /// The smoothed energy and the rows of `layout` (made by row_layout of an
  /// evaluator of a gait of the same structure), with exact derivatives
  /// w.r.t. gait_parameters() when `derivatives`: one templated pass per
  /// phase, run with double or ceres::Jet. `wanted` (one flag per gait
  /// parameter, null: all) limits the derivatives to those parameters (the
  /// others come back zero): a phase that needs 5 lanes or fewer runs a
  /// 5-lane Jet. No checks: a pose outside the model gives non-finite
  /// values, which the caller reports.
  CycleRowsResult evaluate_rows(EnergyMetric metric, const Smoothing& smoothing, const CycleRowLayout& layout,
                                bool derivatives, const std::vector<bool>* wanted = nullptr) const;

 private:
  struct PhasePlan {
    std::string name;
    double start = 0.0;
    PhaseMotion<double> motion;
  };

  LanderModel lander_;  ///< with the gait's gravity
  GaitSpec gait_;
  CycleOptions options_;
  std::vector<PhasePlan> plan_;
};

}  // namespace landergait
