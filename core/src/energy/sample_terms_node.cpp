// One leg's energy terms on a recorded pass as a single tape node
// (energy/sample_terms_node.hpp): the forward is actuator_sample<double> on
// the inputs' values, making the three integrands only; the reverse their
// hand-written vector-Jacobian product. The node keeps the inputs' values,
// the metric and the smoothing (so the reverse needs nothing but the leg's
// model, which outlives the tape's use) and recomputes the forward's
// intermediates in its reverse.
#include "landergait/energy/sample_terms_node.hpp"

#include <limits>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using terms_node_detail::kInputCount;
using terms_node_detail::kOutputCount;
constexpr int kSettingCount = 6;  // metric, smoothing (enabled, velocity, power, force, brake)

void put_settings(EnergyMetric metric, const Smoothing& sm, double* v) {
  v[0] = static_cast<double>(static_cast<int>(metric));
  v[1] = sm.enabled ? 1.0 : 0.0;
  v[2] = sm.velocity;
  v[3] = sm.power;
  v[4] = sm.force;
  v[5] = sm.brake;
}
EnergyMetric metric_of(const double* v) { return static_cast<EnergyMetric>(static_cast<int>(v[0])); }
Smoothing smoothing_of(const double* v) {
  Smoothing sm;
  sm.enabled = v[1] != 0.0;
  sm.velocity = v[2];
  sm.power = v[3];
  sm.force = v[4];
  sm.brake = v[5];
  return sm;
}

/// A thread's LegSamples for the double forward and the reverse: only the
/// entries the integrands read are set (for_each_input), and only those read.
LegSample<double>& scratch(int which) { return node_layout::thread_scratch<LegSample<double>>(which); }

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  LegSample<double>& p = scratch(0);
  LegSample<double>& bar = scratch(1);
  terms_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);
  const std::array<double, 3> seed{{output_adjoint[0], output_adjoint[1], output_adjoint[2]}};
  sample_terms_reverse(leg, metric_of(values + kInputCount), smoothing_of(values + kInputCount), p, seed, bar);
  terms_node_detail::for_each_input(bar, node_layout::AdjointAdder{inputs, adjoint});
}

}  // namespace

void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Taped>& ws,
                  SampleTerms<Taped>& out) {
  static_assert(kOutputCount == 3, "the node makes the three integrands");
  std::array<double, kInputCount + kSettingCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  LegSample<double>& p = scratch(0);
  terms_node_detail::for_each_input_of(record, ws, p);
  put_settings(metric, sm, values.data() + kInputCount);
  const LegModel& m = leg.model();
  std::array<double, 3> integrand;
  for (std::size_t j = 0; j < 3; ++j) {
    const adjoint_detail::ActuatorInputs<double> in = adjoint_detail::actuator_inputs(p, j);
    integrand[j] = actuator_sample(m.struts[j].actuator, metric, sm, in.f, in.v, in.fy, in.fz).integrand;
  }
  node_layout::OutputIndices index;
  if (record.on_tape())
    index.start(Tape::active()->node(&reverse, &m, values.data(), values.size(), inputs.data(), inputs.size(),
                                     kOutputCount));
  for (std::size_t j = 0; j < 3; ++j) out.actuators[j].integrand = Taped(integrand[j], index.next());
  terms_node_detail::for_each_unmade(out, [](Taped& x) { x = Taped(std::numeric_limits<double>::quiet_NaN()); });
}

}  // namespace autodiff
}  // namespace landergait
