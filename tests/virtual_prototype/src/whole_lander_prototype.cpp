// The Simbody model of the whole walking lander. See
// include/landergait/whole_lander_prototype.hpp and docs/virtual-prototype.md
// ("The whole lander").
//
// Shared with the project's model: the lander description and the prescribed
// motions (body pose, actuator extensions). The Newton-Euler code
// (leg_dynamics.hpp, Leg::evaluate) is not used; the only project code called
// is the inverse kinematics that turns a foot path into b_j(t) (the motion
// drivers) and the home configuration that seeds the first assembly.
#include "landergait/whole_lander_prototype.hpp"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "simbody_eigen.hpp"

namespace landergait {

using simbody_eigen::mass_properties;
using simbody_eigen::max_abs;
using simbody_eigen::to_eigen;
using simbody_eigen::to_simtk;

namespace {

constexpr int kLegs = 4;

/// The prescribed motions, evaluated once per time: Simbody asks for q, q'
/// and q'' of each prescribed mobilizer separately.
class MotionSource {
 public:
  void set_body(BodyPath m) {
    body_ = std::move(m);
    valid_ = false;
  }
  void set_actuators(int leg, ActuatorMotion m) {
    actuators_[static_cast<std::size_t>(leg)] = std::move(m);
    valid_ = false;
  }
  /// Empty when complete, else what is missing.
  std::string missing() const {
    if (!body_) return "the body motion";
    for (int i = 0; i < kLegs; ++i)
      if (!actuators_[static_cast<std::size_t>(i)]) return "the actuator motion of leg " + std::to_string(i);
    return {};
  }
  const BodyPose<double>& body(double t) const {
    update(t);
    return pose_;
  }
  const ActuatorMotionSample& actuators(int leg, double t) const {
    update(t);
    return strokes_[static_cast<std::size_t>(leg)];
  }

 private:
  void update(double t) const {
    if (valid_ && t == time_) return;
    const std::string what = missing();
    if (!what.empty()) throw std::logic_error("WholeLanderPrototype: no " + what + " set");
    pose_ = body_(t);
    for (std::size_t i = 0; i < kLegs; ++i) strokes_[i] = actuators_[i](t);
    check(t);
    time_ = t;
    valid_ = true;
  }
  void check(double t) const {
    auto finite = [](const auto& m) { return m.allFinite(); };
    if (!finite(pose_.position) || !finite(pose_.velocity) || !finite(pose_.acceleration) || !finite(pose_.rotation) ||
        !finite(pose_.angular_velocity) || !finite(pose_.angular_acceleration))
      throw InputError("WholeLanderPrototype: the body motion is not finite at t = " + std::to_string(t) + " s");
    if ((pose_.rotation.transpose() * pose_.rotation - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-12 ||
        pose_.rotation.determinant() < 0.0)
      throw InputError("WholeLanderPrototype: the body rotation at t = " + std::to_string(t) +
                       " s is not a proper rotation matrix (R^T R != I to 1e-12 or det R < 0)");
    for (std::size_t i = 0; i < kLegs; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        const ActuatorMotionSample& a = strokes_[i];
        if (!std::isfinite(a.extension[j]) || !std::isfinite(a.rate[j]) || !std::isfinite(a.acceleration[j]))
          throw InputError("WholeLanderPrototype: actuator " + std::to_string(j) + " of leg " + std::to_string(i) +
                           " has a non-finite motion at t = " + std::to_string(t) + " s");
      }
  }

  BodyPath body_;
  std::array<ActuatorMotion, kLegs> actuators_;
  mutable bool valid_ = false;
  mutable double time_ = 0.0;
  mutable BodyPose<double> pose_;
  mutable std::array<ActuatorMotionSample, kLegs> strokes_;
};

/// The body's prescribed pose on its Free mobilizer (Ground frame F = W,
/// body frame M = B). The mobilizer is modelled with Euler angles (body-fixed
/// X-Y-Z, Simbody's option), so q = (XYZ angles of R_WB, position); q' and q''
/// follow from the angular velocity and acceleration in W through Simbody's
/// own N(q) (Simbody's u's for a Free mobilizer are w_FM and v_FM, both in F,
/// with or without Euler angles). Not quaternions: Simbody 3.7 passes nq = nu
/// = 6 to calcPrescribedPositionDot of a quaternion mobilizer and then reads
/// seven q-dots (MobilizedBodyImpl::realizePosition), so a prescribed
/// quaternion motion reads an uninitialised value.
class BodyPoseMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit BodyPoseMotion(std::shared_ptr<const MotionSource> source) : source_(std::move(source)) {}
  Implementation* clone() const override { return new BodyPoseMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }

  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    check(nq);
    const BodyPose<double>& p = source_->body(s.getTime());
    const SimTK::Vec3 a = angles(p);
    for (int i = 0; i < 3; ++i) {
      q[i] = a[i];
      q[3 + i] = p.position[i];
    }
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    check(nq);
    const BodyPose<double>& p = source_->body(s.getTime());
    const SimTK::Vec3 da = SimTK::Rotation::calcNForBodyXYZInParentFrame(angles(p)) * to_simtk(p.angular_velocity);
    for (int i = 0; i < 3; ++i) {
      qdot[i] = da[i];
      qdot[3 + i] = p.velocity[i];
    }
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdotdot) const override {
    check(nq);
    const BodyPose<double>& p = source_->body(s.getTime());
    const SimTK::Vec3 a = angles(p), w = to_simtk(p.angular_velocity);
    const SimTK::Mat33 N = SimTK::Rotation::calcNForBodyXYZInParentFrame(a);
    const SimTK::Vec3 da = N * w;
    const SimTK::Vec3 dda =
        N * to_simtk(p.angular_acceleration) + SimTK::Rotation::calcNDotForBodyXYZInParentFrame(a, da) * w;
    for (int i = 0; i < 3; ++i) {
      qdotdot[i] = dda[i];
      qdotdot[3 + i] = p.acceleration[i];
    }
  }

