// One stance leg's drive Jacobian, on a recorded pass, as a single tape node
// (dynamics/drive_jacobian_node.hpp): the forward is
// foot_force_drive_jacobian<double> on the inputs' values, the reverse its
// hand-written vector-Jacobian product from the kept inputs.
#include "landergait/dynamics/drive_jacobian_node.hpp"

namespace landergait {
namespace autodiff {
namespace {

using drive_jacobian_node_detail::kInputCount;
using drive_jacobian_node_detail::kOutputCount;

/// A thread's kinematics and base rotation for the double forward and the
/// reverse (the members for_each_input_of walks): only the entries
/// foot_force_drive_jacobian reads are set, and only those read.
struct Primal {
  LegKinematics<double> k;
  Mat3 rotation;
};

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  Primal& p = node_layout::thread_scratch<Primal>(0);
  Primal& bar = node_layout::thread_scratch<Primal>(1);
  drive_jacobian_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);
  Mat3 J_bar;
  drive_jacobian_node_detail::for_each_output(J_bar, node_layout::ValueReader{output_adjoint});
  foot_force_drive_jacobian_reverse(p.k, p.rotation, J_bar, bar.k, bar.rotation);
  drive_jacobian_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

Mat3T<Taped> foot_force_drive_jacobian(const LegModel& leg, const LegKinematics<Taped>& k, const Mat3T<Taped>& rotation) {
  const drive_jacobian_node_detail::InputRefs<const LegKinematics<Taped>, const Mat3T<Taped>> taped{k, rotation};
  node_layout::NodeInputs<kInputCount> in;
  Primal& p = node_layout::thread_scratch<Primal>(0);
  drive_jacobian_node_detail::for_each_input_of(in.recorder(), taped, p);
  const Mat3 J = landergait::detail::foot_force_drive_jacobian(leg, p.k, p.rotation);
  Mat3T<Taped> out;
  drive_jacobian_node_detail::for_each_output_of(node_layout::OutputWriter{in.make(&reverse, nullptr, kOutputCount)}, J,
                                                 out);
  return out;
}

}  // namespace autodiff
}  // namespace landergait
