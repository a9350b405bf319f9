#pragma once
// The block kernel, written once and compiled per instruction set by
// sample_block_baseline.cpp and sample_block_avx2.cpp (see sample_block.hpp).
#include "landergait/simd/sample_block.hpp"
#include "landergait/energy/sample_cost_adjoint.hpp"
#include "landergait/simd/simd_batch.hpp"

namespace landergait::detail {
// Every name here lives in the instruction set's inline namespace, so the
// two translation units never share a template instantiation.
inline namespace LANDERGAIT_SIMD_ABI {

template <int W> struct BlockWorkspace {
  FootSample<Batch<W>> foot;
  LegSample<Batch<W>> sample;
  SampleTerms<Batch<W>> exact, cost;
  CostAdjointWorkspace<Batch<W>> adjoint;
  Eigen::Matrix<Batch<W>, 9, 1> gradient;
  Eigen::Matrix<Batch<W>, kMarginsPerSample, 9> margin_jacobian;
};

template <int W> void lane_terms(const SampleTerms<Batch<W>>& b, int l, SampleTerms<double>& out) {
  for (std::size_t j = 0; j < 3; ++j) {
    const ActuatorSample<Batch<W>>& a = b.actuators[j];
    out.actuators[j] = {a.friction[l], a.force[l], a.power[l], a.current[l], a.electrical[l], a.integrand[l]};
  }
  for (std::size_t k = 0; k < b.margins.size(); ++k) out.margins[k] = b.margins[k][l];
}

/// Samples first..first+W-1 of the block in W lanes.
template <int W>
void run_lanes(const SampleBlockRequest& rq, const SampleBlockInput& in, int first, SampleBlockOutput& out,
               BlockWorkspace<W>& ws) {
  const Leg& leg = *rq.leg;
  for (int l = 0; l < W; ++l) {
    const FootSample<double>& f = in.feet[static_cast<std::size_t>(std::min(first + l, in.count - 1))];
    ws.foot.time.set(l, f.time);
    for (int k = 0; k < 3; ++k) {
      ws.foot.position(k).set(l, f.position(k));
      ws.foot.velocity(k).set(l, f.velocity(k));
      ws.foot.acceleration(k).set(l, f.acceleration(k));
    }
  }
  leg.evaluate(ws.foot, ws.sample);
  Smoothing exact = rq.smoothing;
  exact.enabled = false;
  sample_terms(leg, rq.metric, exact, ws.sample, ws.exact);
  if (rq.smoothing.enabled) sample_terms(leg, rq.metric, rq.smoothing, ws.sample, ws.cost);
  const Batch<W> cond = actuator_condition_number(actuator_jacobian(ws.sample.kinematics));
  if (rq.gradient) sample_cost_gradient(leg, rq.metric, rq.smoothing, ws.sample, ws.gradient, ws.adjoint);
  bool jacobian = false;
  for (int l = 0; l < W && first + l < in.count; ++l) jacobian = jacobian || in.margin_jacobian[static_cast<std::size_t>(first + l)];
  // Every lane's margin Jacobian (reverse sweeps) when one of them is asked for.
  if (jacobian) sample_margin_jacobian(leg, rq.smoothing, ws.sample, ws.margin_jacobian, ws.adjoint);
  for (int l = 0; l < W && first + l < in.count; ++l) {
    const auto i = static_cast<std::size_t>(first + l);
    lane_terms(ws.exact, l, out.exact[i]);
    if (rq.smoothing.enabled) lane_terms(ws.cost, l, out.cost[i]);
    else out.cost[i] = out.exact[i];
    JointLimitState& js = out.joints[i];
    for (std::size_t j = 0; j < 3; ++j) {
      const StrutState<Batch<W>>& s = ws.sample.kinematics.struts[j];
      js.extension[j] = s.extension[l];
      js.angle_a[j] = s.angle_a[l];
      js.angle_b[j] = s.angle_b[l];
      js.cos_b[j] = s.cos_b[l];
    }
    js.condition_number = cond[l];
    if (rq.gradient)
      for (int k = 0; k < 9; ++k) out.gradient[i][static_cast<std::size_t>(k)] = ws.gradient(k)[l];
    if (in.margin_jacobian[i])
      for (int k = 0; k < kMarginsPerSample; ++k)
        for (int c = 0; c < 9; ++c) out.margin_jacobian[i][static_cast<std::size_t>(9 * k + c)] = ws.margin_jacobian(k, c)[l];
  }
}

template <int W> void run_block(const SampleBlockRequest& rq, const SampleBlockInput& in, SampleBlockOutput& out) {
  static_assert(kSampleBlock % W == 0, "a block is a whole number of batches");
  // One workspace per thread, built once: no allocation and no set-up per block.
  thread_local BlockWorkspace<W> ws;
  for (int first = 0; first < in.count; first += W) run_lanes<W>(rq, in, first, out, ws);
}

}  // namespace LANDERGAIT_SIMD_ABI
}  // namespace landergait::detail
