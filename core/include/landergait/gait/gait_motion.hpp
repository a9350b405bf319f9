#pragma once
// The lander's prescribed motion in one phase of a crawl gait, templated on
// the scalar: the cycle evaluator runs it with double, the cycle gradient
// with ceres::Jet (one source for both). Body: one rest-to-rest quintic per
// axis (minimum jerk); swing foot: the quintic via-point spline
// from lift-off to touch-down, via heights above the straight step line.
#include <array>
#include <vector>

#include "landergait/trajectory/foot_path.hpp"
#include "landergait/gait/gait.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {

template <class S> struct PhaseMotion {
  int swing_leg = -1;                        ///< -1: four feet down (a body shift)
  S duration{1};                             ///< s
  Vec3T<S> body_from = Vec3T<S>::Zero();     ///< body origin at the start, W
  Vec3T<S> body_to = Vec3T<S>::Zero();       ///< at the end (= body_from in a swing)
  std::array<Vec3T<S>, kLegCount> feet;      ///< ground points at the start, W (move with the step length)
  Vec3T<S> swing_step = Vec3T<S>::Zero();    ///< touch-down minus lift-off of the swing foot, W
  std::vector<std::array<S, 3>> via;         ///< (time, forward) fractions and height (m) of the swing's via points
};

/// Body position for a horizontal place (x, y) on a gait's ground: it rises with the plane.
template <class S> Vec3T<S> body_on_ground(const GaitGround& g, const S& x, const S& y) {
  using std::tan;
  return Vec3T<S>(x, y, S(tan(g.slope)) * (x * S(g.uphill().x()) + y * S(g.uphill().y())));
}

/// The swing foot's path relative to its lift-off point (a swing phase):
/// the via points' fractions and heights mapped onto the step.
template <class S> FootPath<S> swing_foot_path(const PhaseMotion<S>& p) {
  std::vector<FootViaPoint<S>> via;
  for (const auto& v : p.via) {
    FootViaPoint<S> q;
    q.time = v[0] * p.duration;
    q.forward = v[1] * p.swing_step.x();
    q.height = v[2] + v[1] * p.swing_step.z();
    via.push_back(q);
  }
  return FootPath<S>(p.duration, p.swing_step, via);
}

/// The sample's inputs at time tau into the phase: s.time = start + tau, all
/// of s.pose (the body level, not turning) and all of s.feet (position,
/// stance, velocity and acceleration of the swing foot, zero for a stance
/// foot, every force zero). Everything else of `s` (bases, legs, leg_on_body,
/// body_inertial, body_required) is left as it was: solve_lander_dynamics
/// writes all of it, so a sample reused from an earlier one is not reset
/// (for a taped scalar the reset was ~9 % of the cycle gradient; a field read
/// before it is written here or by the solve would carry a stale tape index).
/// `swing_path` is swing_foot_path(p), made once for all of a phase's samples
/// (its spline factorisation costs more than a sample); nullptr in a shift.
template <class S>
void phase_motion(const PhaseMotion<S>& p, const S& start, const S& tau, const FootPath<S>* swing_path, LanderSample<S>& s) {
  s.time = start + tau;
  // Body: the rest-to-rest quintic s(u) = 10u^3 - 15u^4 + 6u^5 in closed form:
  // the same curve as a FootPath without via points, at a fraction of the cost.
  const S u = tau / p.duration;
  const S progress = minimum_jerk_progress(u);
  const S rate = S(30) * u * u * (S(1) - u) * (S(1) - u) / p.duration;
  const S curvature = S(60) * u * (S(1) - u) * (S(1) - S(2) * u) / (p.duration * p.duration);
  const Vec3T<S> shift = p.body_to - p.body_from;
  s.pose.position = p.body_from + progress * shift;
  s.pose.velocity = rate * shift;
  s.pose.acceleration = curvature * shift;
  s.pose.rotation.setIdentity();
  s.pose.angular_velocity.setZero();
  s.pose.angular_acceleration.setZero();
  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    LanderFoot<S>& f = s.feet[i];
    f.stance = static_cast<int>(i) != p.swing_leg;
    f.position = p.feet[i];
    f.velocity.setZero();
    f.acceleration.setZero();
    f.force.setZero();
  }
  if (p.swing_leg < 0) return;
  if (!swing_path) throw InputError("phase_motion: a swing phase without its foot path");
  const auto q = swing_path->evaluate(tau);
  LanderFoot<S>& f = s.feet[static_cast<std::size_t>(p.swing_leg)];
  f.position += q.position;
  f.velocity = q.velocity;
  f.acceleration = q.acceleration;
}

/// The same, making the swing's path for this one sample.
template <class S>
void phase_motion(const PhaseMotion<S>& p, const S& start, const S& tau, LanderSample<S>& s) {
  if (p.swing_leg < 0) return phase_motion(p, start, tau, static_cast<const FootPath<S>*>(nullptr), s);
  const FootPath<S> path = swing_foot_path(p);
  phase_motion(p, start, tau, &path, s);
}

}  // namespace landergait
