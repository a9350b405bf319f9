// Newton-Euler swing-leg dynamics checked against physics that does not
// use it: virtual work in statics, energy balance along a fast step, every
// body's balance, mirror symmetry and the equivalence of base acceleration
// and gravity.
#include <gtest/gtest.h>

#include <random>

#include "landergait/kinematics/leg_limits.hpp"
#include "asymmetric_leg.hpp"
#include "numdiff.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::AnalyticStep;
using landergait::test::asymmetric_leg;
using landergait::test::reference_lander;

namespace {

FootSample<double> at_rest(const Vec3& p) {
  FootSample<double> f;
  f.position = p;
  return f;
}

double potential_at_extensions(const Leg& leg, const Vec3& b) {
  const Vec3 p = foot_from_extensions(leg.model(), b, leg.model().home_foot);
  LegSample<double> s;
  leg.evaluate(at_rest(p), s);
  return leg_mechanical_energy(leg.model(), s.dynamics, leg.gravity()).potential;
}

/// Reflection of a leg through the X0-Y0 plane (z -> -z in O0). Joint
/// frames stay proper rotations: Hooke base frames become M R M; link
/// frames become M R M Rx(pi), so link-frame vectors map by Q = diag(1,-1,1).
LegModel mirror_leg(const LegModel& leg) {
  const Mat3 M = Vec3(1, 1, -1).asDiagonal();
  const Mat3 Q = Vec3(1, -1, 1).asDiagonal();
  LegModel m = leg;
  m.home_foot = M * leg.home_foot;
  for (std::size_t j = 0; j < 3; ++j) {
    HookeJointModel& h = m.hooke[j];
    h.position = M * leg.hooke[j].position;
    h.rotation = M * leg.hooke[j].rotation * M;
    h.second_angle_limits = {-leg.hooke[j].second_angle_limits[1], -leg.hooke[j].second_angle_limits[0]};
    h.cross.com = M * leg.hooke[j].cross.com;
    h.cross.inertia = M * leg.hooke[j].cross.inertia * M;
    for (RigidBodyInertia* b : {&m.struts[j].fixed_part, &m.struts[j].sliding_part}) {
      b->com = Q * b->com;
      b->inertia = Q * b->inertia * Q;
    }
  }
  for (auto& s : m.ball_in_o3) s = Q * s;
  return m;
}

}  // namespace

TEST(Statics, ActuatorForcesEqualVirtualWork) {
  const LanderModel& m = reference_lander();
  for (int variant = 0; variant < 2; ++variant) {
    const LegModel model = variant == 0 ? m.legs[0] : asymmetric_leg(m.legs[0]);
    const Leg leg(model, m.gravity_in_leg(LegNumber(1)));
    for (const Vec3& dp : {Vec3(0, 0, 0), Vec3(0.05, 0.03, -0.04), Vec3(-0.06, 0.05, 0.08)}) {
      const Vec3 p = model.home_foot + dp;
      LegSample<double> s;
      leg.evaluate(at_rest(p), s);
      const Vec3 b = actuator_extensions<double>(model, p);
      for (int i = 0; i < 3; ++i) {
        // Fourth-order central difference of the potential along b_i, the leg re-solved.
        const auto potential = [&](double bi) {
          Vec3 q = b;
          q(i) = bi;
          return potential_at_extensions(leg, q);
        };
        const double dV = numdiff::central_derivative(potential, b(i), 1e-4, numdiff::Stencil::FivePoint);
        const double f = s.dynamics.drive_force[static_cast<std::size_t>(i)];
        EXPECT_NEAR(f, dV, 1e-6 * std::abs(dV) + 1e-9) << "variant " << variant << " actuator " << i + 1;
        if (dp.norm() == 0.0) std::cout << "variant " << variant << ": f" << i + 1 << " = " << f << " N, dV/db = " << dV << " N\n";
      }
    }
  }
}

