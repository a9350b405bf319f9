// The actuator-energy evaluator: physics cross-checks, the integration
// rule's order, exact gradients against finite differences, thread safety
// and bad input.
#include <gtest/gtest.h>

#include <thread>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/common/input_error.hpp"
#include "numdiff.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::reference_lander;

namespace {

LanderModel frictionless(LanderModel m) {
  for (auto& leg : m.legs)
    for (auto& s : leg.struts) s.actuator.friction = FrictionModel{0.0, 0.0, 1e-3, 2.0, 0.0, 0.0};
  return m;
}

FootTrajectory fast_step(const LanderModel& m, int n) { return sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(1)), n); }

}  // namespace

TEST(Energy, FrictionlessNetWorkIsTheChangeOfMechanicalEnergy) {
  const LanderModel m = frictionless(reference_lander());
  EnergyOptions o;
  o.metric = EnergyMetric::NetWork;
  const LegEnergyEvaluator ev(m, LegNumber(1), o);
  const FootTrajectory tr = fast_step(m, 4001);
  const EnergyReport r = ev.evaluate(tr);
  LegSample<double> a, b;
  ev.leg().evaluate(tr.front(), a);
  ev.leg().evaluate(tr.back(), b);
  const double dE = leg_mechanical_energy(m.legs[0], b.dynamics, ev.leg().gravity()).total() -
                    leg_mechanical_energy(m.legs[0], a.dynamics, ev.leg().gravity()).total();
  // Trapezoid on 4001 samples of a smooth rest-to-rest integrand.
  EXPECT_NEAR(r.total_exact, dE, 1e-7 * std::abs(dE) + 1e-9);
  EXPECT_NEAR(r.actuators[0].positive_work + r.actuators[0].negative_work + r.actuators[1].positive_work +
                  r.actuators[1].negative_work + r.actuators[2].positive_work + r.actuators[2].negative_work,
              r.total_exact, 1e-12);
}

TEST(Energy, FrictionAlwaysCostsWork) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.metric = EnergyMetric::NetWork;
  const FootTrajectory tr = fast_step(m, 801);
  const double with = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr).total_exact;
  const double without = LegEnergyEvaluator(frictionless(m), LegNumber(1), o).evaluate(tr).total_exact;
  EXPECT_GT(with - without, 0.0);
  // The dissipated work is the integral of F_friction * v, each term >= 0.
  o.time_series = true;
  const EnergyReport r = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr);
  double dissipated = 0;
  for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const double vi = r.series.power[i][j] / r.series.force[i][j], vj = r.series.power[i + 1][j] / r.series.force[i + 1][j];
      const double pi = r.series.friction[i][j] * vi, pj = r.series.friction[i + 1][j] * vj;
      EXPECT_GE(pi, -1e-12);
      dissipated += 0.5 * (pi + pj) * (tr[i + 1].time - tr[i].time);
    }
  }
  EXPECT_NEAR(with - without, dissipated, 1e-9 * dissipated);
}

TEST(Energy, HoldingAtRestCostsCopperLossesUnlessBraked) {
  LanderModel m = reference_lander();
  FootTrajectory still(3);
  for (int i = 0; i < 3; ++i) {
    still[static_cast<std::size_t>(i)].time = 10.0 * i;
    still[static_cast<std::size_t>(i)].position = m.legs[0].home_foot;
  }
  EnergyOptions o;
  o.metric = EnergyMetric::Electrical;
  o.smoothing.enabled = false;
  const EnergyReport r = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(still);
  LegSample<double> s;
  Leg(m, LegNumber(1)).evaluate(still[0], s);
  double expected = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    const DriveModel& d = m.legs[0].struts[j].actuator.drive;
    // At rest: static friction is indeterminate (sgn 0 = 0), the load back-drives the screw.
    const double torque = s.dynamics.drive_force[j] * d.lead / (2 * M_PI * d.gear_ratio) * d.efficiency_backward;
    const double current = torque / d.torque_constant;
    expected += d.resistance * current * current * 20.0;
    EXPECT_NEAR(r.actuators[j].rms_current, std::abs(current), 1e-12);
  }
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(r.total_exact, expected, 1e-12 * expected);
  for (auto& leg : m.legs)
    for (auto& st : leg.struts) st.actuator.drive.holding_brake = true;
  EXPECT_EQ(LegEnergyEvaluator(m, LegNumber(1), o).evaluate(still).total_exact, 0.0);
}

