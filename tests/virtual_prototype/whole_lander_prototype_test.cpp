// The whole-lander Simbody prototype (issue 11's independent checks):
// - every leg's actuator forces and joint reactions against the project's
//   single-leg model with a moving base (Leg::evaluate), body moving and
//   turning, three feet loaded, one leg swinging;
// - momentum and power balance of all 37 bodies inside Simbody;
// - statics: the foot forces that make the body's required wrench vanish
//   carry the lander's weight;
// - the swing leg under a body at rest reproduces the swing prototype;
// - the input helpers (ZYX pose, stance feet) against finite differences.
#include <gtest/gtest.h>

#include "whole_lander_test_support.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/virtual_prototype.hpp"
#include "landergait/whole_lander_prototype.hpp"
#include "numdiff.hpp"

using namespace landergait;

namespace {

const LanderModel& reference_lander() {
  static const LanderModel m = default_lander();
  return m;
}

const LanderModel& asymmetric_lander() { return test::physical_asymmetric_lander(); }

struct LanderCase {
  const char* name;
  const LanderModel& (*lander)();
};
std::string lander_case_name(const testing::TestParamInfo<LanderCase>& info) { return info.param.name; }
void PrintTo(const LanderCase& c, std::ostream* os) { *os << c.name << " lander"; }

double lander_mass(const LanderModel& lander) {
  double m = lander.body.inertia.mass;
  for (const LegModel& leg : lander.legs)
    for (std::size_t j = 0; j < 3; ++j)
      m += leg.hooke[j].cross.mass + leg.struts[j].fixed_part.mass + leg.struts[j].sliding_part.mass;
  return m;
}

/// The body's height above the feet with every foot at home and the body level.
double standing_height(const LanderModel& lander) {
  double h = 0.0;
  for (const LegModel& leg : lander.legs)
    h = std::max(h, -(leg.mount_position + leg.mount_rotation * leg.home_foot).z());
  return h;
}

/// a sin(w t + phase) and its two derivatives, per component.
struct Wave {
  Vec3 amplitude, frequency, phase;
  void eval(double t, Vec3& x, Vec3& dx, Vec3& ddx) const {
    for (int i = 0; i < 3; ++i) {
      const double arg = frequency[i] * t + phase[i];
      x[i] = amplitude[i] * std::sin(arg);
      dx[i] = amplitude[i] * frequency[i] * std::cos(arg);
      ddx[i] = -amplitude[i] * frequency[i] * frequency[i] * std::sin(arg);
    }
  }
};

constexpr double kPi = 3.14159265358979323846;

/// A body that sways, heaves and turns about all three axes: accelerations
/// up to about 1.2 m/s^2 and 1.1 rad/s^2 (lunar gravity is 1.62 m/s^2).
BodyPath swaying_body(const LanderModel& lander) {
  const Vec3 p0(0.0, 0.0, standing_height(lander));
  const Wave translation{Vec3(0.04, 0.03, 0.02), Vec3(kPi, 2 * kPi, 1.5 * kPi), Vec3(0.0, 0.3, 1.0)};
  const Wave rotation{Vec3(0.03, 0.04, 0.05), Vec3(2 * kPi, kPi, 1.5 * kPi), Vec3(0.5, 0.2, -0.4)};
  return [p0, translation, rotation](double t) {
    Vec3 x, dx, ddx, a, da, dda;
    translation.eval(t, x, dx, ddx);
    rotation.eval(t, a, da, dda);
    return body_pose_from_zyx(p0 + x, dx, ddx, a, da, dda);
  };
}

/// The body standing still, level, at its standing height.
BodyPath body_at_rest(const LanderModel& lander) {
  const BodyPose<double> p = body_pose_from_zyx(Vec3(0, 0, standing_height(lander)), Vec3::Zero(), Vec3::Zero(),
                                        Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  return [p](double) { return p; };
}

/// Each leg's foot motion relative to O0: stance feet stay at their world
/// point at t = 0 (the home foot), the swing leg follows the fast paper step.
struct Gait {
  BodyPath body;
  std::array<FootMotion, 4> feet;
  int swing_leg = -1;
};

Gait make_gait(const LanderModel& lander, BodyPath body, int swing_leg, double step_duration) {
  Gait g;
  g.body = body;
  g.swing_leg = swing_leg;
  const BodyPose<double> start = body(0.0);
  for (int i = 0; i < 4; ++i) {
    const LegModel& leg = lander.legs[static_cast<std::size_t>(i)];
    if (i == swing_leg) {
      g.feet[static_cast<std::size_t>(i)] = step_foot_motion(lander, i, fast_paper_swing_step(step_duration));
    } else {
      const LegBaseFrame f = leg_base_frame(leg, start);
      g.feet[static_cast<std::size_t>(i)] = stance_foot_motion(leg, body, f.origin + f.rotation * leg.home_foot);
    }
  }
  return g;
}

void drive(WholeLanderPrototype& vp, const LanderModel& lander, const Gait& g) {
  vp.set_body_motion(g.body);
  for (int i = 0; i < 4; ++i)
    vp.set_actuator_motion(i, actuator_motion_from_foot(lander.legs[static_cast<std::size_t>(i)],
                                                        g.feet[static_cast<std::size_t>(i)]));
}

/// Smoothly varying ground forces on the stance feet, about a third of the
/// weight each, with tangential parts; zero on the swing foot.
std::function<FootForces(double)> stance_loads(double weight, int swing_leg) {
  return [weight, swing_leg](double t) {
    FootForces f;
    for (int i = 0; i < 4; ++i) {
      const double k = static_cast<double>(i);
      const Vec3 load = Vec3(0.1 * std::sin(kPi * t + k), 0.08 * std::cos(2 * kPi * t + k),
                             1.0 + 0.2 * std::sin(1.5 * kPi * t + k)) *
                        (weight / 3.0);
      f[static_cast<std::size_t>(i)] = i == swing_leg ? Vec3::Zero().eval() : load;
    }
    return f;
  };
}

std::vector<double> uniform_times(double duration, int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = duration * i / (n - 1);
  return t;
}

/// The project's model of leg i at time t: base motion of O0 from the body's
/// motion (rigid-body kinematics, in O0 coordinates), the foot force mapped
/// from W into O0.
LegSample<double> model_leg(const LanderModel& lander, int i, const Gait& g, double t, const Vec3& foot_force_world,
                            bool ignore_base_motion = false) {
  const LegModel& leg = lander.legs[static_cast<std::size_t>(i)];
  const LegBaseFrame f = leg_base_frame(leg, g.body(t));
  const Mat3 Rt = f.rotation.transpose();
  BaseMotion<double> base;
  base.gravity = Rt * lander.gravity_world;
  if (!ignore_base_motion) {
    base.angular_velocity = Rt * f.angular_velocity;
    base.angular_acceleration = Rt * f.angular_acceleration;
    base.velocity = Rt * f.velocity;
    base.acceleration = Rt * f.acceleration;
  }
  LegSample<double> out;
  Leg(leg, base.gravity, LegNumber::from_index(i)).evaluate(g.feet[static_cast<std::size_t>(i)](t), base, Vec3(Rt * foot_force_world), out);
  return out;
}

using test::Deviation;

/// Every force of every leg, Simbody against the model, in O0, at every sample.
struct LegComparison {
  // [leg][quantity]: 0..2 drive forces, 3..5 body-on-cross forces, 6..8 their
  // moments, 9..11 Hooke forces, 12..14 Hooke moments (bearing point),
  // 15..17 prismatic forces, 18..19 ball forces.
  static constexpr int kQuantities = 20;
  std::array<std::array<Deviation, kQuantities>, 4> curves{};
  double angle = 0.0, rate = 0.0, frame = 0.0, foot_position = 0.0, foot_velocity = 0.0, foot_acceleration = 0.0;
  double stance_foot_speed = 0.0;

  void add(const LanderModel& lander, int i, const Gait& g, const WholeLanderLegSample& p, double t,
           const LegSample<double>& m) {
    const LegModel& leg = lander.legs[static_cast<std::size_t>(i)];
    auto& c = curves[static_cast<std::size_t>(i)];
    const LegDynamics<double>& d = m.dynamics;
    for (std::size_t j = 0; j < 3; ++j) {
      c[j].add(Eigen::VectorXd::Constant(1, d.drive_force[j]), Eigen::VectorXd::Constant(1, p.drive_force[j]));
      c[3 + j].add(d.base_force[j], p.in_o0(p.base_force[j]));
      c[6 + j].add(d.base_moment[j], p.in_o0(p.base_moment[j]));
      c[9 + j].add(d.hooke_force[j], p.in_o0(p.hooke_force[j]));
      // The model states M_J about the bearing point U + c z_b; Simbody's is about U.
      const Vec3 lever = leg.hooke[j].force_offset * m.kinematics.struts[j].axis_b;
      const Vec3 F = p.in_o0(p.hooke_force[j]);
      c[12 + j].add(d.hooke_moment[j], Vec3(p.in_o0(p.hooke_moment[j]) - lever.cross(F)));
      c[15 + j].add(d.prismatic_force[j], p.in_o0(p.prismatic_force[j]));
      angle = std::max({angle, std::abs(p.angle_a[j] - m.kinematics.struts[j].angle_a),
                        std::abs(p.angle_b[j] - m.kinematics.struts[j].angle_b)});
      rate = std::max({rate, std::abs(p.rate_a[j] - m.kinematics.struts[j].rate_a),
                       std::abs(p.rate_b[j] - m.kinematics.struts[j].rate_b)});
    }
    for (std::size_t k = 0; k < 2; ++k) c[18 + k].add(d.ball_force[k], p.in_o0(p.ball_force[k]));

    // Simbody's O0 and foot motion against rigid-body kinematics of the inputs.
    const LegBaseFrame f = leg_base_frame(leg, g.body(t));
    frame = std::max({frame, (f.origin - p.base_origin).norm(), (f.rotation - p.base_rotation).cwiseAbs().maxCoeff()});
    const FootSample<double> r = m.foot;
    const Vec3& w = f.angular_velocity;
    const Vec3 dr = f.rotation * r.position, vr = f.rotation * r.velocity, ar = f.rotation * r.acceleration;
    const Vec3 v = f.velocity + w.cross(dr) + vr;
    const Vec3 a = f.acceleration + f.angular_acceleration.cross(dr) + w.cross(w.cross(dr)) + 2.0 * w.cross(vr) + ar;
    foot_position = std::max(foot_position, (f.origin + dr - p.foot_position).norm());
    foot_velocity = std::max(foot_velocity, (v - p.foot_velocity).norm());
    foot_acceleration = std::max(foot_acceleration, (a - p.foot_acceleration).norm());
    if (i != g.swing_leg)
      stance_foot_speed = std::max({stance_foot_speed, p.foot_velocity.norm(), p.foot_acceleration.norm()});
  }

  /// The largest relative deviation of a leg's curves, and which curve.
  double worst(int leg, int* which = nullptr) const {
    double w = 0.0;
    for (int q = 0; q < kQuantities; ++q) {
      const double r = curves[static_cast<std::size_t>(leg)][static_cast<std::size_t>(q)].relative();
      if (r > w) {
        w = r;
        if (which) *which = q;
      }
    }
    return w;
  }
  double worst_drive_force(int leg) const {
    double w = 0.0;
    for (std::size_t j = 0; j < 3; ++j) w = std::max(w, curves[static_cast<std::size_t>(leg)][j].relative());
    return w;
  }
};

const char* quantity_name(int q) {
  static const char* names[] = {"f1", "f2", "f3", "Fbody_U1", "Fbody_U2", "Fbody_U3", "Mbody_U1", "Mbody_U2",
                                "Mbody_U3", "FJ1", "FJ2", "FJ3", "MJ1", "MJ2", "MJ3", "F12", "F34", "F56",
                                "F14", "F16"};
  return names[q];
}

class WholeLanderOnMovingBody : public testing::TestWithParam<LanderCase> {};

/// The swaying body over 2 s, three feet loaded (stance_loads), leg `swing`
/// stepping: `count` samples from the prototype.
struct MovingRun {
  Gait gait;
  double weight = 0.0;
  std::vector<WholeLanderSample> samples;
};
MovingRun run_moving(const LanderModel& lander, int swing, int count) {
  const double T = 2.0;
  MovingRun r;
  r.weight = lander_mass(lander) * lander.gravity_world.norm();
  r.gait = make_gait(lander, swaying_body(lander), swing, T);
  WholeLanderPrototype vp(lander);
  drive(vp, lander, r.gait);
  r.samples = vp.run(uniform_times(T, count), stance_loads(r.weight, swing));
  return r;
}

TEST_P(WholeLanderOnMovingBody, ThreeStanceFeetOneSwingLegAgreeWithLegModel) {
  const LanderModel& lander = GetParam().lander();
  const int swing = 3;
  const MovingRun run = run_moving(lander, swing, 81);
  const Gait& g = run.gait;
  const double weight = run.weight;
  const std::vector<WholeLanderSample>& samples = run.samples;

  LegComparison cmp, at_rest;  // at_rest: the model without its base motion (must fail)
  double wrench_readouts = 0.0;
  for (const WholeLanderSample& s : samples) {
    ASSERT_LT(s.constraint_error, 1e-10) << "t = " << s.time;
    ASSERT_LT(s.motion_error, 1e-12) << "t = " << s.time;
    // Simbody's two read-outs of the body wrench: -tau and the Free mobilizer's reaction.
    EXPECT_LT(s.body_wrench_mismatch, 1e-9 * weight) << "t = " << s.time;
    wrench_readouts = std::max(wrench_readouts, s.body_wrench_mismatch);
    for (int i = 0; i < 4; ++i) {
      const WholeLanderLegSample& p = s.legs[static_cast<std::size_t>(i)];
      cmp.add(lander, i, g, p, s.time, model_leg(lander, i, g, s.time, p.foot_force));
      at_rest.add(lander, i, g, p, s.time, model_leg(lander, i, g, s.time, p.foot_force, true));
    }
  }
  for (int i = 0; i < 4; ++i) {
    for (int q = 0; q < LegComparison::kQuantities; ++q) {
      const Deviation& d = cmp.curves[static_cast<std::size_t>(i)][static_cast<std::size_t>(q)];
      EXPECT_GT(d.peak, 0.0) << "leg " << i << " " << quantity_name(q);
      EXPECT_LE(d.relative(), 1e-6) << "leg " << i << " " << quantity_name(q) << ": worst " << d.worst << ", peak "
                                    << d.peak;
    }
    int q = 0, q_rest = 0;
    const double w = cmp.worst(i, &q), w_rest = at_rest.worst(i, &q_rest);
    std::printf("%s leg %d (%s): worst relative deviation %.3e (%s), drive forces %.3e; model without base motion "
                "%.3e (%s), drive forces %.3e\n",
                GetParam().name, i, i == swing ? "swing" : "stance", w, quantity_name(q), cmp.worst_drive_force(i),
                w_rest,
                quantity_name(q_rest), at_rest.worst_drive_force(i));
    // The comparison has teeth: the base-motion terms matter on this path.
    EXPECT_GT(at_rest.worst_drive_force(i), 1e-3) << "leg " << i;
  }
  EXPECT_LT(cmp.angle, 1e-9) << "Hooke angles (rad)";
  EXPECT_LT(cmp.rate, 1e-9) << "Hooke rates (rad/s)";
  EXPECT_LT(cmp.frame, 1e-12) << "O0 in W";
  EXPECT_LT(cmp.foot_position, 1e-9) << "m";
  EXPECT_LT(cmp.foot_velocity, 1e-9) << "m/s";
  EXPECT_LT(cmp.foot_acceleration, 1e-9) << "m/s^2";
  EXPECT_LT(cmp.stance_foot_speed, 1e-9) << "stance feet stay put";
  std::printf("Hooke angles %.2e rad, rates %.2e rad/s, O0 %.2e, foot p/v/a %.2e m %.2e m/s %.2e m/s^2, body wrench "
              "read-outs %.2e\n",
              cmp.angle, cmp.rate, cmp.frame, cmp.foot_position, cmp.foot_velocity, cmp.foot_acceleration,
              wrench_readouts);
}

TEST_P(WholeLanderOnMovingBody, MomentumAndPowerBalanceOfAll37Bodies) {
  const LanderModel& lander = GetParam().lander();
  double worst_linear = 0.0, worst_angular = 0.0, worst_power = 0.0, worst_momentum = 0.0, peak_rate = 0.0;
  for (const WholeLanderSample& s : run_moving(lander, 1, 41).samples) {
    EXPECT_NEAR(s.total_mass, lander_mass(lander), 1e-12 * s.total_mass);
    // Linear: body wrench + foot forces + gravity = dP/dt.
    Vec3 linear = s.body_force + s.gravity_force - s.linear_momentum_rate;
    double scale = std::max({s.body_force.norm(), s.gravity_force.norm(), s.linear_momentum_rate.norm()});
    // Angular about W's origin (a fixed point).
    Vec3 angular = s.body_moment_about(Vec3::Zero()) + s.gravity_moment - s.angular_momentum_rate;
    double moment_scale = std::max({s.body_moment.norm(), s.gravity_moment.norm(), s.angular_momentum_rate.norm()});
    for (const WholeLanderLegSample& l : s.legs) {
      linear += l.foot_force;
      angular += l.foot_position.cross(l.foot_force);
      scale = std::max(scale, l.foot_force.norm());
      moment_scale = std::max(moment_scale, l.foot_position.cross(l.foot_force).norm());
    }
    worst_linear = std::max(worst_linear, linear.norm() / scale);
    worst_angular = std::max(worst_angular, angular.norm() / moment_scale);
    worst_momentum = std::max(worst_momentum, s.momentum_mismatch / std::max(1.0, s.angular_momentum.norm()));
    // Power: actuators + body wrench + foot forces = d(KE + PE)/dt.
    const double power = s.actuator_power + s.body_wrench_power + s.foot_force_power;
    const double power_scale = std::max({std::abs(s.actuator_power), std::abs(s.body_wrench_power),
                                         std::abs(s.foot_force_power), std::abs(s.energy_rate)});
    worst_power = std::max(worst_power, std::abs(power - s.energy_rate) / power_scale);
    peak_rate = std::max(peak_rate, s.linear_momentum_rate.norm() / (s.total_mass * lander.gravity_world.norm()));
  }
  EXPECT_GT(peak_rate, 0.1) << "the body's accelerations are not trivial";
  EXPECT_LT(worst_linear, 1e-9);
  EXPECT_LT(worst_angular, 1e-9);
  EXPECT_LT(worst_power, 1e-9);
  EXPECT_LT(worst_momentum, 1e-12);
  std::printf("%s: relative residuals: linear momentum %.2e, angular momentum %.2e, power %.2e; |dP/dt|/(m g) up "
              "to %.2f\n",
              GetParam().name, worst_linear, worst_angular, worst_power, peak_rate);
}

INSTANTIATE_TEST_SUITE_P(Landers, WholeLanderOnMovingBody,
                         testing::Values(LanderCase{"reference", &reference_lander},
                                         LanderCase{"asymmetric", &asymmetric_lander}),
                         lander_case_name);

TEST(WholeLanderPrototype, MomentumAndEnergyRatesAreTimeDerivatives) {
  // The analytic rates (from Simbody's accelerations) against differences of
  // Simbody's momentum and energy in time (central, Richardson-extrapolated:
  // error O(h^4), and h large enough that the assembly's round-off does not
  // show): a check that the accelerations belong to the motion.
  const LanderModel& lander = reference_lander();
  const Gait g = make_gait(lander, swaying_body(lander), 2, 2.0);
  WholeLanderPrototype vp(lander);
  drive(vp, lander, g);
  const FootForces zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  // (P, H, E) stacked.
  auto values = [&](double t) {
    const WholeLanderSample s = vp.evaluate(t, zero);
    Eigen::Matrix<double, 7, 1> v;
    v << s.linear_momentum, s.angular_momentum, s.kinetic_energy + s.potential_energy;
    return v;
  };
  // Richardson on steps 1e-3 and 5e-4: the five-point stencil at 5e-4.
  const double h = 5e-4;
  double worst = 0.0;
  for (double t : {0.3, 0.9, 1.55}) {
    const WholeLanderSample s = vp.evaluate(t, zero);
    const Eigen::Matrix<double, 7, 1> d = numdiff::central_derivative(values, t, h, numdiff::Stencil::FivePoint);
    const Vec3 dP = d.head<3>(), dH = d.segment<3>(3);
    const double dE = d(6);
    const double eP = (dP - s.linear_momentum_rate).norm() / s.linear_momentum_rate.norm();
    const double eH = (dH - s.angular_momentum_rate).norm() / s.angular_momentum_rate.norm();
    const double eE = std::abs(dE - s.energy_rate) / std::abs(s.energy_rate);
    EXPECT_LT(eP, 1e-7) << "t = " << t;
    EXPECT_LT(eH, 1e-7) << "t = " << t;
    EXPECT_LT(eE, 1e-7) << "t = " << t;
    worst = std::max({worst, eP, eH, eE});
  }
  std::printf("momentum and energy rates against Richardson differences (h = %g s): worst relative %.2e\n", h, worst);
}

/// Statics: body at rest, four feet down. Solves the foot forces that make
/// the body's required wrench vanish (minimum norm over the 12 components,
/// from the linear map Simbody gives) and checks that they carry the weight.
/// Returns them.
FootForces expect_statics(const LanderModel& lander, const BodyPath& body) {
  const double weight = lander_mass(lander) * lander.gravity_world.norm();
  const Gait g = make_gait(lander, body, -1, 1.0);
  WholeLanderPrototype vp(lander);
  drive(vp, lander, g);
  const FootForceWrenchMap map = vp.foot_force_map(0.0);

  // The map Simbody gives is the rigid-body one: -F, -(p_foot - p_body) x F.
  const FootForces zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const WholeLanderSample unloaded = vp.evaluate(0.0, zero);
  EXPECT_LT((map.offset.head<3>() - unloaded.body_force).norm(), 1e-12 * weight);
  EXPECT_LT((map.offset.tail<3>() - unloaded.body_moment).norm(), 1e-12 * weight);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 r = unloaded.legs[i].foot_position - unloaded.body_position;
    for (int c = 0; c < 3; ++c) {
      const Vec3 e = Vec3::Unit(c);
      const auto col = map.matrix.col(static_cast<int>(3 * i) + c);
      EXPECT_LT((col.head<3>() + e).norm(), 1e-9) << "leg " << i << " component " << c;
      EXPECT_LT((col.tail<3>() + r.cross(e)).norm(), 1e-9) << "leg " << i << " component " << c;
    }
  }

  // Least squares (minimum norm) over the 12 foot-force components.
  const Eigen::Matrix<double, 12, 1> x = map.matrix.completeOrthogonalDecomposition().solve(-map.offset);
  FootForces f;
  for (std::size_t i = 0; i < 4; ++i) f[i] = x.segment<3>(static_cast<int>(3 * i));
  const WholeLanderSample s = vp.evaluate(0.0, f);
  EXPECT_LT(s.body_force.norm(), 1e-9 * weight);
  EXPECT_LT(s.body_moment.norm(), 1e-9 * weight);
  Vec3 total = Vec3::Zero();
  for (const Vec3& fi : f) total += fi;
  EXPECT_NEAR(total.z(), weight, 1e-9 * weight) << "the feet carry the lander's weight";
  EXPECT_LT(total.head<2>().norm(), 1e-9 * weight);
  // The legs' actuator forces are the single-leg model's under those loads.
  for (int i = 0; i < 4; ++i) {
    const WholeLanderLegSample& p = s.legs[static_cast<std::size_t>(i)];
    const LegSample<double> m = model_leg(lander, i, g, 0.0, p.foot_force);
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR(p.drive_force[j], m.dynamics.drive_force[j], 1e-9 * std::abs(m.dynamics.drive_force[j]))
          << "leg " << i << " f" << j + 1;
  }
  std::printf("static vertical foot forces %.6f %.6f %.6f %.6f N (weight %.6f N), residual body wrench %.2e N, "
              "%.2e N m\n",
              f[0].z(), f[1].z(), f[2].z(), f[3].z(), weight, s.body_force.norm(), s.body_moment.norm());
  return f;
}

TEST(WholeLanderPrototype, StaticsLevelBodyFeetCarryTheWeight) {
  const LanderModel& lander = reference_lander();
  const double weight = lander_mass(lander) * lander.gravity_world.norm();
  const FootForces f = expect_statics(lander, body_at_rest(lander));
  // The reference lander is four-fold symmetric: the minimum-norm forces are
  // a quarter of the weight each, straight up.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(f[i].z(), weight / 4, 1e-9 * weight) << "leg " << i;
    EXPECT_LT(f[i].head<2>().norm(), 1e-9 * weight) << "leg " << i;
  }
}

