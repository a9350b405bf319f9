// The cycle evaluator against the whole-lander Simbody prototype (issue 11's
// independent check of the walking lander): every sample of a crawl-gait
// cycle (shift phases with the body moving and four feet down, swing phases
// with one leg swinging) is handed to Simbody as prescribed motions (the
// body's pose and the twelve actuator strokes with their rates and
// accelerations) and external foot forces. Simbody's actuator forces, Hooke
// reactions, feet and required body wrench must be the cycle evaluator's:
// - (a) given foot forces: the body needs an outside wrench; both models
//   must agree on it;
// - (b) the distribution's foot forces: they balance the lander, so the
//   wrench Simbody finds the body still needs must vanish.
// For the default crawl gait of the reference lander and for an asymmetric
// lander on an asymmetric gait (uneven shifts and durations, a slope across
// the walking direction, Mars gravity, unequal distribution weights).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "landergait/gait/gait_cycle.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/whole_lander_prototype.hpp"
#include "whole_lander_test_support.hpp"

using namespace landergait;
using test::Deviation;

namespace {

const LanderModel& reference_lander() {
  static const LanderModel m = default_lander();
  return m;
}

GaitSpec default_gait(const LanderModel& lander) {
  return load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", lander);
}

/// The default gait made lopsided: every shift and duration different, the
/// ground sloping up across the walking direction, Mars gravity, other via
/// points, and the distribution weighting every actuator differently.
GaitSpec asymmetric_gait(const LanderModel& lander) {
  GaitSpec g = default_gait(lander);
  g.name = "asymmetric crawl";
  g.start_forward = 0.01;
  g.start_sideways = -0.14;
  const std::array<double, 3> forward{{0.03, 0.02, 0.028}}, sideways{{0.29, 0.015, -0.31}};
  for (std::size_t k = 0; k < 3; ++k) {
    g.steps[k].shift_forward = forward[k];
    g.steps[k].shift_sideways = sideways[k];
  }
  g.steps[3].shift_forward = g.step_length - forward[0] - forward[1] - forward[2];
  g.steps[3].shift_sideways = -(sideways[0] + sideways[1] + sideways[2]);
  const std::array<double, 4> shift_durations{{3.5, 2.5, 4.5, 1.5}}, swing_durations{{6.0, 7.5, 9.0, 5.5}};
  for (std::size_t k = 0; k < 4; ++k) {
    g.steps[k].shift_duration = shift_durations[k];
    g.steps[k].swing_duration = swing_durations[k];
  }
  g.swing_via_points = {GaitViaPoint::at(0.25).with_forward(0.1).with_height(0.03), GaitViaPoint::at(0.5).with_forward(0.45).with_height(0.06),
                        GaitViaPoint::at(0.75).with_forward(0.9).with_height(0.025)};
  g.ground.slope = 0.06;
  g.ground.slope_direction = 1.2;
  g.has_gravity = true;
  g.gravity = Vec3(0, 0, -3.71);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 3; ++j) g.distribution.weights[i][j] = 1.0 + 0.3 * static_cast<double>(i) + 0.7 * static_cast<double>(j);
  g.samples_per_phase = 10;
  return g;
}

GaitSpec coarse_default_gait(const LanderModel& lander) {
  GaitSpec g = default_gait(lander);
  g.samples_per_phase = 10;
  return g;
}

struct CycleCase {
  const char* name;
  const LanderModel& (*lander)();
  GaitSpec (*gait)(const LanderModel&);
  bool given_forces;  ///< (a) given foot forces, else (b) the distribution
};
void PrintTo(const CycleCase& c, std::ostream* os) { *os << c.name; }
std::string case_name(const testing::TestParamInfo<CycleCase>& info) { return info.param.name; }

/// (a): smoothly varying ground forces, about a third of the weight each,
/// with tangential parts that differ per leg.
CycleOptions given_foot_forces(double weight) {
  CycleOptions o;
  o.foot_forces = [weight](LegNumber leg, double t) -> Vec3 {  // a Vec3, not an expression on a temporary
    const double k = static_cast<double>(leg.index());
    return Vec3(0.1 * std::sin(0.3 * t + k), 0.08 * std::cos(0.5 * t + 2 * k), 1.0 + 0.2 * std::sin(0.4 * t + k)) *
           (weight / 3.0);
  };
  return o;
}

