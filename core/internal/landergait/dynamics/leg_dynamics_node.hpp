#pragma once
// One leg's Newton-Euler (solve_leg_dynamics, leg_dynamics.hpp) as a single
// node of a recorded pass (autodiff/tape_scalar.hpp, Tape::node): the
// forward runs solve_leg_dynamics<double> on the inputs' values, and the
// reverse below is the hand-written vector-Jacobian product of the outputs
// a recorded pass reads later (the drive and prismatic forces: the energy
// terms, the foot load; the base joints' forces and moments: the leg's
// wrench on the body) with respect to every input solve_leg_dynamics reads:
// each strut's state (frames, axes, rates, end-point motion), the ball
// centres, the base motion (angular velocity and acceleration, origin
// velocity and acceleration, gravity in O0) and the foot force. The node
// makes only those outputs (for_each_output_of): every other LegDynamics
// field (body motions and frames, inertial wrenches, prismatic moments,
// ball and Hooke joints' forces) is a quiet NaN with no tape index
// (for_each_unmade_of), so that a reader added later makes the energy NaN
// instead of getting a value without its derivative. Unlike
// leg_dynamics_adjoint.hpp (the swing kernel's reverse, base at rest,
// rotation adjoints as rotation vectors), it takes every matrix entry as an
// independent input, so its result is the tape's own adjoint of
// solve_leg_dynamics<Taped>, entry by entry, for a moving base.
// It recomputes the forward's ball solves with the same helpers
// (auxiliary_ball_solve, main_ball_solve) and
// reverses the stages: joint-force recursion -> main 2x2 solve -> auxiliary
// 2x2 solves -> inertial wrenches, where a strut's fixed and sliding parts
// share their frame's rates (one reverse of them for both) and a Hooke
// joint's cross and its strut's fixed part share their origin's
// acceleration (one reverse of it for both). The wrenches' reverse reads the
// kept inertial forces and recomputes no acceleration.
// Templated on the scalar,
// branch-free on values, allocation-free. Derivation: docs/dynamics.md,
// "The reverse of one leg's Newton-Euler".
#include <array>

#include "landergait/autodiff/node_layout.hpp"
#include "landergait/dynamics/leg_dynamics.hpp"

namespace landergait {
namespace node_detail {

/// References to solve_leg_dynamics' inputs (or to same-shaped structs:
/// their values, their adjoints), as for_each_input_of walks them.
template <class K, class B, class V> struct InputRefs {
  K& k;
  B& base;
  V& foot;
};

/// Calls f(x, y, ...) for every scalar that solve_leg_dynamics reads, in a
/// fixed order (the node's input layout), on the same entry of each of the
/// same-shaped inputs p (members k, base, foot: the Taped inputs, their
/// values, their adjoints).
template <class F, class... P> void for_each_input_of(F&& f, P&... p) {
  using node_layout::mat3;
  using node_layout::vec3;
  for (std::size_t j = 0; j < 3; ++j) {
    mat3(f, p.k.struts[j].rotation...);
    mat3(f, p.k.struts[j].cross_rotation...);
    vec3(f, p.k.struts[j].axis_a...);
    vec3(f, p.k.struts[j].axis_b...);
    vec3(f, p.k.struts[j].omega...);
    vec3(f, p.k.struts[j].alpha...);
    vec3(f, p.k.struts[j].tip...);
    vec3(f, p.k.struts[j].tip_velocity...);
    vec3(f, p.k.struts[j].tip_acceleration...);
    f(p.k.struts[j].rate_a...);
    f(p.k.struts[j].acc_a...);
  }
  for (std::size_t b = 0; b < 2; ++b) vec3(f, p.k.ball[b]...);
  vec3(f, p.base.angular_velocity...);
  vec3(f, p.base.angular_acceleration...);
  vec3(f, p.base.velocity...);
  vec3(f, p.base.acceleration...);
  vec3(f, p.base.gravity...);
  vec3(f, p.foot...);
}
/// Calls f(x) for every scalar that solve_leg_dynamics reads (for_each_input_of on one set).
template <class K, class B, class V, class F> void for_each_input(K& k, B& base, V& foot_force, F&& f) {
  InputRefs<K, B, V> p{k, base, foot_force};
  for_each_input_of(f, p);
}
inline constexpr int kInputCount = 3 * 41 + 6 + 15 + 3;

/// Calls f(x, y, ...) for every output the node makes, on the same entry of
/// each of the LegDynamics d: what a recorded pass reads of a leg's
/// Newton-Euler (the drive and prismatic forces: sample_terms,
/// add_foot_force_to_leg; the base joints' forces and moments:
/// leg_wrench_on_body). The foot force is a copy of the input.
template <class F, class... D> void for_each_output_of(F&& f, D&... d) {
  using node_layout::vec3;
  for (std::size_t j = 0; j < 3; ++j) f(d.drive_force[j]...);
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.prismatic_force[j]...);
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.base_force[j]...);
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.base_moment[j]...);
}
/// Calls f(x) for every output the node makes (for_each_output_of on one LegDynamics).
template <class D, class F> void for_each_output(D& d, F&& f) { for_each_output_of(f, d); }
inline constexpr int kOutputCount = 3 + 3 * 9;

