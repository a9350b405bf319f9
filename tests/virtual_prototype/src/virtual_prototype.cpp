// The Simbody virtual prototype of one swing leg. See
// include/landergait/virtual_prototype.hpp and docs/virtual-prototype.md.
//
// Only the lander description (LegModel) and, as the motion-driver input, the
// extensions b_j(t) from solve_leg_kinematics are shared with the project's
// model. The Newton-Euler code (leg_dynamics.hpp, Leg::evaluate) is not used.
#include "landergait/virtual_prototype.hpp"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "landergait/kinematics/step_frame.hpp"
#include "simbody_eigen.hpp"

namespace landergait {

namespace {

using simbody_eigen::mass_properties;
using simbody_eigen::max_abs;
using simbody_eigen::to_eigen;
using simbody_eigen::to_simtk;

/// The motion-driver input: the commanded foot motion and the extensions it
/// needs, from the project's inverse kinematics. Cached by time, because
/// Simbody asks for q, q' and q'' of three sliders separately.
class Driver {
 public:
  explicit Driver(LegModel leg) : leg_(std::move(leg)) {}

  void set_motion(FootMotion motion) {
    motion_ = std::move(motion);
    valid_ = false;
  }
  bool has_motion() const { return static_cast<bool>(motion_); }

  const LegKinematics<double>& kinematics(double t) const {
    update(t);
    return kinematics_;
  }
  const FootSample<double>& foot(double t) const {
    update(t);
    return foot_;
  }

 private:
  void update(double t) const {
    if (valid_ && t == time_) return;
    if (!motion_) throw std::logic_error("VirtualPrototype: no foot motion set");
    foot_ = motion_(t);
    solve_leg_kinematics(leg_, foot_, kinematics_);
    time_ = t;
    valid_ = true;
  }

  LegModel leg_;
  FootMotion motion_;
  mutable bool valid_ = false;
  mutable double time_ = 0.0;
  mutable FootSample<double> foot_;
  mutable LegKinematics<double> kinematics_;
};

/// Prescribed position-level motion of slider j: q = b_j(t), q' = b_j'(t),
/// q'' = b_j''(t) (the paper's ADAMS motion driver on the prismatic joint).
class StrutDriverMotion : public SimTK::Motion::Custom::Implementation {
 public:
  StrutDriverMotion(std::shared_ptr<const Driver> driver, int strut)
      : driver_(std::move(driver)), strut_(static_cast<std::size_t>(strut)) {}

  Implementation* clone() const override { return new StrutDriverMotion(*this); }

  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }

  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    check(nq);
    q[0] = driver_->kinematics(s.getTime()).struts[strut_].extension;
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    check(nq);
    qdot[0] = driver_->kinematics(s.getTime()).struts[strut_].extension_rate;
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdotdot) const override {
    check(nq);
    qdotdot[0] = driver_->kinematics(s.getTime()).struts[strut_].extension_acc;
  }

 private:
  static void check(int nq) {
    if (nq != 1) throw std::logic_error("StrutDriverMotion: a slider has one q, got " + std::to_string(nq));
  }
  std::shared_ptr<const Driver> driver_;
  std::size_t strut_;
};

/// The test rig's joint friction (docs/friction-fit.md), written here from
/// the equation and sharing no code with the project's friction model:
///   F = [Fc + (Fs - Fc) exp(-(|v|/vs)^delta) + mu |F_perp|] sgn(v) + c v,
/// applied to slider j against its motion. |F_perp| (the joint's transverse
/// reaction) is an input: evaluate() reads it from a frictionless pass, which
/// it does not change (the friction acts along the slider only).
class PrismaticFriction : public SimTK::Force::Custom::Implementation {
 public:
  PrismaticFriction(const std::array<SimTK::MobilizedBody::Slider, 3>& slides, const LegModel& leg) : slides_(slides) {
    for (std::size_t j = 0; j < 3; ++j) parameters_[j] = leg.struts[j].actuator.friction;
  }

