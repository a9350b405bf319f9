#pragma once
// Exact derivatives of one sample's actuator-level outputs with respect to
// the foot's position, velocity and acceleration (O0) by a hand-written
// reverse sweep (adjoint), for the swing phase (base at rest, no foot force).
// It reuses the primal LegSample that Leg::evaluate filled and walks the
// model's stages backwards:
//   drive and transverse forces -> prismatic forces -> ball forces (the three
//   2x2 solves) -> inertial wrenches -> body motions -> auxiliary strut
//   kinematics -> ball kinematics -> main strut kinematics.
// The dynamic stages (up to the body motions) are the sibling of the forward
// Newton-Euler pass, dynamics/leg_dynamics_adjoint.hpp; the kinematic ones
// are here.
// leg_reverse_sweep does that for any seeds (adjoints of each strut's drive
// force, transverse force, extension rate, extension and angles); on top of
// it, sample_cost_gradient gives the gradient of the summed energy integrand
// and sample_margin_jacobian the Jacobian of the 24 margins of sample_terms.
// Both equal forward mode (ceres::Jet<double, 9>) to round-off
// (tests/core/sample_cost_adjoint_test.cpp) at a fraction of its cost.
// docs/energy.md, "Exact gradient by a reverse sweep".
//
// Rotation adjoints. Every strut frame R (and cross frame C) enters through
// its columns e_k; a variation of the frame is a small rotation dR = [dphi]x R,
// so the adjoint of R is carried as the vector tau = sum_k e_k x ebar_k
// (dcost = tau . dphi). For a strut, dphi = dtheta_a z_a + dtheta_b z_b with
// dtheta_a = z_b . dp / (L cos theta_b), dtheta_b = y . dp / L, the same map as
// the rates from v (strut_kinematics.hpp), which turns tau into a foot (or
// ball) position adjoint. A vector q = R q_local contributes q x qbar; a
// vector q_local = R^T q contributes (R qbar_local) x q.
//
// Templated on the scalar and branch-free on values (select, min_of, max_of
// from scalar_ops.hpp): it also runs on a SIMD batch of samples. Branches are
// on options and model data only. Allocation-free; thread-safe with one
// workspace per thread.
#include <array>
#include <cmath>

#include "landergait/dynamics/leg_dynamics_adjoint.hpp"
#include "landergait/energy/energy_model.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/energy/sample_terms.hpp"
#include "landergait/common/scalar_ops.hpp"

