#pragma once
// A leg: the immutable description of one leg plus its gravity, evaluated
// sample by sample into a plain result struct. The leg holds no mutable
// state, so one Leg serves any number of threads, each with its own
// LegSample workspace; evaluation allocates nothing.
#include "landergait/model/lander_model.hpp"
#include "landergait/dynamics/leg_dynamics.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {

/// Everything computed for one leg at one sample.
template <class S> struct LegSample {
  FootSample<S> foot;
  LegKinematics<S> kinematics;
  LegDynamics<S> dynamics;
};

/// One leg at one sample: its inverse kinematics from the foot's motion
/// (O0), then its Newton-Euler on the moving base with the ground's force on
/// the foot (O0), into out.kinematics and out.dynamics (out.foot is the
/// caller's: `foot` may be it).
template <class S>
void solve_leg(const LegModel& leg, const FootSample<S>& foot, const BaseMotion<S>& base, const Vec3T<S>& foot_force,
               LegSample<S>& out) {
  solve_leg_kinematics(leg, foot, out.kinematics);
  solve_leg_dynamics(leg, out.kinematics, base, foot_force, out.dynamics);
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), one leg's kinematics and
/// Newton-Euler are a single tape node with a hand-written reverse
/// (core/src/dynamics/leg_solve_node.cpp) that makes only what a recorded
/// pass reads of them (the rest is NaN): found by argument-dependent lookup
/// wherever the template above would run with Taped.
void solve_leg(const LegModel& leg, const FootSample<Taped>& foot, const BaseMotion<Taped>& base,
               const Vec3T<Taped>& foot_force, LegSample<Taped>& out);
}  // namespace autodiff

class Leg {
 public:
  /// Leg `number` (1..4) of a lander, with gravity in its base frame O0
  /// for the body at rest and level (the swing phase of the seed, eq. 14).
  Leg(const LanderModel& lander, LegNumber number)
      : model_(lander.legs.at(static_cast<std::size_t>(number.index()))),
        number_(number),
        gravity_(lander.gravity_in_leg(number)) {}
  /// A leg with an explicit gravity vector in O0.
  Leg(LegModel model, const Vec3& gravity_in_o0, LegNumber number = LegNumber(1))
      : model_(std::move(model)), number_(number), gravity_(gravity_in_o0) {}

  const LegModel& model() const { return model_; }
  LegNumber number() const { return number_; }
  const Vec3& gravity() const { return gravity_; }

  /// Swing phase: base at rest, no foot force (paper eq. 30).
  template <class S> void evaluate(const FootSample<S>& foot, LegSample<S>& out) const {
    BaseMotion<S> base;
    base.gravity = gravity_.template cast<S>();
    evaluate(foot, base, Vec3T<S>(Vec3T<S>::Zero()), out);
  }

  /// General: the base frame moves (stance phase) and the ground pushes on
  /// the foot with `foot_force` (O0). `base.gravity` is used as given.
  template <class S>
  void evaluate(const FootSample<S>& foot, const BaseMotion<S>& base,
                const typename FootSample<S>::Vector& foot_force, LegSample<S>& out) const {
    out.foot = foot;
    solve_leg_kinematics(model_, foot, out.kinematics);
    solve_leg_dynamics(model_, out.kinematics, base, foot_force, out.dynamics);
  }

 private:
  LegModel model_;
  LegNumber number_;
  Vec3 gravity_;
};

/// Kinetic and potential energy of every body of a leg (J); potential is
/// -m g . r_c with r_c in O0 (the zero level is U1).
struct LegMechanicalEnergy {
  double kinetic = 0.0;
  double potential = 0.0;
  double total() const { return kinetic + potential; }
};
LegMechanicalEnergy leg_mechanical_energy(const LegModel& leg, const LegDynamics<double>& d, const Vec3& gravity);

/// Residual of every body's force and moment balance (moment about O0) from
/// the computed joint forces; zero up to round-off for a correct solution.
/// Also checks that the frictionless joints transmit nothing along their
/// free directions. Returns the largest residual component (N or N m).
double leg_balance_residual(const LegModel& leg, const LegKinematics<double>& k, const LegDynamics<double>& d);

/// The mass properties of body b of a leg.
const RigidBodyInertia& body_inertia(const LegModel& leg, int body);

}  // namespace landergait