/// The plain sample values the prototype takes: pose, strokes, foot forces.
WholeLanderInput prototype_input(const LanderSample<double>& s) {
  WholeLanderInput in;
  in.time = s.time;
  in.body = s.pose;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const StrutState<double>& st = s.legs[i].kinematics.struts[j];
      in.actuators[i].extension[j] = st.extension;
      in.actuators[i].rate[j] = st.extension_rate;
      in.actuators[i].acceleration[j] = st.extension_acc;
    }
    in.foot_forces[i] = s.feet[i].force;
  }
  return in;
}

/// Per leg: f1..f3, Fbody_U1..3 and Mbody_U1..3 (body on cross, about U_j),
/// FJ1..3 and MJ1..3 (cross on fixed part, about the bearing point); all in O0.
constexpr int kQuantities = 15;
const char* quantity_name(int q) {
  static const char* names[kQuantities] = {"f1",       "f2",       "f3",  "Fbody_U1", "Fbody_U2",
                                           "Fbody_U3", "Mbody_U1", "Mbody_U2", "Mbody_U3", "FJ1",
                                           "FJ2",      "FJ3",      "MJ1", "MJ2",      "MJ3"};
  return names[q];
}

class CycleAgainstSimbody : public testing::TestWithParam<CycleCase> {};

