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
// those). The forward runs actuator_sample<double> (energy_model.hpp, the
// double path's own function) on the inputs' values; the reverse below is
// the hand-written vector-Jacobian product of the integrands:
// actuator_sample_adjoint (sample_cost_adjoint.hpp, the swing kernel's own
// reverse of actuator_sample) seeded on the integrand alone, which reverses
// the drive only for the Electrical metric. sample_terms itself reads no
// base motion, so the swing kernel's reverse holds for a moving base as it
// is. Templated on the scalar, branch-free on values, allocation-free.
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
inline constexpr int kInputCount = 3 * 11;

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

/// The adjoints of the integrands' inputs (`bar`, added to, at the entries
/// terms_node_detail::for_each_input lists) from the integrands' adjoints
/// `integrand_seed` (actuator j's in entry j), at the primal `ws`. Exact
/// mode (sm.enabled false): the derivative of the branch taken, as the
/// recorded template gives.
template <class S>
void sample_terms_reverse(const LegModel& m, EnergyMetric metric, const Smoothing& sm, const LegSample<S>& ws,
                          const std::array<S, 3>& integrand_seed, LegSample<S>& bar) {
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = ws.kinematics.struts[j];
    StrutState<S>& sb = bar.kinematics.struts[j];
    const Vec3T<S>& P = ws.dynamics.prismatic_force[j];
    const adjoint_detail::ActuatorInputs<S> in = adjoint_detail::actuator_inputs(ws, j);
    ActuatorSample<S> seed;
    seed.integrand = integrand_seed[j];
    S fy_bar{0}, fz_bar{0};
    adjoint_detail::actuator_sample_adjoint(m.struts[j].actuator, metric, sm, in.f, in.v, in.fy, in.fz, seed, false,
                                            bar.dynamics.drive_force[j], sb.extension_rate, fy_bar, fz_bar);
    // F_y = R e_y . P, F_z = R e_z . P.
    sb.rotation.col(1) += fy_bar * P;
    sb.rotation.col(2) += fz_bar * P;
    bar.dynamics.prismatic_force[j] += fy_bar * s.rotation.col(1) + fz_bar * s.rotation.col(2);
  }
}

}  // namespace landergait
