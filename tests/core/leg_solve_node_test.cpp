// One leg's inverse kinematics and Newton-Euler as a single tape node
// (dynamics/leg_solve_node.hpp, core/src/dynamics/leg_solve_node.cpp)
// against independent references:
//   - the node's value of every output and its adjoint of each of its 27
//     inputs against the recorded tape of the templates
//     solve_leg_kinematics<Taped> then solve_leg_dynamics<Taped>, seeded on
//     every output the node makes, on a stance leg under a body moving in
//     all six coordinates, a swing leg under a moving body, a foot force of
//     zero that still carries derivatives, a base at rest (constant inputs);
//   - every field the node does not make is a NaN with no tape index, the
//     copies are the inputs' (or the model's);
//   - all inputs constant: no node, constant outputs, the double forward's values;
//   - central differences of the double forward on all 27 inputs;
//   - end to end: the moving lander on the tape (per leg: its base and foot,
//     this node, its wrench on the body) against forward-mode Jets. (The whole
//     cycle's reverse gradient against evaluate_rows' Jet gradient is
//     LegDynamicsNode.CycleReverseGradientIsTheJetWithFiveSamples and ReverseGradient.*.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_solve_node.hpp"
#include "leg_motion_case.hpp"
#include "moving_lander.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

using LegCase = test::LegMotionCase;
const auto leg_case = test::leg_motion_case;

/// The case's inputs as the node's layout (flat), and back.
std::vector<double> flat(const LegCase& c) {
  LegCase copy = c;
  std::vector<double> x;
  leg_node_detail::for_each_input_of([&](double& v) { x.push_back(v); }, copy);
  return x;
}
LegCase with(const LegCase& c, const std::vector<double>& x) {
  LegCase p = c;
  std::size_t i = 0;
  leg_node_detail::for_each_input_of([&](double& v) { v = x[i++]; }, p);
  return p;
}

/// The case's inputs on the active tape: independent variables but for the
/// constants (a base at rest, no foot force), or all constants.
struct TapedInputs {
  FootSample<Taped> foot;
  BaseMotion<Taped> base;
  Vec3T<Taped> force = Vec3T<Taped>::Zero();
  std::vector<std::int32_t> index;  ///< per input, -1 for a constant
};
TapedInputs taped_inputs(const LegCase& c, bool all_constant = false) {
  const std::vector<double> x = flat(c);
  TapedInputs t;
  std::size_t i = 0;
  leg_node_detail::for_each_input_of(
      [&](Taped& v) {
        const bool base = i >= 9 && i < 24, force = i >= 24;
        const bool constant = all_constant || (base && !c.moving) || (force && !c.has_force);
        v = constant ? Taped(x[i]) : Taped::variable(x[i]);
        t.index.push_back(v.index);
        ++i;
      },
      t);
  return t;
}

/// Calls f(x) for every output the node makes, kinematics then Newton-Euler.
template <class S, class F> void for_each_output(LegSample<S>& s, F&& f) {
  leg_node_detail::for_each_kinematics_output_of(f, s.kinematics);
  node_detail::for_each_output(s.dynamics, f);
}

/// The double forward's outputs (the node's layout).
std::vector<double> double_outputs(const LegCase& c) {
  LegSample<double> s;
  solve_leg(test::reference_lander().legs[1], c.foot, c.base, c.force, s);
  std::vector<double> y;
  for_each_output(s, [&](double& x) { y.push_back(x); });
  return y;
}

/// Fixed pseudo-random weights, one per output.
std::vector<double> output_weights() {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> w(leg_node_detail::kOutputCount);
  for (double& x : w) x = u(rng);
  return w;
}

struct TapeResult {
  std::vector<double> values;  ///< every output's value
  double weighted = 0.0;
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(leg_node_detail::kInputCount);  ///< 0 for a constant input
  std::size_t nodes = 0;
};

