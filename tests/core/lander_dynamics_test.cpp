// Whole-lander Newton-Euler (body on a prescribed pose, stance feet on the
// ground, one leg swinging) checked against physics that does not use it:
// the momentum and angular momentum of all 37 bodies, differentiated in time
// by forward-mode AD of their positions and velocities only, must change as
// the external forces say; the power of the frictionless actuators and of
// the external wrench must be the rate of change of kinetic plus potential
// energy, and its integral over the motion the change of energy.
#include <gtest/gtest.h>

#include <cmath>

#include "landergait/lander_dynamics.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::reference_lander;

namespace {

using J1 = ceres::Jet<double, 1>;

/// a sin(k t + phase) with its first and second derivatives.
template <class S> struct Harmonic {
  double amplitude, frequency, phase;
  S value(const S& t) const { using std::sin; return S(amplitude) * sin(S(frequency) * t + S(phase)); }
  S rate(const S& t) const { using std::cos; return S(amplitude * frequency) * cos(S(frequency) * t + S(phase)); }
  S acc(const S& t) const { return S(-frequency * frequency) * value(t); }
};

/// The reference lander with an off-centre body mass centre and a full
/// inertia tensor, so every term of the body's balance is exercised.
LanderModel test_lander() {
  LanderModel m = reference_lander();
  m.body.inertia.com = Vec3(0.02, -0.015, 0.03);
  m.body.inertia.inertia << 48.5, 1.2, -0.8, 1.2, 50.1, 0.6, -0.8, 0.6, 64.5;
  return m;
}

constexpr double kDuration = 1.0;
constexpr int kSwingLeg = 0;

/// Ground points: the home feet of the lander at rest and level.
std::array<Vec3, kLegCount> ground_points(const LanderModel& m) {
  std::array<Vec3, kLegCount> g;
  const BodyPose<double> rest;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const LegBase<double> b = leg_base(m.legs[i], rest, m.gravity_world);
    g[i] = b.origin + b.rotation * m.legs[i].home_foot;
  }
  return g;
}

/// The body sways and turns on all six coordinates while leg 0 swings
/// forward 0.1 m along a minimum-jerk, sin^2-lifted path; the three stance
/// feet get arbitrary smooth forces (not in balance).
template <class S> void moving_sample(const LanderModel& m, const S& t, LanderSample<S>& s) {
  using std::cos;
  using std::sin;
  const double w = 2 * M_PI / kDuration;
  const std::array<Harmonic<S>, 3> pos{{{0.03, w, 0.0}, {0.02, 2 * w, 0.4}, {0.015, w, 1.1}}};
  const std::array<Harmonic<S>, 3> ang{{{0.02, w, 0.2}, {0.015, 2 * w, 0.3}, {-0.01, w, 0.7}}};
  s.time = t;
  Vec3T<S> e, de, dde;
  for (int k = 0; k < 3; ++k) {
    s.pose.position[k] = pos[static_cast<std::size_t>(k)].value(t);
    s.pose.velocity[k] = pos[static_cast<std::size_t>(k)].rate(t);
    s.pose.acceleration[k] = pos[static_cast<std::size_t>(k)].acc(t);
    e[k] = ang[static_cast<std::size_t>(k)].value(t);
    de[k] = ang[static_cast<std::size_t>(k)].rate(t);
    dde[k] = ang[static_cast<std::size_t>(k)].acc(t);
  }
  set_attitude_zyx(e, de, dde, s.pose);
  const auto ground = ground_points(m);
  const double weight = -m.gravity_world.z() * lander_mass(m);
  for (std::size_t i = 0; i < ground.size(); ++i) {
    FootState<S>& f = s.feet[i];
    f.stance = static_cast<int>(i) != kSwingLeg;
    f.position = ground[i].cast<S>();
    if (f.stance) {
      const double k = 1.0 + 0.3 * static_cast<double>(i);
      f.force = Vec3T<S>(S(0.05 * weight) * sin(S(k * w) * t), S(-0.04 * weight) * cos(S(k * w) * t),
                         S(weight / 3) * (S(1) + S(0.2) * sin(S(w) * t + S(k))));
    } else {
      const S u = t / S(kDuration);
      const S sm = u * u * u * (S(10) - S(15) * u + S(6) * u * u);
      const S dsm = S(30) * u * u * (S(1) - u) * (S(1) - u) / S(kDuration);
      const S ddsm = S(60) * u * (S(1) - u) * (S(1) - S(2) * u) / S(kDuration * kDuration);
      const double v = M_PI / kDuration;
      const S h = S(0.05) * sin(S(v) * t) * sin(S(v) * t);
      const S dh = S(0.05 * v) * sin(S(2 * v) * t), ddh = S(0.1 * v * v) * cos(S(2 * v) * t);
      f.position += Vec3T<S>(S(0.1) * sm, S(0), h);
      f.velocity = Vec3T<S>(S(0.1) * dsm, S(0), dh);
      f.acceleration = Vec3T<S>(S(0.1) * ddsm, S(0), ddh);
    }
  }
  solve_lander_dynamics(m, s);
}

