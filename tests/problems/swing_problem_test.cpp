// The swing via-point problem: exact derivatives of the cost and of every
// constraint against finite differences, and the optimum it reaches on the
// paper's step from Ipopt and SLSQP.
#include <gtest/gtest.h>

#include <map>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/swing_problem.hpp"
#include "numdiff.hpp"

using namespace landergait;
using namespace landergait::problems;

namespace {

SwingProblemOptions paper_step_over_obstacle(int samples) {
  SwingProblemOptions o;
  o.samples = samples;
  o.ground = GroundProfile({Obstacle::profile({0.01, 0.05, 0.09}, {0.0, 0.03, 0.0})});
  o.clearance = 0.005;
  o.energy.metric = EnergyMetric::PositiveWork;
  return o;
}

const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}

/// Central differences of the problem's objective and constraints.
void check_derivatives(const optim::Problem& p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd g = p.gradient(x);
  const Eigen::MatrixXd J = p.jacobian(x);
  // Steps in each variable's unit (s for gaps, m for heights) small enough
  // for the truncation error of the smoothed integrand.
  const numdiff::StepRule step = [](Eigen::Index, double xk) { return std::abs(xk) > 1.0 ? 1e-6 * std::abs(xk) : 1e-7; };
  // Row 0 the objective, then the constraints.
  const Eigen::MatrixXd fd = numdiff::central_jacobian(
      [&](const Eigen::VectorXd& y) {
        Eigen::VectorXd out(1 + J.rows());
        out << p.objective(y), p.constraints(y);
        return out;
      },
      x, step);
  const double gnorm = g.norm();
  const numdiff::Mismatch objective = numdiff::worst_mismatch(
      g.transpose(), fd.topRows(1), [&](Eigen::Index, Eigen::Index, double, double d) { return 1e-6 * std::abs(d) + 1e-8 * gnorm; });
  EXPECT_TRUE(objective.ok()) << "objective: " << objective << " (" << p.variable_name(static_cast<int>(objective.col)) << ")";
  const Eigen::VectorXd c0 = p.constraints(x);
  // Magnitude of each constraint set's values: the round-off of a value
  // scales with its set's magnitude, not with the (possibly tiny) value.
  std::map<std::string, double> magnitude;
  auto set_of = [&](Eigen::Index r) {
    const std::string n = p.constraint_name(static_cast<int>(r));
    return n.substr(0, n.find('.'));
  };
  for (Eigen::Index r = 0; r < c0.size(); ++r) magnitude[set_of(r)] = std::max(magnitude[set_of(r)], std::abs(c0(r)));
  const numdiff::Mismatch rows = numdiff::worst_mismatch(J, fd.bottomRows(J.rows()), [&](Eigen::Index r, Eigen::Index k, double, double d) {
    const double scale = J.row(r).cwiseAbs().maxCoeff();
    // Round-off of the difference quotient: a few ulps of the set's magnitude over h.
    const double roundoff = 8 * std::numeric_limits<double>::epsilon() * magnitude[set_of(r)] / step(k, x(k));
    return 1e-6 * std::abs(d) + 1e-8 * scale + roundoff + 1e-12;
  });
  EXPECT_TRUE(rows.ok()) << rows << ": " << p.constraint_name(static_cast<int>(std::max<Eigen::Index>(rows.row, 0))) << " / "
                         << p.variable_name(static_cast<int>(std::max<Eigen::Index>(rows.col, 0)));
}

}  // namespace

TEST(SwingProblem, SwingsTheLegNumberedInItsOptions) {
  SwingProblemOptions o;
  o.leg = LegNumber(3);
  o.samples = 41;
  const SwingSetup setup(lander(), o);
  EXPECT_EQ(setup.evaluator().leg().number(), LegNumber(3));
  EXPECT_EQ(setup.evaluator().leg().model().name, lander().legs[2].name);
  EXPECT_EQ(evaluate_swing(setup, setup.start(), false).leg, LegNumber(3));
}

TEST(SwingProblem, StartIsThePapersOwnViaPoints) {
  const SwingSetup setup(lander(), paper_step_over_obstacle(400));
  const SwingCandidate c = setup.decode(setup.start());
  ASSERT_EQ(c.times.size(), 3u);
  EXPECT_NEAR(c.duration, 100.0, 1e-12);
  EXPECT_NEAR(c.times[0], 20.0, 1e-12);
  EXPECT_NEAR(c.times[1], 40.0, 1e-12);
  EXPECT_NEAR(c.times[2], 80.0, 1e-12);
  EXPECT_NEAR(c.heights[1], 0.050, 1e-15);
}