/// Calls f(x, y, ...) for every LegDynamics scalar the node does not make
/// (a quiet NaN with no tape index on a recorded pass): the bodies' frames
/// and motions, the inertial wrenches, the prismatic moments, the ball and
/// Hooke joints' forces and moments. With for_each_output_of, the foot force
/// and the conditioning, every scalar of a LegDynamics.
template <class F, class... D> void for_each_unmade_of(F&& f, D&... d) {
  using node_layout::mat3;
  using node_layout::vec3;
  for (std::size_t b = 0; b < kBodyCount; ++b) {
    mat3(f, d.bodies[b].rotation...);
    vec3(f, d.bodies[b].com...);
    vec3(f, d.bodies[b].com_velocity...);
    vec3(f, d.bodies[b].com_acceleration...);
    vec3(f, d.bodies[b].angular_velocity...);
    vec3(f, d.bodies[b].angular_acceleration...);
  }
  for (std::size_t b = 0; b < kBodyCount; ++b) {
    vec3(f, d.inertial[b].force...);
    vec3(f, d.inertial[b].moment...);
  }
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.prismatic_moment[j]...);
  for (std::size_t b = 0; b < 2; ++b) vec3(f, d.ball_force[b]...);
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.hooke_force[j]...);
  for (std::size_t j = 0; j < 3; ++j) vec3(f, d.hooke_moment[j]...);
}
/// Calls f(x) for every LegDynamics scalar the node does not make (for_each_unmade_of on one).
template <class D, class F> void for_each_unmade(D& d, F&& f) { for_each_unmade_of(f, d); }

/// A frame's absolute rates, shared by the bodies on it (a Hooke joint's
/// cross; a strut's fixed and sliding parts): W = w0 + w, AL = al0 + al +
/// w0 x w in O0 and (wl, all) = R^T (W, AL) in the frame, as body_motion and
/// inertial_wrench compute them; and the adjoints the bodies' reverses add
/// to both (the bodies' rates are not outputs of the node).
template <class S> struct FrameRates {
  Vec3T<S> W, AL, wl, all;
  Vec3T<S> W_bar = Vec3T<S>::Zero(), AL_bar = Vec3T<S>::Zero();
  Vec3T<S> wl_bar = Vec3T<S>::Zero(), all_bar = Vec3T<S>::Zero();
};
template <class S>
FrameRates<S> frame_rates(const BaseMotion<S>& base, const Mat3T<S>& R, const Vec3T<S>& w, const Vec3T<S>& al) {
  FrameRates<S> f;
  f.W = base.angular_velocity + w;
  f.AL = base.angular_acceleration + al + base.angular_velocity.cross(w);
  f.wl = R.transpose() * f.W;
  f.all = R.transpose() * f.AL;
  return f;
}

