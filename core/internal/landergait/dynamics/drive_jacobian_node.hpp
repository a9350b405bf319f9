#pragma once
// One stance leg's drive Jacobian J_i (detail::foot_force_drive_jacobian,
// foot_force_distribution.hpp) as a single node of a recorded pass
// (autodiff/tape_scalar.hpp, Tape::node): the forward runs
// foot_force_drive_jacobian<double> on the inputs' values, the reverse below
// is its hand-written vector-Jacobian product with respect to every input it
// reads: the main strut's Hooke axes, end point and axis, the auxiliary
// struts' axes, the ball centres (O0) and the base rotation (entries
// independent). Templated on the scalar, branch-free, allocation-free.
// docs/dynamics.md, "The drive Jacobian and the foot forces' load as tape
// nodes".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"

namespace landergait {
namespace drive_jacobian_node_detail {

/// References to foot_force_drive_jacobian's inputs (or to same-shaped
/// structs: their values, their adjoints), as for_each_input_of walks them.
template <class K, class R> struct InputRefs {
  K& k;
  R& rotation;
};

/// Calls f(x, y, ...) for every scalar foot_force_drive_jacobian reads, in a
/// fixed order (the node's input layout), on the same entry of each of the
/// same-shaped inputs in (members k, rotation). A strut's axis is its
/// rotation's first column.
template <class F, class... I> void for_each_input_of(F&& f, I&... in) {
  node_layout::vec3(f, in.k.struts[kMain].axis_b...);
  node_layout::vec3(f, in.k.struts[kMain].axis_a...);
  node_layout::vec3(f, in.k.struts[kMain].tip...);
  for (std::size_t j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) f(in.k.struts[j].rotation(i, 0)...);
  node_layout::vec3(f, in.k.ball[0]...);
  node_layout::vec3(f, in.k.ball[1]...);
  node_layout::mat3(f, in.rotation...);
}
/// Calls f(x) for every scalar foot_force_drive_jacobian reads (for_each_input_of on one set).
template <class K, class R, class F> void for_each_input(K& k, R& rotation, F&& f) {
  InputRefs<K, R> in{k, rotation};
  for_each_input_of(f, in);
}
inline constexpr int kInputCount = 9 + 9 + 6 + 9;

/// Calls f(x, y, ...) for J's entries, column by column, on the same entry of
/// each of the matrices J: the node's output layout.
template <class F, class... M> void for_each_output_of(F&& f, M&... J) { node_layout::mat3(f, J...); }
/// Calls f(x) for J's entries (for_each_output_of on one).
template <class M, class F> void for_each_output(M& J, F&& f) { for_each_output_of(f, J); }
inline constexpr int kOutputCount = 9;

}  // namespace drive_jacobian_node_detail

/// The adjoints of foot_force_drive_jacobian's inputs (k_bar, rotation_bar,
/// added to at the entries drive_jacobian_node_detail::for_each_input lists)
/// from the adjoint J_bar of J, at the primal (k, rotation). Forward per
/// column c, with F the c-th row of `rotation`: y = (F . pb, F . pa), pb = z_b
/// x tip, pa = z_a x tip; l = M^-1 y; J(0, c) = -x_0 . F, J(a + 1, c) = -l_a
/// |x_a|^2; M = [(z_b x s_1) . x_1, (z_b x s_2) . x_2; (z_a x s_1) . x_1,
/// (z_a x s_2) . x_2] (s ball centres, x auxiliary axes). Reverse: y_bar =
/// M^-T l_bar, M_bar -= y_bar l^T; a triple product (u x v) . x gives u its
/// (v x x), v its (x x u), x its (u x v).
template <class S>
void foot_force_drive_jacobian_reverse(const LegKinematics<S>& k, const Mat3T<S>& rotation, const Mat3T<S>& J_bar,
                                       LegKinematics<S>& k_bar, Mat3T<S>& rotation_bar) {
  const StrutState<S>& s = k.struts[kMain];
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  const std::array<Vec3T<S>, 2> along{{k.struts[1].rotation.col(0), k.struts[2].rotation.col(0)}};
  const detail::Solve2x2<S> M(zb.cross(k.ball[0]).dot(along[0]), zb.cross(k.ball[1]).dot(along[1]), za.cross(k.ball[0]).dot(along[0]),
                      za.cross(k.ball[1]).dot(along[1]));
  const Vec3T<S> pb = zb.cross(s.tip), pa = za.cross(s.tip);
  const Vec3T<S> axis = s.rotation.col(0);
  const std::array<S, 2> length2{{along[0].squaredNorm(), along[1].squaredNorm()}};

  Vec3T<S> pb_bar = Vec3T<S>::Zero(), pa_bar = Vec3T<S>::Zero(), axis_bar = Vec3T<S>::Zero();
  std::array<S, 2> length2_bar{{S(0), S(0)}};
  S m11_bar(0), m12_bar(0), m21_bar(0), m22_bar(0);
  for (int c = 0; c < 3; ++c) {
    const Vec3T<S> foot(rotation.row(c).transpose());
    const std::array<S, 2> l = M.solve(foot.dot(pb), foot.dot(pa));
    // J(0, c) = -axis . F; J(a + 1, c) = -l_a |x_a|^2
    const S j0 = J_bar(0, c);
    axis_bar -= j0 * foot;
    Vec3T<S> foot_bar = -j0 * axis;
    std::array<S, 2> l_bar;
    for (std::size_t a = 0; a < 2; ++a) {
      const S ja = J_bar(static_cast<Eigen::Index>(a) + 1, c);
      l_bar[a] = -ja * length2[a];
      length2_bar[a] -= ja * l[a];
    }
    // l = M^-1 y
    const std::array<S, 2> y_bar = M.solve_transposed(l_bar[0], l_bar[1]);
    m11_bar -= y_bar[0] * l[0];
    m12_bar -= y_bar[0] * l[1];
    m21_bar -= y_bar[1] * l[0];
    m22_bar -= y_bar[1] * l[1];
    // y = (F . pb, F . pa)
    foot_bar += y_bar[0] * pb + y_bar[1] * pa;
    pb_bar += y_bar[0] * foot;
    pa_bar += y_bar[1] * foot;
    rotation_bar.row(c) += foot_bar.transpose();
  }
  StrutState<S>& sb = k_bar.struts[kMain];
  // pb = z_b x tip, pa = z_a x tip
  sb.axis_b += s.tip.cross(pb_bar);
  sb.axis_a += s.tip.cross(pa_bar);
  sb.tip += pb_bar.cross(zb) + pa_bar.cross(za);
  sb.rotation.col(0) += axis_bar;
  // |x_a|^2 and M's triple products (z x s_a) . x_a
  std::array<Vec3T<S>, 2> along_bar{{S(2) * length2_bar[0] * along[0], S(2) * length2_bar[1] * along[1]}};
  const std::array<std::array<S, 2>, 2> m_bar{{{{m11_bar, m12_bar}}, {{m21_bar, m22_bar}}}};
  const std::array<const Vec3T<S>*, 2> axes{{&zb, &za}};
  const std::array<Vec3T<S>*, 2> axes_bar{{&sb.axis_b, &sb.axis_a}};
  for (std::size_t row = 0; row < 2; ++row)
    for (std::size_t a = 0; a < 2; ++a) {
      const Vec3T<S>& z = *axes[row];
      const S& mb = m_bar[row][a];
      *axes_bar[row] += mb * k.ball[a].cross(along[a]);
      k_bar.ball[a] += mb * along[a].cross(z);
      along_bar[a] += mb * z.cross(k.ball[a]);
    }
  for (std::size_t a = 0; a < 2; ++a) k_bar.struts[a + 1].rotation.col(0) += along_bar[a];
}

}  // namespace landergait
