#pragma once
// The whole-lander virtual prototype: an independent Simbody model of the
// walking lander (issue 11's independent check). The frustum body moves on a
// 6-dof mobilizer whose motion is prescribed, each of the four legs is built
// as in the swing prototype (3 Hooke crosses, 3 fixed parts, 3 sliding parts,
// ball-joint loop closures), the twelve actuator extensions b_j(t) are
// prescribed, gravity acts on all 37 bodies and a given external force acts on
// every foot. Simbody then reports every actuator force, every Hooke reaction
// and the wrench the body's prescribed motion needs. It never calls the
// project's Newton-Euler code. See docs/virtual-prototype.md, section "The
// whole lander".
//
// Simbody stays behind a pimpl so that users of this header need not compile
// Simbody's headers.
#include <Eigen/Core>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "landergait/model/lander_model.hpp"
#include "landergait/whole_lander_motion.hpp"

namespace landergait {

/// External forces on the four feet (the ground on the foot, not gravity), in
/// W, applied at the end of link 2; zero for a swing leg.
using FootForces = std::array<Vec3, 4>;

/// Everything the prototype needs at one sample, as plain values: the body's
/// pose with its derivatives, each leg's actuator extensions with theirs, and
/// the foot forces (W). What a gait-cycle evaluator produces per sample.
struct WholeLanderInput {
  double time = 0.0;                             ///< s
  BodyPose<double> body;
  std::array<ActuatorMotionSample, 4> actuators;
  FootForces foot_forces{{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}};
};

struct WholeLanderOptions {
  /// Assembler error tolerance (RMS of the ball-joint position errors, m).
  double assembly_tolerance = 1e-12;
  /// Accuracy of System::projectU for the free Hooke rates.
  double velocity_accuracy = 1e-13;
};

/// One leg at one sample, as Simbody finds it. Vectors in W, SI units, moments
/// about the points named. Strut j: 0 main (links 1/2), 1 aux left, 2 aux right.
struct WholeLanderLegSample {
  Vec3 base_origin = Vec3::Zero();               ///< U1 (O0's origin) in W, from Simbody
  Mat3 base_rotation = Mat3::Identity();         ///< R_W,O0 from Simbody: W = R * O0
  std::array<double, 3> angle_a{{0, 0, 0}};      ///< rad, first Hooke angle (pin body -> cross)
  std::array<double, 3> angle_b{{0, 0, 0}};      ///< rad, second Hooke angle (pin cross -> fixed part)
  std::array<double, 3> rate_a{{0, 0, 0}}, rate_b{{0, 0, 0}};  ///< rad/s, relative rates
  std::array<double, 3> extension{{0, 0, 0}};    ///< m, b_j (prescribed)
  std::array<double, 3> extension_rate{{0, 0, 0}};  ///< m/s, b_j'
  std::array<Vec3, 3> hooke_centre;              ///< U_j in W
  std::array<Mat3, 3> strut_rotation;            ///< link frame of strut j in W

  Vec3 foot_position = Vec3::Zero();             ///< end of link 2 in W
  Vec3 foot_velocity = Vec3::Zero();             ///< absolute, W
  Vec3 foot_acceleration = Vec3::Zero();         ///< absolute, W
  Vec3 foot_force = Vec3::Zero();                ///< the external force applied (input)

  std::array<double, 3> drive_force{{0, 0, 0}};  ///< N, fixed part on sliding part along +x (= -tau)
  std::array<Vec3, 3> prismatic_force;           ///< fixed part on sliding part
  std::array<Vec3, 3> hooke_force;               ///< cross j on fixed part j (second pin)
  std::array<Vec3, 3> hooke_moment;              ///< its moment about U_j
  std::array<Vec3, 3> base_force;                ///< body on cross j (first pin)
  std::array<Vec3, 3> base_moment;               ///< its moment about U_j
  std::array<Vec3, 2> ball_force;                ///< link 1 on link 4 (S2) / link 6 (S3)

  /// A W vector in this leg's O0 coordinates.
  Vec3 in_o0(const Vec3& v) const { return base_rotation.transpose() * v; }
};

/// The whole lander at one sample. Vectors in W.
struct WholeLanderSample {
  double time = 0.0;
  std::array<WholeLanderLegSample, 4> legs;

  /// The body's required wrench: what an outside agent must apply to the body
  /// for it to follow its prescribed motion (the generalized force of the
  /// prescribed 6-dof mobilizer, -tau). Moment about the body origin (B's
  /// geometric centre, `body_position`). Zero when the foot forces carry the
  /// lander.
  Vec3 body_force = Vec3::Zero();
  Vec3 body_moment = Vec3::Zero();
  Vec3 body_position = Vec3::Zero();             ///< m, B's origin as Simbody holds it
  Mat3 body_rotation = Mat3::Identity();         ///< R_WB as Simbody holds it
  /// The required moment about another point (W), e.g. the centre of mass.
  Vec3 body_moment_about(const Vec3& point) const { return body_moment + (body_position - point).cross(body_force); }

