#pragma once
// One stance leg's load by its foot force (add_foot_force_to_leg,
// foot_force_distribution.hpp) as a single node of a recorded pass
// (autodiff/tape_scalar.hpp, Tape::node): the forward runs
// add_foot_force_to_leg<double> on the inputs' values, the reverse below is
// its hand-written vector-Jacobian product with respect to every input it
// reads: the unloaded drive forces f0, the drive Jacobian J, the foot force
// F (W), the base rotation (entries independent), the auxiliary struts' axes
// and the unloaded prismatic forces. Templated on the scalar, branch-free,
// allocation-free. docs/dynamics.md, "The drive Jacobian and the foot
// forces' load as tape nodes".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"

namespace landergait {
namespace foot_load_node_detail {

/// References to add_foot_force_to_leg's inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them.
template <class V, class M, class L> struct InputRefs {
  V& f0;
  M& J;
  V& force;
  M& rotation;
  L& leg;
};

/// Calls f(x, y, ...) for every scalar add_foot_force_to_leg reads, in a
/// fixed order (the node's input layout), on the same entry of each of the
/// same-shaped inputs in (members f0, J, force, rotation, leg). A strut's
/// axis is its rotation's first column.
template <class F, class... I> void for_each_input_of(F&& f, I&... in) {
  node_layout::vec3(f, in.f0...);
  node_layout::mat3(f, in.J...);
  node_layout::vec3(f, in.force...);
  node_layout::mat3(f, in.rotation...);
  for (std::size_t j = 1; j < 3; ++j)
    for (int i = 0; i < 3; ++i) f(in.leg.kinematics.struts[j].rotation(i, 0)...);
  for (std::size_t j = 0; j < 3; ++j) node_layout::vec3(f, in.leg.dynamics.prismatic_force[j]...);
}
/// Calls f(x) for every scalar add_foot_force_to_leg reads (for_each_input_of on one set).
template <class V, class M, class L, class F> void for_each_input(V& f0, M& J, V& force, M& rotation, L& leg, F&& f) {
  InputRefs<V, M, L> in{f0, J, force, rotation, leg};
  for_each_input_of(f, in);
}
inline constexpr int kInputCount = 3 + 9 + 3 + 9 + 6 + 9;

/// Calls f(x, y, ...) for the foot force in O0, the drive forces and the
/// prismatic forces, on the same entry of each of the LegDynamics d: the
/// node's output layout.
template <class F, class... D> void for_each_output_of(F&& f, D&... d) {
  node_layout::vec3(f, d.foot_force...);
  for (std::size_t j = 0; j < 3; ++j) f(d.drive_force[j]...);
  for (std::size_t j = 0; j < 3; ++j) node_layout::vec3(f, d.prismatic_force[j]...);
}
/// Calls f(x) for every output (for_each_output_of on one LegDynamics).
template <class D, class F> void for_each_output(D& d, F&& f) { for_each_output_of(f, d); }
inline constexpr int kOutputCount = 3 + 3 + 9;

}  // namespace foot_load_node_detail

/// The adjoints of add_foot_force_to_leg's inputs (f0_bar, J_bar, force_bar,
/// rotation_bar, leg_bar's auxiliary axes and prismatic forces, added to)
/// from the adjoints `out_bar` of its outputs (foot_force, drive_force,
/// prismatic_force), at the primal inputs. Forward: n = R^T F, c = J F,
/// f = f0 + c, P_0 -= n, P_j += c_j x_j (j = 1, 2).
template <class S>
void add_foot_force_to_leg_reverse(const Mat3T<S>& J, const Vec3T<S>& force, const Mat3T<S>& rotation, const LegSample<S>& leg,
                                   const LegDynamics<S>& out_bar, Vec3T<S>& f0_bar, Mat3T<S>& J_bar, Vec3T<S>& force_bar,
                                   Mat3T<S>& rotation_bar, LegSample<S>& leg_bar) {
  const Vec3T<S> change = J * force;
  Vec3T<S> change_bar;
  for (std::size_t j = 0; j < 3; ++j) change_bar(static_cast<Eigen::Index>(j)) = out_bar.drive_force[j];
  f0_bar += change_bar;
  for (std::size_t j = 0; j < 3; ++j) leg_bar.dynamics.prismatic_force[j] += out_bar.prismatic_force[j];
  for (std::size_t j = 1; j < 3; ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    change_bar(e) += leg.kinematics.struts[j].rotation.col(0).dot(out_bar.prismatic_force[j]);
    leg_bar.kinematics.struts[j].rotation.col(0) += change(e) * out_bar.prismatic_force[j];
  }
  const Vec3T<S> foot_force_bar = out_bar.foot_force - out_bar.prismatic_force[0];
  J_bar += change_bar * force.transpose();
  rotation_bar += force * foot_force_bar.transpose();
  force_bar += J.transpose() * change_bar + rotation * foot_force_bar;
}

}  // namespace landergait