TEST(WholeLanderPrototype, StaticsTiltedBodyAsymmetricLanderFeetCarryTheWeight) {
  const LanderModel& lander = asymmetric_lander();
  const BodyPose<double> p = body_pose_from_zyx(Vec3(0.03, -0.02, standing_height(lander) - 0.04), Vec3::Zero(),
                                        Vec3::Zero(), Vec3(0.05, -0.04, 0.3), Vec3::Zero(), Vec3::Zero());
  expect_statics(lander, [p](double) { return p; });
}

TEST(WholeLanderPrototype, SwingLegUnderBodyAtRestReproducesSwingPrototype) {
  const LanderModel& lander = reference_lander();
  const int swing = 0;
  const double T = 2.0;
  const Gait g = make_gait(lander, body_at_rest(lander), swing, T);
  WholeLanderPrototype whole(lander);
  drive(whole, lander, g);
  VirtualPrototype single(lander, swing);
  single.set_foot_motion(g.feet[swing]);
  const FootForces zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Deviation, 6> d{};
  for (double t : uniform_times(T, 41)) {
    const WholeLanderLegSample w = whole.evaluate(t, zero).legs[swing];
    const PrototypeSample s = single.evaluate(t);
    for (std::size_t j = 0; j < 3; ++j) {
      d[j].add(Eigen::VectorXd::Constant(1, s.drive_force[j]), Eigen::VectorXd::Constant(1, w.drive_force[j]));
      d[3 + j].add(s.base_force[j], w.in_o0(w.base_force[j]));
    }
  }
  double worst = 0.0;
  for (std::size_t q = 0; q < d.size(); ++q) {
    EXPECT_LT(d[q].relative(), 1e-9) << "quantity " << q;
    worst = std::max(worst, d[q].relative());
  }
  std::printf("swing leg under a body at rest against the swing prototype: worst relative deviation %.2e\n", worst);
}

