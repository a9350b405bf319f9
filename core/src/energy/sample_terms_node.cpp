// One leg's energy terms on a recorded pass as a single tape node
// (energy/sample_terms_node.hpp): the forward is sample_terms<double> on the
// inputs' values, the reverse its hand-written vector-Jacobian product. The
// node keeps the inputs' values, the metric and the smoothing (so the
// reverse needs nothing but the leg's model, which outlives the tape's use)
// and recomputes the forward's intermediates in its reverse.
#include "landergait/energy/sample_terms_node.hpp"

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

/// A thread's LegSample for the double forward and the reverse: only the
/// entries sample_terms reads are set (for_each_input), and only those read.
LegSample<double>& scratch(int which) {
  thread_local LegSample<double> s[2];
  return s[which];
}

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  LegSample<double>& p = scratch(0);
  LegSample<double>& bar = scratch(1);
  terms_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);
  SampleTerms<double> seed;
  terms_node_detail::for_each_output(seed, [&](double& x) { x = *output_adjoint++; });
  sample_terms_reverse(leg, metric_of(values + kInputCount), smoothing_of(values + kInputCount), p, seed, bar);
  terms_node_detail::for_each_input(bar, node_layout::AdjointAdder{inputs, adjoint});
}

}  // namespace

void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Taped>& ws,
                  SampleTerms<Taped>& out) {
  std::array<double, kInputCount + kSettingCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  node_layout::InputRecorder record{values.data(), inputs.data()};
  LegSample<double>& p = scratch(0);
  terms_node_detail::for_each_input_of(record, ws, p);
  put_settings(metric, sm, values.data() + kInputCount);
  SampleTerms<double> d;
  landergait::sample_terms(leg, metric, sm, p, d);
  node_layout::OutputIndices index;
  if (record.on_tape())
    index.start(Tape::active()->node(&reverse, &leg.model(), values.data(), values.size(), inputs.data(),
                                     inputs.size(), kOutputCount));
  terms_node_detail::for_each_output_of([&](double x, Taped& to) { to = Taped(x, index.next()); }, d, out);
}

}  // namespace autodiff
}  // namespace landergait
