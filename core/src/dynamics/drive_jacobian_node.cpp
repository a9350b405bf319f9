// One stance leg's drive Jacobian, on a recorded pass, as a single tape node
// (dynamics/drive_jacobian_node.hpp): the forward is
// foot_force_drive_jacobian<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/drive_jacobian_node.hpp"

#include "landergait/autodiff/node_wiring.hpp"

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
  template <class F> void visit(F&& f) { drive_jacobian_node_detail::for_each_input(k, rotation, f); }
};

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const NodeReverseScratch<Primal> scratch(values);
  Primal& p = scratch.primal;
  Primal& bar = scratch.bar;
  Mat3 J_bar;
  unpack_node_values(output_adjoint, [&](auto&& f) { drive_jacobian_node_detail::for_each_output(J_bar, f); });
  foot_force_drive_jacobian_reverse(p.k, p.rotation, J_bar, bar.k, bar.rotation);
  scatter_input_adjoints(inputs, adjoint, [&](auto&& f) { bar.visit(f); });
}

}  // namespace

Mat3T<Taped> foot_force_drive_jacobian(const LegModel& leg, const LegKinematics<Taped>& k, const Mat3T<Taped>& rotation) {
  const NodeInputs<kInputCount> in([&](auto&& f) { drive_jacobian_node_detail::for_each_input(k, rotation, f); });
  Primal& p = node_scratch<Primal>(0);
  unpack_node_values(in.values.data(), [&](auto&& f) { p.visit(f); });
  Mat3 J = landergait::detail::foot_force_drive_jacobian(leg, p.k, p.rotation);
  Mat3T<Taped> out;
  set_node_outputs<kOutputCount>(in.record(&reverse, nullptr, kOutputCount),
                                 [&](auto&& f) { drive_jacobian_node_detail::for_each_output(J, f); },
                                 [&](auto&& f) { drive_jacobian_node_detail::for_each_output(out, f); });
  return out;
}

}  // namespace autodiff
}  // namespace landergait
