#pragma once
// The evaluator's inner kernel: a block of up to kSampleBlock samples
// through the kinematics, Newton-Euler, the energy terms (exact and
// smoothed), the condition number and, on request, the reverse sweep, with
// the samples in SIMD lanes. The kernel is compiled once per instruction
// set (baseline x86-64 and AVX2+FMA) and chosen when the program runs, so
// one binary is portable and fast. In and out are plain doubles (and Vec3,
// which Eigen never over-aligns): nothing whose layout depends on the
// instruction set crosses between the two.
// Internal to the evaluator; public only for its tests and benchmarks.
#include <array>
#include <string>
#include <vector>

#include "landergait/energy/energy_model.hpp"
#include "landergait/model/leg.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/energy/sample_terms.hpp"

namespace landergait::detail {

inline constexpr int kSampleBlock = 4;

struct SampleBlockInput {
  int count = 0;                  ///< samples used, 1..kSampleBlock (the rest repeat the last one)
  std::array<FootSample<double>, kSampleBlock> feet;
  std::array<bool, kSampleBlock> margin_jacobian{};  ///< which samples need it
};

struct SampleBlockOutput {
  std::array<SampleTerms<double>, kSampleBlock> exact;     ///< unsmoothed terms (reports)
  std::array<SampleTerms<double>, kSampleBlock> cost;      ///< with the options' smoothing (the cost)
  std::array<JointLimitState, kSampleBlock> joints;        ///< for the limit checks
  std::array<std::array<double, 9>, kSampleBlock> gradient;  ///< d cost integrand / d(p, v, a), if asked
  /// d margins / d(p, v, a) of the samples input.margin_jacobian names,
  /// row-major 24 x 9. Plain arrays, not Eigen matrices: a fixed-size Eigen
  /// matrix is aligned differently with AVX, and this struct crosses builds.
  std::array<std::array<double, kMarginsPerSample * 9>, kSampleBlock> margin_jacobian;
};

struct SampleBlockRequest {
  const Leg* leg = nullptr;
  EnergyMetric metric = EnergyMetric::Electrical;
  Smoothing smoothing;
  bool gradient = false;
};

// Layouts that differ between instruction sets would break the kernels
// silently; a member Eigen over-aligns under AVX would show here.
static_assert(alignof(SampleBlockInput) == alignof(double), "plain data only");
static_assert(alignof(SampleBlockOutput) == alignof(double), "plain data only");
static_assert(alignof(SampleBlockRequest) == alignof(double), "plain data only");
static_assert(alignof(Leg) == alignof(double), "plain data only");

using SampleBlockKernel = void (*)(const SampleBlockRequest&, const SampleBlockInput&, SampleBlockOutput&);

/// An instruction set the kernel is built for.
struct SampleKernelInfo {
  std::string name;         ///< "baseline" (x86-64 SSE2, 2 lanes), "avx2" (AVX2 + FMA, 4 lanes)
  int lanes = 0;
  SampleBlockKernel kernel = nullptr;
  bool supported = false;   ///< this CPU can run it
};
/// Every kernel built into the library, baseline first.
const std::vector<SampleKernelInfo>& sample_kernels();
/// The widest kernel this CPU supports, or the one named (InputError if it
/// is unknown or unsupported here).
const SampleKernelInfo& sample_kernel(const std::string& name = "auto");

/// The kernels themselves (one translation unit each).
void sample_block_baseline(const SampleBlockRequest&, const SampleBlockInput&, SampleBlockOutput&);
void sample_block_avx2(const SampleBlockRequest&, const SampleBlockInput&, SampleBlockOutput&);
bool sample_block_avx2_built();

}  // namespace landergait::detail