TEST(Energy, TrapezoidalRuleConvergesAtSecondOrder) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.metric = EnergyMetric::Electrical;
  // Smoothing wide enough that the integrand is smooth on these grids; with
  // sharper smoothing the order shows only once h resolves the transitions.
  o.smoothing.power = 1.0;
  o.smoothing.velocity = 1e-2;
  const LegEnergyEvaluator ev(m, LegNumber(1), o);
  // A segment of the step that does not start or end at rest, so the
  // integrand's end slopes do not vanish and the h^2 term shows.
  auto energy = [&](int intervals) {
    const FootPath<double> path = fast_paper_swing_step(2.0);
    const StepFrame frame = step_frame(m, LegNumber(1));
    FootTrajectory tr;
    for (int i = 0; i <= intervals; ++i) {
      const double t = 0.3 + 1.2 * i / intervals;
      const FootState<double> s = path.evaluate(t);
      tr.push_back(frame.to_leg<double>(t, s.position, s.velocity, s.acceleration));
    }
    return ev.evaluate(tr).total;
  };
  const double e1 = energy(50), e2 = energy(100), e3 = energy(200), e4 = energy(400);
  const double order1 = std::log2((e1 - e2) / (e2 - e3)), order2 = std::log2((e2 - e3) / (e3 - e4));
  EXPECT_NEAR(order1, 2.0, 0.1);
  EXPECT_NEAR(order2, 2.0, 0.05);
  std::cout << "observed orders " << order1 << ", " << order2 << "\n";
}

