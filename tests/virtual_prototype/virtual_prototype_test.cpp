// The Simbody virtual prototype against the project's Newton-Euler model
// (Leg::evaluate), plus checks of the Simbody conventions the prototype
// relies on (signs of prescribed-motion forces, mobilizer reactions and
// ball-joint reactions) on systems whose answers are known in closed form.
#include <gtest/gtest.h>

#include "asymmetric_leg.hpp"

#include <Simbody.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/kinematics/step_frame.hpp"
#include "landergait/virtual_prototype.hpp"

namespace {

// ---------------------------------------------------------------------------
// Simbody conventions, on systems with closed-form answers.

/// A block of mass m on a slider along ground x, gravity g, prescribed
/// q = a t^2 / 2: the actuator must push m (a - g_x) along +x.
class SliderDriver : public SimTK::Motion::Custom::Implementation {
 public:
  explicit SliderDriver(double a) : a_(a) {}
  Implementation* clone() const override { return new SliderDriver(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = 0.5 * a_ * s.getTime() * s.getTime();
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = a_ * s.getTime(); }
  void calcPrescribedPositionDotDot(const SimTK::State&, int, SimTK::Real* q) const override { q[0] = a_; }

 private:
  double a_;
};

TEST(SimbodyConventions, MotionForceIsMinusTauAndReactionIsOnChildAtM) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  const Vec3 g(-2.0, -1.62, 0.5);
  Force::UniformGravity(forces, matter, g, 0.0);
  const double mass = 3.0, a = 0.7;
  const Vec3 com(0.1, 0.2, -0.3);
  // Slider frame F on ground at (1, 0, 0); M on the block at its origin.
  MobilizedBody::Slider block(matter.Ground(), Transform(Vec3(1, 0, 0)),
                              Body::Rigid(MassProperties(mass, com, Inertia(1.0))), Transform());
  Motion::Custom(block, new SliderDriver(a));
  system.realizeTopology();
  State s = system.getDefaultState();
  s.setTime(1.5);
  system.realize(s, Stage::Time);
  system.prescribe(s);
  system.realize(s, Stage::Acceleration);
  Vector tau;
  matter.findMotionForces(s, tau);
  // Newton along x: f + m g_x = m a.
  EXPECT_NEAR(-tau[0], mass * (a - g[0]), 1e-12);
  // Reaction on the child (block) by ground, at M (block origin), in ground:
  // F = m (a_com - g); moment about the block origin balances gravity at com.
  Vector_<SpatialVec> r;
  matter.calcMobilizerReactionForces(s, r);
  const SpatialVec& rb = r[block.getMobilizedBodyIndex()];
  const Vec3 F = mass * (Vec3(a, 0, 0) - g);
  EXPECT_NEAR((rb[1] - F).norm(), 0.0, 1e-12);
  // Moment about the block origin O (no rotation): M + c x (m g) = c x (m a_O).
  const Vec3 M_expected = cross(com, F);
  EXPECT_NEAR((rb[0] - M_expected).norm(), 0.0, 1e-12);
  // x component of the reaction is the drive force (mobility forces included).
  EXPECT_NEAR(rb[1][0], -tau[0], 1e-12);
}

TEST(SimbodyConventions, BallReactionOnBody2) {
  using namespace SimTK;
  // A point mass on a free translation, hung from ground by a ball joint:
  // ground (body 1) must pull it with -m g.
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  const Vec3 g(0.3, -1.62, 0.2);
  Force::UniformGravity(forces, matter, g, 0.0);
  const double mass = 2.0;
  MobilizedBody::Translation p(matter.Ground(), Transform(), Body::Rigid(MassProperties(mass, Vec3(0), Inertia(0))),
                               Transform());
  Constraint::Ball ball(matter.Ground(), Vec3(0.5, 1.0, 0.0), p, Vec3(0));
  system.realizeTopology();
  State s = system.getDefaultState();
  p.setQToFitTranslation(s, Vec3(0.5, 1.0, 0.0));
  system.realize(s, Stage::Acceleration);
  Vector_<SpatialVec> bf;
  Vector mf;
  ball.getConstraintForcesAsVectors(s, bf, mf);
  // Constraint forces sit on the left of M udot + G^T lambda = f: the force
  // applied to body 2 is minus the reported body force.
  EXPECT_NEAR((-bf[1][1] - (-mass * g)).norm(), 0.0, 1e-12);
  // Simbody 3.7's getBallReactionForceOnBody2 returns the multipliers
  // re-expressed in body 2, i.e. MINUS the force applied to body 2 (its
  // documentation says "applied"). The prototype negates it; pin that here.
  EXPECT_NEAR((ball.getBallReactionForceOnBody2(s) - (mass * g)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((ball.getBallReactionForceOnBody1(s) - (-mass * g)).norm(), 0.0, 1e-12);
}

}  // namespace

// ---------------------------------------------------------------------------
// The prototype against the project's model.
using namespace landergait;

namespace {

const LanderModel& reference_lander() {
  static const LanderModel m = default_lander();
  return m;
}

FootPath<double> path_for(double duration) {
  return duration == kPaperStepDuration ? paper_swing_step() : fast_paper_swing_step(duration);
}

double peak(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

struct Case {
  int leg;
  double duration;
};

void PrintTo(const Case& c, std::ostream* os) { *os << "leg " << c.leg << ", T = " << c.duration << " s"; }

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return "leg" + std::to_string(info.param.leg) + "_T" + std::to_string(static_cast<int>(info.param.duration)) + "s";
}

class PrototypeVsModel : public testing::TestWithParam<Case> {};

TEST_P(PrototypeVsModel, ActuatorAndHookeForcesAgreeAtEverySample) {
  const Case c = GetParam();
  const LanderModel& lander = reference_lander();
  const FootMotion motion = step_foot_motion(lander, c.leg, path_for(c.duration));
  const Leg leg(lander, LegNumber::from_index(c.leg));
  // Start the Assembler 0.02 rad away from our kinematics' Hooke angles, so
  // the configuration is Simbody's own; the rates it solves from zero.
  PrototypeOptions options;
  options.seed_perturbation = 0.02;
  VirtualPrototype vp(lander, c.leg, options);
  vp.set_foot_motion(motion);

  const int n = kPaperSampleCount;
  std::vector<LegSample<double>> model(static_cast<std::size_t>(n));
  std::vector<PrototypeSample> proto(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = c.duration * (static_cast<double>(i) / (n - 1));
    leg.evaluate(motion(t), model[static_cast<std::size_t>(i)]);
    proto[static_cast<std::size_t>(i)] = vp.evaluate(t);
  }

  // Peaks of the model's curves.
  std::array<std::vector<double>, 3> f;
  std::vector<double> base;
  for (const auto& s : model) {
    for (std::size_t j = 0; j < 3; ++j) f[j].push_back(s.dynamics.drive_force[j]);
    base.push_back(s.dynamics.base_force[0].norm());
  }
  const double base_peak = peak(base);

  double worst_drive = 0.0, worst_base = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const LegDynamics<double>& d = model[i].dynamics;
    const PrototypeSample& p = proto[i];
    // The assembled prototype follows the commanded foot path.
    ASSERT_LT(p.foot_position_error, 1e-9) << "t = " << p.time;
    ASSERT_LT(p.foot_velocity_error, 1e-9) << "t = " << p.time;
    ASSERT_LT(p.foot_acceleration_error, 1e-9) << "t = " << p.time;
    ASSERT_LT(p.constraint_error, 1e-10) << "t = " << p.time;
    ASSERT_LT(p.motion_error, 1e-12) << "t = " << p.time;
    for (std::size_t j = 0; j < 3; ++j) {
      // Simbody assembled from a perturbed guess lands on our kinematics' angles.
      ASSERT_NEAR(p.angle_a[j], model[i].kinematics.struts[j].angle_a, 1e-9) << "t = " << p.time;
      ASSERT_NEAR(p.angle_b[j], model[i].kinematics.struts[j].angle_b, 1e-9) << "t = " << p.time;
    }
    for (std::size_t j = 0; j < 3; ++j) {
      // Simbody's two read-outs of the actuator: -tau and the slider reaction's x.
      ASSERT_NEAR(p.prismatic_force_link[j].x(), p.drive_force[j], 1e-12 * peak(f[j])) << "t = " << p.time;
      const double tol = 1e-6 * peak(f[j]);
      const double e = std::abs(p.drive_force[j] - d.drive_force[j]);
      worst_drive = std::max(worst_drive, e / peak(f[j]));
      EXPECT_LE(e, tol) << "drive force f" << j + 1 << " at t = " << p.time << ": prototype " << p.drive_force[j]
                        << " N, model " << d.drive_force[j] << " N";
    }
    const double e = (p.base_force[0] - d.base_force[0]).norm();
    worst_base = std::max(worst_base, e / base_peak);
    EXPECT_LE(e, 1e-6 * base_peak) << "U1 reaction at t = " << p.time << ": prototype "
                                   << p.base_force[0].transpose() << " N, model " << d.base_force[0].transpose()
                                   << " N";
  }
  RecordProperty("worst_drive_relative", std::to_string(worst_drive));
  RecordProperty("worst_u1_relative", std::to_string(worst_base));
  std::printf("leg %d, T = %g s: worst |df|/peak = %.3e, worst |dF_U1|/peak = %.3e\n", c.leg, c.duration, worst_drive,
              worst_base);
}

/// Largest |a - b| over samples relative to the peak |a| (a = model), for vector curves.
template <class Get>
double relative_deviation(const std::vector<LegSample<double>>& model, const std::vector<PrototypeSample>& proto,
                          Get get) {
  double worst = 0.0, peak_norm = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const auto [a, b] = get(model[i], proto[i]);
    worst = std::max(worst, (a - b).norm());
    peak_norm = std::max(peak_norm, a.norm());
  }
  return peak_norm > 0.0 ? worst / peak_norm : worst;
}

struct BothRuns {
  LegModel leg;
  Vec3 gravity = Vec3::Zero();
  std::vector<LegSample<double>> model;
  std::vector<PrototypeSample> proto;
};

BothRuns run_both(const Leg& leg, VirtualPrototype& vp, const FootMotion& motion, double duration, int n) {
  BothRuns r;
  r.leg = leg.model();
  r.gravity = leg.gravity();
  vp.set_foot_motion(motion);
  for (int i = 0; i < n; ++i) {
    const double t = duration * (static_cast<double>(i) / (n - 1));
    LegSample<double> m;
    leg.evaluate(motion(t), m);
    r.model.push_back(m);
    r.proto.push_back(vp.evaluate(t));
  }
  return r;
}

/// Every joint force the prototype reads, against the model: prismatic
/// forces in the link frames and their moments, ball forces, Hooke forces
/// and moments, base moments; plus the Hooke angles and rates Simbody found.
void expect_all_joint_forces_agree(const BothRuns& r, double tol, const char* label) {
  using P = std::pair<Vec3, Vec3>;
  double worst_force = 0.0;
  auto record = [&worst_force](double v) {
    worst_force = std::max(worst_force, v);
    return v;
  };
  for (std::size_t j = 0; j < 3; ++j) {
    const std::string name = " (strut " + std::to_string(j) + ")";
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j](const LegSample<double>& m, const PrototypeSample& p) {
                const Mat3& R = m.kinematics.struts[j].rotation;
                return P{R.transpose() * m.dynamics.prismatic_force[j], p.prismatic_force_link[j]};
              })), tol) << "prismatic force in the link frame" << name;
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j](const LegSample<double>& m, const PrototypeSample& p) {
                return P{m.dynamics.prismatic_moment[j], p.prismatic_moment[j]};
              })), tol) << "prismatic moment" << name;
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j](const LegSample<double>& m, const PrototypeSample& p) {
                return P{m.dynamics.hooke_force[j], p.hooke_force[j]};
              })), tol) << "Hooke force, cross on fixed part" << name;
    // The model states M_J about the bearing point U + c z_b; Simbody's is about U.
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j, &r](const LegSample<double>& m, const PrototypeSample& p) {
                const double c = r.leg.hooke[j].force_offset;
                const Vec3 lever = c * m.kinematics.struts[j].axis_b;
                return P{m.dynamics.hooke_moment[j], Vec3(p.hooke_moment[j] - lever.cross(p.hooke_force[j]))};
              })), tol) << "Hooke moment about the bearing point" << name;
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j](const LegSample<double>& m, const PrototypeSample& p) {
                return P{m.dynamics.base_force[j], p.base_force[j]};
              })), tol) << "base force, body on cross" << name;
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [j](const LegSample<double>& m, const PrototypeSample& p) {
                return P{m.dynamics.base_moment[j], p.base_moment[j]};
              })), tol) << "base moment about U" << name;
  }
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_LT(record(relative_deviation(r.model, r.proto, [b](const LegSample<double>& m, const PrototypeSample& p) {
                return P{m.dynamics.ball_force[b], p.ball_force[b]};
              })), tol) << "ball force S" << b + 2;
  }
  double angle = 0.0, rate = 0.0, rot = 0.0, ball_mismatch = 0.0, ball_peak = 0.0;
  for (std::size_t i = 0; i < r.model.size(); ++i) {
    const LegKinematics<double>& k = r.model[i].kinematics;
    const PrototypeSample& p = r.proto[i];
    for (std::size_t j = 0; j < 3; ++j) {
      angle = std::max({angle, std::abs(k.struts[j].angle_a - p.angle_a[j]), std::abs(k.struts[j].angle_b - p.angle_b[j])});
      rate = std::max({rate, std::abs(k.struts[j].rate_a - p.rate_a[j]), std::abs(k.struts[j].rate_b - p.rate_b[j])});
      rot = std::max(rot, (k.struts[j].rotation - p.strut_rotation[j]).cwiseAbs().maxCoeff());
    }
    ball_mismatch = std::max(ball_mismatch, p.ball_force_mismatch);
    ball_peak = std::max({ball_peak, p.ball_force[0].norm(), p.ball_force[1].norm()});
  }
  // The model's energies (leg_mechanical_energy) against Simbody's.
  double energy = 0.0, energy_scale = 0.0;
  for (std::size_t i = 0; i < r.model.size(); ++i) {
    const LegMechanicalEnergy e = leg_mechanical_energy(r.leg, r.model[i].dynamics, r.gravity);
    energy = std::max({energy, std::abs(e.kinetic - r.proto[i].kinetic_energy),
                       std::abs(e.potential - r.proto[i].potential_energy)});
    energy_scale = std::max(energy_scale, std::abs(e.potential));
  }
  EXPECT_LT(energy, 1e-12 * energy_scale) << "kinetic / potential energy";
  EXPECT_LT(angle, 1e-9) << "Hooke angles (rad)";
  EXPECT_LT(rate, 1e-9) << "Hooke rates (rad/s)";
  EXPECT_LT(rot, 1e-9) << "link frames";
  EXPECT_LT(ball_mismatch, 1e-9 * ball_peak) << "two Simbody read-outs of the ball force";
  std::printf("%s: worst relative deviation over all joint forces %.3e, Hooke angles %.2e rad, rates %.2e rad/s, "
              "energies %.2e J\n",
              label, worst_force, angle, rate, energy);
}

