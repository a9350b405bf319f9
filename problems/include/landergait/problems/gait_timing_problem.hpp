#pragma once
// The gait timing problem: choose the duration of every body-shift and
// swing phase of a crawl cycle, the body shifts and optionally every leg's
// swing via points and the step length, so that the lander walks on the least actuator energy
// (per metre or per cycle) while it stays statically stable, its stance
// feet neither pull nor slip, its legs stay inside their limits, its swing
// feet clear the ground and the cycle is fast enough. Assembled from named
// variable sets, constraint sets and one cost term (optim::Problem), with
// exact derivatives through the cycle evaluator (gait_cycle_rows.hpp);
// docs/gait-timing.md.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/optim/problem.hpp"

namespace landergait::problems {

enum class GaitObjective { PerMetre, PerCycle };

struct GaitTimingOptions {
  GaitObjective objective = GaitObjective::PerMetre;
  EnergyOptions energy;                          ///< metric and smoothing of the cost
  double shift_duration_min = 0.5, shift_duration_max = 12.0;  ///< s, every body-shift phase
  double swing_duration_min = 1.0, swing_duration_max = 24.0;  ///< s, every swing phase
  double baseline_phase_duration = 5.0;          ///< s, every phase of the baseline gait
  /// m, half-widths of the shift bounds around the baseline's shifts (and start offset)
  double shift_forward_range = 0.025, shift_sideways_range = 0.1;
  bool optimise_via_points = false;              ///< every leg's own swing via points (time, forward, height)
  double via_time_gap = 0.05;                    ///< fraction of the swing kept between neighbouring via time bounds
  double via_height_max = 0.15;                  ///< m
  /// The step length as a variable (set `step_length`, m) within
  /// [step_length_min, step_length_max], which must hold the gait's.
  bool optimise_step_length = false;
  double step_length_min = 0.0, step_length_max = 0.0;  ///< m
  double max_cycle_time = 0.0;                   ///< s, 0: no limit
  double min_speed = 0.0;                        ///< m/s, 0: no limit (the cycle time at most distance / min_speed)
  /// s, 0: free; else the cycle lasts exactly this (an equality: one point of
  /// the energy against cycle time curve). Exclusive with max_cycle_time and min_speed.
  double cycle_time = 0.0;
  double min_stability_margin = 0.05;            ///< m, s_min, every sample of every phase
  double min_normal_force = 5.0;                 ///< N, every stance foot
  double min_friction_margin = 0.0;              ///< N, mu F_n - |F_t| of every stance foot
  double stroke_margin = 0.005;                  ///< m, from every stroke limit
  double angle_margin = 0.02;                    ///< rad, from every Hooke angle limit
  bool force_limits = true, power_limits = true, conditioning = true;
  double clearance = 0.01;                       ///< m, swing foot above the ground at mid-swing (envelope 4u(1-u) h)
  int samples_per_phase = 0;                     ///< 0: the gait file's
};

/// One variable set's components: names, units and the gait parameters they are.
struct GaitVariableSet {
  std::string name;                   ///< "shift_durations", "via_points.leg_2", ...
  std::vector<std::string> components;
  std::vector<std::string> units;     ///< "s", "m", "1" (fractions)
  std::vector<int> parameters;        ///< indices into gait_parameters()
  std::vector<optim::Bounds> bounds;
};

/// Everything that does not change between evaluations.
class GaitTimingSetup {
 public:
  /// Validates the options against the lander and the gait (throws InputError
  /// naming the option). The baseline is the gait's leg order, shifts and via
  /// points with every phase lasting baseline_phase_duration.
  GaitTimingSetup(const LanderModel& lander, const GaitSpec& gait, GaitTimingOptions options);

  const LanderModel& lander() const { return lander_; }
  const GaitTimingOptions& options() const { return options_; }
  const GaitSpec& baseline_gait() const { return baseline_; }
  const GaitCycleEvaluator& baseline_evaluator() const { return *evaluator_; }
  const CycleRowLayout& layout() const { return layout_; }
  const std::vector<GaitVariableSet>& sets() const { return sets_; }
  int variable_count() const { return variable_count_; }
  double distance() const { return distance_; }                 ///< m travelled per cycle by the baseline
  /// m travelled per cycle at x: the baseline's, scaled by the step length when it is a variable.
  double distance(const Eigen::VectorXd& x) const;
  double max_cycle_time() const { return max_cycle_time_; }     ///< s, infinite when unlimited (the fixed time when fixed); the baseline's
  /// s, the limit at x: with min_speed and a variable step length it is distance(x) / min_speed.
  double max_cycle_time(const Eigen::VectorXd& x) const;
  /// Index of the step length in x, -1 when it is not a variable.
  int step_length_variable() const { return step_length_variable_; }
  bool cycle_time_fixed() const { return options_.cycle_time > 0.0; }  ///< the cycle time is an equality
  std::string objective_unit() const { return options_.objective == GaitObjective::PerMetre ? "J/m" : "J"; }
  std::vector<std::string> leg_names() const;

