#pragma once
// One leg's energy terms at a sample (sample_terms, sample_terms.hpp) as a
// single node of a recorded pass (autodiff/tape_scalar.hpp, Tape::node). The
// node makes only what a recorded pass reads of them: the three actuators'
// integrands (the cycle gradient's sample_integrand<Taped> sums them; no
// Taped path reads a margin or another actuator term). Every other
// SampleTerms field (each actuator's friction, force, power, current and
// terminal power, and the 24 margins) is a quiet NaN with no tape index
// (for_each_unmade_of), so that a reader added later makes the energy NaN
// instead of getting a value without its derivative. Its inputs are what the
// integrands read: each strut's drive force, rate, the frame's y and z
// columns (each entry independent) and the prismatic force; not the
// extension, the Hooke angles or the frame's x column (only the margins read
// those). Each integrand reads only its own strut's 11 inputs, so the node's
// forward takes their partial derivatives at once (integrand_and_partials
// below: actuator_adjoint, sample_cost_adjoint.hpp, the swing kernel's own
// reverse of actuator_sample seeded on the integrand alone, which reverses
// the drive only for the Electrical metric, and whose forward part repeats
// actuator_sample's expressions, the same values) and keeps them; its
// reverse is their product with the integrands' seeds. With no input on the
// tape the forward is actuator_sample<double> (energy_model.hpp, the double
// path's own function) alone. sample_terms itself reads no base motion, so
// the swing kernel's reverse holds for a moving base as it is. Templated on
// the scalar, branch-free on values, allocation-free.
// docs/energy.md, "The energy terms as a tape node".
#include "landergait/autodiff/node_layout.hpp"
#include "landergait/energy/sample_cost_adjoint.hpp"
#include "landergait/energy/sample_terms.hpp"

namespace landergait {
namespace terms_node_detail {

/// Calls f(x, y, ...) for every scalar that the integrands read of a
/// LegSample, in a fixed order (the node's input layout), on the same entry
/// of each of the LegSamples ws (the Taped inputs, their values, their adjoints).
template <class F, class... L> void for_each_input_of(F&& f, L&... ws) {
  for (std::size_t j = 0; j < 3; ++j) {
    f(ws.dynamics.drive_force[j]...);
    f(ws.kinematics.struts[j].extension_rate...);
    for (int c = 1; c < 3; ++c)  // F_y = R e_y . P, F_z = R e_z . P
      for (int r = 0; r < 3; ++r) f(ws.kinematics.struts[j].rotation(r, c)...);
    node_layout::vec3(f, ws.dynamics.prismatic_force[j]...);
  }
}
/// Calls f(x) for every scalar that the integrands read of a LegSample (for_each_input_of on one).
template <class L, class F> void for_each_input(L& ws, F&& f) { for_each_input_of(f, ws); }
inline constexpr std::size_t kInputsPerStrut = 11;  ///< f, v, R e_y, R e_z, P
inline constexpr int kInputCount = 3 * static_cast<int>(kInputsPerStrut);

/// Calls f(x, y, ...) for every output the node makes, on the same entry of
/// each of the SampleTerms: each actuator's integrand.
template <class F, class... T> void for_each_output_of(F&& f, T&... terms) {
  for (std::size_t j = 0; j < 3; ++j) f(terms.actuators[j].integrand...);
}
/// Calls f(x) for every output the node makes (for_each_output_of on one).
template <class T, class F> void for_each_output(T& terms, F&& f) { for_each_output_of(f, terms); }
inline constexpr int kOutputCount = 3;

/// Calls f(x, y, ...) for every SampleTerms scalar the node does not make (a
/// quiet NaN with no tape index on a recorded pass): each actuator's
/// friction, force, power, current and terminal power, then the margins.
/// With for_each_output_of, every scalar of a SampleTerms.
template <class F, class... T> void for_each_unmade_of(F&& f, T&... terms) {
  for (std::size_t j = 0; j < 3; ++j) {
    f(terms.actuators[j].friction...);
    f(terms.actuators[j].force...);
    f(terms.actuators[j].power...);
    f(terms.actuators[j].current...);
    f(terms.actuators[j].electrical...);
  }
  for (std::size_t m = 0; m < static_cast<std::size_t>(kMarginsPerSample); ++m) f(terms.margins[m]...);
}
/// Calls f(x) for every SampleTerms scalar the node does not make (for_each_unmade_of on one).
template <class T, class F> void for_each_unmade(T& terms, F&& f) { for_each_unmade_of(f, terms); }
inline constexpr int kUnmadeCount = 3 * 5 + kMarginsPerSample;

}  // namespace terms_node_detail

/// Actuator j's integrand, and through `partial` its derivatives w.r.t. the
/// strut's inputs in the node's layout (for_each_input's kInputsPerStrut
/// entries of strut j: f, v, R e_y, R e_z, P), at the primal `ws`:
/// actuator_adjoint (actuator_sample_adjoint seeded on the integrand; the
/// drive reversed for the Electrical metric only), then F_y = R e_y . P,
/// F_z = R e_z . P to the frame's columns and the prismatic force. Exact
/// mode (sm.enabled false): the derivative of the branch taken, as the
/// recorded template gives.
template <class S>
S integrand_and_partials(const LegModel& m, EnergyMetric metric, const Smoothing& sm, const LegSample<S>& ws,
                         std::size_t j, std::array<S, terms_node_detail::kInputsPerStrut>& partial) {
  const StrutState<S>& s = ws.kinematics.struts[j];
  const Vec3T<S>& P = ws.dynamics.prismatic_force[j];
  const adjoint_detail::ActuatorInputs<S> in = adjoint_detail::actuator_inputs(ws, j);
  S f_bar{0}, v_bar{0}, fy_bar{0}, fz_bar{0};
  const S integrand = adjoint_detail::actuator_adjoint(m.struts[j].actuator, metric, sm, in.f, in.v, in.fy, in.fz,
                                                       f_bar, v_bar, fy_bar, fz_bar);
  partial[0] = f_bar;
  partial[1] = v_bar;
  for (int r = 0; r < 3; ++r) {
    const auto i = static_cast<std::size_t>(r);
    partial[2 + i] = fy_bar * P[r];
    partial[5 + i] = fz_bar * P[r];
    partial[8 + i] = fy_bar * s.rotation(r, 1) + fz_bar * s.rotation(r, 2);
  }
  return integrand;
}

}  // namespace landergait