/// Reverse of frame_rates once every body on the frame has added its
/// adjoints to fr: adds to the frame's (R_bar, w_bar, al_bar) and the base's.
template <class S>
void frame_rates_reverse(const BaseMotion<S>& base, const Mat3T<S>& R, const Vec3T<S>& w, const FrameRates<S>& fr,
                         Mat3T<S>& R_bar, Vec3T<S>& w_bar, Vec3T<S>& al_bar, BaseMotion<S>& base_bar) {
  // wl = R^T W, all = R^T AL
  const Vec3T<S> W_bar = fr.W_bar + R * fr.wl_bar;
  const Vec3T<S> AL_bar = fr.AL_bar + R * fr.all_bar;
  R_bar += fr.W * fr.wl_bar.transpose() + fr.AL * fr.all_bar.transpose();
  // AL = al0 + al + w0 x w, W = w0 + w
  base_bar.angular_acceleration += AL_bar;
  al_bar += AL_bar;
  base_bar.angular_velocity += w.cross(AL_bar) + W_bar;
  w_bar += AL_bar.cross(base.angular_velocity) + W_bar;
}

/// Reverse of detail::inertial_wrench after detail::body_motion for one body
/// on a frame R with absolute rates fr (frame_rates) and origin o, written
/// with its centre of mass's absolute acceleration as the origin's plus the
/// frame's rigid part: a = A_o + AL x c + W x (W x c), c = R c_local (the
/// same as body_motion's sum, by the Jacobi identity; docs/dynamics.md, "The
/// reverse of one leg's Newton-Euler"). So a body's reverse recomputes no
/// acceleration: F = m (a - g) is the forward's (kept) inertial force.
/// Seeds: its inertial wrench's adjoints (F_bar, M_bar). Adds to the
/// adjoints of the frame (R_bar), of fr (W, AL, wl, all), of its origin's
/// absolute acceleration less gravity (A_bar: point_acceleration_reverse
/// takes it on, once for every body with that origin) and, for a body whose
/// origin moves (MovingOrigin: the sliding parts), of its origin (o_bar;
/// else untouched).
template <bool MovingOrigin, class S>
void body_reverse(const RigidBodyInertia& m, const Mat3T<S>& R, const Vec3T<S>& o, const Vec3T<S>& F, FrameRates<S>& fr,
                  const Vec3T<S>& F_bar_in, const Vec3T<S>& M_bar, Mat3T<S>& R_bar, Vec3T<S>& A_bar, Vec3T<S>& o_bar) {
  const Vec3T<S> cl = m.com.template cast<S>();
  const Mat3T<S> I = m.inertia.template cast<S>();
  const Vec3T<S> c = R * cl;
  const Vec3T<S> com = o + c;
  const Vec3T<S> Wc = fr.W.cross(c);
  const Vec3T<S> Iwl = I * fr.wl;
  const Vec3T<S> h = I * fr.all + fr.wl.cross(Iwl);
  // M = R h + com x F
  const Vec3T<S> F_bar = F_bar_in + M_bar.cross(com);
  const Vec3T<S> com_bar = F.cross(M_bar);
  R_bar += M_bar * h.transpose();
  const Vec3T<S> h_bar = R.transpose() * M_bar;
  // h = I all + wl x I wl
  fr.all_bar += I.transpose() * h_bar;
  fr.wl_bar += Iwl.cross(h_bar) + I.transpose() * Vec3T<S>(h_bar.cross(fr.wl));
  // F = m (a - g), a - g = (A_o - g) + AL x c + W x Wc, Wc = W x c
  const Vec3T<S> a_bar = S(m.mass) * F_bar;
  A_bar += a_bar;
  fr.AL_bar += c.cross(a_bar);
  const Vec3T<S> Wc_bar = a_bar.cross(fr.W);
  fr.W_bar += Wc.cross(a_bar) + c.cross(Wc_bar);
  // com = o + c, c = R c_local
  if constexpr (MovingOrigin) o_bar += com_bar;
  const Vec3T<S> c_bar = a_bar.cross(fr.AL) + Wc_bar.cross(fr.W) + com_bar;
  R_bar += c_bar * cl.transpose();
}

