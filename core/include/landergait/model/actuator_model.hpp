#pragma once
// Parameters of one prismatic actuator: joint friction and a ball-screw
// drive with a DC motor. Equations: docs/energy.md. SI units.

namespace landergait {

/// The friction terms that may differ between extension (v > 0) and
/// retraction (v < 0): seal and screw friction depend on the direction, the
/// Stribeck exponent (a shape) and the load coefficient mu (a contact
/// property of the guide) do not. docs/energy.md, eq. F1a.
template <class P> struct FrictionSide {
  P coulomb = P(0.0);             ///< N, Fc
  P static_force = P(0.0);        ///< N, Fs (>= Fc)
  P stribeck_velocity = P(1e-3);  ///< m/s, vs
  P viscous = P(0.0);             ///< N s/m, c
};

/// Friction in a prismatic joint, added to the Newton-Euler drive force
/// along the joint's motion:
///   F = [Fc + (Fs - Fc) exp(-|v/vs|^delta) + mu |F_perp|] sgn(v) + c v.
/// Asymmetric: the fields below hold extension, `retraction` the values for v < 0.
/// Templated on the parameter scalar P so that a fit (landergait/fitting)
/// runs ceres::Jet parameters through the same friction_force the energy
/// evaluator uses; the lander model holds FrictionModel = P double.
template <class P> struct FrictionParameters {
  P coulomb = P(0.0);             ///< N, Fc
  P static_force = P(0.0);        ///< N, Fs (Stribeck peak at rest, >= Fc)
  P stribeck_velocity = P(1e-3);  ///< m/s, vs
  P stribeck_exponent = P(2.0);   ///< delta
  P viscous = P(0.0);             ///< N s/m, c
  P load_coefficient = P(0.0);    ///< mu, on the joint's transverse force |F_perp|
  bool asymmetric = false;        ///< true: retraction (v < 0) uses `retraction`
  FrictionSide<P> retraction{};   ///< used only when asymmetric
  /// The extension side (all of it when symmetric).
  FrictionSide<P> extension() const { return {coulomb, static_force, stribeck_velocity, viscous}; }
};
using FrictionModel = FrictionParameters<double>;

/// A ball screw driven by a DC motor through a gear.
struct DriveModel {
  double lead = 0.004;                  ///< m per screw revolution
  double gear_ratio = 1.0;              ///< motor revolutions per screw revolution
  double efficiency_forward = 0.9;      ///< motor drives the load, (0, 1]
  double efficiency_backward = 0.8;     ///< load back-drives the motor, [0, 1]
  double torque_constant = 0.05;        ///< N m/A (= back-EMF constant, V s/rad)
  double resistance = 0.5;              ///< ohm, winding
  double no_load_current = 0.0;         ///< A, while the motor turns
  bool holding_brake = false;           ///< self-locking screw or brake: holds at rest with zero current
  double brake_speed = 1e-5;            ///< m/s, below this the brake holds
  double regeneration_efficiency = 0.0; ///< fraction of generated power returned, [0, 1]
};

struct ActuatorModel {
  FrictionModel friction;
  DriveModel drive;
};

}  // namespace landergait
