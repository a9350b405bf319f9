#pragma once
// Per-sample actuator energy: friction, mechanical power, and the
// electrical power of a ball-screw drive with a DC motor. Templated on the
// scalar so gradients come from automatic differentiation (and a hand-written
// reverse sweep, sample_cost_adjoint.hpp). Every non-smooth term has an exact
// form (for reporting) and a smooth form (for gradient-based solvers);
// docs/energy.md gives the equations. Branch-free on values: the exact forms
// pick with select() (scalar_ops.hpp), so a SIMD batch of samples works too.
#include <cmath>
#include <type_traits>

#include "landergait/model/actuator_model.hpp"
#include "landergait/common/scalar_ops.hpp"

namespace landergait {

/// What "energy" means for the cost.
enum class EnergyMetric {
  PositiveWork,   ///< integral of max(P, 0): no regeneration, mechanical
  AbsoluteWork,   ///< integral of |P|
  NetWork,        ///< integral of P
  Electrical,     ///< battery energy of the motors: copper, no-load and screw losses, regeneration
};

/// Smoothing of the non-smooth terms.
struct Smoothing {
  bool enabled = true;          ///< false: exact max, |.|, sign (for reporting)
  double velocity = 1e-4;       ///< m/s: sgn(v) ~ tanh(v / velocity)
  double power = 1e-3;          ///< W: max(P,0) ~ (P + sqrt(P^2 + power^2)) / 2
  double force = 1e-6;          ///< N: |F_perp| ~ sqrt(Fy^2 + Fz^2 + force^2) - force
  double brake = 1e-6;          ///< m/s: the holding brake's dead band |v| < v_b ~ a step of this width (brake_release)
};

namespace smooth {
/// Exact sign with a dead band of 1e-8 eps (1e-12 m/s by default): a rate that is zero up to
/// round-off (a path at rest) counts as zero, not as +-1.
template <class S> S sign(const S& x, double eps, bool on) {
  using std::tanh;
  if (on) return tanh(x / eps);
  const S band(1e-8 * eps);
  return select(x > band, S(1), select(x < -band, S(-1), S(0)));
}
template <class S> S positive_part(const S& x, double eps, bool on) {
  using std::sqrt;
  if (on) return S(0.5) * (x + sqrt(x * x + S(eps * eps)));
  return select(x > S(0), x, S(0));
}
template <class S> S abs(const S& x, double eps, bool on) {
  using std::sqrt;
  using std::abs;
  if (on) return sqrt(x * x + S(eps * eps));
  return abs(x);
}
/// Step from 0 (x << 0) to 1 (x >> 0).
template <class S> S step(const S& x, double eps, bool on) {
  using std::tanh;
  if (on) return S(0.5) * (S(1) + tanh(x / eps));
  return select(x > S(0), S(1), S(0));
}
/// The drive's motoring indicator s = [P > 0] (forward efficiency while the
/// motor drives the load, back-driven efficiency otherwise), from the
/// mechanical power P = F v and the rate v. A load held at rest is
/// back-driven (s = 0) in both versions: the exact one counts a rate inside
/// the sign's dead band (zero up to round-off) as rest; the smooth one,
/// (1 + tanh(x))/2 (1 - exp(-x^2)) with x = P / eps, is 0 at P = 0 for every
/// width. The plain smoothed step (1 + tanh(x))/2 is 1/2 at P = 0 for every
/// width: the mean of the two efficiencies for every stance leg that holds
/// the lander, a gap in the holding losses that no tightening closes.
template <class S> S motoring(const S& power, const S& v, double eps, double eps_v, bool on) {
  using std::exp;
  using std::tanh;
  if (on) {
    const S x = power / S(eps);
    return S(0.5) * (S(1) + tanh(x)) * (S(1) - exp(-(x * x)));
  }
  const S moving = sign(v, eps_v, false);
  return select(moving * moving * power > S(0), S(1), S(0));
}
}  // namespace smooth

/// The holding brake's engagement e (1: the brake carries the load, 0: the
/// motor does) as the share of the motor's torque that is left, 1 - e, with
/// tanh x, which the derivative reuses (brake_release_slope).
template <class S> struct BrakeRelease {
  S released{0};  ///< 1 - e: the torque is the unbraked torque times this
  S tanh_x{1};
};

/// Exact: the dead band e = [|v| < v_b]. Smooth: a step of width w around
/// |v| = v_b, e = (1 + tanh x) / (1 + tanh x0) with x = (v_b^2 - v^2) / (2 v_b w)
/// and x0 = v_b / (2 w). Near the band's edge x ~ (v_b - |v|) / w; x is a
/// polynomial in v, so e is smooth at v = 0 too; e = 1 at v = 0 for every
/// width (a load held at rest costs no current, as in the exact band: the
/// same reason as smooth::motoring's); e -> the exact band as w -> 0.
/// 1 - e = (tanh x0 - tanh x) / (1 + tanh x0) is computed as such, so it is
/// exactly 0 at rest on every scalar (a Jet divides by multiplying with the
/// reciprocal, and (1 + t) / (1 + t) would leave round-off there).
template <class S> BrakeRelease<S> brake_release(const S& v, double brake_speed, double width, bool on) {
  BrakeRelease<S> b;
  if (!on) {
    b.released = select(v * v < S(brake_speed * brake_speed), S(0), S(1));
    return b;
  }
  using std::tanh;
  const double x0 = brake_speed * brake_speed / (2.0 * brake_speed * width);  // x at v = 0, computed as x is
  const double t0 = std::tanh(x0);
  b.tanh_x = tanh((S(brake_speed * brake_speed) - v * v) / S(2.0 * brake_speed * width));
  b.released = (S(t0) - b.tanh_x) / S(1.0 + t0);
  return b;
}

/// d(1 - e)/dv of brake_release (exact: 0, the derivative of the branch
/// taken): -(1 - tanh^2 x) / (1 + tanh x0) dx/dv, dx/dv = -v / (v_b w).
template <class S> S brake_release_slope(const BrakeRelease<S>& b, const S& v, double brake_speed, double width, bool on) {
  if (!on) return S(0);
  const double t0 = std::tanh(brake_speed * brake_speed / (2.0 * brake_speed * width));
  return (S(1) - b.tanh_x * b.tanh_x) * v / S((1.0 + t0) * brake_speed * width);
}

/// Everything about one actuator at one sample.
template <class S> struct ActuatorSample {
  S friction{0};     ///< N, added to the drive force along +x
  S force{0};        ///< N, actuator force = Newton-Euler drive force + friction
  S power{0};        ///< W, mechanical power F v
  S current{0};      ///< A, motor current
  S electrical{0};   ///< W, motor terminal power V I
  S integrand{0};    ///< W, the metric's integrand
};

/// One side's Stribeck and force-magnitude intermediates (friction_terms).
template <class S> struct FrictionSideTerms {
  S x2{0};        ///< v^2 / vs^2 (+ a tiny offset)
  S q{0};         ///< x2^(delta/2) = |v/vs|^delta
  S stribeck{0};  ///< (Fs - Fc) exp(-q)
  S load{0};      ///< Fc + stribeck + mu F_perp, the force magnitude that sgn(v) multiplies
};

/// The friction force and the intermediates its reverse sweep needs
/// (sample_cost_adjoint.hpp): the one friction implementation. x2, q,
/// stribeck, load are the extension side's (all of it when symmetric).
template <class S> struct FrictionTerms {
  S sgn{0};       ///< sgn(v), smoothed or exact
  S x2{0};        ///< v^2 / vs^2 (+ a tiny offset)
  S q{0};         ///< x2^(delta/2) = |v/vs|^delta
  S stribeck{0};  ///< (Fs - Fc) exp(-q)
  S load{0};      ///< Fc + stribeck + mu F_perp, the force magnitude that sgn(v) multiplies
  S force{0};     ///< load sgn(v) + c v; asymmetric: w F_ext + (1 - w) F_ret
  // Asymmetric only:
  S extension_weight{1};            ///< w = step(v), smoothed or exact
  S extension_force{0};             ///< F_ext = load sgn + c_ext v
  S retraction_force{0};            ///< F_ret = retraction.load sgn + c_ret v
  FrictionSideTerms<S> retraction;  ///< the retraction side's intermediates
};

namespace detail {
/// One side of eq. F1 without its sign: Fc + (Fs - Fc) exp(-|v/vs|^delta) + mu F_perp.
template <class S, class P>
FrictionSideTerms<S> friction_side(const FrictionSide<P>& m, const P& exponent, const P& load_coefficient, const S& v,
                                   const S& f_perp) {
  using std::exp;
  using std::pow;
  // Model-data shortcuts (same values), only for plain-double parameters: no
  // Stribeck peak, or the common Gaussian exponent 2 (pow(x, 1) = x exactly).
  // A fit keeps every term so that each parameter has its derivative.
  constexpr bool data = std::is_same<P, double>::value;
  FrictionSideTerms<S> t;
  if (!data || m.static_force != m.coulomb) {
    // |v/vs|^delta as (v^2/vs^2)^(delta/2); the tiny offset keeps the derivative finite at v = 0.
    t.x2 = v * v / (S(m.stribeck_velocity) * S(m.stribeck_velocity)) + S(1e-300);
    if (data && exponent == 2.0)
      t.q = t.x2;
    else
      t.q = S(pow(t.x2, S(0.5) * S(exponent)));
    t.stribeck = (S(m.static_force) - S(m.coulomb)) * exp(-t.q);
  }
  t.load = S(m.coulomb) + t.stribeck + S(load_coefficient) * f_perp;
  return t;
}
}  // namespace detail

/// Friction in the direction of motion (docs/energy.md, eqs. F1, F1a) with its
/// intermediates. S is the value scalar (double, Jet, Batch), P the parameter
/// scalar: double for the lander model, a Jet (P = S) when fitting.
/// Asymmetric: the two sides blended by the step w = step(v) (smooth: tanh
/// with the sign's own width, so the gradient stays smooth; exact: select()).
template <class S, class P>
FrictionTerms<S> friction_terms(const FrictionParameters<P>& m, const S& v, const S& f_perp, const Smoothing& sm) {
  FrictionTerms<S> t;
  t.sgn = smooth::sign(v, sm.velocity, sm.enabled);
  const FrictionSideTerms<S> e =
      detail::friction_side(m.extension(), m.stribeck_exponent, m.load_coefficient, v, f_perp);
  t.x2 = e.x2;
  t.q = e.q;
  t.stribeck = e.stribeck;
  t.load = e.load;
  t.force = t.load * t.sgn + S(m.viscous) * v;
  if (m.asymmetric) {
    t.retraction = detail::friction_side(m.retraction, m.stribeck_exponent, m.load_coefficient, v, f_perp);
    t.extension_weight = smooth::step(v, sm.velocity, sm.enabled);
    t.extension_force = t.force;
    t.retraction_force = t.retraction.load * t.sgn + S(m.retraction.viscous) * v;
    t.force = t.extension_weight * t.extension_force + (S(1) - t.extension_weight) * t.retraction_force;
  }
  return t;
}

/// Friction force in the direction of motion (docs/energy.md, eq. F1).
template <class S, class P>
S friction_force(const FrictionParameters<P>& m, const S& v, const S& f_perp, const Smoothing& sm) {
  return friction_terms(m, v, f_perp, sm).force;
}

/// |F_perp| of the transverse joint force (link frame y, z), smoothed at 0;
/// `root` returns the square root it takes (the reverse sweep divides by it).
template <class S> S transverse_force(const S& fy, const S& fz, const Smoothing& sm, S& root) {
  using std::sqrt;
  if (!sm.enabled) return root = sqrt(fy * fy + fz * fz);
  root = sqrt(fy * fy + fz * fz + S(sm.force * sm.force));
  return root - S(sm.force);
}

/// Battery power of a motor at terminal power P_e of which `drawn` is drawn
/// (P_e > 0): drawn + eta_r (P_e - drawn), eta_r of the generated power returned.
template <class S> S battery_power(const S& electrical, const S& drawn, double regeneration_efficiency) {
  return drawn + S(regeneration_efficiency) * (electrical - drawn);
}

/// One actuator at one sample: drive force f (Newton-Euler), rate v = db/dt,
/// transverse joint force components (link frame y, z).
template <class S>
ActuatorSample<S> actuator_sample(const ActuatorModel& a, EnergyMetric metric, const Smoothing& sm, const S& f,
                                  const S& v, const S& fy, const S& fz) {
  ActuatorSample<S> out;
  S root;
  const S f_perp = transverse_force(fy, fz, sm, root);
  out.friction = friction_force(a.friction, v, f_perp, sm);
  out.force = f + out.friction;
  out.power = out.force * v;
  const DriveModel& d = a.drive;
  const double k = d.lead / (2.0 * M_PI * d.gear_ratio);  // m per motor radian
  const S omega = v / S(k);                                // motor speed, rad/s
  // Motor torque: 1/eta_f when the motor drives the load, eta_b when the load back-drives it.
  const S motoring = smooth::motoring(out.power, v, sm.power, sm.velocity, sm.enabled);
  S torque = out.force * S(k) * (motoring / S(d.efficiency_forward) + (S(1) - motoring) * S(d.efficiency_backward));
  if (d.holding_brake) {
    // The brake (or a self-locking screw) carries the load at rest, at zero current.
    torque = torque * brake_release(v, d.brake_speed, sm.brake, sm.enabled).released;
  }
  out.current = torque / S(d.torque_constant) + S(d.no_load_current) * smooth::sign(omega, sm.velocity / k, sm.enabled);
  out.electrical = S(d.torque_constant) * omega * out.current + S(d.resistance) * out.current * out.current;
  switch (metric) {
    case EnergyMetric::PositiveWork: out.integrand = smooth::positive_part(out.power, sm.power, sm.enabled); break;
    case EnergyMetric::AbsoluteWork: out.integrand = smooth::abs(out.power, sm.power, sm.enabled); break;
    case EnergyMetric::NetWork: out.integrand = out.power; break;
    case EnergyMetric::Electrical: {
      const S drawn = smooth::positive_part(out.electrical, sm.power, sm.enabled);
      out.integrand = battery_power(out.electrical, drawn, d.regeneration_efficiency);
      break;
    }
  }
  return out;
}

}  // namespace landergait