TEST_P(CycleAgainstSimbody, ActuatorForcesHookeReactionsAndBodyWrenchAgree) {
  const CycleCase& c = GetParam();
  const LanderModel& lander = c.lander();
  const GaitSpec gait = c.gait(lander);
  const double weight = lander_mass(lander) * (gait.has_gravity ? gait.gravity : lander.gravity_world).norm();
  const GaitCycleEvaluator cycle(lander, gait, c.given_forces ? given_foot_forces(weight) : CycleOptions());
  const GaitCycleResult r = cycle.evaluate();
  ASSERT_NEAR(r.mass * r.gravity, weight, 1e-12 * weight);

  // Whole phases, shift (body moving) and swing (one leg in the air), several samples each.
  ASSERT_EQ(r.phases.size(), 8u);
  for (const CyclePhase& p : r.phases) ASSERT_GE(p.last_sample - p.first_sample + 1, 11) << p.name;
  double body_speed = 0.0;
  for (const CycleSample& cs : r.samples) body_speed = std::max(body_speed, cs.lander.pose.velocity.norm());
  ASSERT_GT(body_speed, 0.01) << "the body moves";

  WholeLanderPrototype vp(cycle.lander());  // with the gait's gravity
  std::array<std::array<Deviation, kQuantities>, 4> curves{};
  Deviation required_force, required_moment;
  double angle = 0.0, stance_foot = 0.0, stance_foot_speed = 0.0, swing_foot = 0.0;
  double residual_force = 0.0, residual_moment = 0.0, lever = 0.0;
  for (const CycleSample& cs : r.samples) {
    const LanderSample<double>& s = cs.lander;
    const WholeLanderSample p = vp.evaluate(prototype_input(s));
    ASSERT_LT(p.constraint_error, 1e-10) << "t = " << s.time;
    ASSERT_LT(p.motion_error, 1e-12) << "t = " << s.time;
    for (std::size_t i = 0; i < 4; ++i) {
      const WholeLanderLegSample& pl = p.legs[i];
      const LegSample<double>& m = s.legs[i];
      const LegDynamics<double>& d = m.dynamics;
      auto& q = curves[i];
      for (std::size_t j = 0; j < 3; ++j) {
        q[j].add(d.drive_force[j], pl.drive_force[j]);
        q[3 + j].add(d.base_force[j], pl.in_o0(pl.base_force[j]));
        q[6 + j].add(d.base_moment[j], pl.in_o0(pl.base_moment[j]));
        q[9 + j].add(d.hooke_force[j], pl.in_o0(pl.hooke_force[j]));
        // The model states M_J about the bearing point U + c z_b; Simbody's is about U.
        const Vec3 arm = lander.legs[i].hooke[j].force_offset * m.kinematics.struts[j].axis_b;
        const Vec3 F = pl.in_o0(pl.hooke_force[j]);
        q[12 + j].add(d.hooke_moment[j], Vec3(pl.in_o0(pl.hooke_moment[j]) - arm.cross(F)));
        angle = std::max({angle, std::abs(pl.angle_a[j] - m.kinematics.struts[j].angle_a),
                          std::abs(pl.angle_b[j] - m.kinematics.struts[j].angle_b)});
      }
      // Simbody's feet, assembled from the strokes: the cycle's ground points and swing path.
      const LanderFoot<double>& f = s.feet[i];
      if (f.stance) {
        stance_foot = std::max(stance_foot, (pl.foot_position - f.position).norm());
        stance_foot_speed = std::max({stance_foot_speed, pl.foot_velocity.norm(), pl.foot_acceleration.norm()});
      } else {
        swing_foot = std::max({swing_foot, (pl.foot_position - f.position).norm(), (pl.foot_velocity - f.velocity).norm(),
                               (pl.foot_acceleration - f.acceleration).norm()});
      }
    }
    // The body's required wrench, moments about W's origin in both.
    required_force.add(s.body_required.force, p.body_force);
    required_moment.add(s.body_required.moment, p.body_moment_about(Vec3::Zero()));
    // About the centre of mass, what (b) balances.
    residual_force = std::max(residual_force, p.body_force.norm());
    residual_moment = std::max(residual_moment, p.body_moment_about(cs.mass_centre).norm());
    for (const WholeLanderLegSample& pl : p.legs) lever = std::max(lever, (pl.foot_position - cs.mass_centre).norm());
  }

  double worst = 0.0;
  int worst_leg = 0, worst_quantity = 0;
  for (int i = 0; i < 4; ++i)
    for (int q = 0; q < kQuantities; ++q) {
      const Deviation& d = curves[static_cast<std::size_t>(i)][static_cast<std::size_t>(q)];
      EXPECT_GT(d.peak, 0.0) << "leg " << i << " " << quantity_name(q);
      EXPECT_LE(d.relative(), 1e-6) << "leg " << i << " " << quantity_name(q) << ": worst " << d.worst << ", peak "
                                    << d.peak;
      if (d.relative() > worst) {
        worst = d.relative();
        worst_leg = i;
        worst_quantity = q;
      }
    }
  EXPECT_LT(angle, 1e-9) << "Hooke angles (rad): Simbody assembled the same branch";
  EXPECT_LT(stance_foot, 1e-9) << "m: the strokes put the stance feet on their ground points";
  EXPECT_LT(stance_foot_speed, 1e-9) << "stance feet stay put";
  EXPECT_LT(swing_foot, 1e-9) << "swing foot position, velocity, acceleration";
  if (c.given_forces) {
    // (a) The given forces do not balance the lander: both models need the same outside wrench.
    EXPECT_GT(required_force.peak, 0.05 * weight);
    EXPECT_LE(required_force.relative(), 1e-6) << "worst " << required_force.worst << " N";
    EXPECT_LE(required_moment.relative(), 1e-6) << "worst " << required_moment.worst << " N m";
  } else {
    // (b) The distribution balances the lander: no outside wrench is needed.
    EXPECT_LT(residual_force, 1e-6 * weight) << "N";
    EXPECT_LT(residual_moment, 1e-6 * weight * lever) << "N m (about the centre of mass)";
  }
  std::printf("%s: %zu samples; worst relative deviation %.2e (leg %d %s); Hooke angles %.1e rad; stance feet %.1e m; "
              "swing foot %.1e; required wrench: peak %.3g N, deviation %.1e N / %.1e N m; |F|/(m g) %.1e, |M_c|/(m g "
              "l) %.1e\n",
              c.name, r.samples.size(), worst, worst_leg, quantity_name(worst_quantity), angle, stance_foot, swing_foot,
              required_force.peak, required_force.worst, required_moment.worst, residual_force / weight,
              residual_moment / (weight * lever));
}

INSTANTIATE_TEST_SUITE_P(
    Gaits, CycleAgainstSimbody,
    testing::Values(CycleCase{"reference_crawl_distributed", &reference_lander, &coarse_default_gait, false},
                    CycleCase{"reference_crawl_given_forces", &reference_lander, &coarse_default_gait, true},
                    CycleCase{"asymmetric_distributed", &test::physical_asymmetric_lander, &asymmetric_gait, false},
                    CycleCase{"asymmetric_given_forces", &test::physical_asymmetric_lander, &asymmetric_gait, true}),
    case_name);

}  // namespace