 private:
  static SimTK::Vec3 angles(const BodyPose<double>& p) {
    return SimTK::Rotation(to_simtk(p.rotation)).convertRotationToBodyFixedXYZ();
  }
  static void check(int nq) {
    if (nq != 6)
      throw std::logic_error("BodyPoseMotion: a Free mobilizer with Euler angles has 6 q's, got " + std::to_string(nq));
  }
  std::shared_ptr<const MotionSource> source_;
};

/// Prescribed extension of one slider: q = b_j(t), q' = b_j'(t), q'' = b_j''(t).
class StrokeMotion : public SimTK::Motion::Custom::Implementation {
 public:
  StrokeMotion(std::shared_ptr<const MotionSource> source, int leg, int strut)
      : source_(std::move(source)), leg_(leg), strut_(static_cast<std::size_t>(strut)) {}
  Implementation* clone() const override { return new StrokeMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    check(nq);
    q[0] = source_->actuators(leg_, s.getTime()).extension[strut_];
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    check(nq);
    qdot[0] = source_->actuators(leg_, s.getTime()).rate[strut_];
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdotdot) const override {
    check(nq);
    qdotdot[0] = source_->actuators(leg_, s.getTime()).acceleration[strut_];
  }

 private:
  static void check(int nq) {
    if (nq != 1) throw std::logic_error("StrokeMotion: a slider has one q, got " + std::to_string(nq));
  }
  std::shared_ptr<const MotionSource> source_;
  int leg_;
  std::size_t strut_;
};

/// One leg's mobilized bodies and loop closures.
struct LegBodies {
  std::array<SimTK::MobilizedBody::Pin, 3> cross;     // body -> cross j (first Hooke axis)
  std::array<SimTK::MobilizedBody::Pin, 3> fixed;     // cross j -> fixed part (second axis)
  std::array<SimTK::MobilizedBody::Slider, 3> slide;  // fixed -> sliding part (x)
  std::array<SimTK::Constraint::Ball, 2> ball;        // link 1 (S2/S3) -- link 4/6 end
  std::array<double, 3> home_angle_a{{0, 0, 0}}, home_angle_b{{0, 0, 0}};
};

}  // namespace

