#pragma once
// The virtual prototype: an independent Simbody multibody model of one swing
// leg (the paper's ADAMS check, section 4), built from the lander description
// alone. It never calls the project's Newton-Euler code; the only thing it
// takes from the project's kinematics is the motion-driver input b_j(t),
// b_j'(t), b_j''(t) of the three prismatic joints (the paper's ADAMS motion
// drivers). Everything else -- the Hooke angles, the body motions and every
// joint force -- comes from Simbody. See docs/virtual-prototype.md.
//
// Simbody stays behind a pimpl so that users of this header need not compile
// Simbody's headers.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {

/// The commanded foot motion relative to O0 as a function of time (s).
using FootMotion = std::function<FootSample<double>(double)>;

/// A foot path written in the step frame of leg `leg`, mapped into O0
/// (landergait::step_frame). The path is copied into the function.
FootMotion step_foot_motion(const LanderModel& lander, int leg, const FootPath<double>& path);

struct PrototypeOptions {
  /// Assembler error tolerance (RMS of the ball-joint position errors, m).
  double assembly_tolerance = 1e-12;
  /// Accuracy of System::projectU for the free Hooke rates.
  double velocity_accuracy = 1e-13;
  /// Added to every seeded Hooke angle (rad) before assembly, to show that
  /// the Assembler -- not the initial guess -- finds the configuration.
  double seed_perturbation = 0.0;
  /// Friction in the three prismatic joints (the test rig, friction_rig.hpp):
  /// a Simbody force element with the leg's own friction parameters
  /// (struts[j].actuator.friction), implemented here on its own. With the
  /// motion prescribed, drive_force then includes the friction it overcomes.
  bool joint_friction = false;
};

/// Every quantity the prototype reports for one sample. Vectors in O0
/// (= Simbody's Ground), SI units. Strut j: 0 main (links 1/2), 1 aux left
/// (links 3/4), 2 aux right (links 5/6).
struct PrototypeSample {
  double time = 0.0;

  // ---- configuration and motion found by Simbody ----
  std::array<double, 3> angle_a{{0, 0, 0}};      ///< rad, first Hooke angle (pin ground -> cross)
  std::array<double, 3> angle_b{{0, 0, 0}};      ///< rad, second Hooke angle (pin cross -> fixed part)
  std::array<double, 3> rate_a{{0, 0, 0}}, rate_b{{0, 0, 0}};  ///< rad/s
  std::array<double, 3> extension{{0, 0, 0}};    ///< m, b_j (prescribed)
  std::array<double, 3> extension_rate{{0, 0, 0}};  ///< m/s, b_j' (prescribed)
  std::array<Mat3, 3> strut_rotation;            ///< link frame of strut j in O0
  Vec3 foot_position = Vec3::Zero();             ///< end of link 2
  Vec3 foot_velocity = Vec3::Zero();
  Vec3 foot_acceleration = Vec3::Zero();

  // ---- forces (our conventions, converted from Simbody's) ----
  std::array<double, 3> drive_force{{0, 0, 0}};  ///< N, fixed part on sliding part along +x (= -tau)
  std::array<Vec3, 3> prismatic_force;           ///< fixed part on sliding part (links 1->2, 3->4, 5->6)
  std::array<Vec3, 3> prismatic_force_link;      ///< the same in the link frame: x, y, z
  std::array<Vec3, 3> prismatic_moment;          ///< its moment about the fixed part's end (U + B x)
  std::array<Vec3, 3> hooke_force;               ///< cross j on fixed part j (second pin)
  std::array<Vec3, 3> hooke_moment;              ///< its moment about the Hooke centre U_j
  std::array<Vec3, 3> base_force;                ///< body (ground) on cross j (first pin)
  std::array<Vec3, 3> base_moment;               ///< its moment about U_j
  std::array<Vec3, 2> ball_force;                ///< link 1 on link 4 (S2) / link 6 (S3)

  // ---- checks ----
  double foot_position_error = 0.0;   ///< m, |Simbody foot - commanded|
  double foot_velocity_error = 0.0;   ///< m/s
  double foot_acceleration_error = 0.0;  ///< m/s^2
  double constraint_error = 0.0;      ///< max |qerr|, |uerr|, |udoterr| (ball joints)
  double motion_error = 0.0;          ///< max |prescribed - actual| over q, u, udot of the sliders
  double ball_force_mismatch = 0.0;   ///< N, getBallReactionForceOnBody2 vs -constraint body force
  /// Energy balance: actuator power sum_j f_j b_j' and the rate of change
  /// of kinetic energy minus gravity's power, sum over the nine bodies of
  /// m (a_c - g).v_c + w.(I al + w x I w). Equal for frictionless joints.
  double actuator_power = 0.0;        ///< W
  double mechanical_power = 0.0;      ///< W
  double kinetic_energy = 0.0;        ///< J (Simbody's)
  double potential_energy = 0.0;      ///< J (Simbody's; zero at U1)

  // ---- joint friction (PrototypeOptions::joint_friction; zero otherwise) ----
  std::array<double, 3> frictionless_drive_force{{0, 0, 0}};  ///< N, drive force of the same motion without friction
  std::array<double, 3> joint_friction{{0, 0, 0}};  ///< N, the element's friction, in the direction of motion
  std::array<double, 3> transverse_force{{0, 0, 0}};  ///< N, |F_perp| = |(y, z) of prismatic_force_link| it used
};

/// A Simbody model of one swing leg: ground = the leg base frame O0 (body at
/// rest), Pin ground -> cross j about the base frame's z, Pin cross -> fixed
/// part about the second Hooke axis, Slider fixed -> sliding part along x,
/// Constraint::Ball at S2 and S3, uniform gravity, prescribed extensions.
class VirtualPrototype {
 public:
  /// Leg `index` of a lander, gravity lander.gravity_in_leg(index).
  VirtualPrototype(const LanderModel& lander, int index, PrototypeOptions options = {});
  /// An explicit leg and gravity in O0.
  VirtualPrototype(const LegModel& leg, const Vec3& gravity, PrototypeOptions options = {});
  ~VirtualPrototype();
  VirtualPrototype(const VirtualPrototype&) = delete;
  VirtualPrototype& operator=(const VirtualPrototype&) = delete;

  /// The commanded foot motion. The prismatic drivers take b_j(t) and its
  /// derivatives from the project's inverse kinematics of this motion.
  void set_foot_motion(FootMotion motion);

  /// Assemble at time t, solve the velocities, realize accelerations and
  /// read every joint force. Throws std::runtime_error if the assembly fails.
  PrototypeSample evaluate(double t);

  /// evaluate() at `count` uniformly spaced times on [0, duration].
  std::vector<PrototypeSample> run(double duration, int count);

  const LegModel& leg() const;
  const Vec3& gravity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landergait
