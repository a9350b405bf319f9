#pragma once
// The swing via-point problem: tune the times and heights (optionally the
// forward positions and the duration) of the swing foot's quintic via
// points to minimise the swing leg's actuator energy, subject to ground and
// obstacle clearance, stroke, Hooke angle, force and power limits, and
// ordered via times. Assembled from named variable sets, constraint sets
// and one cost term (optim::Problem); docs/swing-problem.md.
#include <memory>
#include <string>
#include <vector>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/trajectory/foot_path.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/optim/problem.hpp"
#include "landergait/problems/ground_profile.hpp"

namespace landergait::problems {

struct SwingProblemOptions {
  LegNumber leg{1};                      ///< 1..4
  int via_points = 3;                    ///< K, interior via points
  double duration = kPaperStepDuration;   ///< s (the start value when optimised)
  bool optimise_duration = false;
  double duration_min = 50.0, duration_max = 150.0;  ///< s
  bool optimise_forward = false;         ///< else forward positions follow the min-jerk profile of their times
  double step_length = kPaperStepLength;  ///< m, forward
  int samples = kPaperSampleCount;
  double min_time_gap = 0.05;            ///< fraction of the duration between via times (and the ends)
  double max_height = 0.15;              ///< m, bound on via heights
  GroundProfile ground;                  ///< obstacles (the start level is the ground)
  double clearance = 0.0;                ///< m, foot above the ground profile at interior samples
  double stroke_margin = 0.01;           ///< m, kept from every stroke limit
  double angle_margin = 0.02;            ///< rad, kept from every Hooke angle limit
  bool force_limits = true, power_limits = true;
  /// Samples (evenly spaced, both ends included) at which the leg limits are
  /// constraints; the final report checks every sample. Fewer rows keep the
  /// interior-point KKT systems small; 0 = every sample.
  int limit_samples = 50;
  /// Starting via points in the step frame (time, forward, height); empty:
  /// the paper's via points, scaled to the duration, repeated or thinned to K.
  std::vector<FootViaPoint<double>> start;
  EnergyOptions energy;
};

/// The decoded candidate: the path and its parameters.
struct SwingCandidate {
  FootPath<double> path;
  double duration = 0.0;
  std::vector<double> times, forward, heights;  ///< interior via points
};

/// Everything that does not change between evaluations.
class SwingSetup {
 public:
  /// Validates the options against the lander (throws InputError).
  SwingSetup(const LanderModel& lander, SwingProblemOptions options);

  const LanderModel& lander() const { return lander_; }
  const SwingProblemOptions& options() const { return options_; }
  const LegEnergyEvaluator& evaluator() const { return evaluator_; }

  /// Variable sets in problem order: via_time_gaps (K+1: t1, t2 - t1, ...,
  /// T - tK), via_heights (K), [via_forward (K)]. The path's duration is the
  /// sum of the gaps, so every candidate a solver tries is an ordered path.
  std::vector<optim::VariableSet> variable_sets() const;
  /// The path for a flat variable vector (problem order).
  SwingCandidate decode(const Eigen::VectorXd& x) const;
  /// Samples in O0 with derivatives with respect to the flat variables.
  ParametrizedTrajectory trajectory(const Eigen::VectorXd& x, Eigen::MatrixXd* step_position = nullptr,
                                    Eigen::MatrixXd* d_step_position = nullptr) const;
  /// The paper's own via points as a flat variable vector (the reference to beat).
  Eigen::VectorXd start() const;
  int variable_count() const;
  /// Flat index of component k of a variable set (the problem's layout).
  int column(const std::string& set, int k) const;
  /// The samples where the leg limits are constrained (options().limit_samples
  /// of them, evenly spaced, or every sample), ascending.
  const std::vector<int>& limit_samples() const { return limit_samples_; }

 private:
  LanderModel lander_;
  SwingProblemOptions options_;
  std::vector<int> limit_samples_;
  LegEnergyEvaluator evaluator_;
  StepFrame frame_;
  std::vector<FootViaPoint<double>> start_points_;
  optim::VariableLayout layout_;
};

/// Build the problem. Each call builds an independent instance (its own
/// evaluation cache), so a factory calling this is safe for parallel runs.
std::unique_ptr<optim::Problem> make_swing_problem(std::shared_ptr<const SwingSetup> setup);

/// The exact report (energy, margins, series) at a point.
EnergyReport evaluate_swing(const SwingSetup& setup, const Eigen::VectorXd& x, bool time_series = true);

}  // namespace landergait::problems
