#pragma once
// One leg's inverse kinematics (solve_leg_kinematics, leg_kinematics.hpp) as
// a single node of a recorded pass (autodiff/tape_scalar.hpp, Tape::node):
// the forward runs solve_leg_kinematics<double> on the foot's motion (9
// values: position, velocity, acceleration in O0), and the reverse below is
// the hand-written vector-Jacobian product of every LegKinematics field with
// respect to those 9 inputs. It reads the forward's result (the node keeps
// it) and reverses the stages: the two auxiliary struts (end point = ball
// centre) -> the ball centres' motion on the main strut -> the main strut
// (end point = foot). Templated on the scalar, branch-free where
// solve_strut is (its gimbal-lock select is followed the same way),
// allocation-free. Derivation: docs/kinematics.md, "The reverse of one
// leg's inverse kinematics".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {
namespace kinematics_node {

/// Calls f(x) for a strut's joint coordinates, rates, accelerations, length and cos(theta_b).
template <class St, class F> void for_each_strut_scalar(St& s, F&& f) {
  f(s.angle_a);
  f(s.angle_b);
  f(s.extension);
  f(s.rate_a);
  f(s.rate_b);
  f(s.extension_rate);
  f(s.acc_a);
  f(s.acc_b);
  f(s.extension_acc);
  f(s.length);
  f(s.cos_b);
}

/// Calls f(x, y, ...) for every LegKinematics scalar the node makes, in a
/// fixed order (the node's output layout), on the same entry of each of the
/// LegKinematics k: per strut everything but the first Hooke axis (a
/// constant of the model) and the end point's motion (the strut's input,
/// copied), then the ball centres' motion.
template <class F, class... K> void for_each_output_of(F&& f, K&... k) {
  using node_layout::mat3;
  using node_layout::vec3;
  for (std::size_t j = 0; j < 3; ++j) {
    f(k.struts[j].angle_a...);
    f(k.struts[j].angle_b...);
    f(k.struts[j].extension...);
    f(k.struts[j].rate_a...);
    f(k.struts[j].rate_b...);
    f(k.struts[j].extension_rate...);
    f(k.struts[j].acc_a...);
    f(k.struts[j].acc_b...);
    f(k.struts[j].extension_acc...);
    f(k.struts[j].length...);
    f(k.struts[j].cos_b...);
    mat3(f, k.struts[j].rotation...);
    mat3(f, k.struts[j].cross_rotation...);
    vec3(f, k.struts[j].axis_b...);
    vec3(f, k.struts[j].omega...);
    vec3(f, k.struts[j].alpha...);
  }
  for (std::size_t b = 0; b < 2; ++b) vec3(f, k.ball[b]...);
  for (std::size_t b = 0; b < 2; ++b) vec3(f, k.ball_velocity[b]...);
  for (std::size_t b = 0; b < 2; ++b) vec3(f, k.ball_acceleration[b]...);
}
/// Calls f(x) for every LegKinematics scalar the node makes (for_each_output_of on one).
template <class K, class F> void for_each_output(K& k, F&& f) { for_each_output_of(f, k); }
inline constexpr int kOutputCount = 3 * 38 + 18;
inline constexpr int kInputCount = 9;  ///< foot position, velocity, acceleration

/// Calls f(x) for every scalar of a StrutState (the node's outputs and the copies).
template <class St, class F> void for_each_strut_field(St& s, F&& f) {
  for_each_strut_scalar(s, f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      f(s.rotation(r, c));
      f(s.cross_rotation(r, c));
    }
  node_layout::vec3(f, s.axis_a);
  node_layout::vec3(f, s.axis_b);
  node_layout::vec3(f, s.omega);
  node_layout::vec3(f, s.alpha);
  node_layout::vec3(f, s.tip);
  node_layout::vec3(f, s.tip_velocity);
  node_layout::vec3(f, s.tip_acceleration);
}

/// The LegKinematics fields the node does not make (for_each_output_of):
/// each strut's first Hooke axis, the model's, and its end point's motion,
/// the foot's (main strut) or a ball centre's (auxiliary struts).
template <class S> void set_copies(const LegModel& leg, const FootSample<S>& foot, LegKinematics<S>& k) {
  for (std::size_t j = 0; j < 3; ++j) k.struts[j].axis_a = leg.hooke[j].rotation.col(2).template cast<S>();
  k.struts[kMain].tip = foot.position;
  k.struts[kMain].tip_velocity = foot.velocity;
  k.struts[kMain].tip_acceleration = foot.acceleration;
  for (std::size_t b = 0; b < 2; ++b) {
    k.struts[b + 1].tip = k.ball[b];
    k.struts[b + 1].tip_velocity = k.ball_velocity[b];
    k.struts[b + 1].tip_acceleration = k.ball_acceleration[b];
  }
}

/// Zero every field of a LegKinematics used as an adjoint container (the
/// struct's defaults are not zero: frames are the identity).
template <class S> void zero(LegKinematics<S>& k) {
  for (auto& s : k.struts) for_each_strut_field(s, [](S& x) { x = S(0); });
  for (std::size_t b = 0; b < 2; ++b) {
    k.ball[b].setZero();
    k.ball_velocity[b].setZero();
    k.ball_acceleration[b].setZero();
  }
}

}  // namespace kinematics_node

