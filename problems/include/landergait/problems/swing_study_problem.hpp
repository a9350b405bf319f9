#pragma once
// The swing via-point problem (swing_problem.hpp) as the study problem type
// "swing_via_points": it reads its 'problem' section (docs/studies.md) and
// adapts a SwingSetup to StudyProblem, with the paper's own via points as the
// reference.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "landergait/problems/study_problem.hpp"
#include "landergait/problems/swing_problem.hpp"

namespace landergait::problems {

class SwingStudyProblem final : public StudyProblem {
 public:
  /// `source` and `smoothing_location` ("file:line" of 'energy.smoothing',
  /// empty when the defaults apply) locate the smoothing errors of check().
  SwingStudyProblem(std::shared_ptr<const SwingSetup> setup, std::string source, std::string smoothing_location);

  const std::shared_ptr<const SwingSetup>& setup() const { return setup_; }

  std::string type() const override;
  std::unique_ptr<optim::Problem> make_problem() const override;
  /// The start path gives a finite energy; each smoothing width is at most
  /// half the start path's own peak actuator speed (velocity) or power.
  void check(const std::string& context) const override;
  Eigen::VectorXd reference_point() const override;
  std::string reference_name() const override { return "paper"; }
  std::string objective_unit() const override { return "J"; }
  double exact_objective(const Eigen::VectorXd& x) const override;
  PointReport describe(const Eigen::VectorXd& x) const override;
  /// t, foot (step frame), ground, and per actuator force, power, current.
  double write_solution(const std::filesystem::path& file, const Eigen::VectorXd& x) const override;
  std::string summary() const override;
  Smoothing smoothing() const override { return setup_->evaluator().options().smoothing; }
  std::shared_ptr<const StudyProblem> with_smoothing(const Smoothing& smoothing) const override;

 private:
  std::shared_ptr<const SwingSetup> setup_;
  std::string source_, smoothing_location_;
};

/// The "swing_via_points" type (registered built in). Its sweep axes:
/// step_length (start forward positions scale with it), obstacle_height
/// (every obstacle scaled so the tallest point has it), duration (start
/// times scale with it).
std::shared_ptr<const StudyProblemType> swing_study_problem_type();

/// The columns of the trajectory CSV that write_solution writes, in order
/// (the study's plots address them by these names).
const std::vector<std::string>& swing_trajectory_columns();
/// The start path's peak actuator speed (m/s, over the three struts) and
/// peak mechanical power (W): what the smoothing widths are measured against.
struct SwingPeaks {
  double speed = 0.0, power = 0.0;
};
SwingPeaks start_path_peaks(const SwingSetup& setup);

/// Default smoothing widths as fractions of the start path's own peaks
/// (used when the study sets no 'energy.smoothing'): a 100 s step moves its
/// struts at mm/s, a 1 s step at m/s, so no fixed width fits both. The
/// holding brake's width is a speed too, so it scales with the peak speed.
constexpr double kDefaultVelocitySmoothing = 1e-2, kDefaultPowerSmoothing = 1e-2, kDefaultBrakeSmoothing = 1e-2;

/// The options of a swing_via_points problem; throws std::invalid_argument for another type.
const SwingProblemOptions& swing_options(const StudyProblem& problem);

}  // namespace landergait::problems