TEST(PrototypeVsModelAllForces, FastPaperStepLeg0) {
  const LanderModel& lander = reference_lander();
  VirtualPrototype vp(lander, 0);
  const BothRuns r = run_both(Leg(lander, LegNumber(1)), vp, step_foot_motion(lander, 0, fast_paper_swing_step(2.0)), 2.0, 101);
  expect_all_joint_forces_agree(r, 1e-6, "reference leg 0, T = 2 s");
}

using landergait::test::asymmetric_leg;

TEST(PrototypeVsModelAllForces, AsymmetricLegFastStep) {
  const LanderModel& lander = reference_lander();
  const LegModel leg = asymmetric_leg(lander.legs[1]);
  const Vec3 g = lander.gravity_in_leg(LegNumber(2));
  VirtualPrototype vp(leg, g);
  const BothRuns r = run_both(Leg(leg, g, LegNumber(2)), vp, step_foot_motion(lander, 1, fast_paper_swing_step(1.0)), 1.0, 101);
  double worst = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    double pk = 0.0, dev = 0.0;
    for (std::size_t i = 0; i < r.model.size(); ++i) {
      pk = std::max(pk, std::abs(r.model[i].dynamics.drive_force[j]));
      dev = std::max(dev, std::abs(r.model[i].dynamics.drive_force[j] - r.proto[i].drive_force[j]));
    }
    worst = std::max(worst, dev / pk);
  }
  EXPECT_LT(worst, 1e-6) << "drive forces";
  expect_all_joint_forces_agree(r, 1e-6, "asymmetric leg 1, T = 1 s");
}

