#pragma once
// What one leg puts on the body (leg_wrench_on_body, lander_dynamics.hpp) as
// a single node of a recorded pass (autodiff/tape_scalar.hpp, Tape::node):
// the forward runs leg_wrench_on_body<double> on the inputs' values, the
// reverse below is its hand-written vector-Jacobian product with respect to
// every input it reads: the leg's base frame (rotation entries independent,
// origin) and the three base joints' forces and moments. Templated on the
// scalar, branch-free, allocation-free. docs/dynamics.md, "The legs'
// reactions on the body as a tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {
namespace wrench_node_detail {

/// References to leg_wrench_on_body's inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them.
template <class B, class D> struct InputRefs {
  B& base;
  D& d;
};

/// Calls f(x, y, ...) for every scalar leg_wrench_on_body reads, in a fixed
/// order (the node's input layout), on the same entry of each of the
/// same-shaped inputs p (members base, d: the Taped inputs, their values,
/// their adjoints).
template <class F, class... P> void for_each_input_of(F&& f, P&... p) {
  node_layout::mat3(f, p.base.rotation...);
  node_layout::vec3(f, p.base.origin...);
  for (std::size_t j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      f(p.d.base_force[j][i]...);
      f(p.d.base_moment[j][i]...);
    }
}
/// Calls f(x) for every scalar leg_wrench_on_body reads (for_each_input_of on one set).
template <class B, class D, class F> void for_each_input(B& base, D& d, F&& f) {
  InputRefs<B, D> p{base, d};
  for_each_input_of(f, p);
}
inline constexpr int kInputCount = 9 + 3 + 18;

/// Calls f(x, y, ...) for the wrenches' forces, then their moments.
template <class F, class... W> void for_each_output_of(F&& f, W&... w) {
  node_layout::vec3(f, w.force...);
  node_layout::vec3(f, w.moment...);
}
/// Calls f(x) for the wrench's force, then its moment.
template <class W, class F> void for_each_output(W& w, F&& f) { for_each_output_of(f, w); }
inline constexpr int kOutputCount = 6;

}  // namespace wrench_node_detail

/// The adjoints of leg_wrench_on_body's inputs (base_bar, d_bar, added to,
/// at the entries wrench_node_detail::for_each_input lists) from the
/// adjoint `seed` of the wrench, at the primal (base, d).
template <class S>
void leg_wrench_reverse(const LegModel& leg, const LegBase<S>& base, const LegDynamics<S>& d, const Wrench<S>& seed,
                        LegBase<S>& base_bar, LegDynamics<S>& d_bar) {
  const Mat3T<S>& R = base.rotation;
  const Vec3T<S>& Fb = seed.force;
  const Vec3T<S>& Mb = seed.moment;
  for (std::size_t j = 0; j < 3; ++j) {
    const Vec3T<S> h = leg.hooke[j].position.template cast<S>();
    const Vec3T<S> U = base.origin + R * h;
    const Vec3T<S> F = R * d.base_force[j];
    // moment -= R n_j + U x F: Mb . (U x F) = U . (F x Mb) = F . (Mb x U)
    base_bar.rotation -= Mb * d.base_moment[j].transpose();
    d_bar.base_moment[j] -= R.transpose() * Mb;
    const Vec3T<S> U_bar = -F.cross(Mb);
    // force -= F
    const Vec3T<S> F_bar = -Fb - Mb.cross(U);
    // F = R f_j, U = origin + R h
    base_bar.rotation += F_bar * d.base_force[j].transpose() + U_bar * h.transpose();
    d_bar.base_force[j] += R.transpose() * F_bar;
    base_bar.origin += U_bar;
  }
}

}  // namespace landergait
