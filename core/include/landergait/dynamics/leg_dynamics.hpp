#pragma once
// Newton-Euler dynamics of one hybrid leg (paper section 3, derived in full
// in docs/dynamics.md). Every rigid body (three Hooke crosses, six links)
// gets its inertial-minus-gravity wrench; the two ball-joint forces follow
// from the four Hooke revolute conditions (no moment about a frictionless
// revolute axis), three 2x2 solves, and every other joint wrench
// follows from one body's balance. Works for a moving base (stance phase):
// the base motion enters as the absolute motion of frame O0.
#include <array>

#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/common/scalar_ops.hpp"

namespace landergait {

/// Bodies of one leg, ordered strut by strut: cross, fixed part, sliding part.
enum BodyIndex : int {
  kCross1 = 0, kLink1 = 1, kLink2 = 2,
  kCross2 = 3, kLink3 = 4, kLink4 = 5,
  kCross3 = 6, kLink5 = 7, kLink6 = 8,
  kBodyCount = 9
};

/// The bodies of strut j (0 = main, 1, 2 = auxiliary) in BodyIndex order.
constexpr std::size_t cross_body(std::size_t j) { return 3 * j; }
constexpr std::size_t fixed_body(std::size_t j) { return 3 * j + 1; }
constexpr std::size_t sliding_body(std::size_t j) { return 3 * j + 2; }

/// The inertia of body b (BodyIndex).
inline const RigidBodyInertia& body_inertia(const LegModel& leg, std::size_t b) {
  const std::size_t j = b / 3;
  return (b % 3 == 0) ? leg.hooke[j].cross : (b % 3 == 1) ? leg.struts[j].fixed_part : leg.struts[j].sliding_part;
}

/// Absolute motion of the leg base frame O0 and gravity, all in O0
/// coordinates. Zero motion is the swing phase (body at rest).
template <class S> struct BaseMotion {
  Vec3T<S> angular_velocity = Vec3T<S>::Zero();      ///< rad/s
  Vec3T<S> angular_acceleration = Vec3T<S>::Zero();  ///< rad/s^2
  Vec3T<S> velocity = Vec3T<S>::Zero();              ///< m/s, of the origin U1
  Vec3T<S> acceleration = Vec3T<S>::Zero();          ///< m/s^2, of the origin U1
  Vec3T<S> gravity = Vec3T<S>::Zero();               ///< m/s^2
};

/// Zero including every derivative (a Jet whose value is zero may still
/// carry derivatives, e.g. of a base motion that depends on parameters).
inline bool exactly_zero(double x) { return x == 0.0; }
template <class J> auto exactly_zero(const J& x) -> decltype(x.a == 0 && x.v.isZero(0)) {  // ceres::Jet, by its members
  return x.a == 0 && x.v.isZero(0);
}
template <class S> bool exactly_zero(const Vec3T<S>& v) {
  return exactly_zero(v.x()) && exactly_zero(v.y()) && exactly_zero(v.z());
}
/// True when the base frame is inertial (swing phase): the transport terms vanish.
template <class S> bool base_at_rest(const BaseMotion<S>& b) {
  return exactly_zero(b.angular_velocity) && exactly_zero(b.angular_acceleration) && exactly_zero(b.velocity) &&
         exactly_zero(b.acceleration);
}

/// A force and a moment about a stated point.
template <class S> struct Wrench {
  Vec3T<S> force = Vec3T<S>::Zero();
  Vec3T<S> moment = Vec3T<S>::Zero();
};

/// Absolute motion of one body, in O0 coordinates.
template <class S> struct BodyMotion {
  Mat3T<S> rotation = Mat3T<S>::Identity();  ///< body frame in O0
  Vec3T<S> com = Vec3T<S>::Zero();           ///< centre of mass in O0
  Vec3T<S> com_velocity = Vec3T<S>::Zero();  ///< absolute
  Vec3T<S> com_acceleration = Vec3T<S>::Zero();
  Vec3T<S> angular_velocity = Vec3T<S>::Zero();
  Vec3T<S> angular_acceleration = Vec3T<S>::Zero();
};

/// Every joint force of one leg at one sample. Vectors are in O0; use
/// LegKinematics::struts[j].rotation to express them in link frames.
template <class S> struct LegDynamics {
  std::array<BodyMotion<S>, kBodyCount> bodies;
  std::array<Wrench<S>, kBodyCount> inertial;    ///< m(a-g), dH/dt about O0
  std::array<S, 3> drive_force{{S(0), S(0), S(0)}};  ///< N, f1, f2, f3: on the sliding part along +x
  std::array<Vec3T<S>, 3> prismatic_force;       ///< F_12, F_34, F_56: fixed part on sliding part
  std::array<Vec3T<S>, 3> prismatic_moment;      ///< M_12, M_34, M_56 about the fixed part's end
  std::array<Vec3T<S>, 2> ball_force;            ///< F_14, F_16: link 1 on link 4 / link 6, at S2 / S3
  std::array<Vec3T<S>, 3> hooke_force;           ///< F_J1..3: cross on fixed part
  std::array<Vec3T<S>, 3> hooke_moment;          ///< M_J1..3 about the bearing point U + c*z_b
  std::array<Vec3T<S>, 3> base_force;            ///< body on cross j
  std::array<Vec3T<S>, 3> base_moment;           ///< about the Hooke centre U_j
  Vec3T<S> foot_force = Vec3T<S>::Zero();        ///< F_e, external force on the foot (not gravity)
  S solve_conditioning{1};                       ///< in [0, 1]: 0 = the joint forces are indeterminate (singular)
  bool base_at_rest = true;                      ///< the base frame was inertial (swing phase)
};

namespace detail {

/// Absolute motion of a point given its motion relative to O0.
template <class S>
void absolute_point(const BaseMotion<S>& base, bool at_rest, const Vec3T<S>& r, const Vec3T<S>& v_rel,
                    const Vec3T<S>& a_rel, Vec3T<S>& v_abs, Vec3T<S>& a_abs) {
  if (at_rest) {
    v_abs = v_rel;
    a_abs = a_rel;
    return;
  }
  const Vec3T<S>& w0 = base.angular_velocity;
  v_abs = base.velocity + w0.cross(r) + v_rel;
  a_abs = base.acceleration + base.angular_acceleration.cross(r) + w0.cross(w0.cross(r)) +
          S(2) * w0.cross(v_rel) + a_rel;
}

/// Motion of a body whose frame origin o moves with (vo, ao) relative to O0
/// and which rotates with (w, al) relative to O0.
template <class S>
void body_motion(const BaseMotion<S>& base, bool at_rest, const RigidBodyInertia& m, const Mat3T<S>& R,
                 const Vec3T<S>& o, const Vec3T<S>& vo, const Vec3T<S>& ao, const Vec3T<S>& w,
                 const Vec3T<S>& al, BodyMotion<S>& out) {
  const Vec3T<S> c = R * m.com.template cast<S>();
  const Vec3T<S> wc = w.cross(c);
  out.rotation = R;
  out.com = o + c;
  const Vec3T<S> v_rel = vo + wc;
  const Vec3T<S> a_rel = ao + al.cross(c) + w.cross(wc);
  absolute_point(base, at_rest, out.com, v_rel, a_rel, out.com_velocity, out.com_acceleration);
  if (at_rest) {
    out.angular_velocity = w;
    out.angular_acceleration = al;
  } else {
    out.angular_velocity = base.angular_velocity + w;
    out.angular_acceleration = base.angular_acceleration + al + base.angular_velocity.cross(w);
  }
}

/// Inertial minus gravity wrench about O0: what the joints must supply.
template <class S>
Wrench<S> inertial_wrench(const RigidBodyInertia& m, const BodyMotion<S>& b, const Vec3T<S>& g) {
  // Euler's equation in the body frame, rotated back: two mat-vec products
  // instead of forming R I R^T.
  const Mat3T<S> I = m.inertia.template cast<S>();
  const Vec3T<S> w = b.rotation.transpose() * b.angular_velocity;
  const Vec3T<S> al = b.rotation.transpose() * b.angular_acceleration;
  Wrench<S> d;
  d.force = S(m.mass) * (b.com_acceleration - g);
  d.moment = b.rotation * Vec3T<S>(I * al + w.cross(I * w)) + b.com.cross(d.force);
  return d;
}

/// Moment of wrench w (about O0) taken about point p.
template <class S> Vec3T<S> moment_about(const Wrench<S>& w, const Vec3T<S>& p) {
  return w.moment - p.cross(w.force);
}

// ---- The three 2x2 solves of the ball forces, shared with their reverse
// (core/internal/landergait/dynamics/leg_dynamics_adjoint.hpp), which
// recomputes them from the primal and so gets the same intermediates. ----

/// [m11 m12; m21 m22] x = r by Cramer's rule; solve_transposed is the
/// reverse sweep's M^-T.
template <class S> struct Solve2x2 {
  S m11, m12, m21, m22, det;
  Solve2x2() = default;
  Solve2x2(const S& a11, const S& a12, const S& a21, const S& a22)
      : m11(a11), m12(a12), m21(a21), m22(a22), det(a11 * a22 - a12 * a21) {}
  std::array<S, 2> solve(const S& r1, const S& r2) const { return {{(m22 * r1 - m12 * r2) / det, (m11 * r2 - m21 * r1) / det}}; }
  std::array<S, 2> solve_transposed(const S& r1, const S& r2) const {
    return {{(m22 * r1 - m21 * r2) / det, (m11 * r2 - m12 * r1) / det}};
  }
};

/// Auxiliary strut j's two revolute conditions (second axis: cross -> fixed
/// part, first axis: body -> cross; no moment about either) on its ball
/// force: c1 . F = z_b . M_strut, c2 . F = z_a . (M_strut + M_cross), moments
/// about U_j. They fix the part across the strut, x1 c1 + x2 c2, with G x = r
/// and G the Gram matrix of (c1, c2).
template <class S> struct AuxiliaryBallSolve {
  Vec3T<S> U, r;        ///< Hooke centre, U -> ball
  Vec3T<S> m_strut;     ///< inertial moment of the strut's links about U
  Vec3T<S> c1, c2;      ///< z_b x r, z_a x r
  S r1, r2;             ///< right-hand sides
  Solve2x2<S> gram;     ///< of (c1, c2)
  std::array<S, 2> x;   ///< G^-1 (r1, r2)
  Vec3T<S> across() const { return x[0] * c1 + x[1] * c2; }
  /// 1 = orthogonal rows, 0 = Hooke singularity.
  S conditioning() const { return gram.det / (gram.m11 * gram.m22); }
};
// The helpers fill their result in place (no aggregate of copies): a
// Vec3T<Batch> copied into a struct is not always scalarised again.
template <class S>
LANDERGAIT_ALWAYS_INLINE AuxiliaryBallSolve<S> auxiliary_ball_solve(const LegModel& leg, const StrutState<S>& s,
                                                                    const std::array<Wrench<S>, kBodyCount>& D,
                                                                    std::size_t j) {
  AuxiliaryBallSolve<S> a;
  a.U = leg.hooke[j].position.template cast<S>();
  a.r = s.tip - a.U;
  Wrench<S> strut;  // the strut's links (fixed + sliding)
  strut.force = D[fixed_body(j)].force + D[sliding_body(j)].force;
  strut.moment = D[fixed_body(j)].moment + D[sliding_body(j)].moment;
  a.m_strut = moment_about(strut, a.U);
  const Vec3T<S> m_cross = moment_about(D[cross_body(j)], a.U);
  a.c1 = s.axis_b.cross(a.r);
  a.c2 = s.axis_a.cross(a.r);
  a.r1 = s.axis_b.dot(a.m_strut);
  a.r2 = s.axis_a.dot(a.m_strut + m_cross);
  const S g12 = a.c1.dot(a.c2);
  a.gram = Solve2x2<S>(a.c1.dot(a.c1), g12, g12, a.c2.dot(a.c2));
  a.x = a.gram.solve(a.r1, a.r2);
  return a;
}

/// The main strut's two revolute conditions on F_14 = across_0 + l0 u_2,
/// F_16 = across_1 + l1 u_3: M (l0, l1) = (rb, ra) fixes the parts along the
/// auxiliary struts.
template <class S> struct MainBallSolve {
  Vec3T<S> m_links;         ///< moment of links 1, 2 about O0 less the foot force's
  Vec3T<S> b0, b1, a0, a1;  ///< z_b x S_k, z_a x S_k
  S rb, ra;
  Solve2x2<S> M;            ///< [b0 . along0, b1 . along1; a0 . along0, a1 . along1]
  std::array<S, 2> l;
  /// 1 = orthogonal columns, 0 = singular.
  S conditioning() const {
    using std::abs;
    using std::sqrt;
    return abs(M.det) / sqrt((M.m11 * M.m11 + M.m21 * M.m21) * (M.m12 * M.m12 + M.m22 * M.m22));
  }
};
template <class S>
LANDERGAIT_ALWAYS_INLINE MainBallSolve<S> main_ball_solve(const LegKinematics<S>& k,
                                                          const std::array<Wrench<S>, kBodyCount>& D,
                                                          const Vec3T<S>& foot_force,
                                                          const std::array<Vec3T<S>, 2>& across,
                                                          const std::array<Vec3T<S>, 2>& along) {
  const StrutState<S>& s = k.struts[kMain];
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  MainBallSolve<S> m;
  m.m_links = D[kLink1].moment + D[kLink2].moment - s.tip.cross(foot_force);
  m.b0 = zb.cross(k.ball[0]);
  m.b1 = zb.cross(k.ball[1]);
  m.a0 = za.cross(k.ball[0]);
  m.a1 = za.cross(k.ball[1]);
  m.rb = -zb.dot(m.m_links) - m.b0.dot(across[0]) - m.b1.dot(across[1]);
  m.ra = -za.dot(m.m_links + D[kCross1].moment) - m.a0.dot(across[0]) - m.a1.dot(across[1]);
  m.M = Solve2x2<S>(m.b0.dot(along[0]), m.b1.dot(along[1]), m.a0.dot(along[0]), m.a1.dot(along[1]));
  m.l = m.M.solve(m.rb, m.ra);
  return m;
}

}  // namespace detail

/// Absolute motion of every body of the leg.
template <class S>
void leg_body_motions(const LegModel& leg, const LegKinematics<S>& k, const BaseMotion<S>& base,
                      std::array<BodyMotion<S>, kBodyCount>& out) {
  const Vec3T<S> zero = Vec3T<S>::Zero();
  const bool at_rest = base_at_rest(base);
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = k.struts[j];
    const HookeJointModel& h = leg.hooke[j];
    const StrutModel& st = leg.struts[j];
    const Vec3T<S> U = h.position.template cast<S>();
    detail::body_motion(base, at_rest, h.cross, s.cross_rotation, U, zero, zero, Vec3T<S>(s.rate_a * s.axis_a),
                        Vec3T<S>(s.acc_a * s.axis_a), out[cross_body(j)]);
    detail::body_motion(base, at_rest, st.fixed_part, s.rotation, U, zero, zero, s.omega, s.alpha, out[fixed_body(j)]);
    detail::body_motion(base, at_rest, st.sliding_part, s.rotation, s.tip, s.tip_velocity, s.tip_acceleration,
                        s.omega, s.alpha, out[sliding_body(j)]);
  }
}