TEST(EnergyBalance, ActuatorWorkEqualsChangeOfMechanicalEnergyOnAFastStep) {
  const LanderModel& m = reference_lander();
  for (int variant = 0; variant < 2; ++variant) {
    const LegModel model = variant == 0 ? m.legs[0] : asymmetric_leg(m.legs[0]);
    const Leg leg(model, m.gravity_in_leg(LegNumber(1)));
    const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
    const int n = 4000;  // intervals (even, for Simpson's rule)
    const double h = step.duration / n;
    std::vector<double> power(n + 1), energy(n + 1);
    LegSample<double> s;
    for (int i = 0; i <= n; ++i) {
      leg.evaluate(step.at(i * h), s);
      double p = 0;
      for (std::size_t j = 0; j < 3; ++j) p += s.dynamics.drive_force[j] * s.kinematics.struts[j].extension_rate;
      power[static_cast<std::size_t>(i)] = p;
      energy[static_cast<std::size_t>(i)] = leg_mechanical_energy(model, s.dynamics, leg.gravity()).total();
    }
    double scale = 0, worst = 0, work = 0;
    for (int i = 0; i <= n; ++i) scale = std::max(scale, std::abs(energy[static_cast<std::size_t>(i)] - energy[0]));
    for (int i = 2; i <= n; i += 2) {
      const auto k = static_cast<std::size_t>(i);
      work += h / 3 * (power[k - 2] + 4 * power[k - 1] + power[k]);
      worst = std::max(worst, std::abs(work - (energy[k] - energy[0])));
    }
    ASSERT_GT(scale, 0.1);  // the step does real work (J)
    EXPECT_LT(worst, 1e-5 * scale) << "variant " << variant << ": energy scale " << scale << " J";
    std::cout << "variant " << variant << ": worst |W - dE| = " << worst << " J against an energy swing of " << scale << " J\n";
  }
}

TEST(Balance, EveryBodyBalancesToRoundOff) {
  const LanderModel& m = reference_lander();
  const LegModel model = asymmetric_leg(m.legs[0]);
  const Leg leg(model, m.gravity_in_leg(LegNumber(1)));
  const AnalyticStep step(m, 0, 0.1, 0.05, 0.5);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  for (int i = 0; i <= 50; ++i) {
    LegSample<double> s;
    BaseMotion<double> base;
    base.gravity = leg.gravity();
    const Vec3 foot_force(u(rng), u(rng), u(rng));  // stance-like foot loads too
    leg.evaluate(step.at(i * step.duration / 50), base, foot_force, s);
    double largest = 0;
    const auto& d = s.dynamics;
    for (std::size_t j = 0; j < 3; ++j) {
      largest = std::max({largest, d.base_force[j].norm(), d.hooke_force[j].norm(), d.prismatic_force[j].norm()});
    }
    EXPECT_LT(leg_balance_residual(model, s.kinematics, d), 1e-9 * largest);
  }
}

TEST(Symmetry, MirroredLegsGiveMirroredForces) {
  const LanderModel& m = reference_lander();
  for (int variant = 0; variant < 2; ++variant) {
    const LegModel model = variant == 0 ? m.legs[0] : asymmetric_leg(m.legs[0]);
    const LegModel mirror = mirror_leg(model);
    const Mat3 M = Vec3(1, 1, -1).asDiagonal();
    const Leg a(model, m.gravity_in_leg(LegNumber(1))), b(mirror, M * m.gravity_in_leg(LegNumber(1)));
    const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
    for (double t : {0.0, 0.2, 0.45, 0.8}) {
      FootSample<double> f = step.at(t), g = f;
      g.position = M * f.position;
      g.velocity = M * f.velocity;
      g.acceleration = M * f.acceleration;
      LegSample<double> sa, sb;
      a.evaluate(f, sa);
      b.evaluate(g, sb);
      for (std::size_t j = 0; j < 3; ++j) {
        const double fa = sa.dynamics.drive_force[j], fb = sb.dynamics.drive_force[j];
        EXPECT_NEAR(fa, fb, 1e-10 * (1 + std::abs(fa))) << "variant " << variant << " strut " << j << " t " << t;
        // Reactions mirror as vectors (forces are polar vectors: F' = M F).
        EXPECT_LT((M * sa.dynamics.base_force[j] - sb.dynamics.base_force[j]).norm(),
                  1e-10 * (1 + sa.dynamics.base_force[j].norm()));
      }
      for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_LT((M * sa.dynamics.ball_force[k] - sb.dynamics.ball_force[k]).norm(),
                  1e-10 * (1 + sa.dynamics.ball_force[k].norm()));
      }
    }
  }
}