TEST(WholeLanderPrototype, PlainSampleInputEqualsFunctionInput) {
  // The sample-struct form (what a gait-cycle evaluator hands over) gives the
  // function form's results.
  const LanderModel& lander = reference_lander();
  const double weight = lander_mass(lander) * lander.gravity_world.norm();
  const Gait g = make_gait(lander, swaying_body(lander), 0, 2.0);
  WholeLanderPrototype by_function(lander), by_sample(lander);
  drive(by_function, lander, g);
  const auto loads = stance_loads(weight, 0);
  for (double t : {0.0, 0.7, 1.3}) {
    WholeLanderInput in;
    in.time = t;
    in.body = g.body(t);
    for (std::size_t i = 0; i < 4; ++i)
      in.actuators[i] = actuator_motion_from_foot(lander.legs[i], g.feet[i])(t);
    in.foot_forces = loads(t);
    const WholeLanderSample a = by_function.evaluate(t, loads(t)), b = by_sample.evaluate(in);
    EXPECT_LT((a.body_force - b.body_force).norm(), 1e-9 * weight) << "t = " << t;
    EXPECT_LT((a.body_moment - b.body_moment).norm(), 1e-9 * weight) << "t = " << t;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        EXPECT_NEAR(a.legs[i].drive_force[j], b.legs[i].drive_force[j], 1e-9 * weight) << "t = " << t;
  }
}