  std::vector<optim::VariableSet> variable_sets() const;
  Eigen::VectorXd baseline() const;                             ///< x of the baseline gait
  Eigen::VectorXd parameters(const Eigen::VectorXd& x) const;   ///< gait_parameters of the candidate
  GaitSpec decode(const Eigen::VectorXd& x) const;              ///< throws InputError on a wrong-sized x
  /// The variable's name in the user's terms ("swing_duration2", "via_points.leg_3.height1").
  std::string variable_name(int index) const;
  std::string variable_unit(int index) const;
  /// Objective at x from its cycle energy (J per cycle): per metre of distance(x), or per cycle.
  double objective_of(double energy_per_cycle, const Eigen::VectorXd& x) const;
  /// Its gradient w.r.t. the gait parameters from the energy's (dE/dtheta):
  /// per metre, the step length's entry also carries the distance's change.
  Eigen::VectorXd objective_gradient(double energy_per_cycle, const Eigen::VectorXd& energy_gradient, const Eigen::VectorXd& x) const;
  /// Nominal magnitude of each layout row (its kind's largest |value| on the baseline).
  const std::vector<double>& row_scales() const { return row_scales_; }
  optim::Bounds row_bounds(const CycleRow& row) const;
  /// One flag per gait parameter: is it a variable (the derivatives the problem needs)?
  const std::vector<bool>& wanted_parameters() const { return wanted_; }

 private:
  LanderModel lander_;
  GaitTimingOptions options_;
  GaitSpec baseline_;
  std::shared_ptr<const GaitCycleEvaluator> evaluator_;
  CycleRowLayout layout_;
  std::vector<GaitVariableSet> sets_;
  int variable_count_ = 0, step_length_variable_ = -1, step_length_parameter_ = -1;
  double distance_ = 0.0, max_cycle_time_ = 0.0;
  std::vector<double> row_scales_;
  std::vector<bool> wanted_;
};

/// Build the problem: variable sets shift_durations, swing_durations,
/// shifts[, step_length][, via_points.leg_N]; constraint sets cycle_time, stability.<phase>
/// (one per phase), contact, leg_limits, clearance (sampled, screenable,
/// sparse: a phase's rows depend on its phase's variables only); one cost
/// term, the smoothed energy per metre or per cycle. Each call builds an
/// independent instance (its own evaluation cache).
std::unique_ptr<optim::Problem> make_gait_timing_problem(std::shared_ptr<const GaitTimingSetup> setup);

/// The battery (or metric) energy of a cycle split by what it pays for
/// (exact terms, J per cycle): holding = the copper losses R I^2 (all of
/// them, dominant while a leg holds the lander at rest), friction = the
/// actuators' friction power |F_friction v|, motion = the rest (the work on
/// the lander, gear and no-load losses, minus regeneration).
struct GaitEnergySplit {
  double total = 0.0, holding = 0.0, friction = 0.0, motion = 0.0;
};
GaitEnergySplit gait_energy_split(const GaitCycleResult& result, const LanderModel& lander, EnergyMetric metric);

/// The baseline cycle's peak strut speed |v| (m/s) and peak actuator
/// mechanical power |F v| (W), over every sample, leg and strut: what the
/// smoothing widths are measured against (as the swing problem's start path
/// peaks). Throws InputError when the baseline cannot be evaluated.
struct GaitPeaks {
  double speed = 0.0, power = 0.0;
};
GaitPeaks baseline_peaks(const GaitTimingSetup& setup);
/// The setup's options with default smoothing widths scaled to the
/// baseline's own peaks (kDefaultGaitVelocitySmoothing and
/// kDefaultGaitBrakeSmoothing of the peak speed, kDefaultGaitPowerSmoothing
/// of the peak power; a width stays as it is when its peak is zero): a crawl
/// of 5 s phases moves its struts at mm/s, so the energy model's fixed
/// 0.1 mm/s and 1 mW defaults are no fit for every gait.
constexpr double kDefaultGaitVelocitySmoothing = 1e-2, kDefaultGaitPowerSmoothing = 1e-2, kDefaultGaitBrakeSmoothing = 1e-2;
GaitTimingOptions with_scaled_smoothing(const GaitTimingSetup& setup);

/// The most violated requirement at x (after a solve that failed or was
/// infeasible): which row or bound, its phase, leg and time, by how much.
struct GaitViolation {
  bool any = false;
  std::string what;        ///< "power_f1 front_right in phase 'swing 2 (front_right)' at t = 13.5 s: -12 W below its bound 0 W"
  double amount = 0.0;     ///< in the row's units
  double scaled = 0.0;     ///< amount / row scale
};
GaitViolation most_violated(const GaitTimingSetup& setup, const Eigen::VectorXd& x);

/// Every distinct crawl order of the four legs, up to the cycle's rotation
/// (the first step's leg fixed): 3! = 6 orders of leg numbers.
std::vector<std::array<LegNumber, 4>> distinct_crawl_orders(LegNumber first_leg);
/// The gait with the legs swinging in `order`: each step's sideways place is
/// on the side opposite its swing leg (as far as the gait's widest sideways
/// place), the forward shifts equal, the via points as the gait's.
GaitSpec with_leg_order(const GaitSpec& gait, const LanderModel& lander, const std::array<LegNumber, 4>& order);

}  // namespace landergait::problems