  /// Momentum of all 37 bodies: Simbody's calcSystemMomentumAboutGroundOrigin.
  Vec3 linear_momentum = Vec3::Zero();
  Vec3 angular_momentum = Vec3::Zero();          ///< about W's origin
  /// Their rates from every body's acceleration (sum of m a_c and
  /// I al + w x I w + r_c x m a_c, about W's origin), not differenced.
  Vec3 linear_momentum_rate = Vec3::Zero();
  Vec3 angular_momentum_rate = Vec3::Zero();
  Vec3 gravity_force = Vec3::Zero();             ///< sum of m g over 37 bodies
  Vec3 gravity_moment = Vec3::Zero();            ///< about W's origin
  double total_mass = 0.0;                       ///< kg, 37 bodies

  /// Energy: Simbody's kinetic and potential energy (zero height at W's
  /// origin), their rate from the accelerations, and the power of every
  /// external and actuator force (twelve actuators, body wrench, foot forces).
  double kinetic_energy = 0.0;
  double potential_energy = 0.0;
  double energy_rate = 0.0;                      ///< W, d(KE + PE)/dt
  double actuator_power = 0.0;                   ///< W, sum of f_j b_j'
  double body_wrench_power = 0.0;                ///< W, F.v + M.w of the body
  double foot_force_power = 0.0;                 ///< W, sum of F_e.v_foot

  // ---- checks ----
  double constraint_error = 0.0;     ///< max |qerr|, |uerr|, |udoterr| (8 ball joints)
  double motion_error = 0.0;         ///< max |prescribed - actual| over the 13 prescribed mobilizers
  /// |-tau - the Free mobilizer's reaction on the body|: Simbody derives one
  /// from the other for a 6-dof mobilizer (measured 0), a consistency check only.
  double body_wrench_mismatch = 0.0;
  /// |sum over the bodies of m v_c (and I w + r_c x m v_c) - Simbody's system
  /// momentum|: the per-body read-outs behind the momentum rates are Simbody's.
  double momentum_mismatch = 0.0;
};

/// The required body wrench as an affine function of the twelve foot-force
/// components: [F; M] = offset + matrix * (F_0; F_1; F_2; F_3) (leg-major,
/// x, y, z in W each), at one sample, both read from Simbody.
struct FootForceWrenchMap {
  Eigen::Matrix<double, 6, 1> offset = Eigen::Matrix<double, 6, 1>::Zero();   ///< (F; M) with zero foot forces
  Eigen::Matrix<double, 6, 12> matrix = Eigen::Matrix<double, 6, 12>::Zero();
};

/// A Simbody model of the whole lander. Ground = W; the body on a Free
/// mobilizer with a prescribed motion; per leg Pin body -> cross j about its
/// first Hooke axis, Pin cross -> fixed part, Slider fixed -> sliding part,
/// Constraint::Ball at S2 and S3; uniform gravity lander.gravity_world;
/// prescribed extensions; discrete foot forces.
class WholeLanderPrototype {
 public:
  explicit WholeLanderPrototype(const LanderModel& lander, WholeLanderOptions options = {});
  ~WholeLanderPrototype();
  WholeLanderPrototype(const WholeLanderPrototype&) = delete;
  WholeLanderPrototype& operator=(const WholeLanderPrototype&) = delete;

  void set_body_motion(BodyPath motion);
  /// Leg 0..3 (InputError otherwise).
  void set_actuator_motion(int leg, ActuatorMotion motion);

  /// Assemble at time t (every Hooke angle from Simbody's Assembler, seeded
  /// with the previous sample's angles, the first time with the home
  /// configuration), solve the velocities, apply the foot forces, realize
  /// accelerations and read every force. Throws std::logic_error when a motion
  /// is missing, InputError on a non-finite input, std::runtime_error when the
  /// assembly fails.
  WholeLanderSample evaluate(double t, const FootForces& foot_forces);

  /// The same from plain sample values. The body and actuator motions set
  /// before are replaced by these values (Simbody reads them at this time only).
  WholeLanderSample evaluate(const WholeLanderInput& input);

  /// evaluate() at each time, foot forces from a function of time.
  std::vector<WholeLanderSample> run(const std::vector<double>& times,
                                     const std::function<FootForces(double)>& foot_forces);

  /// The linear map from the foot forces to the body's required wrench at
  /// time t: the configuration is assembled once, then Simbody's accelerations
  /// and motion forces are realized for zero and for each unit foot force.
  FootForceWrenchMap foot_force_map(double t);

  const LanderModel& lander() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landergait
