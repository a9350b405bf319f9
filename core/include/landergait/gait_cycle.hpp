#pragma once
// One cycle of a static crawl gait, evaluated sample by sample: the body's
// pose, the twelve actuators, the foot forces (distribution or given), the
// contact and stability margins, and the energy of every metric per cycle,
// metre, phase, leg and actuator through the per-sample energy terms of the
// swing evaluator (sample_terms.hpp). The public API beside
// LegEnergyEvaluator; docs/gait.md.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "landergait/gait.hpp"
#include "landergait/lander_dynamics.hpp"
#include "landergait/sample_terms.hpp"

namespace landergait {

inline constexpr std::array<EnergyMetric, 4> kEnergyMetrics{
    {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical}};

struct CycleOptions {
  /// Foot forces given per leg and time (W, ground on foot), the seed's way;
  /// empty: the distribution of GaitSpec::distribution.
  std::function<Vec3(int leg, double time)> foot_forces;
};

/// One phase of the cycle.
struct CyclePhase {
  std::string name;                 ///< "shift 1", "swing 1 (rear_right)", ...
  int swing_leg = -1;               ///< -1: four feet down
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

 private:
  struct PhasePlan {
    std::string name;
    int swing_leg = -1;
    double start = 0.0, duration = 0.0;
    Vec3 body_from = Vec3::Zero(), body_to = Vec3::Zero();  ///< body origin, W
    std::array<Vec3, kLegCount> feet_from, feet_to;         ///< ground points, W
  };
  void motion_in_phase(const PhasePlan& p, double t, LanderSample<double>& s) const;

  LanderModel lander_;  ///< with the gait's gravity
  GaitSpec gait_;
  CycleOptions options_;
  std::vector<PhasePlan> plan_;
};

}  // namespace landergait
