// Whole-lander Newton-Euler (body on a prescribed pose, stance feet on the
// ground, one leg swinging) checked against physics that does not use it:
// the momentum and angular momentum of all 37 bodies, differentiated in time
// by forward-mode AD of their positions and velocities only, must change as
// the external forces say; the power of the frictionless actuators and of
// the external wrench must be the rate of change of kinetic plus potential
// energy, and its integral over the motion the change of energy.
#include <gtest/gtest.h>

#include <cmath>

#include "landergait/energy/sample_cost_adjoint.hpp"
#include "moving_lander.hpp"

using namespace landergait;
using namespace landergait::test;

TEST(LanderDynamics, MomentumOfAll37BodiesChangesAsTheExternalForcesSay) {
  const LanderModel m = test_lander();
  const double M = lander_mass(m);
  for (double t : {0.05, 0.3, 0.5, 0.77, 0.95}) {
    LanderSample<J1> s;
    moving_sample(m, J1(t, 0), s);
    const Totals<J1> tot = totals(m, s);
    Vec3 force = M * m.gravity_world;
    Vec3 moment = Vec3::Zero();
    Vec3 scale_f = Vec3::Zero();
    for (const LanderFoot<J1>& f : s.feet) {
      Vec3 F(f.force.x().a, f.force.y().a, f.force.z().a);
      Vec3 p(f.position.x().a, f.position.y().a, f.position.z().a);
      force += F;
      moment += p.cross(F);
      scale_f += F.cwiseAbs();
    }
    // Gravity's moment about W's origin, from the mass centre of all 37 bodies.
    const Vec3T<J1> com = lander_mass_centre(m, s);
    moment += Vec3(com.x().a, com.y().a, com.z().a).cross(M * m.gravity_world);
    const Vec3 required_f(s.body_required.force.x().a, s.body_required.force.y().a, s.body_required.force.z().a);
    const Vec3 required_m(s.body_required.moment.x().a, s.body_required.moment.y().a, s.body_required.moment.z().a);
    force += required_f;
    moment += required_m;
    const double scale = M * m.gravity_world.norm() + scale_f.norm() + required_f.norm();
    EXPECT_LT((derivative(tot.momentum) - force).norm(), 1e-9 * scale) << "t = " << t;
    EXPECT_LT((derivative(tot.angular_momentum) - moment).norm(), 1e-9 * scale) << "t = " << t;
    // The test is not vacuous: the lander accelerates and the feet are out of balance.
    EXPECT_GT(derivative(tot.momentum).norm(), 1e-3 * scale);
    EXPECT_GT(required_f.norm(), 0.01 * scale);
  }
}

TEST(LanderDynamics, PowerOfActuatorsAndExternalWrenchIsTheRateOfEnergy) {
  const LanderModel m = test_lander();
  for (double t : {0.1, 0.45, 0.6, 0.9}) {
    LanderSample<J1> sj;
    moving_sample(m, J1(t, 0), sj);
    const Totals<J1> tot = totals(m, sj);
    LanderSample<double> s;
    moving_sample(m, t, s);
    const double rate = tot.kinetic.v[0] + tot.potential.v[0];
    const double power = external_and_actuator_power(s);
    EXPECT_NEAR(power, rate, 1e-9 * (std::abs(rate) + 1.0)) << "t = " << t;
  }
}

TEST(LanderDynamics, EnergyBalanceOverTheMotion) {
  const LanderModel m = test_lander();
  // Simpson's rule on 2000 intervals: its error (~h^4) is far below 1e-6 J.
  const int n = 2000;
  const double h = kDuration / n;
  double work = 0.0, peak = 0.0;
  for (int k = 0; k <= n; ++k) {
    LanderSample<double> s;
    moving_sample(m, k * h, s);
    const double p = external_and_actuator_power(s);
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    work += weight * p * h / 3.0;
    peak = std::max(peak, std::abs(p));
  }
  LanderSample<double> a, b;
  moving_sample(m, 0.0, a);
  moving_sample(m, kDuration, b);
  const Totals<double> ta = totals(m, a), tb = totals(m, b);
  const double change = (tb.kinetic + tb.potential) - (ta.kinetic + ta.potential);
  EXPECT_NEAR(work, change, 1e-6);
  EXPECT_GT(peak, 1.0);  // real power flows (W)
}