/// Reverse of solve_strut: adds to (p_bar, v_bar, a_bar) the adjoints of the
/// end point's motion from the adjoints `bar` of every StrutState field
/// (axis_a, a constant of the model, has none), at the end point's motion
/// (p, v, a) whose forward solve_strut made `s`.
template <class S>
void strut_reverse(const Mat3& base, const Vec3& origin, const Vec3T<S>& p, const Vec3T<S>& v, const Vec3T<S>& a,
                   const StrutState<S>& s, const StrutState<S>& bar, Vec3T<S>& p_bar, Vec3T<S>& v_bar,
                   Vec3T<S>& a_bar) {
  using std::sqrt;
  const Mat3T<S> Rb = base.template cast<S>();
  const Vec3T<S> d = p - origin.template cast<S>();
  const Vec3T<S> dl = Rb.transpose() * d;
  const S rho = sqrt(dl.x() * dl.x() + dl.y() * dl.y());
  const S& L = s.length;
  const auto off_axis = S(0) < rho;
  const S ca = select(off_axis, dl.x() / rho, S(1)), sa = select(off_axis, dl.y() / rho, S(0));
  const S cb = s.cos_b, sb = -dl.z() / L;
  const Vec3T<S> u = s.rotation.col(0), y = s.rotation.col(1);
  const Vec3T<S>& za = s.axis_a;
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& w = s.omega;
  const S Lcb = L * cb;
  // Reciprocals once: the reverse divides by L, L cos_b and rho many times.
  const S inv_L = S(1) / L, inv_Lcb = S(1) / Lcb;
  const Vec3T<S> za_x_zb = za.cross(zb);
  const Vec3T<S> wu = w.cross(u);
  const Vec3T<S> wwu = w.cross(wu);
  const Vec3T<S> zu = za_x_zb.cross(u);
  const S rab = s.rate_a * s.rate_b;

  S ra_bar = bar.rate_a, rb_bar = bar.rate_b, er_bar = bar.extension_rate;
  S aa_bar = bar.acc_a, ab_bar = bar.acc_b;
  const S& ea_bar = bar.extension_acc;
  S L_bar = bar.length + bar.extension, cb_bar = bar.cos_b, Lcb_bar(0);
  Vec3T<S> u_bar = Vec3T<S>::Zero(), y_bar = Vec3T<S>::Zero(), zb_bar = bar.axis_b;
  Vec3T<S> w_bar = bar.omega;
  const Vec3T<S>& al_bar = bar.alpha;
  p_bar += bar.tip;
  v_bar += bar.tip_velocity;
  a_bar += bar.tip_acceleration;

  // alpha = acc_a za + acc_b zb + ra rb (za x zb)
  aa_bar += za.dot(al_bar);
  ab_bar += zb.dot(al_bar);
  zb_bar += s.acc_b * al_bar;
  S rab_bar = za_x_zb.dot(al_bar);
  Vec3T<S> zz_bar = rab * al_bar;
  // acc_a = zb . r / Lcb, acc_b = y . r / L, extension_acc = u . r
  const Vec3T<S> r = a - (S(2) * s.extension_rate * wu + L * wwu + L * rab * zu);
  const S aa_q = aa_bar * inv_Lcb, ab_q = ab_bar * inv_L;
  const Vec3T<S> r_bar = aa_q * zb + ab_q * y + ea_bar * u;
  zb_bar += aa_q * r;
  Lcb_bar -= aa_q * s.acc_a;
  y_bar += ab_q * r;
  L_bar -= ab_q * s.acc_b;
  u_bar += ea_bar * r;
  // r = a - known, known = 2 Ldot (w x u) + L w x (w x u) + L ra rb ((za x zb) x u)
  a_bar += r_bar;
  const Vec3T<S> k_bar = -r_bar;
  er_bar += S(2) * wu.dot(k_bar);
  Vec3T<S> wu_bar = (S(2) * s.extension_rate) * k_bar;
  const S zu_k = zu.dot(k_bar);
  L_bar += wwu.dot(k_bar) + rab * zu_k;
  rab_bar += L * zu_k;
  const Vec3T<S> wwu_bar = L * k_bar;
  const Vec3T<S> zu_bar = (L * rab) * k_bar;
  zz_bar += u.cross(zu_bar);
  u_bar += zu_bar.cross(za_x_zb);
  w_bar += wu.cross(wwu_bar);
  wu_bar += wwu_bar.cross(w);
  w_bar += u.cross(wu_bar);
  u_bar += wu_bar.cross(w);
  ra_bar += s.rate_b * rab_bar;
  rb_bar += s.rate_a * rab_bar;
  // za x zb (za constant)
  zb_bar += zz_bar.cross(za);
  // omega = ra za + rb zb
  ra_bar += za.dot(w_bar);
  rb_bar += zb.dot(w_bar);
  zb_bar += s.rate_b * w_bar;
  // rate_a = zb . v / Lcb, rate_b = y . v / L, extension_rate = u . v
  const S ra_q = ra_bar * inv_Lcb, rb_q = rb_bar * inv_L;
  v_bar += ra_q * zb + rb_q * y + er_bar * u;
  zb_bar += ra_q * v;
  Lcb_bar -= ra_q * s.rate_a;
  y_bar += rb_q * v;
  L_bar -= rb_q * s.rate_b;
  u_bar += er_bar * v;
  // Lcb = L cos_b
  L_bar += cb * Lcb_bar;
  cb_bar += L * Lcb_bar;
  // u, y, zb: the columns of rotation = Rb local; cross_rotation = Rb cross
  Mat3T<S> R_bar = bar.rotation;
  R_bar.col(0) += u_bar;
  R_bar.col(1) += y_bar;
  R_bar.col(2) += zb_bar;
  const Mat3T<S> l = Rb.transpose() * R_bar;
  const Mat3T<S> c = Rb.transpose() * bar.cross_rotation;
  // local = [ca cb, -ca sb, -sa; sa cb, -sa sb, ca; -sb, -cb, 0], cross = [ca, -sa, 0; sa, ca, 0; 0, 0, 1]
  const S ca_bar = cb * l(0, 0) - sb * l(0, 1) + l(1, 2) + c(0, 0) + c(1, 1);
  const S sa_bar = -l(0, 2) + cb * l(1, 0) - sb * l(1, 1) - c(0, 1) + c(1, 0);
  cb_bar += ca * l(0, 0) + sa * l(1, 0) - l(2, 1);
  const S sb_bar = -ca * l(0, 1) - sa * l(1, 1) - l(2, 0);
  // sb = -dl_z / L
  Vec3T<S> dl_bar = Vec3T<S>::Zero();
  dl_bar.z() -= sb_bar * inv_L;
  L_bar -= sb_bar * sb * inv_L;
  // ca = dl_x / rho, sa = dl_y / rho off the axis (else constants)
  const S inv_rho_safe = S(1) / select(off_axis, rho, S(1));
  const S ca_q = select(off_axis, ca_bar * inv_rho_safe, S(0)), sa_q = select(off_axis, sa_bar * inv_rho_safe, S(0));
  dl_bar.x() += ca_q;
  dl_bar.y() += sa_q;
  S rho_bar = -(ca_q * ca + sa_q * sa);
  // cos_b = rho / L
  rho_bar += cb_bar * inv_L;
  L_bar -= cb_bar * cb * inv_L;
  // angle_b = atan2(-dl_z, rho), rho^2 + dl_z^2 = L^2
  const S inv_L2 = inv_L * inv_L;
  dl_bar.z() -= bar.angle_b * rho * inv_L2;
  rho_bar += bar.angle_b * dl.z() * inv_L2;
  // angle_a = atan2(dl_y, dl_x)
  const S inv_rho = S(1) / rho, inv_rho2 = inv_rho * inv_rho;
  dl_bar.x() -= bar.angle_a * dl.y() * inv_rho2;
  dl_bar.y() += bar.angle_a * dl.x() * inv_rho2;
  // rho = |(dl_x, dl_y)|
  dl_bar.x() += rho_bar * dl.x() * inv_rho;
  dl_bar.y() += rho_bar * dl.y() * inv_rho;
  // L = |d|, dl = Rb^T d, d = p - origin
  p_bar += (L_bar * inv_L) * d + Rb * dl_bar;
}

