// A leg's base frame and its foot seen from it as a single tape node
// (dynamics/leg_base_node.hpp, core/src/dynamics/leg_base_node.cpp): the
// node's adjoint of every input (each rotation entry independent) against
// the recorded tape of the template leg_base_and_foot<Taped>, seeded on all
// 36 outputs, for a body that moves and turns on all six coordinates and a
// moving foot; central differences of the double functions; constant inputs
// record nothing. End to end (the node wired into solve_lander_dynamics by
// ADL): the moving lander against Jets (leg_dynamics_node_test.cpp,
// leg_kinematics_node_test.cpp) and the cycle's reverse gradient
// (reverse_gradient_test.cpp).
#include <gtest/gtest.h>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_base_node.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

/// The node's inputs: the body's pose and the foot's motion in W (gravity is the model's).
struct BaseCase {
  BodyPose<double> pose;
  Vec3 gravity, p, v, a;
};

/// Leg 2 under a turned body moving and turning with every rate and
/// acceleration non-zero, its foot moving near home.
BaseCase base_case() {
  const LanderModel& lander = test::reference_lander();
  BaseCase c;
  c.pose.position = Vec3(0.2, -0.1, 1.1);
  c.pose.velocity = Vec3(0.05, 0.02, -0.03);
  c.pose.acceleration = Vec3(-0.4, 0.3, 0.7);
  set_attitude_zyx(Vec3(0.3, -0.1, 0.05), Vec3(0.11, -0.07, 0.19), Vec3(0.5, 0.35, -0.45), c.pose);
  c.gravity = lander.gravity_world;
  const LegBase<double> b = leg_base(lander.legs[1], c.pose, c.gravity);
  c.p = b.origin + b.rotation * (lander.legs[1].home_foot + Vec3(0.03, -0.02, 0.04));
  c.v = Vec3(0.3, -0.1, 0.2);
  c.a = Vec3(-1.1, 0.6, 0.9);
  return c;
}

template <class F> void for_each_input(BaseCase& c, F&& f) { base_node_detail::for_each_input(c.pose, c.gravity, c.p, c.v, c.a, f); }
std::vector<double> inputs_of(BaseCase c) {
  std::vector<double> v;
  for_each_input(c, [&](double& x) { v.push_back(x); });
  return v;
}
BaseCase with_inputs(BaseCase c, const std::vector<double>& v) {
  std::size_t i = 0;
  for_each_input(c, [&](double& x) { x = v[i++]; });
  return c;
}

/// Output weights: distinct, of both signs.
std::vector<double> output_weights() {
  std::vector<double> w;
  for (int o = 0; o < base_node_detail::kOutputCount; ++o) w.push_back(0.3 + 0.17 * o * ((o % 3 == 1) ? -1.0 : 1.0));
  return w;
}

constexpr std::size_t kGravityFirst = 24;  ///< gravity's place in the input layout
bool is_gravity(std::size_t input) { return input >= kGravityFirst && input < kGravityFirst + 3; }

/// The outputs and the adjoints of the weighted outputs w.r.t. every input
/// but gravity (a constant), by the node or the template's operations.
test::SeededSweep record(const BaseCase& c, bool node) {
  const LanderModel& lander = test::reference_lander();
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> v = inputs_of(c);
  BodyPose<Taped> pose;
  Vec3T<Taped> gravity, p, vel, acc;
  std::vector<std::int32_t> index;
  std::size_t i = 0;
  base_node_detail::for_each_input(pose, gravity, p, vel, acc, [&](Taped& x) {
    if (is_gravity(i)) {  // a constant of the model: the functions take it in double
      x = Taped(v[i++]);
      return;
    }
    x = Taped::variable(v[i++]);
    index.push_back(x.index);
  });
  const Taped time = Taped::variable(0.4);
  LegBase<Taped> base;
  FootSample<Taped> foot;
  if (node)
    leg_base_and_foot(lander.legs[1], pose, lander.gravity_world, time, p, vel, acc, base, foot);  // ADL: the node
  else
    landergait::leg_base_and_foot<Taped>(lander.legs[1], pose, lander.gravity_world, time, p, vel, acc, base, foot);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  EXPECT_EQ(foot.time.index, time.index);
  const std::vector<double> w = output_weights();
  return test::sweep_seeded_outputs(
      tape, [&](auto&& f) { base_node_detail::for_each_output(base, foot, f); }, [&](std::size_t o) { return w[o]; }, index);
}

