#pragma once
// One leg's inputs for the leg nodes' tests (Newton-Euler, the leg's
// kinematics and Newton-Euler as one node): leg 1 of the reference lander,
// its foot's motion in O0, a base motion with gravity, a foot force.
#include <gtest/gtest.h>

#include <cmath>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_dynamics.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "test_support.hpp"

namespace landergait::test {

struct LegMotionCase {
  FootSample<double> foot;
  BaseMotion<double> base;
  Vec3 force = Vec3::Zero();
  bool moving = true;     ///< base motion and gravity are inputs (else constants, base at rest)
  bool has_force = true;  ///< foot force is an input (else constant zero)
};

/// A stance foot (fixed in W: it moves in O0 only when the base moves) or a
/// swing foot; the base moving in all six coordinates or at rest; a foot force or none.
inline LegMotionCase leg_motion_case(bool moving, bool swing, bool force) {
  const LegModel& leg = reference_lander().legs[1];
  LegMotionCase c;
  c.foot.position = leg.home_foot + Vec3(0.03, -0.02, 0.04);
  if (swing) {
    c.foot.velocity = Vec3(0.3, -0.1, 0.2);
    c.foot.acceleration = Vec3(-1.1, 0.7, 2.3);
  } else if (moving) {
    c.foot.velocity = Vec3(-0.05, 0.02, 0.03);
    c.foot.acceleration = Vec3(0.2, -0.15, 0.1);
  }
  c.moving = moving;
  if (moving) {
    c.base.angular_velocity = Vec3(0.11, -0.07, 0.19);
    c.base.angular_acceleration = Vec3(-0.4, 0.3, 0.25);
    c.base.velocity = Vec3(0.05, 0.02, -0.03);
    c.base.acceleration = Vec3(0.3, -0.2, 0.45);
  }
  c.base.gravity = Vec3(0.1, -0.2, -1.62);
  c.has_force = force;
  if (force) c.force = Vec3(12.0, -7.0, 95.0);
  return c;
}

/// Expects a field a node does not make: a NaN with no tape index.
inline void expect_unmade(const autodiff::Taped& x, int field) {
  EXPECT_TRUE(std::isnan(x.a)) << "field " << field;
  EXPECT_TRUE(x.constant()) << "field " << field;
}

}  // namespace landergait::test