TEST(LanderDynamics, BodyAtRestReproducesTheSwingLeg) {
  const LanderModel& m = reference_lander();
  LanderSample<double> s;
  const auto ground = ground_points(m);
  for (std::size_t i = 0; i < ground.size(); ++i) {
    s.feet[i].position = ground[i];
    s.feet[i].stance = i != 1;
  }
  // Leg 1 (rear left) swings: a foot path in its O0 mapped to W.
  const test::AnalyticStep step(m, 1, 0.1, 0.05, 1.0);
  const Leg leg(m, LegNumber(2));
  for (double t : {0.2, 0.5, 0.8}) {
    const FootSample<double> f = step.at(t);
    const LegBase<double> base = leg_base(m.legs[1], s.pose, m.gravity_world);
    s.time = t;
    s.feet[1].position = base.origin + base.rotation * f.position;
    s.feet[1].velocity = base.rotation * f.velocity;
    s.feet[1].acceleration = base.rotation * f.acceleration;
    solve_lander_dynamics(m, s);
    LegSample<double> ref;
    leg.evaluate(f, ref);
    const LegDynamics<double>& d = s.legs[1].dynamics;
    EXPECT_TRUE(d.base_at_rest);
    EXPECT_LT((s.legs[1].foot.velocity - f.velocity).norm(), 1e-15);  // no transport terms
    double peak = 0.0;
    for (std::size_t j = 0; j < 3; ++j) peak = std::max(peak, std::abs(ref.dynamics.drive_force[j]));
    for (std::size_t j = 0; j < 3; ++j) {
      // Only the round trip O0 -> W -> O0 of the foot position differs (round-off).
      EXPECT_NEAR(d.drive_force[j], ref.dynamics.drive_force[j], 1e-12 * peak);
      EXPECT_LT((d.hooke_force[j] - ref.dynamics.hooke_force[j]).norm(), 1e-12 * peak);
      EXPECT_NEAR(s.legs[1].kinematics.struts[j].extension_rate, ref.kinematics.struts[j].extension_rate, 1e-15);
    }
  }
}

TEST(LanderDynamics, GivenFootForcesReachTheLegs) {
  const LanderModel m = test_lander();
  LanderSample<double> s;
  moving_sample(m, 0.4, s);
  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    const Vec3 in_o0 = s.bases[i].rotation.transpose() * s.feet[i].force;
    EXPECT_LT((s.legs[i].dynamics.foot_force - in_o0).norm(), 1e-12 * (1.0 + in_o0.norm()));
    EXPECT_LT(leg_balance_residual(m.legs[i], s.legs[i].kinematics, s.legs[i].dynamics), 1e-9 * 1e4);
    EXPECT_FALSE(s.legs[i].dynamics.base_at_rest);
  }
  EXPECT_TRUE(s.feet[kSwingLeg].force.isZero());
}

TEST(LanderDynamics, EulerRatesGiveTheAngularVelocityOfTheRotation) {
  // omega from set_attitude_zyx against dR/dt R^T by forward-mode AD, and
  // its derivative against the angular acceleration.
  const Vec3 e(0.3, -0.2, 0.5), de(0.7, -1.1, 0.4), dde(-0.5, 0.9, 1.3);
  const double t0 = 0.0;
  BodyPose<J1> p;
  Vec3T<J1> ej, dej, ddej;
  for (int k = 0; k < 3; ++k) {
    const J1 t(t0, 0);
    ej[k] = J1(e[k]) + J1(de[k]) * t + J1(0.5 * dde[k]) * t * t;
    dej[k] = J1(de[k]) + J1(dde[k]) * t;
    ddej[k] = J1(dde[k]);
  }
  set_attitude_zyx(ej, dej, ddej, p);
  Mat3 R, dR;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      R(r, c) = p.rotation(r, c).a;
      dR(r, c) = p.rotation(r, c).v[0];
    }
  const Mat3 W = dR * R.transpose();
  const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
  const Vec3 w_value(p.angular_velocity.x().a, p.angular_velocity.y().a, p.angular_velocity.z().a);
  const Vec3 al_value(p.angular_acceleration.x().a, p.angular_acceleration.y().a, p.angular_acceleration.z().a);
  EXPECT_LT((w - w_value).norm(), 1e-14);
  EXPECT_LT((derivative(p.angular_velocity) - al_value).norm(), 1e-14);
  EXPECT_LT((W + W.transpose()).norm(), 1e-14);
}

TEST(LanderDynamics, SwingReverseSweepRefusesAMovingBaseOrAFootForce) {
  const LanderModel m = test_lander();
  LanderSample<double> s;
  moving_sample(m, 0.4, s);
  const Leg leg(m, LegNumber(2));
  Eigen::Matrix<double, 9, 1> gradient;
  CostAdjointWorkspace<double> ws;
  EXPECT_THROW(sample_cost_gradient(leg, EnergyMetric::Electrical, Smoothing(), s.legs[1], gradient, ws), std::logic_error);
  // At rest but loaded: the sweep has no foot-force terms either.
  LanderSample<double> rest;
  for (std::size_t i = 0; i < rest.feet.size(); ++i) {
    rest.feet[i].position = ground_points(m)[i];
    rest.feet[i].force = Vec3(0, 0, 100);
  }
  solve_lander_dynamics(m, rest);
  EXPECT_TRUE(rest.legs[1].dynamics.base_at_rest);
  EXPECT_THROW(sample_cost_gradient(leg, EnergyMetric::Electrical, Smoothing(), rest.legs[1], gradient, ws), std::logic_error);
  // Unloaded at rest: the swing phase, accepted.
  rest.feet[1].force.setZero();
  solve_lander_dynamics(m, rest);
  EXPECT_NO_THROW(sample_cost_gradient(leg, EnergyMetric::Electrical, Smoothing(), rest.legs[1], gradient, ws));
}
