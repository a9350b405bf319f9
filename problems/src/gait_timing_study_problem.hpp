#pragma once
// The gait timing problem (gait_timing_problem.hpp) as the study problem
// type "gait_timing": it reads its 'problem' section (docs/gait-timing.md)
// and adapts a GaitTimingSetup to StudyProblem, with the baseline gait
// (equal phases, the gait file's shifts) as the reference.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "landergait/problems/gait_timing_problem.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::problems {

class GaitTimingStudyProblem final : public StudyProblem {
 public:
  /// `every_leg_order`: 'leg_order: all', the study sweeps the type's 'leg_order' axis.
  explicit GaitTimingStudyProblem(std::shared_ptr<const GaitTimingSetup> setup, bool every_leg_order = false);

  const std::shared_ptr<const GaitTimingSetup>& setup() const { return setup_; }

  std::string type() const override;
  std::string summary() const override;
  std::unique_ptr<optim::Problem> make_problem() const override;
  /// The baseline gives a finite objective; each smoothing width is at most
  /// half the baseline's own peak actuator speed (velocity) or power.
  void check(const std::string& context) const override;
  Eigen::VectorXd reference_point() const override { return setup_->baseline(); }
  std::string reference_name() const override { return "baseline"; }
  std::string objective_unit() const override { return setup_->objective_unit(); }
  double exact_objective(const Eigen::VectorXd& x) const override;
  /// Durations (s), shifts (m) and via points by name; the cycle time, the
  /// exact energy and its split into holding, friction and motion; the
  /// bounds and rows active at x named by phase, leg and time.
  PointReport describe(const Eigen::VectorXd& x) const override;
  /// The cycle's series CSV in the form of `lander-gait gait` (series.csv).
  double write_solution(const std::filesystem::path& file, const Eigen::VectorXd& x) const override;
  Smoothing smoothing() const override { return setup_->options().energy.smoothing; }
  std::shared_ptr<const StudyProblem> with_smoothing(const Smoothing& smoothing) const override;
  std::vector<std::string> implied_sweeps() const override;
  std::vector<std::string> headline_quantities() const override { return {"cycle_time", "energy_holding", "energy_friction", "energy_motion"}; }

 private:
  std::shared_ptr<const GaitTimingSetup> setup_;
  bool every_leg_order_ = false;
};

/// The "gait_timing" type (registered built in).
std::shared_ptr<const StudyProblemType> gait_timing_study_problem_type();

}  // namespace landergait::problems