/// The weighted outputs and the adjoints of every input, by the node
/// (node = true) or by the templates' recorded operations.
TapeResult leg_gradient(const LegCase& c, bool node, const std::vector<double>& w) {
  const LegModel& leg = test::reference_lander().legs[1];
  Tape tape;
  const autodiff::ActiveTape on(tape);
  TapedInputs in = taped_inputs(c);
  LegSample<Taped> s;
  if (node) {
    autodiff::solve_leg(leg, in.foot, in.base, in.force, s);
  } else {
    landergait::solve_leg_kinematics<Taped>(leg, in.foot, s.kinematics);
    landergait::solve_leg_dynamics<Taped>(leg, s.kinematics, in.base, in.force, s.dynamics);
  }
  TapeResult r;
  r.nodes = tape.node_count();
  const test::SeededSweep swept =
      test::sweep_seeded_outputs(tape, [&](auto&& f) { for_each_output(s, f); }, [&](std::size_t o) { return w[o]; }, in.index);
  r.values = swept.outputs;
  r.gradient = swept.gradient;
  for (std::size_t o = 0; o < r.values.size(); ++o) r.weighted += w[o] * r.values[o];
  return r;
}

void expect_node_is_the_tape(const LegCase& c) {
  const std::vector<double> w = output_weights();
  const TapeResult ref = leg_gradient(c, false, w);
  const TapeResult got = leg_gradient(c, true, w);
  EXPECT_EQ(ref.nodes, 0u);
  EXPECT_EQ(got.nodes, 1u);
  ASSERT_EQ(got.values.size(), ref.values.size());
  for (std::size_t o = 0; o < got.values.size(); ++o)
    EXPECT_NEAR(got.values[o], ref.values[o], 1e-13 * std::max(1.0, std::abs(ref.values[o]))) << "output " << o;
  EXPECT_NEAR(got.weighted, ref.weighted, 1e-13 * std::abs(ref.weighted));
  const double scale = ref.gradient.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  int nonzero = 0;
  for (Eigen::Index i = 0; i < got.gradient.size(); ++i) {
    EXPECT_NEAR(got.gradient(i), ref.gradient(i), 1e-12 * scale) << "input " << i;
    nonzero += ref.gradient(i) != 0.0;
  }
  EXPECT_GE(nonzero, 9);  // at least the foot's motion reaches the outputs
}

TEST(LegSolveNode, StanceLegUnderABodyMovingInSixCoordinatesIsTheTape) { expect_node_is_the_tape(leg_case(true, false, true)); }
TEST(LegSolveNode, SwingLegUnderAMovingBodyIsTheTape) { expect_node_is_the_tape(leg_case(true, true, false)); }
TEST(LegSolveNode, ZeroFootForceOnTheTapeIsTheTape) {
  LegCase c = leg_case(true, false, true);
  c.force.setZero();  // a value of zero that still carries derivatives
  expect_node_is_the_tape(c);
}
TEST(LegSolveNode, BaseAtRestIsTheTape) {
  expect_node_is_the_tape(leg_case(false, true, false));
  expect_node_is_the_tape(leg_case(false, false, true));
}

