// Speed of the energy evaluator (docs: benchmarks/README.md).
//   build/benchmarks/bench_energy --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/simd/sample_block.hpp"

using namespace landergait;

namespace {
const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}
}  // namespace

// One leg-sample: kinematics + Newton-Euler + energy of the three actuators.
static void BM_LegSample(benchmark::State& state) {
  const Leg leg(lander(), LegNumber(1));
  const FootTrajectory tr = sample_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  LegSample<double> s;
  std::size_t i = 0;
  const ActuatorModel& a = leg.model().struts[0].actuator;
  Smoothing sm;
  for (auto _ : state) {
    leg.evaluate(tr[i], s);
    double e = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const Vec3 F = s.kinematics.struts[j].rotation.transpose() * s.dynamics.prismatic_force[j];
      e += actuator_sample(a, EnergyMetric::Electrical, sm, s.dynamics.drive_force[j], s.kinematics.struts[j].extension_rate, F.y(), F.z()).integrand;
    }
    benchmark::DoNotOptimize(e);
    i = (i + 1) % tr.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegSample);

// The evaluator's kernel (sample_block.hpp), 4 samples a block in SIMD
// lanes, for each instruction set this CPU runs: kinematics, Newton-Euler,
// the three actuators' energy terms (exact and smoothed), the 24 margins and
// the condition number; time per sample.
static void BM_SampleKernel(benchmark::State& state, const std::string& isa) {
  const detail::SampleKernelInfo& k = detail::sample_kernel(isa);
  const Leg leg(lander(), LegNumber(1));
  const FootTrajectory tr = sample_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  std::vector<detail::SampleBlockInput> blocks;
  for (std::size_t i = 0; i + detail::kSampleBlock <= tr.size(); i += detail::kSampleBlock) {
    detail::SampleBlockInput in;
    in.count = detail::kSampleBlock;
    for (std::size_t l = 0; l < static_cast<std::size_t>(detail::kSampleBlock); ++l) in.feet[l] = tr[i + l];
    blocks.push_back(in);
  }
  detail::SampleBlockRequest rq;
  rq.leg = &leg;
  detail::SampleBlockOutput out;
  std::size_t i = 0;
  for (auto _ : state) {
    k.kernel(rq, blocks[i], out);
    benchmark::DoNotOptimize(out.cost[0].actuators[0].integrand);
    i = (i + 1) % blocks.size();
  }
  state.SetItemsProcessed(state.iterations() * detail::kSampleBlock);
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(state.iterations() * detail::kSampleBlock),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Kinematics and Newton-Euler only.
static void BM_LegDynamicsOnly(benchmark::State& state) {
  const Leg leg(lander(), LegNumber(1));
  const FootTrajectory tr = sample_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  LegSample<double> s;
  std::size_t i = 0;
  for (auto _ : state) {
    leg.evaluate(tr[i], s);
    benchmark::DoNotOptimize(s.dynamics.drive_force[0]);
    i = (i + 1) % tr.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegDynamicsOnly);

// The full evaluator on the paper's 400-sample swing step (cost and report).
static void BM_SwingStepEnergy(benchmark::State& state, const std::string& isa) {
  EnergyOptions o;
  o.instruction_set = isa;
  const LegEnergyEvaluator ev(lander(), LegNumber(1), o);
  const FootTrajectory tr = sample_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(tr).total);
}

// The same plus the exact gradient of the cost with respect to all 9
// via-point parameters (reverse sweep).
static void BM_SwingStepGradient(benchmark::State& state, const std::string& isa) {
  EnergyOptions o;
  o.instruction_set = isa;
  o.gradient = true;
  const LegEnergyEvaluator ev(lander(), LegNumber(1), o);
  const ParametrizedTrajectory tr = parametrize_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(tr).gradient(0));
}

// What the swing problem asks at a new point: the cost gradient and the
// Jacobian of the 24 margins at 50 of the 400 samples (reverse sweeps).
static void BM_SwingStepGradientAndLimitJacobian(benchmark::State& state) {
  EnergyOptions o;
  o.gradient = true;
  o.margin_jacobian = true;
  for (int k = 0; k < 50; ++k) o.jacobian_samples.push_back(static_cast<int>(std::lround(k * 399.0 / 49.0)));
  const LegEnergyEvaluator ev(lander(), LegNumber(1), o);
  const ParametrizedTrajectory tr = parametrize_in_leg(paper_swing_step(), step_frame(lander(), LegNumber(1)), 400);
  for (auto _ : state) benchmark::DoNotOptimize(ev.evaluate(tr).margin_jacobian(0, 0));
}
BENCHMARK(BM_SwingStepGradientAndLimitJacobian)->Unit(benchmark::kMicrosecond);

// Every instruction set this CPU runs, widest last.
static const bool registered = [] {
  for (const detail::SampleKernelInfo& k : detail::sample_kernels()) {
    if (!k.supported) continue;
    benchmark::RegisterBenchmark(("BM_SampleKernel/" + k.name).c_str(), BM_SampleKernel, k.name);
    benchmark::RegisterBenchmark(("BM_SwingStepEnergy/" + k.name).c_str(), BM_SwingStepEnergy, k.name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_SwingStepGradient/" + k.name).c_str(), BM_SwingStepGradient, k.name)->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

BENCHMARK_MAIN();