// ---------------------------------------------------------------------------
// The input helpers against central differences.

TEST(WholeLanderInputs, ZyxPoseRatesAreExact) {
  const Wave angles{Vec3(0.4, -0.3, 0.9), Vec3(1.3, 2.1, 0.7), Vec3(0.2, 1.0, -0.5)};
  auto pose = [&angles](double t) {
    Vec3 a, da, dda;
    angles.eval(t, a, da, dda);
    return body_pose_from_zyx(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), a, da, dda);
  };
  const double h = 1e-5;
  for (double t : {0.0, 0.4, 1.7}) {
    const BodyPose<double> p = pose(t);
    EXPECT_LT((p.rotation.transpose() * p.rotation - Mat3::Identity()).norm(), 1e-14);
    const Mat3 W = numdiff::central_derivative([&](double u) { return pose(u).rotation; }, t, h) * p.rotation.transpose();  // [w]x
    EXPECT_LT((Vec3(W(2, 1), W(0, 2), W(1, 0)) - p.angular_velocity).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((numdiff::central_derivative([&](double u) { return pose(u).angular_velocity; }, t, h) - p.angular_acceleration).norm(), 1e-8)
        << "t = " << t;
  }
  // Angles (roll, pitch, yaw) = R_WB = Rz(yaw) Ry(pitch) Rx(roll).
  const BodyPose<double> yaw = body_pose_from_zyx(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 0.5), Vec3::Zero(),
                                          Vec3::Zero());
  EXPECT_LT((yaw.rotation * Vec3::UnitX() - Vec3(std::cos(0.5), std::sin(0.5), 0)).norm(), 1e-15);
}