/// Largest deviation of the drive forces and the U1 reaction, relative to
/// their peaks, between a prototype of `vp_leg` and the model of `model_leg`.
double worst_deviation(const LegModel& vp_leg, const LegModel& model_leg, const Vec3& g, const FootMotion& motion,
                       double duration) {
  VirtualPrototype vp(vp_leg, g);
  const BothRuns r = run_both(Leg(model_leg, g, LegNumber(1)), vp, motion, duration, 101);
  std::array<double, 4> dev{}, pk{};
  for (std::size_t i = 0; i < r.model.size(); ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      dev[j] = std::max(dev[j], std::abs(r.proto[i].drive_force[j] - r.model[i].dynamics.drive_force[j]));
      pk[j] = std::max(pk[j], std::abs(r.model[i].dynamics.drive_force[j]));
    }
    dev[3] = std::max(dev[3], (r.proto[i].base_force[0] - r.model[i].dynamics.base_force[0]).norm());
    pk[3] = std::max(pk[3], r.model[i].dynamics.base_force[0].norm());
  }
  double w = 0.0;
  for (std::size_t c = 0; c < 4; ++c) w = std::max(w, dev[c] / pk[c]);
  return w;
}

TEST(PrototypeVsModel, ComparisonDetectsSmallMassPropertyErrors) {
  // The 1e-6 criterion on the fast step has teeth: a model whose mass data
  // differ slightly from the prototype's fails it.
  const LanderModel& lander = reference_lander();
  const LegModel& leg = lander.legs[0];
  const Vec3 g = lander.gravity_in_leg(LegNumber(1));
  const FootMotion motion = step_foot_motion(lander, 0, fast_paper_swing_step(2.0));
  EXPECT_LT(worst_deviation(leg, leg, g, motion, 2.0), 1e-12);
  LegModel wrong = leg;
  wrong.hooke[0].cross.inertia *= 2.0;  // U1 cross inertia off by 100%
  EXPECT_GT(worst_deviation(leg, wrong, g, motion, 2.0), 3e-6);
  wrong = leg;
  wrong.struts[0].fixed_part.inertia(1, 1) *= 1.01;  // link 1 transverse inertia off by 1%
  EXPECT_GT(worst_deviation(leg, wrong, g, motion, 2.0), 3e-5);
  wrong = leg;
  wrong.struts[0].sliding_part.com.y() += 1e-4;  // link 2 centre of mass 0.1 mm off axis
  EXPECT_GT(worst_deviation(leg, wrong, g, motion, 2.0), 3e-6);
}