/// The adjoints of the foot's motion (foot_bar, added to) from the adjoints
/// `seed` of every LegKinematics field, at the primal `foot` whose forward
/// solve_leg_kinematics made `k`.
template <class S>
void leg_kinematics_reverse(const LegModel& leg, const FootSample<S>& foot, const LegKinematics<S>& k,
                            const LegKinematics<S>& seed, FootSample<S>& foot_bar) {
  const StrutState<S>& main = k.struts[kMain];
  StrutState<S> main_bar = seed.struts[kMain];
  for (int kk = 0; kk < 2; ++kk) {
    const auto ks = static_cast<std::size_t>(kk);
    const auto j = static_cast<std::size_t>(kk + 1);
    const Vec3T<S>& s = k.ball[ks];
    const Vec3T<S>& vs = k.ball_velocity[ks];
    Vec3T<S> s_bar = seed.ball[ks], vs_bar = seed.ball_velocity[ks];
    const Vec3T<S> as_bar = [&] {
      Vec3T<S> x = seed.ball_acceleration[ks];
      strut_reverse(leg.hooke[j].rotation, leg.hooke[j].position, s, vs, k.ball_acceleration[ks], k.struts[j],
                    seed.struts[j], s_bar, vs_bar, x);
      return x;
    }();
    // as = alpha x s + omega x vs, vs = omega x s, s = R q
    main_bar.alpha += s.cross(as_bar);
    s_bar += as_bar.cross(main.alpha);
    main_bar.omega += vs.cross(as_bar);
    vs_bar += as_bar.cross(main.omega);
    main_bar.omega += s.cross(vs_bar);
    s_bar += vs_bar.cross(main.omega);
    const Vec3 q = Vec3(leg.struts[kMain].fixed_length, 0.0, 0.0) + leg.ball_in_o3[ks];
    main_bar.rotation += s_bar * q.template cast<S>().transpose();
  }
  strut_reverse(leg.hooke[kMain].rotation, leg.hooke[kMain].position, foot.position, foot.velocity,
                foot.acceleration, main, main_bar, foot_bar.position, foot_bar.velocity, foot_bar.acceleration);
}

}  // namespace landergait