struct WholeLanderPrototype::Impl {
  LanderModel lander;
  WholeLanderOptions options;
  std::shared_ptr<MotionSource> source = std::make_shared<MotionSource>();

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::DiscreteForces foot_loads{forces, matter};
  SimTK::MobilizedBody::Free body;
  std::array<LegBodies, kLegs> legs;
  std::unique_ptr<SimTK::Assembler> assembler;
  SimTK::State state;
  bool seeded = false;  // the state holds a previous sample's Hooke angles

  Impl(const LanderModel& l, WholeLanderOptions o) : lander(l), options(o) {
    using namespace SimTK;
    Force::UniformGravity(forces, matter, to_simtk(lander.gravity_world), 0.0);
    body = MobilizedBody::Free(matter.Ground(), Transform(), Body::Rigid(mass_properties(lander.body.inertia)),
                               Transform());
    Motion::Custom(body, new BodyPoseMotion(source));
    for (std::size_t i = 0; i < kLegs; ++i) {
      const LegModel& leg = lander.legs[i];
      LegBodies& b = legs[i];
      for (std::size_t j = 0; j < 3; ++j) {
        const HookeJointModel& h = leg.hooke[j];
        const StrutModel& st = leg.struts[j];
        // Cross: pin on the body about the first Hooke axis; the joint base
        // frame in B is (mount rotation * R_base, mount + mount rotation * U_j).
        const Transform on_body(Rotation(to_simtk(Mat3(leg.mount_rotation * h.rotation))),
                                to_simtk(Vec3(leg.mount_position + leg.mount_rotation * h.position)));
        b.cross[j] = MobilizedBody::Pin(body, on_body, Body::Rigid(mass_properties(h.cross)), Transform());
        // Fixed part: strut frame R_cross Rx(-pi/2) Rz(theta_b), origin at U_j.
        b.fixed[j] = MobilizedBody::Pin(b.cross[j], Transform(Rotation(-Pi / 2, XAxis), SimTK::Vec3(0)),
                                        Body::Rigid(mass_properties(st.fixed_part)), Transform());
        // Sliding part: origin at the strut's end B_j + b_j along x.
        b.slide[j] = MobilizedBody::Slider(b.fixed[j], Transform(SimTK::Vec3(st.fixed_length, 0, 0)),
                                           Body::Rigid(mass_properties(st.sliding_part)), Transform());
        Motion::Custom(b.slide[j], new StrokeMotion(source, static_cast<int>(i), static_cast<int>(j)));
      }
      for (std::size_t k = 0; k < 2; ++k) {
        const Vec3 s_in_link1 = Vec3(leg.struts[kMain].fixed_length, 0, 0) + leg.ball_in_o3[k];
        b.ball[k] = Constraint::Ball(b.fixed[kMain], to_simtk(s_in_link1), b.slide[k + 1], SimTK::Vec3(0));
      }
      // The home configuration seeds the first assembly.
      FootSample<double> home;
      home.position = leg.home_foot;
      LegKinematics<double> k;
      solve_leg_kinematics(leg, home, k);
      for (std::size_t j = 0; j < 3; ++j) {
        b.home_angle_a[j] = k.struts[j].angle_a;
        b.home_angle_b[j] = k.struts[j].angle_b;
      }
    }
    system.realizeTopology();
    state = system.getDefaultState();
    matter.setUseEulerAngles(state, true);  // see BodyPoseMotion
    system.realizeModel(state);
    assembler = std::make_unique<Assembler>(system);
    assembler->setErrorTolerance(options.assembly_tolerance);
    assembler->setAccuracy(options.assembly_tolerance);
  }

