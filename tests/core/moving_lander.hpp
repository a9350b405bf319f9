#pragma once
// A moving-lander fixture for the whole-lander tests: the body sways and
// turns on all six coordinates while one leg swings, and the 37 bodies'
// momentum, angular momentum and energy computed from positions and
// velocities only (independent of the accelerations the model uses); the
// moving lander on the tape against forward-mode Jets.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"
#include "test_support.hpp"

namespace landergait::test {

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
inline LanderModel test_lander() {
  LanderModel m = reference_lander();
  m.body.inertia.com = Vec3(0.02, -0.015, 0.03);
  m.body.inertia.inertia << 48.5, 1.2, -0.8, 1.2, 50.1, 0.6, -0.8, 0.6, 64.5;
  return m;
}

constexpr double kDuration = 1.0;
constexpr int kSwingLeg = 0;

/// Ground points: the home feet of the lander at rest and level.
inline std::array<Vec3, kLegCount> ground_points(const LanderModel& m) {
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
/// feet get arbitrary smooth forces (not in balance), or `forces` if given.
template <class S>
void moving_sample(const LanderModel& m, const S& t, LanderSample<S>& s,
                   const std::array<Vec3, kLegCount>* forces = nullptr) {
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
    LanderFoot<S>& f = s.feet[i];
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
  if (forces)
    for (std::size_t i = 0; i < ground.size(); ++i)
      if (s.feet[i].stance) s.feet[i].force = (*forces)[i].cast<S>();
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

inline Vec3 derivative(const Vec3T<J1>& v) { return Vec3(v.x().v[0], v.y().v[0], v.z().v[0]); }

/// Power of the frictionless actuators plus the body's external wrench (the
/// stance feet do not move; the swing foot carries no force).
inline double external_and_actuator_power(const LanderSample<double>& s) {
  double p = 0.0;
  for (const LegSample<double>& leg : s.legs)
    for (std::size_t j = 0; j < 3; ++j) p += leg.dynamics.drive_force[j] * leg.kinematics.struts[j].extension_rate;
  const BodyPose<double>& q = s.pose;
  const Vec3 v_origin = q.velocity - q.angular_velocity.cross(q.position);  // body point at W's origin
  return p + s.body_required.force.dot(v_origin) + s.body_required.moment.dot(q.angular_velocity);
}


/// A scalar `f(t)` of the moving lander (f generic in the scalar) on the tape,
/// with every tape node wired in by argument-dependent lookup (per leg: its
/// base and foot in O0, its kinematics and Newton-Euler (one node), its
/// wrench on the body; and the body's inertial wrench), against a
/// forward-mode Jet at t = 0.2 and 0.65: the value to 1e-12 and df/dt by one
/// reverse sweep to 1e-11.
template <class F> void expect_moving_lander_tape_is_the_jet(F&& f) {
  for (double t : {0.2, 0.65}) {
    const J1 j = f(J1(t, 0));
    autodiff::Tape tape;
    const autodiff::ActiveTape on(tape);
    const autodiff::Taped x = autodiff::Taped::variable(t);
    const autodiff::Taped y = f(x);
    // Per leg: its base and foot in O0, its kinematics and Newton-Euler, its wrench on the body; and the body's inertial wrench.
    EXPECT_EQ(tape.node_count(), static_cast<std::size_t>(3 * kLegCount + 1));
    EXPECT_NEAR(y.a, j.a, 1e-12 * std::abs(j.a));
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(y.index)] = 1.0;
    tape.sweep(0);
    EXPECT_NEAR(tape.adjoint[static_cast<std::size_t>(x.index)], j.v(0), 1e-11 * std::abs(j.v(0))) << "t = " << t;
  }
}

}  // namespace landergait::test