TEST(LegBaseNode, AdjointsAreTheRecordedTemplate) {
  const BaseCase c = base_case();
  const test::SeededSweep ref = record(c, false);
  const test::SeededSweep got = record(c, true);
  ASSERT_EQ(got.outputs.size(), static_cast<std::size_t>(base_node_detail::kOutputCount));
  for (std::size_t o = 0; o < ref.outputs.size(); ++o)
    EXPECT_NEAR(got.outputs[o], ref.outputs[o], 1e-13 * std::max(1.0, std::abs(ref.outputs[o]))) << o;
  const double scale = ref.gradient.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < got.gradient.size(); ++i) {
    EXPECT_NEAR(got.gradient(i), ref.gradient(i), 1e-12 * scale) << "input " << i;
    EXPECT_NE(ref.gradient(i), 0.0) << "input " << i;  // every input reaches an output
  }
}

TEST(LegBaseNode, AdjointsAreCentralDifferences) {
  const LanderModel& lander = test::reference_lander();
  const BaseCase c = base_case();
  const test::SeededSweep got = record(c, true);
  const std::vector<double> x = inputs_of(c);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(base_node_detail::kInputCount));  // the node keeps every input it lists, no more
  const std::vector<double> w = output_weights();
  const auto weighted = [&](const std::vector<double>& v) {
    BaseCase q = with_inputs(c, v);
    LegBase<double> b = leg_base(lander.legs[1], q.pose, q.gravity);
    FootSample<double> f = foot_relative_to_base(b, 0.4, q.p, q.v, q.a);
    double sum = 0.0;
    std::size_t o = 0;
    base_node_detail::for_each_output(b, f, [&](double& y) { sum += w[o++] * y; });
    return sum;
  };
  // The reverse itself, called directly, gives gravity's adjoint too (on the tape gravity is a constant).
  BaseCase bar;
  for_each_input(bar, [](double& y) { y = 0.0; });
  LegBase<double> base_bar;
  FootSample<double> foot_bar;
  std::size_t o = 0;
  base_node_detail::for_each_output(base_bar, foot_bar, [&](double& y) { y = w[o++]; });
  leg_base_and_foot_reverse(lander.legs[1], c.pose, c.gravity, c.p, c.v, c.a, base_bar, foot_bar, bar.pose, bar.gravity, bar.p,
                            bar.v, bar.a);
  const std::vector<double> direct = inputs_of(bar);
  const double scale = got.gradient.cwiseAbs().maxCoeff();
  Eigen::Index k = 0;  // the gradient's entry: every input but gravity
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    EXPECT_NEAR(direct[i], (weighted(xp) - weighted(xm)) / (2.0 * h), 1e-6 * scale) << "input " << i << " (reverse)";
    if (is_gravity(i)) continue;
    EXPECT_NEAR(got.gradient(k++), (weighted(xp) - weighted(xm)) / (2.0 * h), 1e-6 * scale) << "input " << i;
  }
}

TEST(LegBaseNode, ConstantInputsRecordNothing) {
  const LanderModel& lander = test::reference_lander();
  BaseCase c = base_case();
  Tape tape;
  const autodiff::ActiveTape on(tape);
  BodyPose<Taped> pose;
  Vec3T<Taped> gravity, p, vel, acc;
  const std::vector<double> v = inputs_of(c);
  std::size_t i = 0;
  base_node_detail::for_each_input(pose, gravity, p, vel, acc, [&](Taped& x) { x = Taped(v[i++]); });
  LegBase<Taped> base;
  FootSample<Taped> foot;
  leg_base_and_foot(lander.legs[1], pose, lander.gravity_world, Taped(0.4), p, vel, acc, base, foot);
  EXPECT_EQ(tape.size(), 0);
  const LegBase<double> b = leg_base(lander.legs[1], c.pose, c.gravity);
  FootSample<double> f = foot_relative_to_base(b, 0.4, c.p, c.v, c.a);
  std::vector<double> ref;
  LegBase<double> bc = b;
  base_node_detail::for_each_output(bc, f, [&](double& y) { ref.push_back(y); });
  std::size_t o = 0;
  base_node_detail::for_each_output(base, foot, [&](Taped& y) {
    EXPECT_TRUE(y.constant());
    EXPECT_EQ(y.a, ref[o++]);
  });
}

}  // namespace
