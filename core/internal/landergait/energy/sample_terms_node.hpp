#pragma once
// One leg's energy terms at a sample (sample_terms, sample_terms.hpp) as a
// single node of a recorded pass (autodiff/tape_scalar.hpp, Tape::node): the
// forward runs sample_terms<double> on the inputs' values, and the reverse
// below is the hand-written vector-Jacobian product of every output (each
// actuator's friction, force, power, current, terminal power and integrand,
// and the leg's 24 margins) with respect to every input sample_terms reads:
// each strut's drive force, rate, extension, Hooke angles, frame (each
// entry independent) and prismatic force. The actuators' part is
// actuator_sample_adjoint (sample_cost_adjoint.hpp), the swing kernel's own
// reverse of actuator_sample, seeded on all its outputs; sample_terms
// itself reads no base motion, so the swing kernel's reverse holds for a
// moving base as it is. Templated on the scalar, branch-free on values,
// allocation-free. docs/energy.md, "The energy terms as a tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/energy/sample_cost_adjoint.hpp"
#include "landergait/energy/sample_terms.hpp"

namespace landergait {
namespace terms_node_detail {

/// Calls f(x, y, ...) for every scalar that sample_terms reads of a
/// LegSample, in a fixed order (the node's input layout), on the same entry
/// of each of the LegSamples ws (the Taped inputs, their values, their adjoints).
template <class F, class... L> void for_each_input_of(F&& f, L&... ws) {
  for (std::size_t j = 0; j < 3; ++j) {
    f(ws.dynamics.drive_force[j]...);
    f(ws.kinematics.struts[j].extension_rate...);
    f(ws.kinematics.struts[j].extension...);
    f(ws.kinematics.struts[j].angle_a...);
    f(ws.kinematics.struts[j].angle_b...);
    node_layout::mat3(f, ws.kinematics.struts[j].rotation...);
    node_layout::vec3(f, ws.dynamics.prismatic_force[j]...);
  }
}
/// Calls f(x) for every scalar that sample_terms reads of a LegSample (for_each_input_of on one).
template <class L, class F> void for_each_input(L& ws, F&& f) { for_each_input_of(f, ws); }
inline constexpr int kInputCount = 3 * 17;

/// Calls f(x, y, ...) for every output of sample_terms, on the same entry of
/// each of the SampleTerms: each actuator's terms, then the margins.
template <class F, class... T> void for_each_output_of(F&& f, T&... terms) {
  for (std::size_t j = 0; j < 3; ++j) {
    f(terms.actuators[j].friction...);
    f(terms.actuators[j].force...);
    f(terms.actuators[j].power...);
    f(terms.actuators[j].current...);
    f(terms.actuators[j].electrical...);
    f(terms.actuators[j].integrand...);
  }
  for (std::size_t m = 0; m < static_cast<std::size_t>(kMarginsPerSample); ++m) f(terms.margins[m]...);
}
/// Calls f(x) for every output of sample_terms (for_each_output_of on one).
template <class T, class F> void for_each_output(T& terms, F&& f) { for_each_output_of(f, terms); }
inline constexpr int kOutputCount = 3 * 6 + kMarginsPerSample;

}  // namespace terms_node_detail

/// The adjoints of sample_terms' inputs (`bar`, added to, at the entries
/// terms_node_detail::for_each_input lists) from its outputs' adjoints
/// `seed`, at the primal `ws`. Exact mode (sm.enabled false): the derivative
/// of the branch taken, as the recorded template gives.
template <class S>
void sample_terms_reverse(const LegModel& m, EnergyMetric metric, const Smoothing& sm, const LegSample<S>& ws,
                          const SampleTerms<S>& seed, LegSample<S>& bar) {
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = ws.kinematics.struts[j];
    StrutState<S>& sb = bar.kinematics.struts[j];
    const Vec3T<S>& P = ws.dynamics.prismatic_force[j];
    const Vec3T<S> F = s.rotation.transpose() * P;  // as sample_terms computes it
    const S& f = ws.dynamics.drive_force[j];
    const S& v = s.extension_rate;
    // Stroke and Hooke margins: b - lo, hi - b, theta - lo, hi - theta.
    sb.extension += seed.margins[kStrokeLowerMargin + j] - seed.margins[kStrokeUpperMargin + j];
    sb.angle_a += seed.margins[kHookeMargin + 4 * j] - seed.margins[kHookeMargin + 1 + 4 * j];
    sb.angle_b += seed.margins[kHookeMargin + 2 + 4 * j] - seed.margins[kHookeMargin + 3 + 4 * j];
    // Force and power margins: limit - |F|, limit - |P| (the smoothing's |.|) seed F and P.
    const adjoint_detail::ActuatorForceTape<S> t =
        adjoint_detail::actuator_force(m.struts[j].actuator.friction, sm, f, v, F.y(), F.z());
    S force_slope, power_slope;
    adjoint_detail::abs_with_derivative(t.force, sm.force, sm.enabled, force_slope);
    adjoint_detail::abs_with_derivative(t.power, sm.power, sm.enabled, power_slope);
    ActuatorSample<S> a = seed.actuators[j];
    a.force -= seed.margins[kForceMargin + j] * force_slope;
    a.power -= seed.margins[kPowerMargin + j] * power_slope;
    // The actuator: every output seeded.
    S fy_bar{0}, fz_bar{0};
    adjoint_detail::actuator_sample_adjoint(m.struts[j].actuator, metric, sm, f, v, F.y(), F.z(), a, true,
                                            bar.dynamics.drive_force[j], sb.extension_rate, fy_bar, fz_bar);
    // F = R^T P: F.y = R.col(1) . P, F.z = R.col(2) . P.
    sb.rotation.col(1) += fy_bar * P;
    sb.rotation.col(2) += fz_bar * P;
    bar.dynamics.prismatic_force[j] += fy_bar * s.rotation.col(1) + fz_bar * s.rotation.col(2);
  }
}

}  // namespace landergait
