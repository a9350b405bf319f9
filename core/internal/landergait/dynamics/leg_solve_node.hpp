#pragma once
// One leg's inverse kinematics and Newton-Euler (solve_leg, model/leg.hpp)
// as a single node of a recorded pass (autodiff/tape_scalar.hpp,
// Tape::node): the forward runs solve_leg<double> on the inputs' values
// (the foot's motion in O0, the base motion, the foot force in O0), and the
// reverse is the Newton-Euler node's reverse (leg_dynamics_reverse,
// dynamics/leg_dynamics_node.hpp) followed by the kinematics node's
// (leg_kinematics_reverse, kinematics/leg_kinematics_node.hpp), the
// kinematics' adjoints passed from one to the other in the node, with no
// tape statements between them. The node makes only what a recorded pass
// reads later of a leg: the kinematics fields below (for the drive
// Jacobian, the foot load and the energy terms) and the Newton-Euler
// node's outputs (node_detail::for_each_output); every other field of the
// LegKinematics and LegDynamics is a quiet NaN with no tape index (the
// copies of kinematics_node::set_copies excepted: the model's first Hooke
// axes, the end points' motion), so that a reader added later makes the
// energy NaN instead of getting a value without its derivative.
// docs/dynamics.md, "One leg as one tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/leg_dynamics_node.hpp"
#include "landergait/kinematics/leg_kinematics_node.hpp"
#include "landergait/model/leg.hpp"

namespace landergait {
namespace leg_node_detail {

/// References to solve_leg's inputs (or to same-shaped structs: their
/// values, their adjoints), as for_each_input_of walks them.
template <class Foot, class B, class V> struct InputRefs {
  Foot& foot;
  B& base;
  V& force;
};

/// Calls f(x, y, ...) for every scalar solve_leg reads, in a fixed order
/// (the node's input layout): the foot's position, velocity, acceleration
/// (O0), the base motion, the foot force (O0).
template <class F, class... P> void for_each_input_of(F&& f, P&... p) {
  using node_layout::vec3;
  vec3(f, p.foot.position...);
  vec3(f, p.foot.velocity...);
  vec3(f, p.foot.acceleration...);
  vec3(f, p.base.angular_velocity...);
  vec3(f, p.base.angular_acceleration...);
  vec3(f, p.base.velocity...);
  vec3(f, p.base.acceleration...);
  vec3(f, p.base.gravity...);
  vec3(f, p.force...);
}
inline constexpr int kInputCount = 9 + 15 + 3;

/// Calls f(x, y, ...) for every LegKinematics scalar the node makes, on the
/// same entry of each of the LegKinematics k: what a recorded pass reads of
/// a leg's kinematics (sample_terms: each strut's extension rate and its
/// frame's second and third columns; foot_force_drive_jacobian: the main
/// strut's second Hooke axis, the ball centres, the frames' first columns).
/// The extensions and Hooke angles are read only by the margins, which the
/// recorded pass does not make (energy/sample_terms_node.hpp).
template <class F, class... K> void for_each_kinematics_output_of(F&& f, K&... k) {
  using node_layout::mat3;
  using node_layout::vec3;
  for (std::size_t j = 0; j < 3; ++j) {
    f(k.struts[j].extension_rate...);
    mat3(f, k.struts[j].rotation...);
  }
  vec3(f, k.struts[kMain].axis_b...);
  for (std::size_t b = 0; b < 2; ++b) vec3(f, k.ball[b]...);
}
inline constexpr int kKinematicsOutputCount = 3 * 10 + 3 + 6;
inline constexpr int kOutputCount = kKinematicsOutputCount + node_detail::kOutputCount;

/// Calls f(x) for every LegKinematics scalar the node neither makes nor
/// copies (kinematics_node::set_copies): NaN on a recorded pass. The
/// auxiliary struts' end-point velocity and acceleration are copies of the
/// ball centres' (NaN too).
template <class K, class F> void for_each_kinematics_unmade(K& k, F&& f) {
  using node_layout::mat3;
  using node_layout::vec3;
  for (std::size_t j = 0; j < 3; ++j) {
    auto& s = k.struts[j];
    f(s.extension);
    f(s.angle_a);
    f(s.angle_b);
    f(s.rate_a);
    f(s.rate_b);
    f(s.acc_a);
    f(s.acc_b);
    f(s.extension_acc);
    f(s.length);
    f(s.cos_b);
    mat3(f, s.cross_rotation);
    if (j != kMain) vec3(f, s.axis_b);
    vec3(f, s.omega);
    vec3(f, s.alpha);
  }
  for (std::size_t b = 0; b < 2; ++b) {
    vec3(f, k.ball_velocity[b]);
    vec3(f, k.ball_acceleration[b]);
  }
}

}  // namespace leg_node_detail
}  // namespace landergait
