#pragma once
// Walkers for a tape node's layout (autodiff/tape_scalar.hpp, Tape::node):
// a node lists its inputs and outputs as a fixed order of scalars, written
// once as a for_each_... over the model's structs. These call f on the same
// entry of several same-shaped structs at once (the Taped inputs, their
// values, the double primal, ...), so a node's wrapper copies field to
// field in one walk instead of through a flat array and a pointer table;
// and the few steps every node's wrapper and reverse take on such a walk.
#include <algorithm>
#include <cstdint>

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

}  // namespace node_layout
}  // namespace landergait
