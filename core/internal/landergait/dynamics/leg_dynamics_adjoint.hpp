#pragma once
// The reverse sweep (adjoint) of solve_leg_dynamics (leg_dynamics.hpp) for
// the swing phase (base at rest, no foot force), Pinocchio style: a sibling
// of the forward pass that recomputes the forward's three 2x2 solves with the
// same named helpers (detail::auxiliary_ball_solve, main_ball_solve,
// Solve2x2), each just before its reverse, and reverses them stage by stage:
//   drive and transverse forces -> prismatic forces -> the main strut's 2x2
//   solve -> the auxiliary struts' 2x2 solves -> inertial wrenches and body
//   motions,
// ending in the adjoints of the struts' kinematic outputs (StrutAdjoint);
// energy/sample_cost_adjoint.hpp reverses the kinematics from there.
// Rotation adjoints are carried as rotation vectors tau (see that file).
// The stages are always inlined into dynamics_adjoint: as separate calls they
// cost the AVX2 kernel a few per cent (benchmarks/README.md, "House").
// Templated on the scalar, branch-free on values; allocation-free.
#include <array>

#include "landergait/dynamics/leg_dynamics.hpp"
#include "landergait/model/leg.hpp"

namespace landergait {

/// Adjoints of one strut's kinematic outputs (StrutState), accumulated by the
/// later stages; strut_adjoint turns them into the adjoints of its inputs.
template <class S> struct StrutAdjoint {
  Vec3T<S> tau = Vec3T<S>::Zero();               ///< of the strut frame R (rotation vector, O0)
  S angle_a{0};                                  ///< of theta_a, directly and through the cross frame C
  S angle_b{0}, extension{0};
  S rate_a{0}, acc_a{0}, extension_rate{0};
  Vec3T<S> omega = Vec3T<S>::Zero(), alpha = Vec3T<S>::Zero();
  /// Of the end point's position, velocity and acceleration: on exit from
  /// strut_adjoint, the full adjoint of the strut's inputs p, v, a.
  Vec3T<S> tip = Vec3T<S>::Zero(), tip_velocity = Vec3T<S>::Zero(), tip_acceleration = Vec3T<S>::Zero();
};

/// The seeds of a reverse sweep for one strut: adjoints of what the energy
/// terms and the margins read from it (sample_terms.hpp).
template <class S> struct StrutSeed {
  S drive_force{0};                        ///< f_j = u_j . P_j, the Newton-Euler drive force
  S transverse_y{0}, transverse_z{0};      ///< (F_y, F_z) = (y_j, z_j) . P_j, the transverse force in the link frame
  S extension_rate{0};                     ///< b_j'
  S extension{0}, angle_a{0}, angle_b{0};  ///< b_j, theta_a, theta_b (position level)
};
template <class S> using LegSeeds = std::array<StrutSeed<S>, 3>;

/// What the dynamic stages accumulate; fixed size, reused across samples.
template <class S> struct LegDynamicsAdjointWorkspace {
  std::array<StrutAdjoint<S>, 3> struts;
  std::array<Vec3T<S>, kBodyCount> force;   ///< adjoint of inertial[b].force
  std::array<Vec3T<S>, kBodyCount> moment;  ///< adjoint of inertial[b].moment
};

namespace adjoint_detail {

template <class S> Vec3T<S> zero3() { return Vec3T<S>::Zero(); }

/// Reverse of detail::inertial_wrench and detail::body_motion (at rest) for
/// one body. Adds the adjoint of the body's frame to tau and of its angular
/// velocity and acceleration to w_bar, al_bar; returns through com_bar and
/// acc_bar the adjoints of its frame origin and the origin's acceleration.
template <class S>
void body_adjoint(const RigidBodyInertia& m, const BodyMotion<S>& b, const Wrench<S>& D, const Vec3T<S>& origin,
                  const Vec3T<S>& force_bar, const Vec3T<S>& moment_bar, Vec3T<S>& tau, Vec3T<S>& w_bar,
                  Vec3T<S>& al_bar, Vec3T<S>& com_bar, Vec3T<S>& acc_bar) {
  const Mat3T<S>& R = b.rotation;
  const Vec3T<S>& w = b.angular_velocity;
  const Vec3T<S>& al = b.angular_acceleration;
  const Mat3T<S> I = m.inertia.template cast<S>();
  // inertial_wrench: d.moment = R (I al_l + w_l x I w_l) + com x d.force
  const Vec3T<S> Rh = D.moment - b.com.cross(D.force);
  const Vec3T<S> h_bar = R.transpose() * moment_bar;
  const Vec3T<S> wl = R.transpose() * w;
  const Vec3T<S> Iwl = I * wl;
  //   w_l = R^T w, al_l = R^T al: the gyroscopic and Euler terms
  const Vec3T<S> W_bar = R * Vec3T<S>(Iwl.cross(h_bar) + I.transpose() * Vec3T<S>(h_bar.cross(wl)));
  const Vec3T<S> A_bar = R * Vec3T<S>(I.transpose() * h_bar);
  //   + com x force; d.force = m (a_c - g)
  com_bar = D.force.cross(moment_bar);
  acc_bar = S(m.mass) * (force_bar + moment_bar.cross(b.com));
  // body_motion: com = o + c, a_c = a_o + al x c + w x (w x c), c = R c_local
  const Vec3T<S> c = b.com - origin;
  const Vec3T<S> wc = w.cross(c);
  const Vec3T<S> wc_bar = acc_bar.cross(w);
  const Vec3T<S> c_bar = com_bar + acc_bar.cross(al) + wc_bar.cross(w);
  w_bar += W_bar + wc.cross(acc_bar) + c.cross(wc_bar);
  al_bar += A_bar + c.cross(acc_bar);
  tau += Rh.cross(moment_bar) + W_bar.cross(w) + A_bar.cross(al) + c.cross(c_bar);
}

/// Drive and transverse forces, f_j = u_j . P_j, (fy, fz) = (y_j, zb_j) . P_j,
/// so P_bar = R_j (f, fy, fz)_bar; then the prismatic forces P_0 = D_2.force,
/// P_j = D_{sliding j}.force - F_ball[j-1]. Returns the ball forces' adjoints.
template <class S>
LANDERGAIT_ALWAYS_INLINE std::array<Vec3T<S>, 2> prismatic_force_adjoint(const LegKinematics<S>& K, const LegDynamics<S>& D,
                                                const LegSeeds<S>& seeds, LegDynamicsAdjointWorkspace<S>& ws) {
  std::array<Vec3T<S>, 3> P_bar;
  for (std::size_t j = 0; j < 3; ++j) {
    const Mat3T<S>& R = K.struts[j].rotation;
    const StrutSeed<S>& e = seeds[j];
    P_bar[j] = e.drive_force * R.col(0) + e.transverse_y * R.col(1) + e.transverse_z * R.col(2);
    ws.struts[j].tau += P_bar[j].cross(D.prismatic_force[j]);
  }
  for (std::size_t j = 0; j < 3; ++j) ws.force[sliding_body(j)] += P_bar[j];
  return {{Vec3T<S>(-P_bar[1]), Vec3T<S>(-P_bar[2])}};
}

/// Reverse of F_ball[a] = across_a + l_a along_a and of the main strut's 2x2
/// solve M (l0, l1) = (rb, ra): adds to the strut adjoints and the inertial
/// moments' adjoints; returns the adjoints of across_0, across_1. across_a
/// is normal to along_a = u_{a+1}, so l_a = along_a . F_ball[a] and across_a
/// follow from the forward's ball forces; the solve's rows are recomputed by
/// the forward's own helper (its solution is not needed, and inlining drops it).
template <class S>
LANDERGAIT_ALWAYS_INLINE std::array<Vec3T<S>, 2> main_ball_adjoint(const LegKinematics<S>& K, const LegDynamics<S>& D,
                                          const std::array<Vec3T<S>, 2>& ball_bar, LegDynamicsAdjointWorkspace<S>& ws) {
  std::array<StrutAdjoint<S>, 3>& sa = ws.struts;
  std::array<Vec3T<S>, 2> across, along;
  std::array<S, 2> l;
  for (std::size_t a = 0; a < 2; ++a) {
    along[a] = K.struts[a + 1].rotation.col(0);
    l[a] = along[a].dot(D.ball_force[a]);
    across[a] = D.ball_force[a] - l[a] * along[a];
  }
  const detail::MainBallSolve<S> ms = detail::main_ball_solve(K, D.inertial, D.foot_force, across, along);
  std::array<Vec3T<S>, 2> across_bar = ball_bar;
  std::array<S, 2> l_bar;
  for (std::size_t a = 0; a < 2; ++a) {
    l_bar[a] = along[a].dot(ball_bar[a]);
    sa[a + 1].tau += l[a] * along[a].cross(ball_bar[a]);  // along_bar = l_a F_ball_bar
  }
  const StrutState<S>& s = K.struts[kMain];
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  const Vec3T<S>&b0 = ms.b0, &b1 = ms.b1, &a0 = ms.a0, &a1 = ms.a1;
  // lambda = M^-T l_bar: rhs_bar = lambda, M_bar = -lambda l^T
  const std::array<S, 2> lambda = ms.M.solve_transposed(l_bar[0], l_bar[1]);
  const S& rb_bar = lambda[0];
  const S& ra_bar = lambda[1];
  const S m11_bar = -rb_bar * l[0], m12_bar = -rb_bar * l[1], m21_bar = -ra_bar * l[0], m22_bar = -ra_bar * l[1];
  // m11 = b0 . along0, m12 = b1 . along1, m21 = a0 . along0, m22 = a1 . along1
  sa[1].tau += along[0].cross(Vec3T<S>(m11_bar * b0 + m21_bar * a0));
  sa[2].tau += along[1].cross(Vec3T<S>(m12_bar * b1 + m22_bar * a1));
  // rb = -zb . m_links - b0 . across0 - b1 . across1
  // ra = -za . (m_links + n_cross1) - a0 . across0 - a1 . across1
  const Vec3T<S> b0_bar = m11_bar * along[0] - rb_bar * across[0];
  const Vec3T<S> b1_bar = m12_bar * along[1] - rb_bar * across[1];
  const Vec3T<S> a0_bar = m21_bar * along[0] - ra_bar * across[0];
  const Vec3T<S> a1_bar = m22_bar * along[1] - ra_bar * across[1];
  across_bar[0] -= rb_bar * b0 + ra_bar * a0;
  across_bar[1] -= rb_bar * b1 + ra_bar * a1;
  const Vec3T<S> m_links_bar = -rb_bar * zb - ra_bar * za;
  ws.moment[kCross1] -= ra_bar * za;
  ws.moment[kLink1] += m_links_bar;
  ws.moment[kLink2] += m_links_bar;
  // b_k = zb x S_k, a_k = za x S_k (za fixed in the body)
  const Vec3T<S> zb_bar = -rb_bar * ms.m_links + K.ball[0].cross(b0_bar) + K.ball[1].cross(b1_bar);
  sa[kMain].tau += zb.cross(zb_bar);
  sa[1].tip += b0_bar.cross(zb) + a0_bar.cross(za);
  sa[2].tip += b1_bar.cross(zb) + a1_bar.cross(za);
  return across_bar;
}

/// Reverse of auxiliary strut j's 2x2 solve: across = x1 c1 + x2 c2, G x = (r1, r2).
template <class S>
LANDERGAIT_ALWAYS_INLINE void auxiliary_ball_adjoint(const LegModel& m, const LegDynamics<S>& D, const StrutState<S>& s, std::size_t j,
                            const Vec3T<S>& across_bar, LegDynamicsAdjointWorkspace<S>& ws) {
  const detail::AuxiliaryBallSolve<S> aux = detail::auxiliary_ball_solve(m, s, D.inertial, j);
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  const Vec3T<S>&U = aux.U, &r = aux.r, &c1 = aux.c1, &c2 = aux.c2;
  const S& x1 = aux.x[0];
  const S& x2 = aux.x[1];
  // across = x1 c1 + x2 c2
  const S x1_bar = c1.dot(across_bar), x2_bar = c2.dot(across_bar);
  // x = G^-1 (r1, r2): mu = G^-T x_bar, r_bar = mu, G_bar = -mu x^T (G symmetric)
  const std::array<S, 2> mu = aux.gram.solve_transposed(x1_bar, x2_bar);
  const S& mu1 = mu[0];
  const S& mu2 = mu[1];
  const S g11_bar = -mu1 * x1, g22_bar = -mu2 * x2, g12_bar = -(mu1 * x2 + mu2 * x1);
  // g11 = c1 . c1, g12 = c1 . c2, g22 = c2 . c2
  const Vec3T<S> c1_bar = x1 * across_bar + (S(2) * g11_bar) * c1 + g12_bar * c2;
  const Vec3T<S> c2_bar = x2 * across_bar + (S(2) * g22_bar) * c2 + g12_bar * c1;
  // r1 = zb . m_strut, r2 = za . (m_strut + m_cross)
  const Vec3T<S> ms_bar = mu1 * zb + mu2 * za;
  const Vec3T<S> mc_bar = mu2 * za;
  // c1 = zb x r, c2 = za x r, r = S - U
  StrutAdjoint<S>& b = ws.struts[j];
  b.tau += zb.cross(Vec3T<S>(mu1 * aux.m_strut + r.cross(c1_bar)));
  b.tip += c1_bar.cross(zb) + c2_bar.cross(za);
  // m_strut = n_fixed + n_slide - U x (f_fixed + f_slide), m_cross = n_cross - U x f_cross
  const Vec3T<S> Fs_bar = U.cross(ms_bar);
  ws.moment[fixed_body(j)] += ms_bar;
  ws.moment[sliding_body(j)] += ms_bar;
  ws.force[fixed_body(j)] += Fs_bar;
  ws.force[sliding_body(j)] += Fs_bar;
  ws.moment[cross_body(j)] += mc_bar;
  ws.force[cross_body(j)] += U.cross(mc_bar);
}

/// Reverse of the inertial wrenches and body motions (leg_body_motions at rest).
template <class S>
LANDERGAIT_ALWAYS_INLINE void body_motions_adjoint(const LegModel& m, const LegKinematics<S>& K, const LegDynamics<S>& D,
                          LegDynamicsAdjointWorkspace<S>& ws) {
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = K.struts[j];
    StrutAdjoint<S>& b = ws.struts[j];
    const Vec3T<S> U = m.hooke[j].position.template cast<S>();
    const std::size_t cross = cross_body(j), fixed = fixed_body(j), sliding = sliding_body(j);
    Vec3T<S> com_bar, acc_bar;
    // Cross: frame C, origin U fixed, w = rate_a za, al = acc_a za.
    {
      Vec3T<S> tau_c = zero3<S>(), w_bar = zero3<S>(), al_bar = zero3<S>();
      body_adjoint(m.hooke[j].cross, D.bodies[cross], D.inertial[cross], U, ws.force[cross], ws.moment[cross], tau_c,
                   w_bar, al_bar, com_bar, acc_bar);
      b.angle_a += s.axis_a.dot(tau_c);
      b.rate_a += s.axis_a.dot(w_bar);
      b.acc_a += s.axis_a.dot(al_bar);
    }
    // Fixed part: frame R, origin U fixed, (omega, alpha).
    body_adjoint(m.struts[j].fixed_part, D.bodies[fixed], D.inertial[fixed], U, ws.force[fixed], ws.moment[fixed],
                 b.tau, b.omega, b.alpha, com_bar, acc_bar);
    // Sliding part: frame R, origin the tip moving with (v, a), (omega, alpha).
    body_adjoint(m.struts[j].sliding_part, D.bodies[sliding], D.inertial[sliding], s.tip, ws.force[sliding],
                 ws.moment[sliding], b.tau, b.omega, b.alpha, com_bar, acc_bar);
    b.tip += com_bar;
    b.tip_acceleration += acc_bar;
  }
}

/// The sweep's dynamic stages: from the force seeds (drive and transverse
/// forces) through the prismatic and ball forces, the inertial wrenches and
/// the body motions to the adjoints of the struts' kinematic outputs, added
/// to ws.struts.
template <class S>
void dynamics_adjoint(const Leg& leg, const LegSample<S>& primal, const LegSeeds<S>& seeds,
                      LegDynamicsAdjointWorkspace<S>& ws) {
  const LegModel& m = leg.model();
  const LegKinematics<S>& K = primal.kinematics;
  const LegDynamics<S>& D = primal.dynamics;
  ws.force.fill(zero3<S>());
  ws.moment.fill(zero3<S>());
  const std::array<Vec3T<S>, 2> ball_bar = prismatic_force_adjoint(K, D, seeds, ws);
  const std::array<Vec3T<S>, 2> across_bar = main_ball_adjoint(K, D, ball_bar, ws);
  for (std::size_t a = 0; a < 2; ++a) auxiliary_ball_adjoint(m, D, K.struts[a + 1], a + 1, across_bar[a], ws);
  body_motions_adjoint(m, K, D, ws);
}

}  // namespace adjoint_detail

}  // namespace landergait