  static double force(const FrictionModel& p, double v, double transverse) {
    if (v == 0.0) return 0.0;  // at rest friction is static: whatever holds the joint
    // Asymmetric friction: a retracting slider (v < 0) has its own Fc, Fs, vs, c.
    const bool retracting = p.asymmetric && v < 0.0;
    const double fc = retracting ? p.retraction.coulomb : p.coulomb;
    const double fs = retracting ? p.retraction.static_force : p.static_force;
    const double vs = retracting ? p.retraction.stribeck_velocity : p.stribeck_velocity;
    const double c = retracting ? p.retraction.viscous : p.viscous;
    const double peak = (fs - fc) * std::exp(-std::pow(std::abs(v) / vs, p.stribeck_exponent));
    return std::copysign(fc + peak + p.load_coefficient * transverse, v) + c * v;
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    for (std::size_t j = 0; j < 3; ++j) {
      applied_[j] = active_ ? force(parameters_[j], slides_[j].getRate(s), transverse_[j]) : 0.0;
      slides_[j].applyOneMobilityForce(s, 0, -applied_[j], mobility_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

  void set(bool active, const std::array<double, 3>& transverse) {
    active_ = active;
    transverse_ = transverse;
  }
  const std::array<double, 3>& applied() const { return applied_; }

 private:
  std::array<SimTK::MobilizedBody::Slider, 3> slides_;
  std::array<FrictionModel, 3> parameters_;
  bool active_ = false;
  std::array<double, 3> transverse_{{0, 0, 0}};
  mutable std::array<double, 3> applied_{{0, 0, 0}};
};

}  // namespace

FootMotion step_foot_motion(const LanderModel& lander, int leg, const FootPath<double>& path) {
  const StepFrame frame = step_frame(lander, LegNumber::from_index(leg));
  return [frame, path](double t) {
    const FootState<double> s = path.evaluate(t);
    return frame.to_leg(t, s.position, s.velocity, s.acceleration);
  };
}

struct VirtualPrototype::Impl {
  LegModel leg;
  Vec3 gravity;
  PrototypeOptions options;
  std::shared_ptr<Driver> driver;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::array<SimTK::MobilizedBody::Pin, 3> cross;   // ground -> cross j (first Hooke axis)
  std::array<SimTK::MobilizedBody::Pin, 3> fixed;   // cross j -> fixed part (second axis)
  std::array<SimTK::MobilizedBody::Slider, 3> slide;  // fixed -> sliding part (x)
  std::array<SimTK::Constraint::Ball, 2> ball;       // link 1 (S2/S3) -- link 4/6 end
  std::unique_ptr<SimTK::Assembler> assembler;
  SimTK::State state;
  PrismaticFriction* friction = nullptr;  // owned by `forces`; only with options.joint_friction

  Impl(const LegModel& l, const Vec3& g, PrototypeOptions o)
      : leg(l), gravity(g), options(o), driver(std::make_shared<Driver>(l)) {
    using namespace SimTK;
    Force::UniformGravity(forces, matter, to_simtk(gravity), 0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      const HookeJointModel& h = leg.hooke[j];
      const StrutModel& st = leg.struts[j];
      // Cross: frame R_base Rz(theta_a) with origin at U_j.
      Body::Rigid cross_body(mass_properties(h.cross));
      cross[j] = MobilizedBody::Pin(matter.Ground(), Transform(Rotation(to_simtk(h.rotation)), to_simtk(h.position)),
                                    cross_body, Transform());
      // Fixed part: strut frame R_cross Rx(-pi/2) Rz(theta_b), origin at U_j.
      Body::Rigid fixed_body(mass_properties(st.fixed_part));
      fixed[j] = MobilizedBody::Pin(cross[j], Transform(Rotation(-Pi / 2, XAxis), SimTK::Vec3(0)), fixed_body,
                                    Transform());
      // Sliding part: same orientation, origin at the strut's end B_j + b_j along x.
      Body::Rigid slide_body(mass_properties(st.sliding_part));
      slide[j] = MobilizedBody::Slider(fixed[j], Transform(SimTK::Vec3(st.fixed_length, 0, 0)), slide_body, Transform());
      Motion::Custom(slide[j], new StrutDriverMotion(driver, static_cast<int>(j)));
    }
    for (std::size_t k = 0; k < 2; ++k) {
      // S_k on link 1: O3 = link-1 frame shifted by B1 along x.
      const Vec3 s_in_link1 = Vec3(leg.struts[kMain].fixed_length, 0, 0) + leg.ball_in_o3[k];
      ball[k] = Constraint::Ball(fixed[kMain], to_simtk(s_in_link1), slide[k + 1], SimTK::Vec3(0));
    }
    if (options.joint_friction) {
      friction = new PrismaticFriction(slide, leg);
      Force::Custom(forces, friction);
    }
    system.realizeTopology();
    state = system.getDefaultState();
    assembler = std::make_unique<Assembler>(system);
    assembler->setErrorTolerance(options.assembly_tolerance);
    assembler->setAccuracy(options.assembly_tolerance);
  }
};

VirtualPrototype::VirtualPrototype(const LanderModel& lander, int index, PrototypeOptions options)
    : VirtualPrototype(lander.legs.at(static_cast<std::size_t>(index)), lander.gravity_in_leg(LegNumber::from_index(index)), options) {}

VirtualPrototype::VirtualPrototype(const LegModel& leg, const Vec3& gravity, PrototypeOptions options)
    : impl_(std::make_unique<Impl>(leg, gravity, options)) {}

VirtualPrototype::~VirtualPrototype() = default;

void VirtualPrototype::set_foot_motion(FootMotion motion) { impl_->driver->set_motion(std::move(motion)); }

const LegModel& VirtualPrototype::leg() const { return impl_->leg; }
const Vec3& VirtualPrototype::gravity() const { return impl_->gravity; }

PrototypeSample VirtualPrototype::evaluate(double t) {
  using namespace SimTK;
  Impl& m = *impl_;
  if (!m.driver->has_motion()) throw std::logic_error("VirtualPrototype::evaluate: no foot motion set");
  State& s = m.state;
  s.setTime(t);

  // Start the Hooke angles from our kinematics (optionally perturbed); the
  // slider q's are prescribed and set by the Assembler itself.
  const LegKinematics<double>& k = m.driver->kinematics(t);
  for (std::size_t j = 0; j < 3; ++j) {
    m.cross[j].setAngle(s, k.struts[j].angle_a + m.options.seed_perturbation);
    m.fixed[j].setAngle(s, k.struts[j].angle_b - m.options.seed_perturbation);
    m.slide[j].setLength(s, k.struts[j].extension);
  }
  s.updU() = 0.0;
  try {
    m.assembler->assemble(s);
  } catch (const std::exception& e) {
    throw std::runtime_error("VirtualPrototype: assembly failed at t = " + std::to_string(t) + ": " + e.what());
  }
  // Prescribed slider rates, then the free Hooke rates from the ball-joint
  // velocity constraints (a linear solve inside Simbody).
  m.system.realize(s, Stage::Position);
  m.system.projectU(s, m.options.velocity_accuracy);
  m.system.realize(s, Stage::Acceleration);

  PrototypeSample out;
  out.time = t;
  if (m.friction) {
    // Frictionless pass: its drive forces and the transverse joint forces the
    // friction's load term needs; then the same state with friction.
    Vector_<SpatialVec> r0;
    m.matter.calcMobilizerReactionForces(s, r0);
    Vector f0;
    m.matter.findMotionForces(s, f0);
    for (std::size_t j = 0; j < 3; ++j) {
      out.frictionless_drive_force[j] = -f0[m.slide[j].getFirstUIndex(s)];
      const Vec3 P = to_eigen(m.fixed[j].getBodyRotation(s)).transpose() * to_eigen(r0[m.slide[j].getMobilizedBodyIndex()][1]);
      out.transverse_force[j] = std::hypot(P.y(), P.z());
    }
    m.friction->set(true, out.transverse_force);
    s.invalidateAllCacheAtOrAbove(Stage::Dynamics);
    m.system.realize(s, Stage::Acceleration);
    out.joint_friction = m.friction->applied();
    m.friction->set(false, out.transverse_force);
  }

  Vector_<SpatialVec> reactions;
  m.matter.calcMobilizerReactionForces(s, reactions);
  Vector motion_forces;
  m.matter.findMotionForces(s, motion_forces);

  for (std::size_t j = 0; j < 3; ++j) {
    const MobilizedBody::Slider& sl = m.slide[j];
    out.angle_a[j] = m.cross[j].getAngle(s);
    out.angle_b[j] = m.fixed[j].getAngle(s);
    out.rate_a[j] = m.cross[j].getRate(s);
    out.rate_b[j] = m.fixed[j].getRate(s);
    out.extension[j] = sl.getLength(s);
    out.extension_rate[j] = sl.getRate(s);
    const Mat3 R = to_eigen(m.fixed[j].getBodyRotation(s));
    out.strut_rotation[j] = R;

    // Simbody: M udot + tau = f_applied, so the force the motion applies along
    // the slider's +x (fixed part on sliding part) is -tau.
    out.drive_force[j] = -motion_forces[sl.getFirstUIndex(s)];

    // Mobilizer reactions: on the child body, at the child's M frame origin,
    // in Ground; mobility (and motion) forces are included.
    const SpatialVec& rs = reactions[sl.getMobilizedBodyIndex()];
    const Vec3 tip = to_eigen(sl.getBodyOriginLocation(s));
    const Vec3 U = m.leg.hooke[j].position;
    const Vec3 fixed_end = U + m.leg.struts[j].fixed_length * R.col(0);
    out.prismatic_force[j] = to_eigen(rs[1]);
    out.prismatic_force_link[j] = R.transpose() * out.prismatic_force[j];
    out.prismatic_moment[j] = to_eigen(rs[0]) + (tip - fixed_end).cross(out.prismatic_force[j]);

    const SpatialVec& rf = reactions[m.fixed[j].getMobilizedBodyIndex()];  // M at U_j
    out.hooke_force[j] = to_eigen(rf[1]);
    out.hooke_moment[j] = to_eigen(rf[0]);
    const SpatialVec& rc = reactions[m.cross[j].getMobilizedBodyIndex()];  // M at U_j
    out.base_force[j] = to_eigen(rc[1]);
    out.base_moment[j] = to_eigen(rc[0]);
  }

  for (std::size_t b = 0; b < 2; ++b) {
    // The force the ball joint applies to body 2 (the end of link 4/6), i.e.
    // link 1 acting on link 4/6. getConstraintForcesAsVectors reports body
    // forces with the sign they have on the left of M udot + G^T lambda = f,
    // so the applied force is minus the reported one.
    Vector_<SpatialVec> body_forces;
    Vector mobility_forces;
    m.ball[b].getConstraintForcesAsVectors(s, body_forces, mobility_forces);
    out.ball_force[b] = -to_eigen(body_forces[1][1]);
    // Cross-check: Simbody 3.7's getBallReactionForceOnBody2 returns the
    // multipliers in body 2's frame, which is MINUS the applied force despite
    // its documentation (pinned by SimbodyConventions.BallReactionOnBody2).
    const Rotation& R2 = m.slide[b + 1].getBodyRotation(s);
    const Vec3 from_multipliers = -to_eigen(R2 * m.ball[b].getBallReactionForceOnBody2(s));
    out.ball_force_mismatch = std::max(out.ball_force_mismatch, (from_multipliers - out.ball_force[b]).norm());
  }

  const FootSample<double>& foot = m.driver->foot(t);
  const MobilizedBody::Slider& foot_body = m.slide[kMain];
  out.foot_position = to_eigen(foot_body.getBodyOriginLocation(s));
  out.foot_velocity = to_eigen(foot_body.getBodyOriginVelocity(s));
  out.foot_acceleration = to_eigen(foot_body.getBodyOriginAcceleration(s));
  out.foot_position_error = (out.foot_position - foot.position).norm();
  out.foot_velocity_error = (out.foot_velocity - foot.velocity).norm();
  out.foot_acceleration_error = (out.foot_acceleration - foot.acceleration).norm();

  out.constraint_error = std::max({max_abs(s.getQErr()), max_abs(s.getUErr()), max_abs(s.getUDotErr())});
  out.motion_error = std::max({max_abs(m.matter.calcMotionErrors(s, Stage::Position)),
                               max_abs(m.matter.calcMotionErrors(s, Stage::Velocity)),
                               max_abs(m.matter.calcMotionErrors(s, Stage::Acceleration))});

  // Energy balance from Simbody's body motions.
  for (std::size_t j = 0; j < 3; ++j) out.actuator_power += out.drive_force[j] * out.extension_rate[j];
  const std::array<std::pair<const MobilizedBody*, const RigidBodyInertia*>, 9> bodies{{
      {&m.cross[0], &m.leg.hooke[0].cross}, {&m.fixed[0], &m.leg.struts[0].fixed_part},
      {&m.slide[0], &m.leg.struts[0].sliding_part}, {&m.cross[1], &m.leg.hooke[1].cross},
      {&m.fixed[1], &m.leg.struts[1].fixed_part}, {&m.slide[1], &m.leg.struts[1].sliding_part},
      {&m.cross[2], &m.leg.hooke[2].cross}, {&m.fixed[2], &m.leg.struts[2].fixed_part},
      {&m.slide[2], &m.leg.struts[2].sliding_part}}};
  for (const auto& [mob, inertia] : bodies) {
    const Mat3 R = to_eigen(mob->getBodyRotation(s));
    const SimTK::Vec3 com = to_simtk(inertia->com);
    const Vec3 v = to_eigen(mob->findStationVelocityInGround(s, com));
    const Vec3 a = to_eigen(mob->findStationAccelerationInGround(s, com));
    const Vec3 w = to_eigen(mob->getBodyAngularVelocity(s));
    const Vec3 al = to_eigen(mob->getBodyAngularAcceleration(s));
    const Mat3 I = R * inertia->inertia * R.transpose();
    out.mechanical_power += inertia->mass * (a - m.gravity).dot(v) + w.dot(I * al + w.cross(I * w));
  }
  out.kinetic_energy = m.system.calcKineticEnergy(s);
  out.potential_energy = m.system.calcPotentialEnergy(s);
  return out;
}

std::vector<PrototypeSample> VirtualPrototype::run(double duration, int count) {
  if (count < 2) throw std::invalid_argument("VirtualPrototype::run: need at least 2 samples");
  std::vector<PrototypeSample> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back(evaluate(duration * (static_cast<double>(i) / (count - 1))));
  return out;
}

}  // namespace landergait
