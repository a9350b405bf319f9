#pragma once
// The layout of one quintic segment's state at a time (quintic_segment_state,
// trajectory/quintic_spline.hpp) as a single node of a recorded pass
// (core/src/trajectory/spline_sample_node.cpp): the scalars it reads and
// makes, in the node's fixed order, walked by the node's wrapper, its
// reverse and its tests. docs/gait.md, "The swing foot's sample as nodes".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/trajectory/quintic_spline.hpp"

namespace landergait {
namespace spline_sample_node_detail {

/// References to quintic_column_state's inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them: a
/// segment's six normalised coefficients (a 6-vector or a spline's column),
/// its knot times and the time.
template <class C, class T> struct InputRefs {
  C& coefficients;
  T& t_begin;
  T& t_end;
  T& t;
};

/// Calls f(x, y, ...) for every scalar quintic_column_state reads, in a fixed
/// order (the node's input layout), on the same entry of each of the
/// same-shaped inputs in: a_0..a_5, then t_begin, t_end, t.
template <class F, class... I> void for_each_input_of(F&& f, I&... in) {
  for (Eigen::Index j = 0; j < 6; ++j) f(in.coefficients(j)...);
  f(in.t_begin...);
  f(in.t_end...);
  f(in.t...);
}
/// Calls f(x) for every scalar quintic_column_state reads (for_each_input_of on one set).
template <class C, class T, class F> void for_each_input(C& coefficients, T& t_begin, T& t_end, T& t, F&& f) {
  InputRefs<C, T> in{coefficients, t_begin, t_end, t};
  for_each_input_of(f, in);
}
inline constexpr int kInputCount = 6 + 3;

/// Calls f(x, y, ...) for the states' position, velocity, acceleration and
/// jerk (the d-th output is the d-th derivative): the node's output layout.
template <class F, class... Q> void for_each_output_of(F&& f, Q&... state) {
  f(state.position...);
  f(state.velocity...);
  f(state.acceleration...);
  f(state.jerk...);
}
/// Calls f(x) for the state's position, velocity, acceleration and jerk.
template <class Q, class F> void for_each_output(Q& state, F&& f) { for_each_output_of(f, state); }
inline constexpr int kOutputCount = 4;

}  // namespace spline_sample_node_detail
}  // namespace landergait