TEST(WholeLanderInputs, StanceFootRelativeMotionIsExact) {
  const LanderModel& lander = reference_lander();
  const LegModel& leg = lander.legs[2];
  const BodyPath body = swaying_body(lander);
  const LegBaseFrame f0 = leg_base_frame(leg, body(0.0));
  const Vec3 P = f0.origin + f0.rotation * leg.home_foot;
  const FootMotion foot = stance_foot_motion(leg, body, P);
  EXPECT_LT((foot(0.0).position - leg.home_foot).norm(), 1e-14);
  const double h = 1e-5;
  for (double t : {0.2, 0.8, 1.3}) {
    const FootSample<double> s = foot(t);
    const LegBaseFrame f = leg_base_frame(leg, body(t));
    const auto rate = [&](auto&& of) { return numdiff::central_derivative(of, t, h); };
    EXPECT_LT((f.origin + f.rotation * s.position - P).norm(), 1e-14) << "the foot stays at P";
    EXPECT_LT((rate([&](double u) { return foot(u).position; }) - s.velocity).norm(), 1e-9) << "t = " << t;
    EXPECT_LT((rate([&](double u) { return foot(u).velocity; }) - s.acceleration).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((rate([&](double u) { return leg_base_frame(leg, body(u)).origin; }) - f.velocity).norm(), 1e-9) << "t = " << t;
    EXPECT_LT((rate([&](double u) { return leg_base_frame(leg, body(u)).velocity; }) - f.acceleration).norm(), 1e-8) << "t = " << t;
  }
}

TEST(WholeLanderInputs, BadInputGetsAClearError) {
  const LanderModel& lander = reference_lander();
  WholeLanderPrototype vp(lander);
  const FootForces zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  EXPECT_THROW(vp.set_actuator_motion(4, [](double) { return ActuatorMotionSample{}; }), InputError);
  EXPECT_THROW(vp.set_actuator_motion(-1, [](double) { return ActuatorMotionSample{}; }), InputError);
  try {
    vp.evaluate(0.0, zero);
    ADD_FAILURE() << "no motions set";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("body motion"), std::string::npos) << e.what();
  }
  const Gait g = make_gait(lander, body_at_rest(lander), -1, 1.0);
  drive(vp, lander, g);
  FootForces bad = zero;
  bad[2] = Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0);
  try {
    vp.evaluate(0.5, bad);
    ADD_FAILURE() << "NaN foot force accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leg 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = 0.5"), std::string::npos) << e.what();
  }
  vp.set_body_motion([](double) {
    BodyPose<double> p;
    p.rotation(0, 0) = 2.0;  // not a rotation
    return p;
  });
  EXPECT_THROW(vp.evaluate(0.0, zero), InputError);
  vp.set_body_motion(body_at_rest(lander));
  vp.set_actuator_motion(1, [](double) {
    ActuatorMotionSample a;
    a.rate[1] = std::numeric_limits<double>::infinity();
    return a;
  });
  try {
    vp.evaluate(0.25, zero);
    ADD_FAILURE() << "infinite stroke rate accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leg 1"), std::string::npos) << e.what();
  }
  // Back to good input: the prototype recovers.
  drive(vp, lander, g);
  EXPECT_LT(vp.evaluate(0.0, zero).constraint_error, 1e-10);
}

}  // namespace
