// The gait timing problem: exact objective gradient and constraint Jacobian
// against central differences through optim::Problem (every variable set,
// per-leg via points included), the sparse pattern (a phase's rows only on
// its variables), the baseline, bad options, a solve, and infeasible
// requirements reported with the most violated row, its phase, leg and time.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/gait_timing_problem.hpp"
#include "numdiff.hpp"

using namespace landergait;
using namespace landergait::problems;

namespace {

const LanderModel& lander() {
  static const LanderModel l = default_lander();
  return l;
}

GaitSpec crawl() { return load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", lander()); }

GaitTimingOptions small_options() {
  GaitTimingOptions o;
  o.samples_per_phase = 4;
  return o;
}

std::string error_of(const GaitTimingOptions& o) {
  try {
    GaitTimingSetup(lander(), crawl(), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// The objective's gradient and the constraints' Jacobian (dense and sparse,
/// the pattern filling at most `max_fill` of the matrix) against central
/// differences near the baseline.
void expect_derivatives_match_differences(const std::shared_ptr<const GaitTimingSetup>& setup, const optim::Problem& p, double max_fill) {
  const optim::Problem* problem = &p;
  // Near the baseline, off its symmetric values.
  Eigen::VectorXd x = setup->baseline();
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) += 1e-3 * std::sin(1.0 + i) * (setup->variable_unit(static_cast<int>(i)) == "s" ? 100 : 1);
  const Eigen::VectorXd grad = problem->gradient(x);
  const Eigen::MatrixXd J = problem->jacobian(x);
  const Eigen::VectorXd g0 = problem->constraints(x);
  // The sparse values are the dense Jacobian's entries (the pattern holds every derivative).
  const optim::JacobianStructure st = problem->jacobian_structure();
  Eigen::VectorXd values(st.nonzeros());
  problem->jacobian_values(x, st, values);
  Eigen::MatrixXd sparse = Eigen::MatrixXd::Zero(J.rows(), J.cols());
  for (int k = 0; k < st.nonzeros(); ++k) sparse(st.rows[static_cast<std::size_t>(k)], st.cols[static_cast<std::size_t>(k)]) += values(k);
  EXPECT_LE((sparse - J).cwiseAbs().maxCoeff(), 1e-12 * (1 + J.cwiseAbs().maxCoeff()));
  EXPECT_LT(st.nonzeros(), max_fill * static_cast<double>(J.size())) << "a phase's rows depend on its phase's variables only";
  const numdiff::StepRule step = numdiff::relative_step(1e-6);
  // Row 0 the objective, then the constraints.
  const Eigen::MatrixXd fd = numdiff::central_jacobian(
      [&](const Eigen::VectorXd& y) {
        Eigen::VectorXd out(1 + J.rows());
        out << problem->objective(y), problem->constraints(y);
        return out;
      },
      x, step);
  const double gscale = grad.cwiseAbs().maxCoeff();
  const numdiff::Mismatch objective = numdiff::worst_mismatch(
      grad.transpose(), fd.topRows(1), [&](Eigen::Index, Eigen::Index, double, double d) { return 1e-6 * (gscale + std::abs(d)); });
  EXPECT_TRUE(objective.ok()) << "objective: " << objective << " (" << problem->variable_name(static_cast<int>(objective.col)) << ")";
  const numdiff::Mismatch rows = numdiff::worst_mismatch(J, fd.bottomRows(J.rows()), [&](Eigen::Index r, Eigen::Index k, double, double d) {
    return 1e-6 * (std::abs(d) + J.row(r).cwiseAbs().maxCoeff()) +
           64 * std::numeric_limits<double>::epsilon() * (1 + std::abs(g0(r))) / step(k, x(k));
  });
  EXPECT_TRUE(rows.ok()) << rows << ": " << problem->constraint_name(static_cast<int>(std::max<Eigen::Index>(rows.row, 0))) << " / "
                         << problem->variable_name(static_cast<int>(std::max<Eigen::Index>(rows.col, 0)));
}

}  // namespace

TEST(GaitTimingProblem, DerivativesMatchCentralDifferences) {
  GaitTimingOptions o = small_options();
  o.optimise_via_points = true;
  o.max_cycle_time = 60.0;
  const auto setup = std::make_shared<const GaitTimingSetup>(lander(), crawl(), o);
  const auto problem = make_gait_timing_problem(setup);
  EXPECT_EQ(problem->num_variables(), 4 + 4 + 8 + 4 * 9);
  for (const char* set : {"shift_durations", "swing_durations", "shifts", "via_points.leg_1", "via_points.leg_4"})
    EXPECT_NO_THROW(problem->variable_set(set)) << set;
  for (const char* set : {"cycle_time", "stability.shift_1", "stability.swing_4", "contact", "leg_limits", "clearance"})
    EXPECT_GE(problem->constraint_offset(set), 0) << set;
  expect_derivatives_match_differences(setup, *problem, 0.25);
}

TEST(GaitTimingProblem, StepLengthDerivativesMatchCentralDifferences) {
  // The step length moves the swung feet, every swing step and the closing
  // shift, and the metres of the energy per metre; with min_speed the cycle
  // time's limit too (T <= d(L) / v: 60 s at the gait's 0.1 m).
  GaitTimingOptions o = small_options();
  o.optimise_step_length = true;
  o.step_length_min = 0.06;
  o.step_length_max = 0.14;
  o.min_speed = 0.1 / 60.0;
  const auto setup = std::make_shared<const GaitTimingSetup>(lander(), crawl(), o);
  const auto problem = make_gait_timing_problem(setup);
  ASSERT_EQ(problem->num_variables(), 4 + 4 + 8 + 1);
  EXPECT_EQ(setup->step_length_variable(), 16);
  EXPECT_EQ(setup->variable_name(16), "step_length");
  EXPECT_EQ(setup->variable_unit(16), "m");
  EXPECT_EQ(problem->variable_name(16), "step_length.step_length");
  EXPECT_EQ(problem->lower_bounds()(16), 0.06);
  EXPECT_EQ(problem->upper_bounds()(16), 0.14);
  EXPECT_NEAR(setup->max_cycle_time(setup->baseline()), 60.0, 1e-12);
  expect_derivatives_match_differences(setup, *problem, 0.5);  // 7 or 8 of 17 variables per phase
  // Every phase's rows but the first shift's depend on it; the cycle time row too.
  const Eigen::MatrixXd J = problem->jacobian(setup->baseline());
  EXPECT_NE(J(problem->constraint_offset("cycle_time"), 16), 0.0);
  EXPECT_EQ(J.col(16).segment(problem->constraint_offset("stability.shift_1"), 4 * 5).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(J.col(16).segment(problem->constraint_offset("stability.swing_1"), 3 * 5).cwiseAbs().maxCoeff(), 0.0);
}

TEST(GaitTimingProblem, BaselineHasEqualPhasesAndMidRangeShifts) {
  GaitTimingOptions o = small_options();
  o.baseline_phase_duration = 6.0;
  const GaitTimingSetup setup(lander(), crawl(), o);
  for (const GaitStep& s : setup.baseline_gait().steps) {
    EXPECT_EQ(s.shift_duration, 6.0);
    EXPECT_EQ(s.swing_duration, 6.0);
  }
  const Eigen::VectorXd x = setup.baseline();
  const auto sets = setup.variable_sets();
  int i = 0;
  for (const auto& s : sets)
    for (int c = 0; c < s.size(); ++c, ++i) {
      if (s.name() != "shifts") continue;
      EXPECT_NEAR(x(i), 0.5 * (s.bounds()[static_cast<std::size_t>(c)].lower + s.bounds()[static_cast<std::size_t>(c)].upper), 1e-15);
    }
  EXPECT_EQ(setup.variable_name(4 + 1), "swing_duration2");
  EXPECT_EQ(setup.variable_unit(4 + 1), "s");
  EXPECT_NEAR(setup.distance(), 0.1, 1e-12);
}

TEST(GaitTimingProblem, BadOptionsNameTheKey) {
  const auto has = [](const std::string& e, const std::string& part) { EXPECT_NE(e.find(part), std::string::npos) << e; };
  GaitTimingOptions o = small_options();
  o.shift_duration_min = 5;
  o.shift_duration_max = 2;
  has(error_of(o), "'shift_duration_bounds': need 0 < min < max");
  o = small_options();
  o.baseline_phase_duration = 30;
  has(error_of(o), "'baseline_phase_duration'");
  o = small_options();
  o.max_cycle_time = 3;
  has(error_of(o), "'max_cycle_time': the cycle time limit 3 s is below the shortest cycle");
  o = small_options();
  o.max_cycle_time = 50;
  o.min_speed = 0.01;
  has(error_of(o), "not both");
  o = small_options();
  o.min_stability_margin = -1;
  has(error_of(o), "'min_stability_margin'");
  // The step length's bounds: positive, ordered, around the gait's 0.1 m; only with the variable.
  for (const auto& [lo, hi] : {std::make_pair(0.0, 0.12), std::make_pair(-0.05, 0.12), std::make_pair(0.12, 0.08), std::make_pair(0.1, 0.1)}) {
    o = small_options();
    o.optimise_step_length = true;
    o.step_length_min = lo;
    o.step_length_max = hi;
    has(error_of(o), "'step_length_bounds': need 0 < min < max, got [");
  }
  o.step_length_min = 0.11;
  o.step_length_max = 0.2;
  has(error_of(o), "'step_length_bounds': [0.11, 0.2] m must hold the gait's step_length 0.1 m");
  o.optimise_step_length = false;
  has(error_of(o), "'step_length_bounds': given ([0.11, 0.2] m) but the step length is not a variable");
}

// The study's formulation (data/studies/gait_timing.yaml): with every forward
// shift within 25 +- 5 mm no shift phase is empty, and the optimum has no
// duration on a bound. Why: moving any duration to either bound, the others
// kept, costs exact energy; a swing at its upper bound pays more holding (the
// copper losses of the legs that hold the lander), one at its lower bound more
// friction (viscous, with the strut speeds). docs/gait-timing.md, "Results".
TEST(GaitTimingProblem, EveryShiftMovesTheBodyAndTheOptimumIsInterior) {
  GaitTimingOptions o = small_options();
  o.shift_forward_range = 0.005;
  o.shift_duration_min = 0.1;
  o.max_cycle_time = 60.0;
  o = with_scaled_smoothing(GaitTimingSetup(lander(), crawl(), o));
  const auto setup = std::make_shared<const GaitTimingSetup>(lander(), crawl(), o);
  const auto problem = make_gait_timing_problem(setup);
  // SLSQP reads its rows within 0.3 of their scale, as the study does
  // (docs/gait-timing.md, "The main job": with 0.1 it can end infeasible).
  optim::SolverOptions solver;
  solver.screening.near = 0.3;
  const optim::RunRecord r = optim::solve("nlopt:slsqp", *problem, solver);
  ASSERT_TRUE(r.feasible) << r.message;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
  for (const GaitStep& s : setup->decode(x).steps) EXPECT_GE(s.shift_forward, 0.01 - 1e-9);  // the closing fourth too
  const auto split_at = [&](const Eigen::VectorXd& at) {
    return gait_energy_split(GaitCycleEvaluator(setup->lander(), setup->decode(at)).evaluate(), setup->lander(), o.energy.metric);
  };
  const GaitEnergySplit best = split_at(x);
  const Eigen::VectorXd lo = problem->lower_bounds(), hi = problem->upper_bounds();
  for (Eigen::Index i = 0; i < 8; ++i) {  // shift_duration1..4, swing_duration1..4
    const std::string name = setup->variable_name(static_cast<int>(i));
    EXPECT_GT(x(i) - lo(i), 1e-2 * (hi(i) - lo(i))) << name << " on its lower bound";
    EXPECT_GT(hi(i) - x(i), 1e-2 * (hi(i) - lo(i))) << name << " on its upper bound";
    for (const double bound : {lo(i), hi(i)}) {
      Eigen::VectorXd moved = x;
      moved(i) = bound;
      const GaitEnergySplit at = split_at(moved);
      EXPECT_GT(at.total, best.total) << name << " = " << bound;
      if (i >= 4) {  // a swing: holding against friction
        if (bound == hi(i)) {
          EXPECT_GT(at.holding, best.holding) << name << " = " << bound;
        } else {
          EXPECT_GT(at.friction, best.friction) << name << " = " << bound;
        }
      }
    }
  }
}

TEST(GaitTimingProblem, CrawlOrdersAreDistinctUpToRotation) {
  const auto orders = distinct_crawl_orders(LegNumber(1));
  ASSERT_EQ(orders.size(), 6u);
  for (const auto& order : orders) {
    const GaitSpec g = with_leg_order(crawl(), lander(), order);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(g.steps[k].leg, order[k]);
    EXPECT_NO_THROW(validate_gait(g, lander()));
  }
  // The gait file's own order gives back its own shifts.
  const GaitSpec c = crawl();
  const GaitSpec same = with_leg_order(c, lander(), {c.steps[0].leg, c.steps[1].leg, c.steps[2].leg, c.steps[3].leg});
  EXPECT_NEAR(same.start_sideways, c.start_sideways, 1e-12);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(same.steps[k].shift_sideways, c.steps[k].shift_sideways, 1e-12);
}