TEST(VirtualPrototype, EnergyBalanceFromSimbodyAlone) {
  // Frictionless joints: actuator power = dKE/dt - gravity power, with every
  // term from Simbody's own motion and forces.
  const LanderModel& lander = reference_lander();
  VirtualPrototype vp(lander, 0);
  vp.set_foot_motion(step_foot_motion(lander, 0, fast_paper_swing_step(1.0)));
  double worst = 0.0, peak_power = 0.0;
  for (const PrototypeSample& p : vp.run(1.0, 201)) {
    worst = std::max(worst, std::abs(p.actuator_power - p.mechanical_power));
    peak_power = std::max(peak_power, std::abs(p.actuator_power));
  }
  EXPECT_GT(peak_power, 1.0);
  EXPECT_LT(worst, 1e-9 * peak_power);
  std::printf("power balance: worst |P_actuators - P_mechanical| = %.3e W (peak power %.3f W)\n", worst, peak_power);
}

TEST(VirtualPrototype, EnergyIntegralMatchesSimbodyEnergies) {
  // The work done by the actuators over a rest-to-rest step equals the change
  // of Simbody's potential energy (kinetic energy is zero at both ends).
  // Trapezoidal work on a fine grid.
  const LanderModel& lander = reference_lander();
  VirtualPrototype vp(lander, 0);
  vp.set_foot_motion(step_foot_motion(lander, 0, fast_paper_swing_step(1.0)));
  const int n = 4001;
  const std::vector<PrototypeSample> s = vp.run(1.0, n);
  double work = 0.0;
  for (int i = 1; i < n; ++i) {
    const auto& a = s[static_cast<std::size_t>(i - 1)];
    const auto& b = s[static_cast<std::size_t>(i)];
    work += 0.5 * (a.actuator_power + b.actuator_power) * (b.time - a.time);
  }
  const double dE = (s.back().kinetic_energy + s.back().potential_energy) -
                    (s.front().kinetic_energy + s.front().potential_energy);
  EXPECT_NEAR(s.front().kinetic_energy, 0.0, 1e-20);
  EXPECT_NEAR(work, dE, 1e-6 * std::max(1.0, std::abs(dE)));
  std::printf("actuator work %.9f J, change of mechanical energy %.9f J\n", work, dE);
}

