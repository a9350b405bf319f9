#pragma once
// Walkers for a tape node's layout (autodiff/tape_scalar.hpp, Tape::node):
// a node lists its inputs and outputs as a fixed order of scalars, written
// once as a for_each_... over the model's structs. These call f on the same
// entry of several same-shaped structs at once (the Taped inputs, their
// values, the double primal, ...), so a node's wrapper copies field to
// field in one walk instead of through a flat array and a pointer table;
// and the few steps every node's wrapper and reverse take on such a walk.
// Every hand-written node's wiring is here (one header for all of them).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace node_layout {

/// f(x[i], y[i], ...) for i = 0, 1, 2 of same-sized 3-vectors x, y, ...
template <class F, class... V> void vec3(F&& f, V&... v) {
  for (int i = 0; i < 3; ++i) f(v[i]...);
}

/// f(x(r, c), y(r, c), ...) for every entry of 3x3 matrices, column by column.
template <class F, class... M> void mat3(F&& f, M&... m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) f(m(r, c)...);
}

/// A node wrapper's walk of its inputs (scalars with a value `a` and a tape
/// index, autodiff::Taped): each one's value goes to the node's values and
/// to the double primal, its index to the node's inputs.
struct InputRecorder {
  double* value;
  std::int32_t* input;
  std::int32_t last_index = -1;  ///< the largest index: < 0 when no input is on the tape
  template <class T> void operator()(const T& x, double& primal) {
    *value++ = x.a;
    *input++ = x.index;
    last_index = std::max(last_index, x.index);
    primal = x.a;
  }
  bool on_tape() const { return last_index >= 0; }
};

/// A node reverse's walk of its inputs: each one's value from the node's
/// values into the double primal, its adjoint zeroed.
struct PrimalReader {
  const double* value;
  void operator()(double& primal, double& adjoint) {
    primal = *value++;
    adjoint = 0.0;
  }
};

/// A node reverse's last walk of its inputs: each one's adjoint added at its
/// tape index (none for a constant, index -1).
struct AdjointAdder {
  const std::int32_t* input;
  double* adjoint;
  void operator()(double x) {
    const std::int32_t at = *input++;
    if (at >= 0) adjoint[at] += x;
  }
};

/// The tape indices of a node's outputs in their walk's order: first,
/// first + 1, ... once the node is made (start), else -1 (constants).
struct OutputIndices {
  std::int32_t index = -1, step = 0;
  void start(std::int32_t first) {
    index = first;
    step = 1;
  }
  std::int32_t next() {
    const std::int32_t i = index;
    index += step;
    return i;
  }
};

/// A node wrapper's arrays for Tape::node: its N inputs' values and tape
/// indices (a node that keeps only its inputs), filled by an input walk
/// with recorder(), and the node's making once they are filled. The
/// recorder is a temporary of the walk, not a member (as a member, pointing
/// into the arrays beside it, GCC 12 copied the arrays into the tape by a
/// memmove call each); make() reads the indices instead of the recorder's
/// last_index (on_tape(): one vectorised pass, not a compare per input).
template <std::size_t N> struct NodeInputs {
  std::array<double, N> values;
  std::array<std::int32_t, N> inputs;
  InputRecorder recorder() { return InputRecorder{values.data(), inputs.data()}; }
  /// Whether any input is on the tape (an index >= 0), after the walk: the
  /// indices ANDed keep the sign bit only if every one is negative (a
  /// constant); one instruction a step in SSE2, which has no 32-bit max.
  bool on_tape() const {
    std::int32_t all = -1;
    for (const std::int32_t i : inputs) all &= i;
    return all >= 0;
  }
  /// The node's output indices: the node made on the active tape when any
  /// input is on it, else none (constant outputs).
  OutputIndices make(autodiff::Tape::NodeReverse reverse, const void* context, int output_count) const {
    OutputIndices index;
    if (on_tape())
      index.start(autodiff::Tape::active()->node(reverse, context, values.data(), values.size(), inputs.data(),
                                                 inputs.size(), output_count));
    return index;
  }
};

/// A node wrapper's walk of the double forward's result and its Taped
/// outputs together: each output its value at the next output index.
struct OutputWriter {
  OutputIndices index;
  template <class T> void operator()(double x, T& to) { to = T(x, index.next()); }
};

/// A node reverse's walk of its outputs' adjoints: each scalar the next of
/// the tape's `output_adjoint` (in the output walk's order).
struct ValueReader {
  const double* value;
  void operator()(double& x) { x = *value++; }
};

/// A thread's scratch T number `which` (0, 1: a node's double primal and its
/// inputs' adjoints), made once per thread instead of per call: the nodes'
/// double structs (a LegKinematics, a LegSample) are large and set their
/// members' defaults when made. A walk sets what a call reads; nothing is
/// kept from one call to the next (a node's forward and reverse share 0).
template <class T> T& thread_scratch(int which) {
  thread_local T s[2];
  return s[which];
}

}  // namespace node_layout
}  // namespace landergait