TEST(Energy, SmoothCostApproachesExactAsSmoothingShrinks) {
  const LanderModel m = reference_lander();
  const FootTrajectory tr = fast_step(m, 401);
  EnergyOptions o;
  o.metric = EnergyMetric::PositiveWork;
  double previous = 1e9;
  for (double eps : {1e-2, 1e-3, 1e-4}) {
    o.smoothing.power = eps;
    o.smoothing.velocity = eps * 0.1;
    const EnergyReport r = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr);
    const double gap = std::abs(r.total - r.total_exact);
    EXPECT_LT(gap, previous);
    previous = gap;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(Energy, SmoothedBrakeIsAStepThatTendsToTheExactDeadBand) {
  // Pointwise: e_w(v) = (1 + tanh x) / (1 + tanh x0), x = (v_b^2 - v^2) / (2 v_b w),
  // so |e_w - [|v| < v_b]| <= 1 - tanh|x| <= 2 exp(-2 |x|): the band's edge is a
  // step of width w, and e_w(0) = 1 exactly for every width.
  const double vb = 2e-4;
  for (double w : {1e-3, 1e-4, 1e-5, 1e-6, 1e-8}) {
    EXPECT_EQ(brake_release(0.0, vb, w, true).released, 0.0) << "w = " << w;
    double previous = 2.0;
    for (double r = 0.0; r <= 3.0; r += 0.0625) {
      const double v = (r == 1.0 ? 1.0 + 1e-3 : r) * vb;
      const double smooth = 1.0 - brake_release(v, vb, w, true).released;  // the engagement e
      const double exact = 1.0 - brake_release(v, vb, w, false).released;
      const double x = (vb * vb - v * v) / (2.0 * vb * w);
      EXPECT_EQ(1.0 - brake_release(-v, vb, w, true).released, smooth);
      EXPECT_GE(smooth, 0.0);
      EXPECT_LE(smooth, 1.0 + 1e-15);
      EXPECT_LE(smooth, previous) << "not monotone in |v| at v = " << v << ", w = " << w;
      EXPECT_LE(std::abs(smooth - exact), 2.0 * std::exp(-2.0 * std::abs(x)) + 1e-15) << "v = " << v << ", w = " << w;
      previous = smooth;
    }
  }
  // On the energy: the 100 s step with a dead band of 0.5 mm/s, which the
  // struts cross several times; only the brake's width shrinks, and the
  // smoothed electrical energy closes on the exact one. The other widths are
  // small enough that without a brake the gap is 1e-12, not so small that the
  // exact sign's dead band (1e-8 of the velocity width) falls below the
  // round-off of the rates at rest.
  LanderModel m = reference_lander();
  for (auto& leg : m.legs)
    for (auto& st : leg.struts) {
      st.actuator.drive.holding_brake = true;
      st.actuator.drive.brake_speed = 5e-4;
    }
  const FootTrajectory tr = sample_in_leg(paper_swing_step(), step_frame(m, LegNumber(1)), 401);
  EnergyOptions o;
  o.metric = EnergyMetric::Electrical;
  o.smoothing.velocity = 1e-9;
  o.smoothing.power = 1e-9;
  o.smoothing.force = 1e-9;
  o.time_series = true;
  double previous = 1e9, braked = 0;
  for (double w : {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
    o.smoothing.brake = w;
    const EnergyReport r = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr);
    const double gap = std::abs(r.total - r.total_exact) / r.total_exact;
    std::cout << "brake width " << w << " m/s: smoothed " << r.total << " J, exact " << r.total_exact << " J, gap " << gap << "\n";
    EXPECT_LT(gap, previous) << "w = " << w;
    previous = gap;
    braked = 0;
    for (std::size_t i = 0; i < tr.size(); ++i)
      for (std::size_t j = 0; j < 3; ++j) braked += std::abs(r.series.power[i][j] / r.series.force[i][j]) < 5e-4 ? 1 : 0;
  }
  EXPECT_LT(previous, 1e-9);
  // The test means something: exactly, the brake holds at a good share of the samples and saves energy.
  EXPECT_GT(braked, 0.1 * 3 * tr.size());
  LanderModel free = m;
  for (auto& leg : free.legs)
    for (auto& st : leg.struts) st.actuator.drive.holding_brake = false;
  EXPECT_LT(LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr).total_exact,
            0.9 * LegEnergyEvaluator(free, LegNumber(1), o).evaluate(tr).total_exact);
}

class EnergyGradient : public ::testing::TestWithParam<EnergyMetric> {};

