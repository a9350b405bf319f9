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
void unpack(const double* values, LegSample<double>& ws) {
  int i = 0;
  terms_node_detail::for_each_input(ws, [&](double& x) { x = values[i++]; });
}

void reverse(const void* context, const double* values, const std::int32_t* inputs, const double* output_adjoint,
             double* adjoint) {
  const LegModel& leg = *static_cast<const LegModel*>(context);
  LegSample<double>& p = scratch(0);
  LegSample<double>& bar = scratch(1);
  unpack(values, p);
  terms_node_detail::for_each_input(bar, [](double& x) { x = 0.0; });
  SampleTerms<double> seed;
  int o = 0;
  terms_node_detail::for_each_output(seed, [&](double& x) { x = output_adjoint[o++]; });
  sample_terms_reverse(leg, metric_of(values + kInputCount), smoothing_of(values + kInputCount), p, seed, bar);
  int i = 0;
  terms_node_detail::for_each_input(bar, [&](double& x) {
    const std::int32_t at = inputs[i++];
    if (at >= 0) adjoint[at] += x;
  });
}

}  // namespace

void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Taped>& ws,
                  SampleTerms<Taped>& out) {
  std::array<double, kInputCount + kSettingCount> values;
  std::array<std::int32_t, kInputCount> inputs;
  int i = 0;
  bool on_tape = false;
  terms_node_detail::for_each_input(ws, [&](const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i++)] = x.index;
    on_tape = on_tape || !x.constant();
  });
  put_settings(metric, sm, values.data() + kInputCount);
  LegSample<double>& p = scratch(0);
  unpack(values.data(), p);
  SampleTerms<double> d;
  landergait::sample_terms(leg, metric, sm, p, d);
  int first = -1;  // no input on the tape: constant outputs
  if (on_tape)
    first = Tape::active()->node(&reverse, &leg.model(), values.data(), values.size(), inputs.data(), inputs.size(),
                                 kOutputCount);
  std::array<const double*, kOutputCount> from;
  int n = 0;
  terms_node_detail::for_each_output(d, [&](const double& x) { from[static_cast<std::size_t>(n++)] = &x; });
  int o = 0;
  terms_node_detail::for_each_output(out, [&](Taped& x) {
    const double v = *from[static_cast<std::size_t>(o)];
    x = first < 0 ? Taped(v) : Taped(v, first + o);
    ++o;
  });
}

}  // namespace autodiff
}  // namespace landergait
