// One leg's energy terms on a recorded pass as a single tape node
// (energy/sample_terms_node.hpp), making the three integrands only. The
// forward takes each integrand with its partial derivatives w.r.t. its
// strut's inputs (integrand_and_partials) and the node keeps those
// partials; the reverse adds their product with the integrands' seeds to the
// inputs' adjoints (no model, no recomputation). With no input on the tape
// the forward is actuator_sample<double> alone and records nothing.
#include "landergait/energy/sample_terms_node.hpp"

#include <algorithm>
#include <limits>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using terms_node_detail::kInputCount;
using terms_node_detail::kInputsPerStrut;
using terms_node_detail::kOutputCount;

/// values: integrand j's partials w.r.t. inputs kInputsPerStrut j, ... (the strut's own).
void reverse(const void*, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  for (std::size_t j = 0; j < 3; ++j) {
    const double seed = output_adjoint[j];
    for (std::size_t k = j * kInputsPerStrut; k < (j + 1) * kInputsPerStrut; ++k)
      if (inputs[k] >= 0) adjoint[inputs[k]] += seed * values[k];
  }
}

}  // namespace

void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Taped>& ws,
                  SampleTerms<Taped>& out) {
  static_assert(kOutputCount == 3, "the node makes the three integrands");
  node_layout::NodeInputs<static_cast<std::size_t>(kInputCount)> node;
  LegSample<double>& p = node_layout::thread_scratch<LegSample<double>>(0);  // only the inputs set and read
  terms_node_detail::for_each_input_of(node.recorder(), ws, p);
  const LegModel& m = leg.model();
  const bool on_tape = node.on_tape();
  std::array<double, 3> integrand;
  for (std::size_t j = 0; j < 3; ++j) {
    if (on_tape) {
      std::array<double, kInputsPerStrut> partial;
      integrand[j] = integrand_and_partials(m, metric, sm, p, j, partial);
      std::copy(partial.begin(), partial.end(), node.values.begin() + static_cast<std::ptrdiff_t>(j * kInputsPerStrut));
    } else {
      const adjoint_detail::ActuatorInputs<double> in = adjoint_detail::actuator_inputs(p, j);
      integrand[j] = actuator_sample(m.struts[j].actuator, metric, sm, in.f, in.v, in.fy, in.fz).integrand;
    }
  }
  node_layout::OutputIndices index = node.make(&reverse, nullptr, kOutputCount);
  for (std::size_t j = 0; j < 3; ++j) out.actuators[j].integrand = Taped(integrand[j], index.next());
  terms_node_detail::for_each_unmade(out, [](Taped& x) { x = Taped(std::numeric_limits<double>::quiet_NaN()); });
}

}  // namespace autodiff
}  // namespace landergait
