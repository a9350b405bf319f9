#pragma once
// Exact kinematics of the series-parallel hybrid leg from the foot's
// position, velocity and acceleration in O0 (paper section 2, with exact
// derivatives instead of the paper's numerical differentiation).
#include <array>

#include "landergait/model/lander_model.hpp"
#include "landergait/kinematics/strut_kinematics.hpp"

namespace landergait {

/// Foot motion relative to the leg base frame O0 at one sample.
template <class S> struct FootSample {
  using Vector = Vec3T<S>;
  S time{0};                                     ///< s
  Vec3T<S> position = Vec3T<S>::Zero();          ///< m, O0
  Vec3T<S> velocity = Vec3T<S>::Zero();          ///< m/s, derivative in O0
  Vec3T<S> acceleration = Vec3T<S>::Zero();      ///< m/s^2, second derivative in O0
};

/// The state of every joint of one leg.
template <class S> struct LegKinematics {
  std::array<StrutState<S>, 3> struts;           ///< main (theta1, theta2, b1), aux (theta3, theta4, b2), (theta5, theta6, b3)
  std::array<Vec3T<S>, 2> ball;                  ///< S2, S3 in O0
  std::array<Vec3T<S>, 2> ball_velocity;
  std::array<Vec3T<S>, 2> ball_acceleration;
};

/// Ball-joint centre k (0: S2, 1: S3) in O0 for a main-strut frame R.
template <class S>
Vec3T<S> ball_position(const LegModel& leg, int k, const Mat3T<S>& main_rotation) {
  const Vec3 in_o2 = Vec3(leg.struts[kMain].fixed_length, 0.0, 0.0) + leg.ball_in_o3[static_cast<std::size_t>(k)];
  return main_rotation * in_o2.template cast<S>();
}

/// Inverse kinematics with exact rates: fills every joint coordinate,
/// velocity and acceleration. Allocation-free; thread-safe on separate outputs.
template <class S>
void solve_leg_kinematics(const LegModel& leg, const FootSample<S>& foot, LegKinematics<S>& out) {
  StrutState<S>& main = out.struts[kMain];
  solve_strut(leg.hooke[kMain].rotation, leg.hooke[kMain].position, leg.struts[kMain].fixed_length,
              foot.position, foot.velocity, foot.acceleration, main);
  for (int k = 0; k < 2; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const Vec3T<S> s = ball_position<S>(leg, k, main.rotation);
    const Vec3T<S> vs = main.omega.cross(s);
    const Vec3T<S> as = main.alpha.cross(s) + main.omega.cross(vs);
    out.ball[ks] = s;
    out.ball_velocity[ks] = vs;
    out.ball_acceleration[ks] = as;
    const auto j = static_cast<std::size_t>(k + 1);
    solve_strut(leg.hooke[j].rotation, leg.hooke[j].position, leg.struts[j].fixed_length, s, vs, as,
                out.struts[j]);
  }
}

/// Extensions (b1, b2, b3) for a foot position: positions only.
template <class S>
Eigen::Matrix<S, 3, 1> actuator_extensions(const LegModel& leg, const Vec3T<S>& foot) {
  FootSample<S> f;
  f.position = foot;
  LegKinematics<S> k;
  solve_leg_kinematics(leg, f, k);
  return {k.struts[0].extension, k.struts[1].extension, k.struts[2].extension};
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), one leg's inverse kinematics is a
/// single tape node with a hand-written reverse (core/src/kinematics/leg_kinematics_node.cpp):
/// found by argument-dependent lookup wherever the template above would run
/// with Taped, so every translation unit gets the same function.
void solve_leg_kinematics(const LegModel& leg, const FootSample<Taped>& foot, LegKinematics<Taped>& out);
}  // namespace autodiff

}  // namespace landergait