TEST_P(EnergyGradient, MatchesCentralFiniteDifferences) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.metric = GetParam();
  o.gradient = true;
  o.margin_jacobian = true;
  // Smoothing scaled to the fast step's power levels keeps the cost smooth
  // enough for finite differences to be accurate.
  o.smoothing.power = 1e-2;
  o.smoothing.velocity = 1e-3;
  const LegEnergyEvaluator ev(m, LegNumber(1), o);
  const StepFrame frame = step_frame(m, LegNumber(1));
  const std::vector<FootViaPoint<double>> base = paper_swing_via_points<double>(2.0);
  auto at = [&](const Eigen::VectorXd& theta) {
    FootPath<double> path = fast_paper_swing_step(2.0);
    path.set_parameters(theta);
    return ev.evaluate(parametrize_in_leg(path, frame, 201));
  };
  FootPath<double> path = fast_paper_swing_step(2.0);
  const Eigen::VectorXd theta = path.parameters();
  const EnergyReport r = at(theta);
  ASSERT_EQ(r.gradient.size(), theta.size());
  // Steps small enough that the truncation error of the sharp (smoothed)
  // integrand is below 1e-6 relative: times in s, lengths in m.
  const auto step = [](Eigen::Index k, double) { return k < 3 ? 1e-6 : 1e-7; };
  // Row 0 the total, then the margins: one evaluation per point.
  const Eigen::MatrixXd fd = numdiff::central_jacobian(
      [&](const Eigen::VectorXd& t) {
        const EnergyReport e = at(t);
        Eigen::VectorXd out(1 + e.margins.size());
        out << e.total, e.margins;
        return out;
      },
      theta, step);
  const double gnorm = r.gradient.norm();
  const numdiff::Mismatch g = numdiff::worst_mismatch(
      r.gradient.transpose(), fd.topRows(1), [&](Eigen::Index, Eigen::Index, double, double d) { return 1e-6 * std::abs(d) + 1e-9 * gnorm; });
  EXPECT_TRUE(g.ok()) << "gradient: " << g << " (" << path.parameter_names()[static_cast<std::size_t>(g.col)] << ")";
  const numdiff::Mismatch mj = numdiff::worst_mismatch(r.margin_jacobian, fd.bottomRows(fd.rows() - 1), [&](Eigen::Index, Eigen::Index c, double, double) {
    return 1e-6 * r.margin_jacobian.col(c).cwiseAbs().maxCoeff() + 1e-10;
  });
  EXPECT_TRUE(mj.ok()) << "margins: " << mj;
}

INSTANTIATE_TEST_SUITE_P(Metrics, EnergyGradient,
                         ::testing::Values(EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork,
                                           EnergyMetric::Electrical),
                         [](const auto& info) { return metric_name(info.param); });

// The evaluator runs samples in SIMD lanes; every sample count (a partial
// last block) must give what the one-sample model gives, sample by sample.
TEST(Energy, BatchedEvaluationMatchesTheOneSampleModel) {
  const LanderModel m = reference_lander();
  for (EnergyMetric metric : {EnergyMetric::PositiveWork, EnergyMetric::Electrical}) {
    EnergyOptions o;
    o.metric = metric;
    o.margins = true;
    const LegEnergyEvaluator ev(m, LegNumber(2), o);
    Smoothing exact = o.smoothing;
    exact.enabled = false;
    for (int n : {2, 3, 5, 8, 9, 31}) {
      const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(2)), n);
      const EnergyReport r = ev.evaluate(tr);
      double total = 0.0, total_exact = 0.0, peak0 = 0.0, cond = 0.0;
      LegSample<double> s;
      for (std::size_t i = 0; i < tr.size(); ++i) {
        const double w = 0.5 * ((i + 1 < tr.size() ? tr[i + 1].time : tr[i].time) - (i > 0 ? tr[i - 1].time : tr[i].time));
        ev.leg().evaluate(tr[i], s);
        for (std::size_t j = 0; j < 3; ++j) {
          const Vec3 F = s.kinematics.struts[j].rotation.transpose() * s.dynamics.prismatic_force[j];
          const ActuatorModel& a = m.legs[1].struts[j].actuator;
          const double f = s.dynamics.drive_force[j], v = s.kinematics.struts[j].extension_rate;
          total += w * actuator_sample(a, metric, o.smoothing, f, v, F.y(), F.z()).integrand;
          const ActuatorSample<double> e = actuator_sample(a, metric, exact, f, v, F.y(), F.z());
          total_exact += w * e.integrand;
          if (j == 0) peak0 = std::max(peak0, std::abs(e.force));
          EXPECT_NEAR(r.margins(kMarginsPerSample * static_cast<Eigen::Index>(i) + static_cast<Eigen::Index>(j)),
                      s.kinematics.struts[j].extension - m.legs[1].struts[j].stroke_limits[0], 1e-15);
        }
        cond = std::max(cond, actuator_condition_number(m.legs[1], s.kinematics));
      }
      EXPECT_NEAR(r.total, total, 1e-13 * std::abs(total)) << n << " samples";
      EXPECT_NEAR(r.total_exact, total_exact, 1e-13 * std::abs(total_exact)) << n << " samples";
      EXPECT_NEAR(r.actuators[0].peak_force, peak0, 1e-13 * peak0);
      EXPECT_NEAR(r.max_condition_number, cond, 1e-13 * cond);
    }
  }
}

