// One stance leg's drive Jacobian, on a recorded pass, as a single tape node
// (dynamics/drive_jacobian_node.hpp): the forward is
// foot_force_drive_jacobian<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/drive_jacobian_node.hpp"

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using drive_jacobian_node_detail::kInputCount;
using drive_jacobian_node_detail::kOutputCount;

/// A thread's kinematics and base rotation for the double forward and the
/// reverse: only the entries foot_force_drive_jacobian reads are set, and
/// only those read.
struct Primal {
  LegKinematics<double> k;
  Mat3 rotation;
};
Primal& scratch(int which) {
  thread_local Primal p[2];
  return p[which];
}
void unpack(const double* values, Primal& p) {
  int i = 0;
  drive_jacobian_node_detail::for_each_input(p.k, p.rotation, [&](double& x) { x = values[i++]; });
}

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  Primal& p = scratch(0);
  Primal& bar = scratch(1);
  unpack(values, p);
  drive_jacobian_node_detail::for_each_input(bar.k, bar.rotation, [](double& x) { x = 0.0; });
  Mat3 J_bar;
  int o = 0;
  drive_jacobian_node_detail::for_each_output(J_bar, [&](double& x) { x = output_adjoint[o++]; });
  foot_force_drive_jacobian_reverse(p.k, p.rotation, J_bar, bar.k, bar.rotation);
  int i = 0;
  drive_jacobian_node_detail::for_each_input(bar.k, bar.rotation, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

Mat3T<Taped> foot_force_drive_jacobian(const LegModel& leg, const LegKinematics<Taped>& k, const Mat3T<Taped>& rotation) {
  std::array<double, kInputCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  drive_jacobian_node_detail::for_each_input(k, rotation, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  Primal& p = scratch(0);
  unpack(values.data(), p);
  const Mat3 J = landergait::detail::foot_force_drive_jacobian(leg, p.k, p.rotation);
  int first = -1;  // no input on the tape: a constant J
  if (on_tape)
    first = Tape::active()->node(&reverse, nullptr, values.data(), values.size(), inputs.data(), inputs.size(), kOutputCount);
  Mat3T<Taped> out;
  int o = 0;
  drive_jacobian_node_detail::for_each_output(out, [&](Taped& x) {
    const double v = J(o % 3, o / 3);  // the output layout is column by column
    x = first < 0 ? Taped(v) : Taped(v, first + o);
    ++o;
  });
  return out;
}

}  // namespace autodiff
}  // namespace landergait
