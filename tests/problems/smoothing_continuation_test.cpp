// The smoothing continuation (smoothing_continuation.hpp) on the electrical
// metric, whose default-width optimum the issue found inflated: starting
// from an SLSQP optimum of the wide smoothing, tightening and re-solving
// drives |smoothed - exact| / exact under 0.1 %, and every number it reports
// is recomputed independently at its point. The same on a short crawl of
// the gait_timing type, whose stance legs hold the lander at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "landergait/common/format.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/smoothing_continuation.hpp"
#include "landergait/problems/study_problem.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "study_inputs.hpp"

using namespace landergait;
using namespace landergait::problems;

namespace {

/// The default study's step over the 30 mm ridge with 100 samples, on the
/// electrical metric. Widths <= 0: the scaled defaults (fractions of the
/// start path's peaks, swing_study_problem.hpp).
std::shared_ptr<const SwingStudyProblem> electrical_problem(double velocity, double power, const LanderModel& lander = default_lander()) {
  SwingProblemOptions o;
  o.samples = 100;
  o.limit_samples = 20;
  o.ground = GroundProfile({Obstacle::profile({0.01, 0.05, 0.09}, {0.0, 0.03, 0.0})});
  o.clearance = 0.005;
  o.energy.metric = EnergyMetric::Electrical;
  if (velocity <= 0.0 || power <= 0.0) {
    const SwingPeaks peaks = start_path_peaks(SwingSetup(lander, o));
    velocity = kDefaultVelocitySmoothing * peaks.speed;
    power = kDefaultPowerSmoothing * peaks.power;
    o.energy.smoothing.brake = kDefaultBrakeSmoothing * peaks.speed;
  }
  o.energy.smoothing.velocity = velocity;
  o.energy.smoothing.power = power;
  return std::make_shared<const SwingStudyProblem>(std::make_shared<const SwingSetup>(lander, o), "test", "test:1");
}

/// The reference lander with a holding brake (or self-locking screw) on every
/// drive that carries the load below `brake_speed`.
LanderModel braked_lander(double brake_speed) {
  LanderModel m = default_lander();
  for (auto& leg : m.legs)
    for (auto& s : leg.struts) {
      s.actuator.drive.holding_brake = true;
      s.actuator.drive.brake_speed = brake_speed;
    }
  return m;
}

/// A short crawl (4 samples per phase) of the gait_timing type on the
/// electrical metric, with the type's scaled default widths.
std::shared_ptr<const StudyProblem> gait_problem() {
  const StudyProblemInputs in = landergait::test::electrical_study_inputs();
  YamlReader r = YamlReader::from_string(
      "problem:\n  type: gait_timing\n  gait: ../gaits/crawl.yaml\n  samples_per_phase: 4\n  max_cycle_time: 60\n", "study.yaml");
  YamlReader p = r.child("problem");
  return study_problem_type("gait_timing").build(p, in);
}

/// SLSQP from the problem's own start, then the continuation from its point.
ContinuationSummary solve_then_continue(const StudyProblem& problem, const optim::SolverOptions& options) {
  const optim::RunRecord first = optim::solve("nlopt:slsqp", *problem.make_problem(), options);
  EXPECT_TRUE(first.feasible) << first.message;
  if (!first.feasible) return {};
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(first.best_x.data(), static_cast<Eigen::Index>(first.best_x.size()));
  return continue_smoothing(problem, "nlopt:slsqp", options, x0, first.best_objective);
}

/// The continuation started misleading and closed, each round feasible and
/// tightening every width by the factor; its numbers recomputed at its point.
void expect_closed(const StudyProblem& problem, const ContinuationSummary& c) {
  for (const ContinuationRound& r : c.rounds)
    std::printf("velocity %.3g m/s, power %.3g W, brake %.3g m/s: smoothed %.9g, exact %.9g, gap %.3g %%\n", r.smoothing.velocity,
                r.smoothing.power, r.smoothing.brake, r.smoothed, r.exact, 100.0 * r.gap);
  ASSERT_GE(c.rounds.size(), 2u);
  EXPECT_GT(c.rounds.front().gap, 1e-3) << "the wide smoothing must mislead here, else the test proves nothing";
  EXPECT_TRUE(c.converged) << c.warning;
  EXPECT_LE(c.gap, 1e-3);
  EXPECT_TRUE(c.warning.empty());
  EXPECT_GT(c.evaluations, 0);
  for (std::size_t k = 1; k < c.rounds.size(); ++k) {
    EXPECT_TRUE(c.rounds[k].feasible) << "round " << k;
    EXPECT_DOUBLE_EQ(c.rounds[k].smoothing.velocity, 0.1 * c.rounds[k - 1].smoothing.velocity);
    EXPECT_DOUBLE_EQ(c.rounds[k].smoothing.power, 0.1 * c.rounds[k - 1].smoothing.power);
    EXPECT_DOUBLE_EQ(c.rounds[k].smoothing.brake, 0.1 * c.rounds[k - 1].smoothing.brake);
  }
  // Independent recomputation at the final point: the exact energy and the smoothed objective at the final widths.
  EXPECT_NEAR(c.exact, problem.exact_objective(c.x), 1e-12 * std::abs(c.exact));
  EXPECT_NEAR(c.smoothed, problem.with_smoothing(c.smoothing)->make_problem()->objective(c.x), 1e-12 * std::abs(c.smoothed));
  EXPECT_NEAR(c.gap, std::abs(c.smoothed - c.exact) / c.exact, 1e-15);
}

TEST(SmoothingContinuation, DrivesTheGapUnderTenthOfAPercentOnTheElectricalMetric) {
  const auto problem = electrical_problem(0.0, 0.0);
  const ContinuationSummary c = solve_then_continue(*problem, optim::SolverOptions());
  expect_closed(*problem, c);
  // The final point is feasible for the exact problem's constraints too.
  const auto exact_problem = problem->with_smoothing(Smoothing{false, 1.0, 1.0, 1.0});
  const auto p = exact_problem->make_problem();
  EXPECT_LE(p->max_violation(c.x, p->constraints(c.x)), 1e-6);
}

TEST(SmoothingContinuation, ClosesOnTheElectricalMetricWithAHoldingBrake) {
  // Every drive holds with zero current below 0.2 mm/s, a tenth of the
  // step's peak strut speed: the brake's smooth step is tightened with the
  // other widths, from the scaled default (1 % of the peak speed).
  const auto problem = electrical_problem(0.0, 0.0, braked_lander(2e-4));
  const ContinuationSummary c = solve_then_continue(*problem, optim::SolverOptions());
  expect_closed(*problem, c);
  // The brake's width had to shrink too: at the final point, with the final
  // velocity, power and force widths but the brake's starting width, the
  // smoothed and exact energies are more than 0.1 % apart.
  Smoothing wide_brake = c.smoothing;
  wide_brake.brake = c.rounds.front().smoothing.brake;
  const double with_wide_brake = problem->with_smoothing(wide_brake)->make_problem()->objective(c.x);
  std::printf("at the final point with the starting brake width %.3g m/s: smoothed %.9g, exact %.9g\n", wide_brake.brake,
              with_wide_brake, c.exact);
  EXPECT_GT(std::abs(with_wide_brake - c.exact) / c.exact, 1e-3);
  // And the brake saves energy here: the same point without it costs more.
  const auto unbraked = electrical_problem(c.smoothing.velocity, c.smoothing.power);
  EXPECT_GT(unbraked->exact_objective(c.x), c.exact);
}

TEST(SmoothingContinuation, NoRoundsWhenTheGapIsAlreadySmall) {
  const auto problem = electrical_problem(1e-4, 1e-3);
  const optim::SolverOptions options;
  const Eigen::VectorXd x = problem->reference_point();
  // Claim the smoothed value equals the exact one: nothing to do, reported as converged.
  const ContinuationSummary c = continue_smoothing(*problem, "nlopt:slsqp", options, x, problem->exact_objective(x));
  EXPECT_EQ(c.rounds.size(), 1u);
  EXPECT_TRUE(c.converged);
  EXPECT_EQ(c.evaluations, 0);
}

TEST(SmoothingContinuation, WarnsWithBothNumbersWhenRoundsRunOut) {
  const auto problem = electrical_problem(1e-4, 1e-3);
  const optim::SolverOptions options;
  const Eigen::VectorXd x = problem->reference_point();
  ContinuationOptions none;
  none.max_rounds = 0;
  const double smoothed = problem->make_problem()->objective(x);
  const ContinuationSummary c = continue_smoothing(*problem, "nlopt:slsqp", options, x, smoothed, none);
  ASSERT_FALSE(c.converged);
  EXPECT_NE(c.warning.find(format_number(smoothed, 6)), std::string::npos) << c.warning;
  EXPECT_NE(c.warning.find(format_number(c.exact, 6)), std::string::npos) << c.warning;
}

TEST(SmoothingContinuation, ClosesOnTheGaitTimingProblem) {
  // Issue 9: on the crawl the gap stayed at 0.89 % after 6 rounds, down to
  // 1e-10 m/s and 1e-9 W: the stance legs hold the lander at rest (P = 0),
  // where the smoothed motoring step was 1/2 for every width
  // (smooth::motoring). Now every round tightens the gap.
  const auto problem = gait_problem();
  optim::SolverOptions options;
  options.run.max_evaluations = 40;  // each solve on a budget: the gap at the point is what is measured
  expect_closed(*problem, solve_then_continue(*problem, options));
}

}  // namespace
