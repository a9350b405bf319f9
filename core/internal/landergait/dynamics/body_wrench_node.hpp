#pragma once
// The layout of the body's inertial-minus-gravity wrench
// (body_inertial_wrench, lander_dynamics.hpp) as a single node of a recorded
// pass (core/src/dynamics/body_wrench_node.cpp): the scalars it reads and
// makes, in the node's fixed order, walked by the node's wrapper, its
// reverse and its tests. docs/dynamics.md, "The body's inertial wrench as a
// tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"
#include "landergait/dynamics/leg_wrench_node.hpp"

namespace landergait {
namespace body_wrench_node_detail {

/// References to body_inertial_wrench's inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them.
template <class P, class V> struct InputRefs {
  P& pose;
  V& gravity;
};

/// Calls f(x, y, ...) for every scalar body_inertial_wrench reads, in a fixed
/// order (the node's input layout), on the same entry of each of the
/// same-shaped inputs in (members pose, gravity): the pose's position,
/// acceleration, rotation (column by column), angular velocity and
/// acceleration, then gravity (a constant of the model, kept for the reverse).
template <class F, class... I> void for_each_input_of(F&& f, I&... in) {
  node_layout::vec3(f, in.pose.position...);
  node_layout::vec3(f, in.pose.acceleration...);
  node_layout::mat3(f, in.pose.rotation...);
  node_layout::vec3(f, in.pose.angular_velocity...);
  node_layout::vec3(f, in.pose.angular_acceleration...);
  node_layout::vec3(f, in.gravity...);
}
/// Calls f(x) for every scalar body_inertial_wrench reads (for_each_input_of on one set).
template <class P, class V, class F> void for_each_input(P& pose, V& gravity, F&& f) {
  InputRefs<P, V> in{pose, gravity};
  for_each_input_of(f, in);
}
inline constexpr int kInputCount = 21 + 3;  ///< the pose, gravity

/// The output layout is a wrench's, as the legs' wrench node has it: the
/// force, then the moment.
using wrench_node_detail::for_each_output;
using wrench_node_detail::for_each_output_of;
using wrench_node_detail::kOutputCount;

}  // namespace body_wrench_node_detail
}  // namespace landergait