/// Reverse of a frame origin p's absolute acceleration less gravity, A - g
/// with A = a0 + al0 x p + w0 x (w0 x p) + 2 w0 x vp + ap (p, vp, ap relative
/// to O0, as absolute_point computes it), from its adjoint A_bar (what every
/// body on that origin added). A Hooke centre is at rest in O0 (Moving false:
/// vp = ap = 0 and p is a constant: p_bar, vp_bar, ap_bar stay untouched).
template <bool Moving, class S>
void point_acceleration_reverse(const BaseMotion<S>& base, const Vec3T<S>& p, const Vec3T<S>& vp, const Vec3T<S>& A_bar,
                                BaseMotion<S>& base_bar, Vec3T<S>& p_bar, Vec3T<S>& vp_bar, Vec3T<S>& ap_bar) {
  const Vec3T<S>& w0 = base.angular_velocity;
  base_bar.acceleration += A_bar;
  base_bar.gravity -= A_bar;
  base_bar.angular_acceleration += p.cross(A_bar);
  // w0 x t, t = w0 x p
  const Vec3T<S> t = w0.cross(p);
  const Vec3T<S> t_bar = A_bar.cross(w0);
  base_bar.angular_velocity += t.cross(A_bar) + p.cross(t_bar);
  if constexpr (Moving) {
    base_bar.angular_velocity += S(2) * vp.cross(A_bar);
    p_bar += A_bar.cross(base.angular_acceleration) + t_bar.cross(w0);
    vp_bar += S(2) * t_bar;
    ap_bar += A_bar;
  }
}

}  // namespace node_detail

