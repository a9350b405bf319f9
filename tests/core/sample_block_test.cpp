// The evaluator's block kernel is built once per instruction set: every
// build must give the one-sample model's values, so results never depend
// on the CPU a study runs on.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/simd/sample_block.hpp"
#include "landergait/energy/sample_cost_adjoint.hpp"
#include "test_support.hpp"

using namespace landergait;
using namespace landergait::detail;
using landergait::test::reference_lander;

namespace {
constexpr const char* kAvx2NotBuiltReason = "a Debug build or a non-x86-64 compiler";

bool avx2_kernel_built() {
  for (const SampleKernelInfo& k : sample_kernels())
    if (k.name == "avx2") return true;
  return false;
}

double worst_relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }
}  // namespace

TEST(SampleBlock, EveryInstructionSetGivesTheOneSampleModel) {
  const LanderModel& m = reference_lander();
  // Also with a holding brake whose dead band (20 mm/s, a smooth step 5 mm/s
  // wide) the struts cross near the step's ends: the brake's step in batches.
  LanderModel braked = m;
  for (auto& l : braked.legs)
    for (auto& st : l.struts) {
      st.actuator.drive.holding_brake = true;
      st.actuator.drive.brake_speed = 0.02;
    }
  const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(3)), 37);
  ASSERT_FALSE(sample_kernels().empty());
  EXPECT_EQ(sample_kernels().front().name, "baseline");
  std::string tested, skipped;
  for (const SampleKernelInfo& k : sample_kernels()) {
    if (!k.supported) {
      skipped += " " + k.name + " (this CPU lacks it)";
      continue;
    }
    tested += " " + k.name;
    for (int variant = 0; variant < 4; ++variant) {
      const bool brake = variant >= 2;
      const EnergyMetric metric = variant % 2 == 0 ? EnergyMetric::PositiveWork : EnergyMetric::Electrical;
      const Leg leg(brake ? braked : m, LegNumber(3));
      SampleBlockRequest rq;
      rq.leg = &leg;
      rq.metric = metric;
      rq.gradient = true;
      rq.smoothing.brake = 5e-3;
      Smoothing exact = rq.smoothing;
      exact.enabled = false;
      double worst = 0.0;
      for (std::size_t i0 = 0; i0 < tr.size(); i0 += kSampleBlock) {
        SampleBlockInput in;
        in.count = static_cast<int>(std::min<std::size_t>(kSampleBlock, tr.size() - i0));
        for (int l = 0; l < in.count; ++l) in.feet[static_cast<std::size_t>(l)] = tr[i0 + static_cast<std::size_t>(l)];
        SampleBlockOutput out;
        k.kernel(rq, in, out);
        for (int l = 0; l < in.count; ++l) {
          const auto ul = static_cast<std::size_t>(l);
          LegSample<double> s;
          leg.evaluate(in.feet[ul], s);
          SampleTerms<double> ref_exact, ref_cost;
          sample_terms(leg, metric, exact, s, ref_exact);
          sample_terms(leg, metric, rq.smoothing, s, ref_cost);
          Eigen::Matrix<double, 9, 1> g;
          CostAdjointWorkspace<double> ws;
          sample_cost_gradient(leg, metric, rq.smoothing, s, g, ws);
          for (std::size_t j = 0; j < 3; ++j) {
            worst = std::max(worst, worst_relative(out.exact[ul].actuators[j].integrand, ref_exact.actuators[j].integrand));
            worst = std::max(worst, worst_relative(out.exact[ul].actuators[j].force, ref_exact.actuators[j].force));
            worst = std::max(worst, worst_relative(out.cost[ul].actuators[j].integrand, ref_cost.actuators[j].integrand));
            worst = std::max(worst, worst_relative(out.cost[ul].actuators[j].current, ref_cost.actuators[j].current));
            worst = std::max(worst, worst_relative(out.joints[ul].extension[j], s.kinematics.struts[j].extension));
            worst = std::max(worst, worst_relative(out.joints[ul].angle_a[j], s.kinematics.struts[j].angle_a));
            worst = std::max(worst, worst_relative(out.joints[ul].angle_b[j], s.kinematics.struts[j].angle_b));
          }
          for (std::size_t q = 0; q < ref_cost.margins.size(); ++q)
            worst = std::max(worst, worst_relative(out.cost[ul].margins[q], ref_cost.margins[q]));
          worst = std::max(worst, worst_relative(out.joints[ul].condition_number, actuator_condition_number(leg.model(), s.kinematics)));
          for (int c = 0; c < 9; ++c)
            worst = std::max(worst, std::abs(out.gradient[ul][static_cast<std::size_t>(c)] - g(c)) / std::max(1.0, g.cwiseAbs().maxCoeff()));
        }
      }
      // Vector elementary functions are within 2 ulp of glibc's, and the AVX2
      // build contracts a*b+c into fused multiply-adds: round-off only.
      EXPECT_LT(worst, 1e-13) << k.name << ", " << metric_name(metric) << (brake ? ", brake" : "");
    }
  }
  if (!avx2_kernel_built()) skipped += " avx2 (not built: " + std::string(kAvx2NotBuiltReason) + ")";
  // In the test's output and its XML record, so a run that checked fewer
  // kernels than the machine could says so.
  std::cout << "[ kernels  ] tested:" << tested << (skipped.empty() ? "" : "; skipped:" + skipped) << "\n";
  ::testing::Test::RecordProperty("kernels_tested", tested);
  ::testing::Test::RecordProperty("kernels_skipped", skipped);
}

TEST(SampleBlock, OptimisedBuildsTestTheAvx2KernelWhereTheCpuHasIt) {
  // Debug builds compile the AVX2 kernel out (core/CMakeLists.txt: without
  // inlining, its AVX2 copies of shared inline code could be linked into
  // other files); optimised builds on an AVX2 + FMA CPU must have it.
#if defined(NDEBUG) && (defined(__x86_64__) || defined(__i386__))
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    ASSERT_TRUE(avx2_kernel_built()) << "an optimised x86-64 build must compile the AVX2 kernel";
    EXPECT_TRUE(sample_kernel("avx2").supported);
    return;
  }
#endif
  GTEST_SKIP() << "the AVX2 kernel is " << (avx2_kernel_built() ? "built, but this CPU lacks AVX2 + FMA" : std::string("not built: ") + kAvx2NotBuiltReason);
}

TEST(SampleBlock, UnknownOrUnsupportedInstructionSetIsAnError) {
  EXPECT_NO_THROW(sample_kernel("auto"));
  EXPECT_NO_THROW(sample_kernel("baseline"));
  try {
    sample_kernel("avx9");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown instruction set 'avx9'"), std::string::npos) << e.what();
  }
  for (const SampleKernelInfo& k : sample_kernels()) {
    if (!k.supported) {
      EXPECT_THROW(sample_kernel(k.name), InputError);
    }
  }
}