/// Newton-Euler: all joint forces of the leg for the given kinematics,
/// base motion and external foot force (O0). Allocation-free.
template <class S>
void solve_leg_dynamics(const LegModel& leg, const LegKinematics<S>& k, const BaseMotion<S>& base,
                        const Vec3T<S>& foot_force, LegDynamics<S>& out) {
  leg_body_motions(leg, k, base, out.bodies);
  out.base_at_rest = base_at_rest(base);
  for (std::size_t b = 0; b < kBodyCount; ++b)
    out.inertial[b] = detail::inertial_wrench(body_inertia(leg, b), out.bodies[b], base.gravity);
  out.foot_force = foot_force;
  const auto& D = out.inertial;

  // Unknowns: the ball forces F_14, F_16 (link 1 on links 4 and 6). Each
  // auxiliary strut's two revolute conditions fix the part of its ball force
  // across the strut (rows c1, c2 are both normal to it); the main strut's
  // two conditions then fix the parts along the struts. Three 2x2 solves
  // (docs/dynamics.md, section 3).
  std::array<Vec3T<S>, 2> across, along;
  S conditioning{1};
  for (std::size_t a = 0; a < 2; ++a) {
    const StrutState<S>& s = k.struts[a + 1];
    const detail::AuxiliaryBallSolve<S> aux = detail::auxiliary_ball_solve(leg, s, D, a + 1);
    across[a] = aux.across();
    along[a] = s.rotation.col(0);
    conditioning = min_of(aux.conditioning(), conditioning);
  }
  {
    const detail::MainBallSolve<S> main = detail::main_ball_solve(k, D, foot_force, across, along);
    out.ball_force[0] = across[0] + main.l[0] * along[0];
    out.ball_force[1] = across[1] + main.l[1] * along[1];
    conditioning = min_of(main.conditioning(), conditioning);
  }
  out.solve_conditioning = conditioning;

  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = k.struts[j];
    const HookeJointModel& h = leg.hooke[j];
    const Vec3T<S> U = h.position.template cast<S>();
    // Sliding part: W_fixed->sliding = D_sliding - (external load at the tip).
    Wrench<S> w_slide = D[sliding_body(j)];
    const Vec3T<S> tip_load = (j == 0) ? foot_force : out.ball_force[j - 1];
    w_slide.force -= tip_load;
    w_slide.moment -= s.tip.cross(tip_load);
    const Vec3T<S> fixed_end = U + S(leg.struts[j].fixed_length) * s.rotation.col(0);
    out.prismatic_force[j] = w_slide.force;
    out.prismatic_moment[j] = detail::moment_about(w_slide, fixed_end);
    out.drive_force[j] = s.rotation.col(0).dot(w_slide.force);
    // Fixed part: W_cross->fixed = D_fixed + W_fixed->sliding (+ ball reactions on link 1).
    Wrench<S> w_hooke = D[fixed_body(j)];
    w_hooke.force += w_slide.force;
    w_hooke.moment += w_slide.moment;
    if (j == 0) {
      for (std::size_t b = 0; b < 2; ++b) {
        w_hooke.force += out.ball_force[b];
        w_hooke.moment += k.ball[b].cross(out.ball_force[b]);
      }
    }
    out.hooke_force[j] = w_hooke.force;
    out.hooke_moment[j] = detail::moment_about(w_hooke, Vec3T<S>(U + S(h.force_offset) * s.axis_b));
    // Cross: W_body->cross = D_cross + W_cross->fixed.
    Wrench<S> w_base = D[cross_body(j)];
    w_base.force += w_hooke.force;
    w_base.moment += w_hooke.moment;
    out.base_force[j] = w_base.force;
    out.base_moment[j] = detail::moment_about(w_base, U);
  }
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), one leg's Newton-Euler is a single
/// tape node with a hand-written reverse (core/src/dynamics/leg_dynamics_node.cpp):
/// found by argument-dependent lookup wherever the template above would run
/// with Taped, so every translation unit gets the same function.
void solve_leg_dynamics(const LegModel& leg, const LegKinematics<Taped>& k, const BaseMotion<Taped>& base,
                        const Vec3T<Taped>& foot_force, LegDynamics<Taped>& out);
}  // namespace autodiff

}  // namespace landergait