TEST(Symmetry, ReferenceLegIsLeftRightSymmetric) {
  // The reference leg's two auxiliary struts mirror each other: a mirrored
  // foot path swaps their forces.
  const LanderModel& m = reference_lander();
  const Leg leg(m, LegNumber(1));
  const Mat3 M = Vec3(1, 1, -1).asDiagonal();
  const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
  // Gravity has no Z0 component, so it is mirror-invariant.
  ASSERT_NEAR(leg.gravity().z(), 0.0, 1e-15);
  for (double t : {0.1, 0.5, 0.9}) {
    FootSample<double> f = step.at(t), g = f;
    g.position = M * f.position;
    g.velocity = M * f.velocity;
    g.acceleration = M * f.acceleration;
    LegSample<double> sa, sb;
    leg.evaluate(f, sa);
    leg.evaluate(g, sb);
    EXPECT_NEAR(sa.dynamics.drive_force[0], sb.dynamics.drive_force[0], 1e-10);
    EXPECT_NEAR(sa.dynamics.drive_force[1], sb.dynamics.drive_force[2], 1e-10);
    EXPECT_NEAR(sa.dynamics.drive_force[2], sb.dynamics.drive_force[1], 1e-10);
  }
}

TEST(BaseMotion, UniformBaseAccelerationIsEquivalentToGravity) {
  const LanderModel& m = reference_lander();
  const LegModel model = asymmetric_leg(m.legs[0]);
  const Leg leg(model, m.gravity_in_leg(LegNumber(1)));
  const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
  BaseMotion<double> moving, still;
  moving.gravity = leg.gravity();
  moving.acceleration = Vec3(0.3, -0.2, 0.5);
  moving.velocity = Vec3(0.05, 0.0, 0.01);  // a constant velocity changes nothing
  still.gravity = leg.gravity() - moving.acceleration;
  for (double t : {0.2, 0.6}) {
    LegSample<double> a, b;
    leg.evaluate(step.at(t), moving, Vec3::Zero(), a);
    leg.evaluate(step.at(t), still, Vec3::Zero(), b);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(a.dynamics.drive_force[j], b.dynamics.drive_force[j], 1e-11 * (1 + std::abs(b.dynamics.drive_force[j])));
      EXPECT_LT((a.dynamics.base_moment[j] - b.dynamics.base_moment[j]).norm(), 1e-11 * (1 + b.dynamics.base_moment[j].norm()));
    }
  }
}

TEST(ForceOffset, MovesTheReportedHookeMomentNotTheActuatorForces) {
  const LanderModel& m = reference_lander();
  LegModel shifted = m.legs[0];
  for (auto& h : shifted.hooke) h.force_offset += 0.05;
  const Leg a(m, LegNumber(1)), b(shifted, m.gravity_in_leg(LegNumber(1)));
  const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
  LegSample<double> sa, sb;
  a.evaluate(step.at(0.3), sa);
  b.evaluate(step.at(0.3), sb);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_NEAR(sa.dynamics.drive_force[j], sb.dynamics.drive_force[j], 1e-12);
    // The paper: M_J = [-c F_y, c F_x, 0] in the link frame for an offset c along the link's z axis.
    const Mat3& R = sa.kinematics.struts[j].rotation;
    const Vec3 F = R.transpose() * sa.dynamics.hooke_force[j];
    const Vec3 dM = R.transpose() * (sa.dynamics.hooke_moment[j] - sb.dynamics.hooke_moment[j]);
    EXPECT_LT((dM - Vec3(-0.05 * F.y(), 0.05 * F.x(), 0.0)).norm(), 1e-11 * (1 + F.norm()));
  }
}
