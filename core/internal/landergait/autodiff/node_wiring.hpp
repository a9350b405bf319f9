#pragma once
// The wiring every hand-written tape node shares (Tape::node): gather its
// Taped inputs' values and tape indices in the node's input layout, record
// it when any input is on the tape, set its Taped outputs from the double
// forward, and in the reverse scatter the inputs' adjoints back. A layout is
// a visitor: `visit(f)` calls f(x) for each scalar in a fixed order.
#include <array>
#include <cstdint>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {

/// A thread's two scratch copies of a node's primal (0: the inputs' values,
/// 1: their adjoints), for its double forward and its reverse.
template <class Primal> Primal& node_scratch(int which) {
  thread_local Primal p[2];
  return p[which];
}

/// In a node's reverse: its primal from the node's kept values (scratch 0)
/// and its inputs' adjoints zeroed (scratch 1); Primal::visit(f) is the
/// node's input layout.
template <class Primal> struct NodeReverseScratch {
  Primal& primal = node_scratch<Primal>(0);
  Primal& bar = node_scratch<Primal>(1);
  explicit NodeReverseScratch(const double* values) {
    int i = 0;
    primal.visit([&](double& x) { x = values[i++]; });
    bar.visit([](double& x) { x = 0.0; });
  }
};

/// The values and tape indices of a node's N inputs.
template <std::size_t N> struct NodeInputs {
  std::array<double, N> values;
  std::array<std::int32_t, N> inputs;
  bool on_tape = false;  ///< false: every input is a constant, the outputs are too
  template <class Visit> explicit NodeInputs(Visit&& visit_inputs) {
    std::size_t i = 0;
    visit_inputs([&](const Taped& x) {
      values[i] = x.a;
      inputs[i++] = x.index;
      on_tape = on_tape || !x.constant();
    });
  }
  /// The node's first output on the active tape, or -1 (nothing recorded) when no input is on it.
  int record(Tape::NodeReverse reverse, const void* context, int output_count) const {
    if (!on_tape) return -1;
    return Tape::active()->node(reverse, context, values.data(), values.size(), inputs.data(), inputs.size(), output_count);
  }
};

/// Sets a node's N Taped outputs (visit_taped) to the double forward's
/// (visit_double, the same layout): outputs first, first + 1, ... of the
/// tape, or constants if first < 0.
template <std::size_t N, class VisitDouble, class VisitTaped>
void set_node_outputs(int first, VisitDouble&& visit_double, VisitTaped&& visit_taped) {
  std::array<double, N> from;
  std::size_t n = 0;
  visit_double([&](const double& y) { from[n++] = y; });
  int o = 0;
  visit_taped([&](Taped& y) {
    const double v = from[static_cast<std::size_t>(o)];
    y = first < 0 ? Taped(v) : Taped(v, first + o);
    ++o;
  });
}

/// In a node's reverse: adds the inputs' adjoints (visit, the input layout)
/// to `adjoint` where their statements are (constants have none).
template <class Visit> void scatter_input_adjoints(const std::int32_t* inputs, double* adjoint, Visit&& visit) {
  int i = 0;
  visit([&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

/// Fills the scalars a layout visits from a node's kept values.
template <class Visit> void unpack_node_values(const double* values, Visit&& visit) {
  int i = 0;
  visit([&](double& x) { x = values[i++]; });
}

}  // namespace autodiff
}  // namespace landergait
