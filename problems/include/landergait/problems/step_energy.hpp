#pragma once
// The energy of one given swing step (`lander-gait energy`, docs/energy.md,
// "The energy command"): every metric, friction included and named, and
// each actuator's split into drive work, friction loss, copper loss,
// drive-train loss and unrecovered generation. The step comes from named
// via points (command line or YAML file), a trajectory CSV, or a study's
// results folder.
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/trajectory/foot_path.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"

namespace landergait::problems {

/// One actuator over the step (J unless stated; exact terms, trapezoidal
/// rule on the sample times as LegEnergyEvaluator). Balances:
/// mechanical_work = drive_work + friction_loss, and
/// electrical = mechanical_work + copper_loss + drive_train_loss + unrecovered_generation.
struct ActuatorStepEnergy {
  double drive_work = 0.0;              ///< integral of f_drive v: the Newton-Euler drive force alone, no friction
  double drive_positive_work = 0.0;     ///< integral of max(f_drive v, 0): what `forces` reports as drive only
  double friction_loss = 0.0;           ///< integral of F_friction v (>= 0)
  double mechanical_work = 0.0;         ///< integral of P = (f_drive + F_friction) v
  double positive_work = 0.0;           ///< integral of max(P, 0)
  double negative_work = 0.0;           ///< integral of min(P, 0)
  double copper_loss = 0.0;             ///< integral of R I^2
  double drive_train_loss = 0.0;        ///< screw and gear efficiency, no-load current: terminal - mechanical - copper
  double unrecovered_generation = 0.0;  ///< (1 - eta_r) of the generated terminal energy, lost
  double electrical = 0.0;              ///< battery energy with regeneration
  double peak_force = 0.0;              ///< N, max |f_drive + F_friction|
  double peak_power = 0.0;              ///< W, max |P|
  double rms_current = 0.0;             ///< A
};

struct StepEnergy {
  LegNumber leg{1};            ///< 1..4
  std::string leg_name;        ///< the lander file's name of the leg
  std::string source;          ///< what was evaluated, e.g. "via points (command line)"
  std::string friction;        ///< friction_label(): the model the figures include
  std::string kernel;          ///< the sample kernel that ran
  EnergyMetric metric = EnergyMetric::Electrical;  ///< the evaluator's (for `energy`, exact)
  double energy = 0.0;         ///< J, the metric's exact value, as LegEnergyEvaluator's total_exact
  std::size_t samples = 0;
  double start_time = 0.0, end_time = 0.0;  ///< s
  // Every metric, friction included (J):
  double positive_work = 0.0, absolute_work = 0.0, net_work = 0.0, electrical = 0.0;
  double drive_positive_work = 0.0;  ///< J, the drive force alone (no friction), as `forces` reports
  std::array<ActuatorStepEnergy, 3> actuators;
  std::vector<LimitViolation> violations;
};

/// Evaluate with LegEnergyEvaluator (options.time_series is set here) and
/// split per actuator. Throws InputError.
StepEnergy evaluate_step_energy(const LanderModel& lander, LegNumber leg, const FootTrajectory& trajectory, EnergyOptions options,
                                const std::string& source);

/// A via point from "t=40,forward=0.1,height=0.02[,lateral=0]" (s, m; the
/// keys in any order, time also as "time"). Throws InputError naming the key.
FootViaPoint<double> parse_via_point(const std::string& text);

/// A step from a YAML file: duration (s), step_length (m) and via_points, a
/// list of {time, forward, height[, lateral]}.
struct ViaPointStep {
  double duration = kPaperStepDuration;
  double step_length = kPaperStepLength;
  std::vector<FootViaPoint<double>> via_points;
};
ViaPointStep read_via_point_step(const std::string& file);

/// The step's samples in the leg's base frame O0 (FootPath through the via
/// points, `samples` uniform times), as the swing problem samples it.
FootTrajectory via_point_trajectory(const LanderModel& lander, LegNumber leg, const ViaPointStep& step, int samples);

/// One step of a study's results folder: the study file named in runs.json
/// re-read, the run's point decoded by the study's own problem.
struct StudyStep {
  LanderModel lander;
  LegNumber leg{1};              ///< 1..4
  EnergyOptions energy;          ///< the study's
  FootTrajectory trajectory;
  std::string source;            ///< e.g. "results/x, sweep point 1, ipopt run 3 (best)"
  double study_exact_energy = 0.0;  ///< J, the study's own exact figure for it (runs.json), for comparison
};
/// `run`: "" = the best feasible run at the point over every solver; a
/// solver's label = its best feasible run; the study's reference name
/// (runs.json "reference_name") = the reference step. `point` is 1-based.
StudyStep read_study_step(const std::string& folder, const std::string& run, int point);

void print_step_energy(std::ostream& out, const StepEnergy& e);
nlohmann::json step_energy_json(const StepEnergy& e);

}  // namespace landergait::problems
