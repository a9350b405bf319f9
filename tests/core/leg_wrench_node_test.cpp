// What one leg puts on the body as a single tape node
// (dynamics/leg_wrench_node.hpp, core/src/dynamics/leg_wrench_node.cpp):
// the node's adjoint of every input (each rotation entry independent)
// against the recorded tape of the template leg_wrench_on_body<Taped>,
// seeded on all six outputs; central differences of the double function;
// constant inputs record nothing. End to end (the node wired into
// solve_lander_dynamics by ADL): reverse_gradient_test.cpp and
// energy_terms_node_test.cpp, the cycle's reverse gradient against Jets.
#include <gtest/gtest.h>

#include <random>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_wrench_node.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

struct WrenchCase {
  LegBase<double> base;
  LegDynamics<double> d;
};

/// Leg 2 under a turned, moving body, with a foot force.
WrenchCase wrench_case() {
  const LanderModel& lander = test::reference_lander();
  const LegModel& leg = lander.legs[1];
  BodyPose<double> pose;
  pose.position = Vec3(0.2, -0.1, 1.1);
  pose.rotation = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.1, Vec3::UnitY()) *
                   Eigen::AngleAxisd(0.05, Vec3::UnitX())).toRotationMatrix();
  pose.angular_velocity = Vec3(0.11, -0.07, 0.19);
  pose.velocity = Vec3(0.05, 0.02, -0.03);
  WrenchCase c;
  c.base = leg_base(leg, pose, lander.gravity_world);
  FootSample<double> f;
  f.position = leg.home_foot + Vec3(0.03, -0.02, 0.04);
  f.velocity = Vec3(0.3, -0.1, 0.2);
  LegSample<double> s;
  Leg(leg, c.base.motion.gravity).evaluate(f, c.base.motion, Vec3(12.0, -7.0, 95.0), s);
  c.d = s.dynamics;
  return c;
}

std::vector<double> inputs_of(WrenchCase c) {
  std::vector<double> v;
  wrench_node_detail::for_each_input(c.base, c.d, [&](double& x) { v.push_back(x); });
  return v;
}
WrenchCase with_inputs(WrenchCase c, const std::vector<double>& v) {
  std::size_t i = 0;
  wrench_node_detail::for_each_input(c.base, c.d, [&](double& x) { x = v[i++]; });
  return c;
}

const std::array<double, 6> kWeights{{0.7, -1.3, 0.4, 2.1, -0.6, 0.9}};

/// The weighted wrench and its adjoints of every input, by the node or the template's operations.
test::SeededSweep record(const WrenchCase& c, bool node) {
  const LegModel& leg = test::reference_lander().legs[1];
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> v = inputs_of(c);
  LegBase<Taped> base;
  LegDynamics<Taped> d;
  std::vector<std::int32_t> index;
  std::size_t i = 0;
  wrench_node_detail::for_each_input(base, d, [&](Taped& x) {
    x = Taped::variable(v[i++]);
    index.push_back(x.index);
  });
  Wrench<Taped> w = node ? leg_wrench_on_body(leg, base, d) : landergait::leg_wrench_on_body<Taped>(leg, base, d);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  return test::sweep_seeded_outputs(
      tape, [&](auto&& f) { wrench_node_detail::for_each_output(w, f); }, [](std::size_t o) { return kWeights[o]; }, index);
}

TEST(LegWrenchNode, AdjointsAreTheRecordedTemplate) {
  const WrenchCase c = wrench_case();
  const auto [ref_out, ref] = record(c, false);
  const auto [out, g] = record(c, true);
  for (std::size_t o = 0; o < 6; ++o) EXPECT_NEAR(out[o], ref_out[o], 1e-13 * std::max(1.0, std::abs(ref_out[o]))) << o;
  const double scale = ref.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    EXPECT_NEAR(g(i), ref(i), 1e-12 * scale) << "input " << i;
    EXPECT_NE(ref(i), 0.0) << "input " << i;  // every input reaches the wrench
  }
}

TEST(LegWrenchNode, AdjointsAreCentralDifferences) {
  const LegModel& leg = test::reference_lander().legs[1];
  const WrenchCase c = wrench_case();
  const auto [out, g] = record(c, true);
  const std::vector<double> x = inputs_of(c);
  const auto weighted = [&](const std::vector<double>& v) {
    const WrenchCase p = with_inputs(c, v);
    Wrench<double> w = leg_wrench_on_body(leg, p.base, p.d);
    double sum = 0.0;
    std::size_t o = 0;
    wrench_node_detail::for_each_output(w, [&](double& y) { sum += kWeights[o++] * y; });
    return sum;
  };
  test::expect_central_differences(x, g, weighted);
}

TEST(LegWrenchNode, ConstantInputsRecordNothing) {
  const LegModel& leg = test::reference_lander().legs[1];
  WrenchCase c = wrench_case();
  Tape tape;
  const autodiff::ActiveTape on(tape);
  LegBase<Taped> base;
  LegDynamics<Taped> d;
  const std::vector<double> v = inputs_of(c);
  std::size_t i = 0;
  wrench_node_detail::for_each_input(base, d, [&](Taped& x) { x = Taped(v[i++]); });
  Wrench<Taped> w = leg_wrench_on_body(leg, base, d);
  EXPECT_EQ(tape.size(), 0);
  Wrench<double> ref = leg_wrench_on_body(leg, c.base, c.d);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(w.force[k].constant());
    EXPECT_EQ(w.force[k].a, ref.force[k]);
    EXPECT_EQ(w.moment[k].a, ref.moment[k]);
  }
}

}  // namespace