namespace landergait {

/// Everything the reverse sweep accumulates; fixed size, reused across samples.
template <class S> struct CostAdjointWorkspace : LegDynamicsAdjointWorkspace<S> {
  std::array<S, 3> integrand{{S(0), S(0), S(0)}};  ///< per actuator, as actuator_sample(...).integrand
};

namespace adjoint_detail {

/// Throws std::logic_error: the swing sweep was handed a stance-phase primal.
/// Out of line, so the SIMD kernels that inline the sweep carry no exception code.
[[noreturn]] void refuse_moving_base();

/// What actuator_sample reads from strut j (sample_terms.hpp): the drive
/// force, the rate and the transverse force (link frame y, z).
template <class S> struct ActuatorInputs {
  S f{0}, v{0}, fy{0}, fz{0};
};
template <class S> ActuatorInputs<S> actuator_inputs(const LegSample<S>& primal, std::size_t j) {
  const StrutState<S>& s = primal.kinematics.struts[j];
  const Vec3T<S>& P = primal.dynamics.prismatic_force[j];
  return {primal.dynamics.drive_force[j], s.extension_rate, s.rotation.col(1).dot(P), s.rotation.col(2).dot(P)};
}

/// smooth::abs(x, eps, on), and through `derivative` its derivative:
/// x / sqrt(x^2 + eps^2), or copysign(1, x) as ceres::abs gives (-1 at x = -0).
template <class S> S abs_with_derivative(const S& x, double eps, bool on, S& derivative) {
  if (on) {
    using std::sqrt;
    const S h = sqrt(x * x + S(eps * eps));
    derivative = x / h;
    return h;
  }
  using std::abs;
  derivative = select(S(1) / x < S(0), S(-1), S(1));
  return abs(x);
}

/// smooth::positive_part(x, eps, on), and through `derivative` its
/// derivative: (1 + x / sqrt(x^2 + eps^2)) / 2, or [x > 0].
template <class S> S positive_part_with_derivative(const S& x, double eps, bool on, S& derivative) {
  if (on) {
    using std::sqrt;
    const S h = sqrt(x * x + S(eps * eps));
    derivative = S(0.5) * (S(1) + x / h);
    return S(0.5) * (x + h);
  }
  derivative = select(x > S(0), S(1), S(0));
  return smooth::positive_part(x, eps, false);
}

/// The actuator force F = f + F_friction(v, F_perp(fy, fz)) and power P = F v
/// with the intermediates their reverse needs, from actuator_sample's own
/// functions (energy_model.hpp): the same values.
template <class S> struct ActuatorForceTape {
  S root{0};                 ///< the square root in F_perp
  FrictionTerms<S> friction;
  S force{0}, power{0};
};
template <class S>
ActuatorForceTape<S> actuator_force(const FrictionModel& fm, const Smoothing& sm, const S& f, const S& v, const S& fy,
                                    const S& fz) {
  ActuatorForceTape<S> t;
  const S f_perp = transverse_force(fy, fz, sm, t.root);
  t.friction = friction_terms(fm, v, f_perp, sm);
  t.force = f + t.friction.force;
  t.power = t.force * v;
  return t;
}

/// Reverse of actuator_force: from the adjoints of F and P, adds the
/// derivatives w.r.t. f, v, fy, fz. Exact mode: the derivative of the branch taken.
template <class S>
void actuator_force_adjoint(const FrictionModel& fm, const Smoothing& sm, const ActuatorForceTape<S>& t, const S& v,
                            const S& fy, const S& fz, S force_bar, const S& power_bar, S& f_bar, S& v_bar, S& fy_bar,
                            S& fz_bar) {
  // P = F v
  force_bar += power_bar * v;
  v_bar += power_bar * t.force;
  // F = f + F_friction
  f_bar += force_bar;
  const FrictionTerms<S>& fr = t.friction;
  // Asymmetric: F_friction = w F_ext + (1 - w) F_ret, w = step(v) = (1 + sgn) / 2 when smooth.
  S extension_bar = force_bar, retraction_bar{0};
  if (fm.asymmetric) {
    extension_bar = force_bar * fr.extension_weight;
    retraction_bar = force_bar * (S(1) - fr.extension_weight);
    if (sm.enabled)
      v_bar += force_bar * (fr.extension_force - fr.retraction_force) * S(0.5 / sm.velocity) * (S(1) - fr.sgn * fr.sgn);
  }
  // One side: F_side = load sgn + c v, load = Fc + stribeck + mu f_perp.
  S fp_bar{0};
  auto side = [&](const FrictionSide<double>& m, const FrictionSideTerms<S>& st, const S& side_bar) {
    v_bar += S(m.viscous) * side_bar;
    const S load_bar = side_bar * fr.sgn;
    // sgn = tanh(v / eps_v) (exact: constant)
    if (sm.enabled) v_bar += side_bar * st.load * S(1.0 / sm.velocity) * (S(1) - fr.sgn * fr.sgn);
    // stribeck = (Fs - Fc) exp(-q), q = x2^(delta/2), x2 = v^2 / vs^2 + tiny
    if (m.static_force != m.coulomb) {
      const S q_bar = -st.stribeck * load_bar;
      const S x2_bar = q_bar * S(0.5 * fm.stribeck_exponent) * st.q / st.x2;  // q / x2 = x2^(delta/2 - 1)
      v_bar += x2_bar * S(2.0 / (m.stribeck_velocity * m.stribeck_velocity)) * v;
    }
    fp_bar += S(fm.load_coefficient) * load_bar;
  };
  side(fm.extension(), {fr.x2, fr.q, fr.stribeck, fr.load}, extension_bar);
  if (fm.asymmetric) side(fm.retraction, fr.retraction, retraction_bar);
  // f_perp = sqrt(fy^2 + fz^2 (+ eps_F^2)) (- eps_F)
  if (fm.load_coefficient != 0.0) {
    fp_bar = fp_bar / t.root;
    fy_bar += fp_bar * fy;
    fz_bar += fp_bar * fz;
  }
}

/// The drive's intermediates (motor speed, efficiency, brake, current and
/// terminal power) from the actuator force F, the power P and the rate v:
/// actuator_sample's expressions in the same order (same values), with the
/// tanh and exp its reverse reuses.
template <class S> struct DriveTape {
  double k = 0.0;  ///< m per motor radian
  S omega{0}, xp{0}, tp{0}, gp{0}, eff{0}, torque0{0}, sgn_w{0}, current{0}, electrical{0};
  BrakeRelease<S> brake;
};
template <class S> DriveTape<S> drive_forward(const DriveModel& d, const Smoothing& sm, const S& force, const S& power, const S& v) {
  using std::exp;
  using std::tanh;
  const bool on = sm.enabled;
  DriveTape<S> t;
  t.k = d.lead / (2.0 * M_PI * d.gear_ratio);
  t.omega = v / S(t.k);
  // motoring = (1 + tanh x)/2 (1 - exp(-x^2)), x = P / eps (smooth::motoring); tanh and exp kept for the derivative.
  t.xp = power / S(sm.power);
  t.tp = on ? tanh(t.xp) : S(0);
  t.gp = on ? exp(-(t.xp * t.xp)) : S(0);
  const S motoring = on ? S(0.5) * (S(1) + t.tp) * (S(1) - t.gp) : smooth::motoring(power, v, sm.power, sm.velocity, false);
  t.eff = motoring / S(d.efficiency_forward) + (S(1) - motoring) * S(d.efficiency_backward);
  t.torque0 = force * S(t.k) * t.eff;
  S torque = t.torque0;
  if (d.holding_brake) {
    t.brake = brake_release(v, d.brake_speed, sm.brake, on);
    torque = t.torque0 * t.brake.released;
  }
  t.sgn_w = smooth::sign(t.omega, sm.velocity / t.k, on);
  t.current = torque / S(d.torque_constant) + S(d.no_load_current) * t.sgn_w;
  t.electrical = S(d.torque_constant) * t.omega * t.current + S(d.resistance) * t.current * t.current;
  return t;
}

/// Reverse of drive_forward: from the adjoints of the terminal power and the
/// current, adds the derivatives w.r.t. F, P and v. Exact mode: the
/// derivative of the branch taken.
template <class S>
void drive_adjoint(const DriveModel& d, const Smoothing& sm, const DriveTape<S>& t, const S& force, const S& v,
                   const S& electrical_bar, const S& current_seed, S& force_bar, S& power_bar, S& v_bar) {
  const bool on = sm.enabled;
  const double k = t.k;
  // electrical = kt omega I + R I^2
  const S current_bar = (S(d.torque_constant) * t.omega + S(2.0 * d.resistance) * t.current) * electrical_bar + current_seed;
  S omega_bar = S(d.torque_constant) * t.current * electrical_bar;
  // current = torque / kt + I0 sgn(omega): d tanh(x/e)/dx = (1 - tanh^2)/e
  if (on) omega_bar += S(d.no_load_current * k / sm.velocity) * (S(1) - t.sgn_w * t.sgn_w) * current_bar;
  const S torque_bar = current_bar / S(d.torque_constant);
  S torque0_bar = torque_bar;
  if (d.holding_brake) {
    // torque = torque0 (1 - e), 1 - e = brake_release(v) (exact: a constant branch)
    torque0_bar = torque_bar * t.brake.released;
    if (on) v_bar += torque_bar * t.torque0 * brake_release_slope(t.brake, v, d.brake_speed, sm.brake, on);
  }
  // torque0 = F k (s / eta_f + (1 - s) eta_b), s = step(P)
  force_bar += torque0_bar * S(k) * t.eff;
  if (on) {
    const S motoring_bar = torque0_bar * force * S(k * (1.0 / d.efficiency_forward - d.efficiency_backward));
    // d motoring / dP = ((1 - tanh^2 x)(1 - exp(-x^2))/2 + (1 + tanh x) x exp(-x^2)) / eps
    power_bar += motoring_bar * (S(0.5) * (S(1) - t.tp * t.tp) * (S(1) - t.gp) + (S(1) + t.tp) * t.xp * t.gp) / S(sm.power);
  }
  // omega = v / k
  v_bar += omega_bar / S(k);
}

/// Reverse of actuator_sample (energy_model.hpp) for seeds on any of its
/// outputs (`seed`: the adjoints of friction, force, power, current,
/// electrical and integrand): returns the integrand and adds the derivatives
/// w.r.t. the drive force f, the rate v and the transverse components fy,
/// fz. The drive (current, terminal power) is reversed for the Electrical
/// metric, or for every metric when `drive_outputs` (seeds on the current
/// or the terminal power). The forward part repeats actuator_sample's
/// expressions in the same order (same value); each reverse block names the
/// forward line it reverses. Exact mode: the derivative of the branch taken.
template <class S>
S actuator_sample_adjoint(const ActuatorModel& act, EnergyMetric metric, const Smoothing& sm, const S& f, const S& v,
                          const S& fy, const S& fz, const ActuatorSample<S>& seed, bool drive_outputs, S& f_bar,
                          S& v_bar, S& fy_bar, S& fz_bar) {
  const DriveModel& d = act.drive;
  const bool on = sm.enabled;
  // ---- forward ----
  const ActuatorForceTape<S> t = actuator_force(act.friction, sm, f, v, fy, fz);
  const S& power = t.power;
  // friction = F - f: its seed is F's, less f's.
  S force_bar = seed.force + seed.friction, power_bar = seed.power;
  f_bar -= seed.friction;
  S integrand{0}, slope{0};
  switch (metric) {
    case EnergyMetric::PositiveWork:
      // integrand = positive_part(P)
      integrand = positive_part_with_derivative(power, sm.power, on, slope);
      power_bar += seed.integrand * slope;
      break;
    case EnergyMetric::AbsoluteWork:
      // integrand = |P|
      integrand = abs_with_derivative(power, sm.power, on, slope);
      power_bar += seed.integrand * slope;
      break;
    case EnergyMetric::NetWork:  // integrand = P
      integrand = power;
      power_bar += seed.integrand;
      break;
    case EnergyMetric::Electrical: break;
  }
  if (metric == EnergyMetric::Electrical || drive_outputs) {
    const DriveTape<S> dt = drive_forward(d, sm, t.force, power, v);
    S electrical_bar = seed.electrical;
    if (metric == EnergyMetric::Electrical) {
      // integrand = drawn + eta_r (P_e - drawn), drawn = positive_part(P_e)
      S drawn_bar;
      const S drawn = positive_part_with_derivative(dt.electrical, sm.power, on, drawn_bar);
      const double eta_r = d.regeneration_efficiency;
      integrand = battery_power(dt.electrical, drawn, eta_r);
      electrical_bar += seed.integrand * (S(eta_r) + S(1.0 - eta_r) * drawn_bar);
    }
    // ---- reverse of the drive ----
    drive_adjoint(d, sm, dt, t.force, v, electrical_bar, seed.current, force_bar, power_bar, v_bar);
  }
  // ---- reverse of the mechanical part ----
  actuator_force_adjoint(act.friction, sm, t, v, fy, fz, force_bar, power_bar, f_bar, v_bar, fy_bar, fz_bar);
  return integrand;
}

/// Reverse of actuator_sample(...).integrand alone: returns the integrand and
/// adds its derivatives w.r.t. f, v, fy, fz (actuator_sample_adjoint seeded
/// on the integrand).
template <class S>
S actuator_adjoint(const ActuatorModel& act, EnergyMetric metric, const Smoothing& sm, const S& f, const S& v,
                   const S& fy, const S& fz, S& f_bar, S& v_bar, S& fy_bar, S& fz_bar) {
  ActuatorSample<S> seed;
  seed.integrand = S(1);
  return actuator_sample_adjoint(act, metric, sm, f, v, fy, fz, seed, false, f_bar, v_bar, fy_bar, fz_bar);
}

/// The adjoint of a strut's end point p from the adjoints of its frame (tau),
/// of L = |p - U|, of L cos theta_b and of its two angles: dL = u . dp,
/// d(L cos_b) = (cos_b u - sin_b y) . dp with sin_b = -za . u,
/// dtheta_a = zb . dp / (L cos_b), dtheta_b = y . dp / L, and the frame turns
/// by dphi = dtheta_a za + dtheta_b zb.
template <class S>
Vec3T<S> tip_position_adjoint(const StrutState<S>& s, const Vec3T<S>& tau, const S& L_bar, const S& Lcb_bar,
                              const S& angle_a_bar, const S& angle_b_bar) {
  const Vec3T<S> u = s.rotation.col(0);
  const Vec3T<S> y = s.rotation.col(1);
  const S L = s.length;
  const S theta_a_bar = s.axis_a.dot(tau) + angle_a_bar;
  const S theta_b_bar = s.axis_b.dot(tau) + angle_b_bar;
  const S sb = -s.axis_a.dot(u);
  return (L_bar + Lcb_bar * s.cos_b) * u + (theta_b_bar / L - Lcb_bar * sb) * y +
         (theta_a_bar / (L * s.cos_b)) * s.axis_b;
}

/// Reverse of solve_strut (strut_kinematics.hpp): from the adjoints of its
/// outputs in `b`, the adjoints of its inputs p, v, a (added to b.tip,
/// b.tip_velocity, b.tip_acceleration).
template <class S> void strut_adjoint(const StrutState<S>& s, StrutAdjoint<S>& b) {
  const Vec3T<S> u = s.rotation.col(0);
  const Vec3T<S> y = s.rotation.col(1);
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  const Vec3T<S>& w = s.omega;
  const Vec3T<S>& v = s.tip_velocity;
  const S L = s.length, Lcb = L * s.cos_b;
  const S ra = s.rate_a, rb = s.rate_b, rab = ra * rb;
  const Vec3T<S> zz = za.cross(zb);
  // alpha = acc_a za + acc_b zb + ra rb (za x zb)
  const S aa_bar = b.acc_a + za.dot(b.alpha);
  const S ab_bar = zb.dot(b.alpha);
  S rab_bar = zz.dot(b.alpha);
  Vec3T<S> zz_bar = rab * b.alpha;
  Vec3T<S> zb_bar = s.acc_b * b.alpha;
  // acc_a = zb . r / Lcb, acc_b = y . r / L, with r = a - known in the basis {u, y, zb}
  const Vec3T<S> r = s.extension_acc * u + (s.acc_b * L) * y + (s.acc_a * Lcb) * zb;
  const Vec3T<S> r_bar = (aa_bar / Lcb) * zb + (ab_bar / L) * y;
  zb_bar += (aa_bar / Lcb) * r;
  Vec3T<S> y_bar = (ab_bar / L) * r;
  S Lcb_bar = -aa_bar * s.acc_a / Lcb;
  S L_bar = -ab_bar * s.acc_b / L;
  // r = a - known, known = 2 e (w x u) + L w x (w x u) + L ra rb (zz x u)
  b.tip_acceleration += r_bar;
  const Vec3T<S> wu = w.cross(u), wwu = w.cross(wu), k3 = zz.cross(u);
  S e_bar = b.extension_rate - S(2) * wu.dot(r_bar);
  L_bar -= (wwu + rab * k3).dot(r_bar);
  rab_bar -= L * k3.dot(r_bar);
  const Vec3T<S> wwu_bar = -L * r_bar;
  const Vec3T<S> wu_bar = (-S(2) * s.extension_rate) * r_bar + wwu_bar.cross(w);
  Vec3T<S> w_bar = b.omega + wu.cross(wwu_bar) + u.cross(wu_bar);
  const Vec3T<S> k3_bar = (-L * rab) * r_bar;
  Vec3T<S> u_bar = wu_bar.cross(w) + k3_bar.cross(zz);
  zz_bar += u.cross(k3_bar);
  zb_bar += zz_bar.cross(za);  // zz = za x zb
  S ra_bar = b.rate_a + rb * rab_bar;
  S rb_bar = ra * rab_bar;
  // omega = ra za + rb zb
  ra_bar += za.dot(w_bar);
  rb_bar += zb.dot(w_bar);
  zb_bar += rb * w_bar;
  // extension_rate = u . v, rate_b = y . v / L, rate_a = zb . v / Lcb
  b.tip_velocity += e_bar * u + (rb_bar / L) * y + (ra_bar / Lcb) * zb;
  u_bar += e_bar * v;
  y_bar += (rb_bar / L) * v;
  zb_bar += (ra_bar / Lcb) * v;
  L_bar -= rb_bar * rb / L;
  Lcb_bar -= ra_bar * ra / Lcb;
  // The frame R = [u y zb] from the direction; extension b = L - B.
  const Vec3T<S> tau = b.tau + u.cross(u_bar) + y.cross(y_bar) + zb.cross(zb_bar);
  b.tip += tip_position_adjoint(s, tau, S(L_bar + b.extension), Lcb_bar, b.angle_a, b.angle_b);
}

/// The sweep's kinematic stages: adds the rate and position seeds to the
/// strut adjoints `sa`, then reverses the auxiliary struts, the balls and the
/// main strut down to the foot's (p, v, a).
template <class S>
void kinematics_adjoint(const LegKinematics<S>& K, const LegSeeds<S>& seeds, std::array<StrutAdjoint<S>, 3>& sa,
                        Eigen::Matrix<S, 9, 1>& gradient) {
  for (std::size_t j = 0; j < 3; ++j) {
    sa[j].extension_rate += seeds[j].extension_rate;
    sa[j].extension += seeds[j].extension;
    sa[j].angle_a += seeds[j].angle_a;
    sa[j].angle_b += seeds[j].angle_b;
  }
  // ---- auxiliary strut kinematics, then the balls: s = R c_k, vs = w x s, as = al x s + w x vs ----
  StrutAdjoint<S>& bm = sa[kMain];
  const StrutState<S>& main = K.struts[kMain];
  for (std::size_t a = 0; a < 2; ++a) {
    StrutAdjoint<S>& b = sa[a + 1];
    adjoint_detail::strut_adjoint(K.struts[a + 1], b);
    const Vec3T<S>& s = K.ball[a];
    const Vec3T<S>& vs = K.ball_velocity[a];
    const Vec3T<S> vs_bar = b.tip_velocity + b.tip_acceleration.cross(main.omega);
    bm.alpha += s.cross(b.tip_acceleration);
    bm.omega += vs.cross(b.tip_acceleration) + s.cross(vs_bar);
    const Vec3T<S> s_bar = b.tip + b.tip_acceleration.cross(main.alpha) + vs_bar.cross(main.omega);
    bm.tau += s.cross(s_bar);
  }

  // ---- main strut kinematics: the foot's p, v, a ----
  adjoint_detail::strut_adjoint(main, bm);
  gradient.template segment<3>(0) = bm.tip;
  gradient.template segment<3>(3) = bm.tip_velocity;
  gradient.template segment<3>(6) = bm.tip_acceleration;
}

}  // namespace adjoint_detail

/// The reverse sweep from actuator-level seeds: the gradient w.r.t. the
/// foot's (p, v, a) in O0 (order p, v, a) of
///   sum_j seeds[j] . (f_j, F_j,y, F_j,z, b_j', b_j, theta_a,j, theta_b,j),
/// the drive force, the transverse force (link frame y, z), the rate, the
/// extension and the Hooke angles of each strut. `primal` is the LegSample
/// that leg.evaluate(foot, primal) filled (swing phase: base at rest, gravity
/// leg.gravity(), no foot force). Allocation-free; branch-free on values.
template <class S>
void leg_reverse_sweep(const Leg& leg, const LegSample<S>& primal, const LegSeeds<S>& seeds,
                       Eigen::Matrix<S, 9, 1>& gradient, CostAdjointWorkspace<S>& ws) {
  // The sweep has no transport terms of a moving base and no foot-force terms.
  if (!primal.dynamics.base_at_rest || !exactly_zero(primal.dynamics.foot_force))
    adjoint_detail::refuse_moving_base();
  for (auto& a : ws.struts) a = StrutAdjoint<S>();
  adjoint_detail::dynamics_adjoint(leg, primal, seeds, ws);
  adjoint_detail::kinematics_adjoint(primal.kinematics, seeds, ws.struts, gradient);
}

/// The same for seeds on the kinematic outputs only (rates, extensions,
/// angles; the force seeds are ignored): the kinematic stages alone, a
/// fraction of the full sweep's cost.
template <class S>
void leg_kinematic_reverse_sweep(const LegKinematics<S>& kinematics, const LegSeeds<S>& seeds,
                                 Eigen::Matrix<S, 9, 1>& gradient, CostAdjointWorkspace<S>& ws) {
  for (auto& a : ws.struts) a = StrutAdjoint<S>();
  adjoint_detail::kinematics_adjoint(kinematics, seeds, ws.struts, gradient);
}

/// Value of the summed integrand sum_j actuator_sample(...).integrand and its
/// gradient w.r.t. the foot's (p, v, a) in O0 (order p, v, a); `primal` is the
/// LegSample that leg.evaluate(foot, primal) filled (swing phase: base at rest,
/// gravity leg.gravity(), no foot force). Allocation-free; branch-free on values.
template <class S>
S sample_cost_gradient(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<S>& primal,
                       Eigen::Matrix<S, 9, 1>& gradient, CostAdjointWorkspace<S>& ws) {
  const LegModel& m = leg.model();
  // ---- energy terms: integrand_j = actuator_sample(f_j, v_j, F_j.y, F_j.z) gives the seeds ----
  LegSeeds<S> seeds{};
  S value{0};
  for (std::size_t j = 0; j < 3; ++j) {
    const adjoint_detail::ActuatorInputs<S> in = adjoint_detail::actuator_inputs(primal, j);
    StrutSeed<S>& e = seeds[j];
    ws.integrand[j] = adjoint_detail::actuator_adjoint(m.struts[j].actuator, metric, sm, in.f, in.v, in.fy, in.fz,
                                                       e.drive_force, e.extension_rate, e.transverse_y, e.transverse_z);
    value += ws.integrand[j];
  }
  leg_reverse_sweep(leg, primal, seeds, gradient, ws);
  return value;
}

/// The Jacobian G (kMarginsPerSample x 9) of one sample's margins
/// (sample_terms.hpp, same order; force and power margins with the
/// smoothing's |.|; no margin depends on the metric) w.r.t. the foot's
/// (p, v, a) in O0, for the `primal` that leg.evaluate filled (swing phase).
/// Per strut: one full sweep seeded with the derivatives of the actuator
/// force F_j = f_j + F_friction(b_j', F_perp) and one kinematic sweep for the
/// rate b_j' give the force and power rows (P_j = F_j b_j'); the position
/// rows (b_j, theta_a, theta_b: p only) are closed-form, chained through the
/// ball centre for the auxiliary struts. Equals forward mode to round-off.
/// Allocation-free; branch-free on values.
template <class S>
void sample_margin_jacobian(const Leg& leg, const Smoothing& sm, const LegSample<S>& primal,
                            Eigen::Matrix<S, kMarginsPerSample, 9>& G, CostAdjointWorkspace<S>& ws) {
  using adjoint_detail::tip_position_adjoint;
  const LegModel& m = leg.model();
  const LegKinematics<S>& K = primal.kinematics;
  const S zero(0), one(1);
  const Vec3T<S> no_turn = adjoint_detail::zero3<S>();
  Eigen::Matrix<S, 9, 1> force_grad, rate_grad;
  G.setZero();
  for (std::size_t j = 0; j < 3; ++j) {
    const int r = static_cast<int>(j);
    // ---- force and power: F_j = f_j + F_friction(b_j', F_perp,j), P_j = F_j b_j' ----
    const FrictionModel& fm = m.struts[j].actuator.friction;
    const adjoint_detail::ActuatorInputs<S> in = adjoint_detail::actuator_inputs(primal, j);
    const adjoint_detail::ActuatorForceTape<S> t = adjoint_detail::actuator_force(fm, sm, in.f, in.v, in.fy, in.fz);
    LegSeeds<S> seeds{};
    StrutSeed<S>& e = seeds[j];
    adjoint_detail::actuator_force_adjoint(fm, sm, t, in.v, in.fy, in.fz, one, zero, e.drive_force, e.extension_rate,
                                           e.transverse_y, e.transverse_z);
    leg_reverse_sweep(leg, primal, seeds, force_grad, ws);
    LegSeeds<S> rate{};
    rate[j].extension_rate = one;
    leg_kinematic_reverse_sweep(K, rate, rate_grad, ws);
    S force_slope, power_slope;  // d|F|/dF, d|P|/dP
    adjoint_detail::abs_with_derivative(t.force, sm.force, sm.enabled, force_slope);
    adjoint_detail::abs_with_derivative(t.power, sm.power, sm.enabled, power_slope);
    G.row(kForceMargin + r) = (-force_slope * force_grad).transpose();
    G.row(kPowerMargin + r) = (-power_slope * (in.v * force_grad + t.force * rate_grad)).transpose();

    // ---- position level: rows of (b_j, theta_a, theta_b) w.r.t. the strut's end point ----
    const StrutState<S>& s = K.struts[j];
    std::array<Vec3T<S>, 3> rows{{tip_position_adjoint(s, no_turn, one, zero, zero, zero),
                                  tip_position_adjoint(s, no_turn, zero, zero, one, zero),
                                  tip_position_adjoint(s, no_turn, zero, zero, zero, one)}};
    // An auxiliary strut ends at the ball S = R_1 c: dS = dphi_1 x S turns an
    // adjoint w of S into the main frame's tau = S x w.
    if (j > 0)
      for (Vec3T<S>& w : rows)
        w = tip_position_adjoint(K.struts[kMain], Vec3T<S>(K.ball[j - 1].cross(w)), zero, zero, zero, zero);
    G.template block<1, 3>(kStrokeLowerMargin + r, 0) = rows[0].transpose();
    G.template block<1, 3>(kStrokeUpperMargin + r, 0) = -rows[0].transpose();
    for (int k = 0; k < 2; ++k) {
      const int row = kHookeMargin + 4 * r + 2 * k;
      G.template block<1, 3>(row, 0) = rows[static_cast<std::size_t>(k + 1)].transpose();
      G.template block<1, 3>(row + 1, 0) = -rows[static_cast<std::size_t>(k + 1)].transpose();
    }
  }
}

}  // namespace landergait