TEST(LegSolveNode, NodeMakesOnlyWhatARecordedPassReads) {
  const LegModel& leg = test::reference_lander().legs[1];
  for (const LegCase& c : {leg_case(true, false, true), leg_case(true, true, false)}) {
    Tape tape;
    const autodiff::ActiveTape on(tape);
    TapedInputs in = taped_inputs(c);
    LegSample<Taped> s;
    autodiff::solve_leg(leg, in.foot, in.base, in.force, s);
    const std::vector<double> expected = double_outputs(c);
    LegSample<double> ref;
    solve_leg(leg, c.foot, c.base, c.force, ref);
    std::size_t o = 0;
    for_each_output(s, [&](Taped& x) {
      EXPECT_EQ(x.a, expected[o]) << "output " << o;
      EXPECT_FALSE(x.constant()) << "output " << o;
      ++o;
    });
    EXPECT_EQ(o, static_cast<std::size_t>(leg_node_detail::kOutputCount));
    int unmade = 0;
    const auto expect_nan = [&](Taped& x) { test::expect_unmade(x, unmade++); };
    leg_node_detail::for_each_kinematics_unmade(s.kinematics, expect_nan);
    node_detail::for_each_unmade(s.dynamics, expect_nan);
    // The copies: the model's first Hooke axes, the end points' motion (the
    // foot's, the ball centres': their velocity and acceleration are NaN).
    for (std::size_t j = 0; j < 3; ++j) {
      const StrutState<Taped>& st = s.kinematics.struts[j];
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(st.axis_a[i].a, ref.kinematics.struts[j].axis_a[i]);
        EXPECT_TRUE(st.axis_a[i].constant());
        const Taped& tip = j == kMain ? in.foot.position[i] : s.kinematics.ball[j - 1][i];
        EXPECT_EQ(st.tip[i].index, tip.index);
        if (j == kMain) {
          EXPECT_EQ(st.tip_velocity[i].index, in.foot.velocity[i].index);
          EXPECT_EQ(st.tip_acceleration[i].index, in.foot.acceleration[i].index);
        } else {
          EXPECT_TRUE(std::isnan(st.tip_velocity[i].a) && st.tip_velocity[i].constant());
          EXPECT_TRUE(std::isnan(st.tip_acceleration[i].a) && st.tip_acceleration[i].constant());
        }
      }
    }
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s.dynamics.foot_force[i].index, in.force[i].index);  // the input itself
    EXPECT_EQ(s.dynamics.base_at_rest, ref.dynamics.base_at_rest);
  }
}

TEST(LegSolveNode, ConstantInputsMakeNoNode) {
  const LegModel& leg = test::reference_lander().legs[1];
  const LegCase c = leg_case(true, false, true);
  Tape tape;
  const autodiff::ActiveTape on(tape);
  TapedInputs in = taped_inputs(c, true);
  LegSample<Taped> s;
  autodiff::solve_leg(leg, in.foot, in.base, in.force, s);
  EXPECT_EQ(tape.node_count(), 0u);
  EXPECT_EQ(tape.size(), 0);
  const std::vector<double> expected = double_outputs(c);
  std::size_t o = 0;
  for_each_output(s, [&](Taped& x) {
    EXPECT_EQ(x.a, expected[o++]);
    EXPECT_TRUE(x.constant());
  });
}

TEST(LegSolveNode, AdjointIsTheCentralDifferences) {
  const LegModel& leg = test::reference_lander().legs[1];
  const std::vector<double> w = output_weights();
  for (const LegCase& c : {leg_case(true, false, true), leg_case(true, true, true)}) {
    const TapeResult r = leg_gradient(c, true, w);
    test::expect_central_differences(flat(c), r.gradient, [&](const std::vector<double>& x) {
      const LegCase p = with(c, x);
      LegSample<double> s;
      solve_leg(leg, p.foot, p.base, p.force, s);
      double sum = 0.0;
      std::size_t o = 0;
      for_each_output(s, [&](double& y) { sum += w[o++] * y; });
      return sum;
    });
  }
}

/// Every output the node makes, of every leg of the moving lander, weighted,
/// and the legs' wrenches on the body.
template <class S> S lander_legs(const LanderModel& m, const S& t, const std::vector<double>& w) {
  LanderSample<S> s;
  test::moving_sample(m, t, s);
  S out(0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegCount); ++i) {
    std::size_t o = 0;
    for_each_output(s.legs[i], [&](S& x) { out += S(w[o++] * (1.0 + 0.1 * static_cast<double>(i))) * x; });
    out += s.leg_on_body[i].force.sum() + s.leg_on_body[i].moment.sum();
  }
  return out;
}

TEST(LegSolveNode, MovingLanderOnTheTapeIsTheJet) {
  const LanderModel m = test::test_lander();
  const std::vector<double> w = output_weights();
  test::expect_moving_lander_tape_is_the_jet([&](const auto& t) { return lander_legs(m, t, w); });
}

}  // namespace