/// Linear and angular momentum (about W's origin) and kinetic and potential
/// energy of all 37 bodies, from positions and velocities only.
template <class S> struct Totals {
  Vec3T<S> momentum = Vec3T<S>::Zero(), angular_momentum = Vec3T<S>::Zero();
  S kinetic{0}, potential{0};
};

template <class S> void add_body(const RigidBodyInertia& m, const Mat3T<S>& R, const Vec3T<S>& c, const Vec3T<S>& v,
                                 const Vec3T<S>& w, const Vec3& g, Totals<S>& t) {
  const Mat3T<S> I = R * m.inertia.cast<S>() * R.transpose();
  t.momentum += S(m.mass) * v;
  t.angular_momentum += c.cross(Vec3T<S>(S(m.mass) * v)) + I * w;
  t.kinetic += S(0.5 * m.mass) * v.squaredNorm() + S(0.5) * w.dot(I * w);
  t.potential -= S(m.mass) * g.cast<S>().dot(c);
}

template <class S> Totals<S> totals(const LanderModel& m, const LanderSample<S>& s) {
  Totals<S> t;
  const BodyPose<S>& p = s.pose;
  const Vec3T<S> c = p.rotation * m.body.inertia.com.cast<S>();
  add_body(m.body.inertia, p.rotation, Vec3T<S>(p.position + c), Vec3T<S>(p.velocity + p.angular_velocity.cross(c)),
           p.angular_velocity, m.gravity_world, t);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegCount); ++i) {
    const LegBase<S>& b = s.bases[i];
    for (int k = 0; k < kBodyCount; ++k) {
      const BodyMotion<S>& q = s.legs[i].dynamics.bodies[static_cast<std::size_t>(k)];
      add_body(body_inertia(m.legs[i], k), Mat3T<S>(b.rotation * q.rotation), Vec3T<S>(b.origin + b.rotation * q.com),
               Vec3T<S>(b.rotation * q.com_velocity), Vec3T<S>(b.rotation * q.angular_velocity), m.gravity_world, t);
    }
  }
  return t;
}

Vec3 derivative(const Vec3T<J1>& v) { return Vec3(v.x().v[0], v.y().v[0], v.z().v[0]); }

/// Power of the frictionless actuators plus the body's external wrench (the
/// stance feet do not move; the swing foot carries no force).
double external_and_actuator_power(const LanderSample<double>& s) {
  double p = 0.0;
  for (const LegSample<double>& leg : s.legs)
    for (std::size_t j = 0; j < 3; ++j) p += leg.dynamics.drive_force[j] * leg.kinematics.struts[j].extension_rate;
  const BodyPose<double>& q = s.pose;
  const Vec3 v_origin = q.velocity - q.angular_velocity.cross(q.position);  // body point at W's origin
  return p + s.body_required.force.dot(v_origin) + s.body_required.moment.dot(q.angular_velocity);
}

}  // namespace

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
    for (const FootState<J1>& f : s.feet) {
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
  const Leg leg(m, 1);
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