TEST(VirtualPrototype, AssemblyDoesNotDependOnTheInitialGuess) {
  // The Assembler finds the same configuration from a guess 0.05 rad off.
  const LanderModel& lander = reference_lander();
  const FootMotion motion = step_foot_motion(lander, 0, paper_swing_step());
  VirtualPrototype exact(lander, 0);
  PrototypeOptions off;
  off.seed_perturbation = 0.05;
  VirtualPrototype perturbed(lander, 0, off);
  exact.set_foot_motion(motion);
  perturbed.set_foot_motion(motion);
  for (double t : {0.0, 17.0, 40.0, 63.5, 100.0}) {
    const PrototypeSample a = exact.evaluate(t), b = perturbed.evaluate(t);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(a.angle_a[j], b.angle_a[j], 1e-10) << "t = " << t;
      EXPECT_NEAR(a.angle_b[j], b.angle_b[j], 1e-10) << "t = " << t;
      EXPECT_NEAR(a.drive_force[j], b.drive_force[j], 1e-7) << "t = " << t;
    }
    EXPECT_LT(b.foot_position_error, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperStep, PrototypeVsModel,
                         testing::Values(Case{0, kPaperStepDuration}, Case{0, 2.0}, Case{2, kPaperStepDuration},
                                         Case{2, 2.0}),
                         case_name);

}  // namespace