/// The adjoints of solve_leg_dynamics' inputs (k_bar, base_bar, foot_bar,
/// added to) from its outputs' adjoints `seed` (LegDynamics as adjoint
/// container, of which it reads only the node's outputs, for_each_output),
/// at the primal (k, base, foot_force) with its forward's result d, of which
/// it reads only the inertial wrenches and the ball forces.
template <class S>
void leg_dynamics_reverse(const LegModel& leg, const LegKinematics<S>& k, const BaseMotion<S>& base,
                          const Vec3T<S>& foot_force, const LegDynamics<S>& d, const LegDynamics<S>& seed,
                          LegKinematics<S>& k_bar, BaseMotion<S>& base_bar, Vec3T<S>& foot_bar) {
  const auto& D = d.inertial;
  std::array<Vec3T<S>, kBodyCount> DF_bar, DM_bar;  // adjoints of the inertial wrenches
  for (std::size_t b = 0; b < kBodyCount; ++b) {
    DF_bar[b].setZero();
    DM_bar[b].setZero();
  }
  std::array<Vec3T<S>, 2> ball_bar{{Vec3T<S>::Zero(), Vec3T<S>::Zero()}};

  // Joint-force recursion, strut by strut (sliding part -> fixed part -> cross).
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = k.struts[j];
    StrutState<S>& sb = k_bar.struts[j];
    const HookeJointModel& h = leg.hooke[j];
    const Vec3T<S> U = h.position.template cast<S>();
    const Vec3T<S> u = s.rotation.col(0);
    const Vec3T<S> tip_load = (j == 0) ? foot_force : d.ball_force[j - 1];
    const Vec3T<S> WsF = D[sliding_body(j)].force - tip_load;
    // base_moment = Wb.M - U x Wb.F, Wb = D_cross + Wh
    const Vec3T<S> WbF_bar = seed.base_force[j] + U.cross(seed.base_moment[j]);
    const Vec3T<S>& WbM_bar = seed.base_moment[j];
    DF_bar[cross_body(j)] += WbF_bar;
    DM_bar[cross_body(j)] += WbM_bar;
    // Wh = Wb (hooke_force, hooke_moment are not outputs)
    const Vec3T<S>& WhF_bar = WbF_bar;
    const Vec3T<S>& WhM_bar = WbM_bar;
    if (j == 0) {  // + the ball reactions on link 1
      for (std::size_t b = 0; b < 2; ++b) {
        ball_bar[b] += WhF_bar + WhM_bar.cross(k.ball[b]);
        k_bar.ball[b] += d.ball_force[b].cross(WhM_bar);
      }
    }
    // Wh = D_fixed + Ws
    DF_bar[fixed_body(j)] += WhF_bar;
    DM_bar[fixed_body(j)] += WhM_bar;
    // drive = u . Ws.F, prismatic_force = Ws.F (prismatic_moment is not an output)
    const Vec3T<S> WsF_bar = WhF_bar + seed.drive_force[j] * u + seed.prismatic_force[j];
    const Vec3T<S>& WsM_bar = WhM_bar;
    const Vec3T<S> u_bar = seed.drive_force[j] * WsF;
    // Ws = D_sliding - (load, tip x load)
    DF_bar[sliding_body(j)] += WsF_bar;
    DM_bar[sliding_body(j)] += WsM_bar;
    const Vec3T<S> load_bar = -WsF_bar - WsM_bar.cross(s.tip);
    sb.tip -= tip_load.cross(WsM_bar);
    if (j == 0)
      foot_bar += load_bar;
    else
      ball_bar[j - 1] += load_bar;
    sb.rotation.col(0) += u_bar;
  }

  // The main strut's solve: F_ball[a] = across_a + l_a along_a, M l = (rb, ra).
  std::array<Vec3T<S>, 2> across, along, across_bar;
  std::array<detail::AuxiliaryBallSolve<S>, 2> auxiliary;  // once, for both stages
  for (std::size_t a = 0; a < 2; ++a) {
    along[a] = k.struts[a + 1].rotation.col(0);
    auxiliary[a] = detail::auxiliary_ball_solve(leg, k.struts[a + 1], D, a + 1);
    across[a] = auxiliary[a].across();
  }
  {
    const detail::MainBallSolve<S> ms = detail::main_ball_solve(k, D, foot_force, across, along);
    const StrutState<S>& s = k.struts[kMain];
    StrutState<S>& sb = k_bar.struts[kMain];
    const Vec3T<S>& zb = s.axis_b;
    const Vec3T<S>& za = s.axis_a;
    std::array<S, 2> l_bar;
    for (std::size_t a = 0; a < 2; ++a) {
      across_bar[a] = ball_bar[a];
      l_bar[a] = along[a].dot(ball_bar[a]);
    }
    std::array<Vec3T<S>, 2> along_bar{{Vec3T<S>(ms.l[0] * ball_bar[0]), Vec3T<S>(ms.l[1] * ball_bar[1])}};
    const std::array<S, 2> lambda = ms.M.solve_transposed(l_bar[0], l_bar[1]);
    const S& rb_bar = lambda[0];
    const S& ra_bar = lambda[1];
    const S m11_bar = -rb_bar * ms.l[0], m12_bar = -rb_bar * ms.l[1], m21_bar = -ra_bar * ms.l[0], m22_bar = -ra_bar * ms.l[1];
    // m11 = b0 . along0, m12 = b1 . along1, m21 = a0 . along0, m22 = a1 . along1
    along_bar[0] += m11_bar * ms.b0 + m21_bar * ms.a0;
    along_bar[1] += m12_bar * ms.b1 + m22_bar * ms.a1;
    // rb = -zb . m_links - b0 . across0 - b1 . across1, ra = -za . (m_links + n_cross1) - a0 . across0 - a1 . across1
    const Vec3T<S> b0_bar = m11_bar * along[0] - rb_bar * across[0];
    const Vec3T<S> b1_bar = m12_bar * along[1] - rb_bar * across[1];
    const Vec3T<S> a0_bar = m21_bar * along[0] - ra_bar * across[0];
    const Vec3T<S> a1_bar = m22_bar * along[1] - ra_bar * across[1];
    across_bar[0] -= rb_bar * ms.b0 + ra_bar * ms.a0;
    across_bar[1] -= rb_bar * ms.b1 + ra_bar * ms.a1;
    const Vec3T<S> m_links_bar = -rb_bar * zb - ra_bar * za;
    sb.axis_b += -rb_bar * ms.m_links + k.ball[0].cross(b0_bar) + k.ball[1].cross(b1_bar);
    sb.axis_a += -ra_bar * Vec3T<S>(ms.m_links + D[kCross1].moment) + k.ball[0].cross(a0_bar) + k.ball[1].cross(a1_bar);
    DM_bar[kCross1] -= ra_bar * za;
    // b_k = zb x S_k, a_k = za x S_k
    k_bar.ball[0] += b0_bar.cross(zb) + a0_bar.cross(za);
    k_bar.ball[1] += b1_bar.cross(zb) + a1_bar.cross(za);
    // m_links = n_1 + n_2 - tip x F_e
    DM_bar[kLink1] += m_links_bar;
    DM_bar[kLink2] += m_links_bar;
    sb.tip -= foot_force.cross(m_links_bar);
    foot_bar += s.tip.cross(m_links_bar);
    for (std::size_t a = 0; a < 2; ++a) k_bar.struts[a + 1].rotation.col(0) += along_bar[a];
  }

  // The auxiliary struts' solves: across = x1 c1 + x2 c2, G x = (r1, r2).
  for (std::size_t a = 0; a < 2; ++a) {
    const std::size_t j = a + 1;
    const StrutState<S>& s = k.struts[j];
    StrutState<S>& sb = k_bar.struts[j];
    const detail::AuxiliaryBallSolve<S>& aux = auxiliary[a];
    const Vec3T<S>& zb = s.axis_b;
    const Vec3T<S>& za = s.axis_a;
    const S& x1 = aux.x[0];
    const S& x2 = aux.x[1];
    const S x1_bar = aux.c1.dot(across_bar[a]), x2_bar = aux.c2.dot(across_bar[a]);
    const std::array<S, 2> mu = aux.gram.solve_transposed(x1_bar, x2_bar);
    const S g11_bar = -mu[0] * x1, g22_bar = -mu[1] * x2, g12_bar = -(mu[0] * x2 + mu[1] * x1);
    const Vec3T<S> c1_bar = x1 * across_bar[a] + (S(2) * g11_bar) * aux.c1 + g12_bar * aux.c2;
    const Vec3T<S> c2_bar = x2 * across_bar[a] + (S(2) * g22_bar) * aux.c2 + g12_bar * aux.c1;
    // r1 = zb . m_strut, r2 = za . (m_strut + m_cross)
    const Vec3T<S> ms_bar = mu[0] * zb + mu[1] * za;
    const Vec3T<S> mc_bar = mu[1] * za;
    const Vec3T<S> m_cross = aux.U.cross(D[cross_body(j)].force);
    sb.axis_b += mu[0] * aux.m_strut + aux.r.cross(c1_bar);
    sb.axis_a += mu[1] * Vec3T<S>(aux.m_strut + D[cross_body(j)].moment - m_cross) + aux.r.cross(c2_bar);
    // c1 = zb x r, c2 = za x r, r = tip - U
    sb.tip += c1_bar.cross(zb) + c2_bar.cross(za);
    // m_strut = n_f + n_s - U x (f_f + f_s), m_cross = n_c - U x f_c
    const Vec3T<S> Fs_bar = aux.U.cross(ms_bar);
    DM_bar[fixed_body(j)] += ms_bar;
    DM_bar[sliding_body(j)] += ms_bar;
    DF_bar[fixed_body(j)] += Fs_bar;
    DF_bar[sliding_body(j)] += Fs_bar;
    DM_bar[cross_body(j)] += mc_bar;
    DF_bar[cross_body(j)] += aux.U.cross(mc_bar);
  }

  // Inertial wrenches: each body's reverse (body_reverse), then its frame's
  // rates' (frame_rates_reverse) and its origin's acceleration's
  // (point_acceleration_reverse), each once for all the bodies that share it.
  Vec3T<S> unused = Vec3T<S>::Zero();  // the origin adjoints of the Hooke centres (constants)
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = k.struts[j];
    StrutState<S>& sb = k_bar.struts[j];
    const Vec3T<S> U = leg.hooke[j].position.template cast<S>();
    const std::size_t cross = cross_body(j), fixed = fixed_body(j), sliding = sliding_body(j);
    Vec3T<S> AU_bar = Vec3T<S>::Zero();  // the cross's and the fixed part's origin U
    {  // cross: frame C, origin U at rest, w = rate_a za, al = acc_a za
      const Vec3T<S> w = s.rate_a * s.axis_a, al = s.acc_a * s.axis_a;
      node_detail::FrameRates<S> fr = node_detail::frame_rates(base, s.cross_rotation, w, al);
      Vec3T<S> w_bar = Vec3T<S>::Zero(), al_bar = Vec3T<S>::Zero();
      node_detail::body_reverse<false>(leg.hooke[j].cross, s.cross_rotation, U, D[cross].force, fr, DF_bar[cross],
                                       DM_bar[cross], sb.cross_rotation, AU_bar, unused);
      node_detail::frame_rates_reverse(base, s.cross_rotation, w, fr, sb.cross_rotation, w_bar, al_bar, base_bar);
      sb.rate_a += s.axis_a.dot(w_bar);
      sb.acc_a += s.axis_a.dot(al_bar);
      sb.axis_a += s.rate_a * w_bar + s.acc_a * al_bar;
    }
    // The fixed part (origin U at rest) and the sliding part (origin the tip
    // with (v, a)) are both on the strut's frame R with (omega, alpha).
    node_detail::FrameRates<S> fr = node_detail::frame_rates(base, s.rotation, s.omega, s.alpha);
    Vec3T<S> Atip_bar = Vec3T<S>::Zero();
    node_detail::body_reverse<false>(leg.struts[j].fixed_part, s.rotation, U, D[fixed].force, fr, DF_bar[fixed],
                                     DM_bar[fixed], sb.rotation, AU_bar, unused);
    node_detail::body_reverse<true>(leg.struts[j].sliding_part, s.rotation, s.tip, D[sliding].force, fr,
                                    DF_bar[sliding], DM_bar[sliding], sb.rotation, Atip_bar, sb.tip);
    node_detail::frame_rates_reverse(base, s.rotation, s.omega, fr, sb.rotation, sb.omega, sb.alpha, base_bar);
    node_detail::point_acceleration_reverse<false>(base, U, unused, AU_bar, base_bar, unused, unused, unused);
    node_detail::point_acceleration_reverse<true>(base, s.tip, s.tip_velocity, Atip_bar, base_bar, sb.tip,
                                                  sb.tip_velocity, sb.tip_acceleration);
  }
}

/// Zero every input adjoint (the structs' defaults are not zero: frames are the identity).
template <class S> void zero_inputs(LegKinematics<S>& k, BaseMotion<S>& base, Vec3T<S>& foot) {
  node_detail::for_each_input(k, base, foot, [](S& x) { x = S(0); });
}
/// Zero every output adjoint.
template <class S> void zero_outputs(LegDynamics<S>& d) {
  node_detail::for_each_output(d, [](S& x) { x = S(0); });
}

}  // namespace landergait
