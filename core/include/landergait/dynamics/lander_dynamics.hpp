#pragma once
// Newton-Euler of the whole lander at one sample (docs/dynamics.md, section
// 5): the body follows a prescribed pose, each foot is either on the ground
// (stance: fixed ground point) or follows a prescribed path (swing), and the
// ground pushes on the stance feet with given forces. Every leg is solved on
// its moving base; the body's balance of its inertial wrench, gravity and the
// legs' reactions at the twelve Hooke centres then gives the wrench the body
// still needs from outside (zero when the foot forces balance the lander).
// Templated on the scalar; allocation-free.
#include <array>

#include "landergait/dynamics/body_motion.hpp"
#include "landergait/model/leg.hpp"

namespace landergait {

inline constexpr int kLegCount = 4;

/// One foot in W: its motion and the ground's force on it.
template <class S> struct LanderFoot {
  bool stance = true;                               ///< on the ground: velocity and acceleration are zero
  Vec3T<S> position = Vec3T<S>::Zero();             ///< m, W (stance: the ground point)
  Vec3T<S> velocity = Vec3T<S>::Zero();             ///< m/s, W
  Vec3T<S> acceleration = Vec3T<S>::Zero();         ///< m/s^2, W
  Vec3T<S> force = Vec3T<S>::Zero();                ///< N, ground on foot, W (zero in swing)
};

/// Everything computed for the lander at one sample. Wrenches in W, moments about W's origin.
template <class S> struct LanderSample {
  S time{0};
  BodyPose<S> pose;
  std::array<LanderFoot<S>, kLegCount> feet;
  std::array<LegBase<S>, kLegCount> bases;
  std::array<LegSample<S>, kLegCount> legs;           ///< per leg, in its O0 (legs[i].dynamics.foot_force = R0^T feet[i].force)
  std::array<Wrench<S>, kLegCount> leg_on_body;       ///< reaction of each leg on the body at its three Hooke centres
  Wrench<S> body_inertial;                            ///< body: m (a_c - g) and dH/dt (what acts on it must supply)
  Wrench<S> body_required;                            ///< external wrench the body still needs: body_inertial - sum leg_on_body
};

/// The body's inertial-minus-gravity wrench in W about W's origin.
template <class S>
Wrench<S> body_inertial_wrench(const RigidBodyInertia& m, const BodyPose<S>& pose, const Vec3& gravity_world) {
  BodyMotion<S> b;
  b.rotation = pose.rotation;
  const Vec3T<S> c = pose.rotation * m.com.template cast<S>();
  const Vec3T<S>& w = pose.angular_velocity;
  b.com = pose.position + c;
  b.com_acceleration = pose.acceleration + pose.angular_acceleration.cross(c) + w.cross(w.cross(c));
  b.angular_velocity = w;
  b.angular_acceleration = pose.angular_acceleration;
  return detail::inertial_wrench(m, b, Vec3T<S>(gravity_world.template cast<S>()));
}

/// What leg `leg` puts on the body (minus the body's wrenches on its three
/// crosses), in W about W's origin.
template <class S>
Wrench<S> leg_wrench_on_body(const LegModel& leg, const LegBase<S>& base, const LegDynamics<S>& d) {
  Wrench<S> w;
  for (std::size_t j = 0; j < 3; ++j) {
    const Vec3T<S> U = base.origin + base.rotation * leg.hooke[j].position.template cast<S>();
    const Vec3T<S> F = base.rotation * d.base_force[j];
    w.force -= F;
    w.moment -= base.rotation * d.base_moment[j] + U.cross(F);
  }
  return w;
}

/// Solve every leg and the body's balance. `out.pose`, `out.feet` (motions
/// and stance forces) and `out.time` are the inputs; the rest is filled.
template <class S> void solve_lander_dynamics(const LanderModel& lander, LanderSample<S>& out) {
  const Vec3& g = lander.gravity_world;
  out.body_inertial = body_inertial_wrench(lander.body.inertia, out.pose, g);
  out.body_required = out.body_inertial;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegCount); ++i) {
    const LegModel& leg = lander.legs[i];
    LanderFoot<S>& foot = out.feet[i];
    if (foot.stance) {
      foot.velocity.setZero();
      foot.acceleration.setZero();
    } else {
      foot.force.setZero();
    }
    LegBase<S>& base = out.bases[i];
    LegSample<S>& s = out.legs[i];
    leg_base_and_foot(leg, out.pose, g, out.time, foot.position, foot.velocity, foot.acceleration, base, s.foot);
    solve_leg(leg, s.foot, base.motion, Vec3T<S>(base.rotation.transpose() * foot.force), s);  // for Taped, ADL finds the node
    out.leg_on_body[i] = leg_wrench_on_body(leg, base, s.dynamics);
    out.body_required.force -= out.leg_on_body[i].force;
    out.body_required.moment -= out.leg_on_body[i].moment;
  }
}

/// Total mass of the lander (body and 36 leg bodies), kg.
double lander_mass(const LanderModel& lander);

/// Centre of mass of all 37 bodies in W.
template <class S> Vec3T<S> lander_mass_centre(const LanderModel& lander, const LanderSample<S>& s) {
  Vec3T<S> sum = S(lander.body.inertia.mass) * (s.pose.position + s.pose.rotation * lander.body.inertia.com.template cast<S>());
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegCount); ++i) {
    const LegModel& leg = lander.legs[i];
    for (int b = 0; b < kBodyCount; ++b) {
      sum += S(body_inertia(leg, b).mass) * (s.bases[i].origin + s.bases[i].rotation * s.legs[i].dynamics.bodies[static_cast<std::size_t>(b)].com);
    }
  }
  return sum / S(lander_mass(lander));
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), what one leg puts on the body is a
/// single tape node with a hand-written reverse (core/src/dynamics/leg_wrench_node.cpp):
/// found by argument-dependent lookup wherever leg_wrench_on_body would run
/// with Taped, so every translation unit gets the same function.
Wrench<Taped> leg_wrench_on_body(const LegModel& leg, const LegBase<Taped>& base, const LegDynamics<Taped>& d);
/// The body's inertial-minus-gravity wrench on a recorded pass: one tape node
/// (core/src/dynamics/body_wrench_node.cpp), found by argument-dependent
/// lookup from solve_lander_dynamics<Taped>. `m` must outlive the tape's use.
Wrench<Taped> body_inertial_wrench(const RigidBodyInertia& m, const BodyPose<Taped>& pose, const Vec3& gravity_world);
}  // namespace autodiff

}  // namespace landergait