// Margin Jacobian rows for a subset of the samples are those rows of the full Jacobian.
TEST(Energy, MarginJacobianForChosenSamples) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.margin_jacobian = true;
  const ParametrizedTrajectory tr = parametrize_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(1)), 41);
  const EnergyReport all = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr);
  ASSERT_EQ(all.margin_jacobian.rows(), kMarginsPerSample * 41);
  EXPECT_EQ(all.gradient.size(), 0) << "the cost gradient was not asked for";
  o.jacobian_samples = {0, 7, 40};
  const EnergyReport some = LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr);
  ASSERT_EQ(some.margin_jacobian.rows(), kMarginsPerSample * 3);
  EXPECT_EQ(some.jacobian_samples, o.jacobian_samples);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(some.margin_jacobian.middleRows<kMarginsPerSample>(kMarginsPerSample * k),
              all.margin_jacobian.middleRows<kMarginsPerSample>(kMarginsPerSample * o.jacobian_samples[static_cast<std::size_t>(k)]));
  for (const std::vector<int>& bad : {std::vector<int>{3, 3}, std::vector<int>{5, 2}, std::vector<int>{41}, std::vector<int>{-1}}) {
    o.jacobian_samples = bad;
    EXPECT_THROW(LegEnergyEvaluator(m, LegNumber(1), o).evaluate(tr), InputError);
  }
}

TEST(Energy, ConcurrentEvaluationsAgreeWithSerial) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.time_series = true;
  const LegEnergyEvaluator ev(m, LegNumber(1), o);
  const FootTrajectory tr = fast_step(m, 400);
  const EnergyReport serial = ev.evaluate(tr);
  std::vector<EnergyReport> out(4);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < out.size(); ++k) threads.emplace_back([&, k] { out[k] = ev.evaluate(tr); });
  for (auto& t : threads) t.join();
  for (const auto& r : out) {
    EXPECT_EQ(r.total, serial.total);
    EXPECT_EQ(r.series.current.back(), serial.series.current.back());
  }
}

TEST(EnergyErrors, NaNSampleNamesTheTime) {
  const LanderModel m = reference_lander();
  FootTrajectory tr = fast_step(m, 50);
  tr[17].velocity.y() = std::nan("");
  try {
    LegEnergyEvaluator(m, LegNumber(1)).evaluate(tr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 17 (t = "), std::string::npos) << e.what();
  }
}

TEST(EnergyErrors, LeavingTheWorkspaceIsFlaggedWithLegAndTime) {
  const LanderModel m = reference_lander();
  FootTrajectory tr = fast_step(m, 50);
  for (auto& f : tr) f.position += 0.4 * f.position.normalized() * (f.time > 1.0 ? 1.0 : 0.0);
  const EnergyReport r = LegEnergyEvaluator(m, LegNumber(1)).evaluate(tr);
  ASSERT_FALSE(r.feasible());
  EXPECT_EQ(r.violations.front().limit, "stroke b1 (max)");
  EXPECT_GT(r.violations.front().time, 1.0);
  EXPECT_LT(r.min_stroke_margin, 0.0);
  EXPECT_TRUE(std::isfinite(r.total));
}

TEST(EnergyErrors, BadSmoothingAndTooFewSamples) {
  const LanderModel m = reference_lander();
  EnergyOptions o;
  o.smoothing.power = -1.0;
  EXPECT_THROW(LegEnergyEvaluator(m, LegNumber(1), o), InputError);
  FootTrajectory one(1);
  EXPECT_THROW(LegEnergyEvaluator(m, LegNumber(1)).evaluate(one), InputError);
  EXPECT_THROW(metric_from_name("joules"), InputError);
}