TEST(SwingProblem, ExactDerivativesOfCostAndConstraints) {
  for (int variant = 0; variant < 3; ++variant) {
    SwingProblemOptions o = paper_step_over_obstacle(120);
    o.limit_samples = 20;
    // Smoothing wide enough that round-off in the rates at rest (1e-16 m/s,
    // amplified by the friction slope F_c / eps) stays below the differences.
    o.energy.smoothing.power = 1e-2;
    o.energy.smoothing.velocity = 1e-2;
    if (variant == 1) {
      o.energy.metric = EnergyMetric::Electrical;
      o.optimise_forward = true;
    }
    if (variant == 2) {
      o.optimise_duration = true;
      o.duration = 3.0;
      o.duration_min = 2.0;
      o.duration_max = 4.0;
      o.energy.metric = EnergyMetric::AbsoluteWork;
    }
    auto setup = std::make_shared<const SwingSetup>(lander(), o);
    const auto p = make_swing_problem(setup);
    Eigen::VectorXd x = p->start();
    x(1) *= 1.1;  // off the paper's symmetric timing
    x(0) *= 0.93;
    check_derivatives(*p, x);
  }
}

TEST(SwingProblem, IpoptAndSlsqpAgreeAndBeatThePapersViaPoints) {
  // Nonconvex: several local minima. Each solver starts from the paper's own
  // via points and from seeded random points, and both beat the paper's via
  // points by a quarter.
  auto setup = std::make_shared<const SwingSetup>(lander(), paper_step_over_obstacle(200));
  const optim::ProblemFactory factory = [setup] { return make_swing_problem(setup); };
  const auto p = factory();
  const double paper_energy = p->objective(p->start());
  optim::SolverOptions so;
  // A budget in evaluations, not seconds: the result must not depend on the
  // machine's speed (or a sanitizer build's).
  so.run.max_evaluations = 4000;
  optim::MultiStartOptions ms;
  ms.runs = 3;
  ms.jobs = 2;
  ms.base_seed = 1;
  double best[2];
  Eigen::VectorXd xbest[2];
  const char* solvers[2] = {"ipopt", "nlopt:slsqp"};
  for (int s = 0; s < 2; ++s) {
    const optim::MultiStartResult r = optim::run_multistart(factory, solvers[s], so, ms);
    ASSERT_NE(r.best(), nullptr);
    EXPECT_TRUE(r.best()->feasible);
    best[s] = r.best()->best_objective;
    xbest[s] = Eigen::Map<const Eigen::VectorXd>(r.best()->best_x.data(), static_cast<Eigen::Index>(r.best()->best_x.size()));
    std::cout << solvers[s] << ": best " << best[s] << " J (paper's via points " << paper_energy << " J), x = "
              << xbest[s].transpose() << "\n";
  }
  EXPECT_LT(best[0], 0.75 * paper_energy);
  EXPECT_LT(best[1], 0.75 * paper_energy);
  // Which basin a start falls into depends on round-off along the way; in
  // the best one found, both solvers started there stop at the same point:
  // neither improves on it by more than 1e-4, and their points agree (gaps to
  // 0.1 s of 100 s, heights to 0.1 mm: the optimum is flat along its active
  // constraints, the objectives agree far closer).
  const Eigen::VectorXd x_star = best[0] <= best[1] ? xbest[0] : xbest[1];
  const double f_star = std::min(best[0], best[1]);
  Eigen::VectorXd polished[2];
  double f_polished[2];
  for (int s = 0; s < 2; ++s) {
    optim::SolverOptions from = so;
    from.run.start = x_star;
    const optim::RunRecord r = optim::solve(solvers[s], *factory(), from);
    EXPECT_TRUE(r.feasible) << solvers[s];
    f_polished[s] = r.best_objective;
    polished[s] = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
    std::cout << solvers[s] << " from the best point: " << f_polished[s] << " J, x = " << polished[s].transpose() << "\n";
    EXPECT_GT(f_polished[s], f_star * (1.0 - 1e-4)) << solvers[s] << " improves on the best point found";
  }
  EXPECT_NEAR(f_polished[0], f_polished[1], 1e-4 * f_star);
  EXPECT_LT((polished[0].head(4) - polished[1].head(4)).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT((polished[0].tail(3) - polished[1].tail(3)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SwingProblemErrors, BadOptionsNameTheKey) {
  auto expect = [](SwingProblemOptions o, const std::string& part) {
    try {
      SwingSetup(lander(), o);
      ADD_FAILURE() << "expected an error containing " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  SwingProblemOptions o;
  EXPECT_THROW(o.leg = LegNumber(5), InputError);  // a leg outside 1..4 cannot be named
  o.via_points = 0;
  expect(o, "'via_points'");
  o = {};
  o.samples = 2;
  expect(o, "'samples'");
  o = {};
  o.min_time_gap = 0.3;
  expect(o, "'min_time_gap'");
  o = {};
  o.optimise_duration = true;
  o.duration_min = 120;
  expect(o, "'duration_bounds'");
  o = {};
  using Via = FootViaPoint<double>;
  o.start = {Via::at(50.0).with_forward(0.05).with_height(0.03), Via::at(40.0).with_forward(0.06).with_height(0.03),
             Via::at(80.0).with_forward(0.09).with_height(0.02)};
  expect(o, "'start'");
  EXPECT_THROW(Obstacle::box(0.05, 0.02, 0.01), InputError);
  EXPECT_THROW(Obstacle::profile({0.0, 0.0}, {0.0, 0.01}), InputError);
}

TEST(GroundProfile, HeightAndSlope) {
  const GroundProfile g({Obstacle::box(0.02, 0.04, 0.01), Obstacle::profile({0.05, 0.07, 0.09}, {0.0, 0.03, 0.0})});
  EXPECT_EQ(g.height(0.0), 0.0);
  EXPECT_EQ(g.height(0.03), 0.01);
  EXPECT_EQ(g.height(0.02), 0.01);  // a box's side counts as the box
  EXPECT_NEAR(g.height(0.06), 0.015, 1e-15);
  EXPECT_NEAR(g.slope(0.06), 1.5, 1e-12);
  EXPECT_NEAR(g.slope(0.08), -1.5, 1e-12);
  EXPECT_EQ(g.height(0.1), 0.0);
}

TEST(ClearanceEnvelope, ContinuousWithContinuousSlopeAndNeverBelowTheClearance) {
  const GroundProfile g({Obstacle::box(0.02, 0.04, 0.01), Obstacle::profile({0.05, 0.07, 0.09}, {0.0, 0.03, 0.0})});
  const double clearance = 0.004;
  const ClearanceEnvelope e(g, clearance);
  const double dx = 1e-7;
  double max_curvature = 0.0;
  for (double x = 0.0; x <= 0.1; x += dx * 97) {
    // The slope is the derivative of the height (central differences) ...
    const double fd = numdiff::central_derivative([&](double y) { return e.height(y); }, x, dx);
    // (to the differences' own error, curvature (< 1e4 /m) x dx, where a rounding starts or ends)
    EXPECT_NEAR(e.slope(x), fd, 1e-6 * (1.0 + std::abs(fd)) + 1e4 * dx) << "x = " << x;
    // ... and itself continuous: its change over dx stays bounded by the sharpest rounding.
    max_curvature = std::max(max_curvature, std::abs(e.slope(x + dx) - e.slope(x)) / dx);
    if (g.height(x) > 0.0) {
      EXPECT_GE(e.height(x), g.height(x) + clearance - 1e-15) << "x = " << x;
    }
  }
  EXPECT_LT(max_curvature, 1e6);  // a jump in the slope would show as ~1/dx = 1e7
  EXPECT_EQ(e.height(0.0), 0.0);
  EXPECT_EQ(e.height(0.1), 0.0);
}

TEST(SwingProblem, GroundRowsAndTheirJacobianAreContinuousAlongASweptViaPoint) {
  auto setup = std::make_shared<const SwingSetup>(lander(), paper_step_over_obstacle(200));
  const auto p = make_swing_problem(setup);
  const int row0 = p->constraint_offset("ground_clearance");
  const int rows = p->constraint_set(1).rows();
  // Sweep the second via time by 1 s (every sample's forward position moves
  // by up to ~2 mm, across the ridge's edges and peak, ~0.5 mm apart) and
  // record the largest change per step. Halving the step halves it for a
  // continuous function; a jump (the clearance switching on at an edge, a
  // kink in the slope) would keep it.
  const auto worst_change = [&](int steps) {
    Eigen::VectorXd x = p->start();
    const double h = 1.0 / steps;
    Eigen::VectorXd g0 = p->constraints(x).segment(row0, rows);
    Eigen::MatrixXd j0 = p->jacobian(x).middleRows(row0, rows);
    std::pair<double, double> worst{0.0, 0.0};
    for (int k = 0; k < steps; ++k) {
      x(1) += h;
      x(2) -= h;  // keep the duration
      const Eigen::VectorXd g = p->constraints(x).segment(row0, rows);
      const Eigen::MatrixXd j = p->jacobian(x).middleRows(row0, rows);
      worst.first = std::max(worst.first, (g - g0).cwiseAbs().maxCoeff());
      worst.second = std::max(worst.second, (j - j0).cwiseAbs().maxCoeff());
      g0 = g;
      j0 = j;
    }
    return worst;
  };
  const auto coarse = worst_change(100), fine = worst_change(200);
  EXPECT_LT(fine.first, 0.6 * coarse.first);
  EXPECT_LT(fine.second, 0.6 * coarse.second);
}

TEST(SwingProblem, DeclaredJacobianStructureCoversEveryDerivative) {
  SwingProblemOptions o = paper_step_over_obstacle(60);
  o.limit_samples = 10;
  auto setup = std::make_shared<const SwingSetup>(lander(), o);
  const auto p = make_swing_problem(setup);
  const optim::JacobianStructure s = p->jacobian_structure();
  Eigen::MatrixXd declared = Eigen::MatrixXd::Zero(p->num_constraints(), p->num_variables());
  for (int k = 0; k < s.nonzeros(); ++k) declared(s.rows[static_cast<std::size_t>(k)], s.cols[static_cast<std::size_t>(k)]) = 1.0;
  Eigen::VectorXd x = p->start();
  x(0) *= 0.93;
  const Eigen::MatrixXd J = p->jacobian(x);
  for (Eigen::Index r = 0; r < J.rows(); ++r)
    for (Eigen::Index c = 0; c < J.cols(); ++c)
      if (J(r, c) != 0.0) {
        EXPECT_EQ(declared(r, c), 1.0) << p->constraint_name(static_cast<int>(r));
      }
  // The duration row touches the gaps only.
  EXPECT_EQ(declared.row(0).sum(), static_cast<double>(o.via_points + 1));
  Eigen::VectorXd values(s.nonzeros());
  p->jacobian_values(x, s, values);
  for (int k = 0; k < s.nonzeros(); ++k)
    EXPECT_EQ(values[k], J(s.rows[static_cast<std::size_t>(k)], s.cols[static_cast<std::size_t>(k)]));
}

// The point cache builds the leg limits' margin Jacobian only once a solver
// asks for a leg-limit derivative; the gradient must not depend on whether
// it did (the evaluator's gradient with and without the margin Jacobian),
// and a screened NLP's rows, built at their own samples only, must equal
// the same rows of the whole block.
TEST(SwingProblem, GradientIsTheSameWithAndWithoutTheMarginJacobian) {
  auto setup = std::make_shared<const SwingSetup>(lander(), paper_step_over_obstacle(120));
  const auto with = make_swing_problem(setup), without = make_swing_problem(setup), screened = make_swing_problem(setup);
  Eigen::VectorXd x = with->start();
  int leg_limits = -1;
  for (int k = 0; k < with->num_constraint_sets(); ++k)
    if (with->constraint_set(k).name() == "leg_limits") leg_limits = k;
  ASSERT_GE(leg_limits, 0);
  const optim::ConstraintSet& limits = with->constraint_set(leg_limits);
  ASSERT_GT(limits.rows(), 10);
  for (int step = 0; step < 4; ++step) {
    x(0) *= 0.97;
    x(x.size() - 1) += 1e-3;
    const Eigen::MatrixXd J = with->jacobian(x);  // asks for every leg-limit row first
    const Eigen::VectorXd g_with = with->gradient(x), g_without = without->gradient(x);
    for (Eigen::Index j = 0; j < x.size(); ++j) EXPECT_EQ(g_with(j), g_without(j)) << "variable " << j << ", step " << step;

    const std::vector<int> rows = {0, 3, limits.rows() / 2, limits.rows() - 1};
    for (const auto& v : with->variable_sets()) {
      const int cols = with->layout().slice(v.name()).size;
      Eigen::MatrixXd all = Eigen::MatrixXd::Zero(limits.rows(), cols), some = Eigen::MatrixXd::Zero(4, cols), none(0, cols);
      ASSERT_TRUE(limits.fill_jacobian_block(v.name(), with->values(x), all));
      // A problem that only ever asks for these rows: its margin Jacobian covers their samples alone.
      const optim::ConstraintSet& own = screened->constraint_set(leg_limits);
      ASSERT_TRUE(own.fill_jacobian_rows(v.name(), screened->values(x), rows, some));
      ASSERT_TRUE(own.fill_jacobian_rows(v.name(), screened->values(x), {}, none));
      for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(some.row(static_cast<Eigen::Index>(i)), all.row(rows[i])) << v.name();
      EXPECT_EQ(screened->gradient(x), g_without);
    }
    EXPECT_GT(J.cwiseAbs().sum(), 0.0);
  }
}