  /// Configuration and velocities at time t (prescribed q's and u's from the
  /// motions, Hooke angles from the Assembler, Hooke rates from projectU).
  void assemble(double t) {
    using namespace SimTK;
    const std::string what = source->missing();
    if (!what.empty()) throw std::logic_error("WholeLanderPrototype: no " + what + " set");
    State& s = state;
    if (!seeded) {
      for (std::size_t i = 0; i < kLegs; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
          legs[i].cross[j].setAngle(s, legs[i].home_angle_a[j]);
          legs[i].fixed[j].setAngle(s, legs[i].home_angle_b[j]);
        }
    }
    s.setTime(t);
    s.updU() = 0.0;
    seeded = false;  // until this assembly succeeds
    try {
      system.realize(s, Stage::Time);
      system.prescribe(s);
      assembler->assemble(s);
      system.realize(s, Stage::Position);
      system.projectU(s, options.velocity_accuracy);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error("WholeLanderPrototype: assembly failed at t = " + std::to_string(t) + " s: " + e.what());
    }
    for (std::size_t i = 0; i < kLegs; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        if (!(std::abs(legs[i].fixed[j].getAngle(s)) < Pi / 2))
          throw std::runtime_error("WholeLanderPrototype: leg " + std::to_string(i) + " strut " + std::to_string(j) +
                                   " assembled past its Hooke joint's gimbal lock (|theta_b| >= pi/2) at t = " +
                                   std::to_string(t) + " s");
    seeded = true;
  }

  /// Foot forces as discrete body forces on the end of link 2 of each leg.
  void apply(const FootForces& f) {
    foot_loads.clearAllBodyForces(state);
    for (std::size_t i = 0; i < kLegs; ++i)
      foot_loads.addForceToBodyPoint(state, legs[i].slide[kMain], SimTK::Vec3(0), to_simtk(f[i]));
    system.realize(state, SimTK::Stage::Acceleration);
  }

  /// The body's required wrench (F; M about B's origin), -tau of its motion.
  Eigen::Matrix<double, 6, 1> required_wrench() const {
    SimTK::Vector tau;
    matter.findMotionForces(state, tau);
    const int u0 = body.getFirstUIndex(state);
    Eigen::Matrix<double, 6, 1> w;
    for (int i = 0; i < 3; ++i) {
      w[i] = -tau[u0 + 3 + i];  // force, conjugate to v_FM
      w[3 + i] = -tau[u0 + i];  // moment about M's origin, conjugate to w_FM
    }
    return w;
  }

  WholeLanderSample read(double t, const FootForces& foot_forces) const;
};

WholeLanderSample WholeLanderPrototype::Impl::read(double t, const FootForces& foot_forces) const {
  using namespace SimTK;
  const State& s = state;
  WholeLanderSample out;
  out.time = t;

  Vector_<SpatialVec> reactions;
  matter.calcMobilizerReactionForces(s, reactions);
  Vector tau;
  matter.findMotionForces(s, tau);

  // ---- the body ----
  const Eigen::Matrix<double, 6, 1> w = required_wrench();
  out.body_force = w.head<3>();
  out.body_moment = w.tail<3>();
  out.body_position = to_eigen(body.getBodyOriginLocation(s));
  out.body_rotation = to_eigen(body.getBodyRotation(s));
  // Second read-out: the Free mobilizer's reaction on the body, at its origin.
  const SpatialVec& rb = reactions[body.getMobilizedBodyIndex()];
  out.body_wrench_mismatch =
      std::max((to_eigen(rb[1]) - out.body_force).norm(), (to_eigen(rb[0]) - out.body_moment).norm());
  out.body_wrench_power = out.body_force.dot(to_eigen(body.getBodyOriginVelocity(s))) +
                          out.body_moment.dot(to_eigen(body.getBodyAngularVelocity(s)));

  // ---- the legs ----
  for (std::size_t i = 0; i < kLegs; ++i) {
    const LegModel& leg = lander.legs[i];
    const LegBodies& b = legs[i];
    WholeLanderLegSample& o = out.legs[i];
    // O0 in W: the U1 cross's inboard frame on the body.
    const Transform X_GF = b.cross[kMain].getBodyTransform(s) * ~b.cross[kMain].getMobilizerTransform(s);
    o.base_rotation = to_eigen(X_GF.R()) * leg.hooke[kMain].rotation.transpose();
    o.base_origin = to_eigen(X_GF.p()) - o.base_rotation * leg.hooke[kMain].position;
    for (std::size_t j = 0; j < 3; ++j) {
      const MobilizedBody::Slider& sl = b.slide[j];
      o.angle_a[j] = b.cross[j].getAngle(s);
      o.angle_b[j] = b.fixed[j].getAngle(s);
      o.rate_a[j] = b.cross[j].getRate(s);
      o.rate_b[j] = b.fixed[j].getRate(s);
      o.extension[j] = sl.getLength(s);
      o.extension_rate[j] = sl.getRate(s);
      o.hooke_centre[j] = to_eigen(b.cross[j].getBodyOriginLocation(s));
      o.strut_rotation[j] = to_eigen(b.fixed[j].getBodyRotation(s));
      // M udot + tau = f_applied: the motion applies -tau along +x.
      o.drive_force[j] = -tau[sl.getFirstUIndex(s)];
      // Mobilizer reactions: on the child, at its M origin, in Ground.
      o.prismatic_force[j] = to_eigen(reactions[sl.getMobilizedBodyIndex()][1]);
      const SpatialVec& rf = reactions[b.fixed[j].getMobilizedBodyIndex()];  // M at U_j
      o.hooke_force[j] = to_eigen(rf[1]);
      o.hooke_moment[j] = to_eigen(rf[0]);
      const SpatialVec& rc = reactions[b.cross[j].getMobilizedBodyIndex()];  // M at U_j
      o.base_force[j] = to_eigen(rc[1]);
      o.base_moment[j] = to_eigen(rc[0]);
      out.actuator_power += o.drive_force[j] * o.extension_rate[j];
    }
    for (std::size_t k = 0; k < 2; ++k) {
      // Constraint body forces carry the left-hand-side sign: applied = minus.
      Vector_<SpatialVec> body_forces;
      Vector mobility_forces;
      b.ball[k].getConstraintForcesAsVectors(s, body_forces, mobility_forces);
      o.ball_force[k] = -to_eigen(body_forces[1][1]);
    }
    const MobilizedBody::Slider& foot = b.slide[kMain];
    o.foot_position = to_eigen(foot.getBodyOriginLocation(s));
    o.foot_velocity = to_eigen(foot.getBodyOriginVelocity(s));
    o.foot_acceleration = to_eigen(foot.getBodyOriginAcceleration(s));
    o.foot_force = foot_forces[i];
    out.foot_force_power += o.foot_force.dot(o.foot_velocity);
  }

  // ---- momentum and energy of all 37 bodies, from Simbody's body motions ----
  const Vec3 g = lander.gravity_world;
  const SpatialVec h = matter.calcSystemMomentumAboutGroundOrigin(s);
  out.angular_momentum = to_eigen(h[0]);
  out.linear_momentum = to_eigen(h[1]);
  Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
  for (MobilizedBodyIndex k(1); k < matter.getNumBodies(); ++k) {
    const MobilizedBody& mb = matter.getMobilizedBody(k);
    const MassProperties& mp = mb.getBodyMassProperties(s);
    const double m = mp.getMass();
    const Mat3 R = to_eigen(mb.getBodyRotation(s));
    const Mat3 I = R * to_eigen(mp.calcCentralInertia().toMat33()) * R.transpose();
    const Vec3 r = to_eigen(mb.findStationLocationInGround(s, mp.getMassCenter()));
    const Vec3 v = to_eigen(mb.findStationVelocityInGround(s, mp.getMassCenter()));
    const Vec3 a = to_eigen(mb.findStationAccelerationInGround(s, mp.getMassCenter()));
    const Vec3 om = to_eigen(mb.getBodyAngularVelocity(s));
    const Vec3 al = to_eigen(mb.getBodyAngularAcceleration(s));
    out.total_mass += m;
    linear += m * v;
    angular += I * om + r.cross(m * v);
    out.linear_momentum_rate += m * a;
    out.angular_momentum_rate += I * al + om.cross(I * om) + r.cross(m * a);
    out.gravity_force += m * g;
    out.gravity_moment += r.cross(m * g);
    out.energy_rate += m * (a - g).dot(v) + om.dot(I * al);
  }
  out.momentum_mismatch =
      std::max((linear - out.linear_momentum).norm(), (angular - out.angular_momentum).norm());
  out.kinetic_energy = system.calcKineticEnergy(s);
  out.potential_energy = system.calcPotentialEnergy(s);

  out.constraint_error = std::max({max_abs(s.getQErr()), max_abs(s.getUErr()), max_abs(s.getUDotErr())});
  out.motion_error = std::max({max_abs(matter.calcMotionErrors(s, Stage::Position)),
                               max_abs(matter.calcMotionErrors(s, Stage::Velocity)),
                               max_abs(matter.calcMotionErrors(s, Stage::Acceleration))});
  return out;
}

WholeLanderPrototype::WholeLanderPrototype(const LanderModel& lander, WholeLanderOptions options)
    : impl_(std::make_unique<Impl>(lander, options)) {}

WholeLanderPrototype::~WholeLanderPrototype() = default;

void WholeLanderPrototype::set_body_motion(BodyPath motion) { impl_->source->set_body(std::move(motion)); }

void WholeLanderPrototype::set_actuator_motion(int leg, ActuatorMotion motion) {
  if (leg < 0 || leg >= kLegs)
    throw InputError("WholeLanderPrototype::set_actuator_motion: leg " + std::to_string(leg) +
                     " does not exist (legs 0..3)");
  impl_->source->set_actuators(leg, std::move(motion));
}

const LanderModel& WholeLanderPrototype::lander() const { return impl_->lander; }

WholeLanderSample WholeLanderPrototype::evaluate(double t, const FootForces& foot_forces) {
  if (!std::isfinite(t)) throw InputError("WholeLanderPrototype::evaluate: the time is not finite");
  for (std::size_t i = 0; i < kLegs; ++i)
    if (!foot_forces[i].allFinite())
      throw InputError("WholeLanderPrototype::evaluate: the foot force of leg " + std::to_string(i) +
                       " is not finite at t = " + std::to_string(t) + " s");
  impl_->assemble(t);
  impl_->apply(foot_forces);
  return impl_->read(t, foot_forces);
}

WholeLanderSample WholeLanderPrototype::evaluate(const WholeLanderInput& input) {
  set_body_motion([pose = input.body](double) { return pose; });
  for (int i = 0; i < kLegs; ++i)
    set_actuator_motion(i, [a = input.actuators[static_cast<std::size_t>(i)]](double) { return a; });
  return evaluate(input.time, input.foot_forces);
}

std::vector<WholeLanderSample> WholeLanderPrototype::run(const std::vector<double>& times,
                                                         const std::function<FootForces(double)>& foot_forces) {
  if (!foot_forces) throw std::logic_error("WholeLanderPrototype::run: empty foot-force function");
  std::vector<WholeLanderSample> out;
  out.reserve(times.size());
  for (double t : times) out.push_back(evaluate(t, foot_forces(t)));
  return out;
}

FootForceWrenchMap WholeLanderPrototype::foot_force_map(double t) {
  if (!std::isfinite(t)) throw InputError("WholeLanderPrototype::foot_force_map: the time is not finite");
  Impl& m = *impl_;
  m.assemble(t);
  FootForces f{};
  for (Vec3& v : f) v.setZero();
  FootForceWrenchMap map;
  m.apply(f);
  map.offset = m.required_wrench();
  for (int c = 0; c < 3 * kLegs; ++c) {
    f[static_cast<std::size_t>(c / 3)][c % 3] = 1.0;
    m.apply(f);
    map.matrix.col(c) = m.required_wrench() - map.offset;
    f[static_cast<std::size_t>(c / 3)][c % 3] = 0.0;
  }
  return map;
}

}  // namespace landergait
