// One leg's inverse kinematics as a single tape node
// (kinematics/leg_kinematics_node.hpp, core/src/kinematics/leg_kinematics_node.cpp)
// against independent references:
//   - the node's value of every LegKinematics field and its adjoint of each
//     of the 9 foot inputs against the recorded tape of the template
//     solve_leg_kinematics<Taped>, seeded on every field, on a stance leg
//     under a body moving in all six coordinates, a swing leg, and with some
//     inputs constant;
//   - at the main strut's gimbal lock (rho = 0), solve_strut's contract:
//     the node's forward is the template's, the positions finite and the
//     lock's (theta_a = 0);
//   - central differences of the double forward.
// The lander's recorded pass runs the leg's kinematics inside one node with
// its Newton-Euler (dynamics/leg_solve_node.hpp), whose reverse is
// leg_kinematics_reverse: end to end, the moving lander against Jets is
// LegSolveNode.MovingLanderOnTheTapeIsTheJet, the whole cycle's reverse
// gradient against evaluate_rows' Jet gradient
// LegDynamicsNode.CycleReverseGradientIsTheJetWithFiveSamples.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <functional>
#include <random>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/kinematics/leg_kinematics_node.hpp"
#include "moving_lander.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

/// Calls f(x) for every scalar of LegKinematics (the node's outputs and the copies).
template <class K, class F> void for_each_field(K& k, F&& f) {
  for (auto& s : k.struts) kinematics_node::for_each_strut_field(s, f);
  for (std::size_t b = 0; b < 2; ++b)
    for (int i = 0; i < 3; ++i) {
      f(k.ball[b][i]);
      f(k.ball_velocity[b][i]);
      f(k.ball_acceleration[b][i]);
    }
}
constexpr int kFieldCount = 3 * 50 + 18;

template <class F> void for_each_input(FootSample<F>& foot, const std::function<void(F&)>& f) {
  for (int i = 0; i < 3; ++i) f(foot.position[i]);
  for (int i = 0; i < 3; ++i) f(foot.velocity[i]);
  for (int i = 0; i < 3; ++i) f(foot.acceleration[i]);
}

/// The moving lander's model (test_lander() returns by value: keep one).
const LanderModel& lander() {
  static const LanderModel m = test::test_lander();
  return m;
}

/// Leg `leg` of the moving lander at time t (body moving in all six coordinates; leg 0 swings).
FootSample<double> moving_foot(std::size_t leg, double t) {
  LanderSample<double> s;
  test::moving_sample(lander(), t, s);
  return s.legs[leg].foot;
}

/// Fixed pseudo-random weights, one per field.
std::vector<double> field_weights() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> w(kFieldCount);
  for (double& x : w) x = u(rng);
  return w;
}

struct TapeResult {
  std::vector<double> values;  ///< every field's value
  double weighted = 0.0;
  Eigen::Matrix<double, 9, 1> gradient = Eigen::Matrix<double, 9, 1>::Zero();  ///< 0 for a constant input
};

/// The weighted fields and the adjoints of the 9 inputs (constant[i]: input i is not on the tape),
/// by the node (node = true) or by the template's recorded operations.
TapeResult kinematics_gradient(std::size_t leg_index, const FootSample<double>& foot, const std::array<bool, 9>& constant,
                               bool node, const std::vector<double>& w) {
  const LegModel& leg = lander().legs[leg_index];
  Tape tape;
  const autodiff::ActiveTape on(tape);
  FootSample<double> f = foot;
  std::vector<double> v;
  for_each_input<double>(f, [&](double& x) { v.push_back(x); });
  FootSample<Taped> ft;
  std::vector<std::int32_t> index;
  std::size_t i = 0;
  for_each_input<Taped>(ft, [&](Taped& x) {
    x = constant[i] ? Taped(v[i]) : Taped::variable(v[i]);
    index.push_back(x.index);
    ++i;
  });
  LegKinematics<Taped> k;
  if (node)
    autodiff::solve_leg_kinematics(leg, ft, k);
  else
    landergait::solve_leg_kinematics<Taped>(leg, ft, k);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  TapeResult r;
  Taped sum(0.0);
  std::size_t o = 0;
  for_each_field(k, [&](Taped& x) {
    r.values.push_back(x.a);
    sum += Taped(w[o++]) * x;
  });
  r.weighted = sum.a;
  tape.reset_adjoints();
  tape.adjoint[static_cast<std::size_t>(sum.index)] = 1.0;
  tape.sweep(0);
  for (std::size_t n = 0; n < 9; ++n)
    if (index[n] >= 0) r.gradient(static_cast<Eigen::Index>(n)) = tape.adjoint[static_cast<std::size_t>(index[n])];
  return r;
}

void expect_node_is_the_tape(std::size_t leg, const FootSample<double>& foot, const std::array<bool, 9>& constant = {}) {
  const std::vector<double> w = field_weights();
  const TapeResult ref = kinematics_gradient(leg, foot, constant, false, w);
  const TapeResult got = kinematics_gradient(leg, foot, constant, true, w);
  ASSERT_EQ(got.values.size(), static_cast<std::size_t>(kFieldCount));
  for (std::size_t o = 0; o < got.values.size(); ++o)
    EXPECT_NEAR(got.values[o], ref.values[o], 1e-15 * (1.0 + std::abs(ref.values[o]))) << "field " << o;
  const double scale = ref.gradient.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < 9; ++i) {
    EXPECT_NEAR(got.gradient(i), ref.gradient(i), 1e-12 * scale) << "input " << i;
    if (constant[static_cast<std::size_t>(i)])
      EXPECT_EQ(got.gradient(i), 0.0);
    else
      EXPECT_NE(ref.gradient(i), 0.0) << "input " << i;  // every input reaches the seeded fields
  }
}

TEST(LegKinematicsNode, StanceLegUnderABodyMovingInSixCoordinatesIsTheTape) {
  for (double t : {0.23, 0.61}) {
    const FootSample<double> f = moving_foot(1, t);
    ASSERT_GT(f.velocity.norm(), 1e-3);  // a stance foot fixed in W moves in O0
    ASSERT_GT(f.acceleration.norm(), 1e-3);
    expect_node_is_the_tape(1, f);
    expect_node_is_the_tape(3, moving_foot(3, t));
  }
}

TEST(LegKinematicsNode, SwingLegIsTheTape) {
  for (double t : {0.3, 0.55}) expect_node_is_the_tape(static_cast<std::size_t>(test::kSwingLeg), moving_foot(0, t));
}

TEST(LegKinematicsNode, ConstantInputsAreTheTape) {
  const FootSample<double> f = moving_foot(2, 0.4);
  expect_node_is_the_tape(2, f, {{false, false, false, true, true, true, true, true, true}});  // velocity, acceleration constant
  expect_node_is_the_tape(2, f, {{true, false, true, false, true, false, true, false, true}});
  expect_node_is_the_tape(2, f, {{true, true, true, true, true, true, false, false, false}});  // only the acceleration
}

TEST(LegKinematicsNode, AllConstantInputsMakeNoNode) {
  const LegModel& leg = lander().legs[1];
  const FootSample<double> f = moving_foot(1, 0.4);
  Tape tape;
  const autodiff::ActiveTape on(tape);
  FootSample<Taped> ft;
  ft.position = f.position.cast<Taped>();
  ft.velocity = f.velocity.cast<Taped>();
  ft.acceleration = f.acceleration.cast<Taped>();
  LegKinematics<Taped> k;
  autodiff::solve_leg_kinematics(leg, ft, k);
  LegKinematics<double> d;
  solve_leg_kinematics(leg, f, d);
  EXPECT_EQ(tape.node_count(), 0u);
  EXPECT_EQ(tape.size(), 0);
  std::vector<double> ref;
  for_each_field(d, [&](double& x) { ref.push_back(x); });
  std::size_t o = 0;
  for_each_field(k, [&](Taped& x) {
    EXPECT_TRUE(x.constant());
    EXPECT_EQ(x.a, ref[o++]);
  });
}

/// The foot on the main strut's first Hooke axis (rho = 0 exactly: U1's base
/// frame is O0), at the moving stance foot's distance, with its rates.
FootSample<double> foot_on_the_main_hooke_axis(const LegModel& leg, const FootSample<double>& moving, double off_axis = 0.0) {
  FootSample<double> f = moving;
  const HookeJointModel& u1 = leg.hooke[kMain];
  f.position = u1.position + u1.rotation * Vec3(off_axis, 0.0, -moving.position.norm());
  return f;
}

TEST(LegKinematicsNode, GimbalLockOfTheMainStrutIsSolveStrutsContract) {
  // solve_strut's contract is the branch cos(theta_b) > 0; at the gimbal
  // lock (the end point on the first Hooke axis, rho = 0, cos(theta_b) = 0)
  // its `off_axis` select takes theta_a = 0, so the positions stay defined:
  // the angles, b, L, the frames (those of theta_a = 0, the limit from the
  // base's +x side), the ball centres and the auxiliary struts' positions.
  // What divides by L cos(theta_b) is outside the branch and not finite
  // there: theta_a's rate, the accelerations, omega, alpha and all that
  // follows from them (the ball centres' motion, the auxiliary struts'
  // rates). So no derivative of the node is checked here: the recorded
  // template's tape differentiates some of the defined outputs (L, b: d/L),
  // and is NaN on theta_a (atan2 at the origin) and on every rate; the
  // node's reverse, which multiplies every seed through the recomputed
  // (non-finite) forward, is NaN there for every seed. What is checked: the
  // node's forward is the template's field by field, non-finite exactly
  // where the template is, and the positions are finite and the lock's.
  const LegModel& leg = lander().legs[1];
  const FootSample<double> f = foot_on_the_main_hooke_axis(leg, moving_foot(1, 0.23));
  const Vec3 dl = leg.hooke[kMain].rotation.transpose() * (f.position - leg.hooke[kMain].position);
  ASSERT_EQ(dl.x(), 0.0);
  ASSERT_EQ(dl.y(), 0.0);
  const TapeResult ref = kinematics_gradient(1, f, {}, false, field_weights());
  const TapeResult got = kinematics_gradient(1, f, {}, true, field_weights());
  ASSERT_EQ(got.values.size(), ref.values.size());
  int non_finite = 0;
  for (std::size_t o = 0; o < ref.values.size(); ++o) {
    if (std::isfinite(ref.values[o]))
      EXPECT_NEAR(got.values[o], ref.values[o], 1e-15 * (1.0 + std::abs(ref.values[o]))) << "field " << o;
    else
      EXPECT_FALSE(std::isfinite(got.values[o])) << "field " << o;
    non_finite += !std::isfinite(ref.values[o]);
  }
  EXPECT_GT(non_finite, 0);  // the rates: outside the branch

  LegKinematics<double> k;
  solve_leg_kinematics(leg, f, k);
  const StrutState<double>& m = k.struts[kMain];
  EXPECT_EQ(m.angle_a, 0.0);
  EXPECT_EQ(m.angle_b, M_PI / 2);
  EXPECT_EQ(m.cos_b, 0.0);
  EXPECT_NEAR(m.length, f.position.norm(), 1e-15);
  EXPECT_NEAR(m.extension, m.length - leg.struts[kMain].fixed_length, 1e-15);
  // The frames are those of theta_a = 0: the limit of the off-axis frames
  // from the base's +x side (1e-9 m off the axis).
  StrutState<double> near;
  solve_strut(leg.hooke[kMain].rotation, leg.hooke[kMain].position, leg.struts[kMain].fixed_length,
              foot_on_the_main_hooke_axis(leg, moving_foot(1, 0.23), 1e-9).position, f.velocity, f.acceleration, near);
  EXPECT_GT(near.cos_b, 0.0);
  EXPECT_NEAR((m.rotation - near.rotation).norm(), 0.0, 1e-8);
  EXPECT_NEAR((m.cross_rotation - near.cross_rotation).norm(), 0.0, 1e-8);
  EXPECT_NEAR((m.axis_b - near.axis_b).norm(), 0.0, 1e-8);
  EXPECT_NEAR((m.rotation.col(0) - f.position / m.length).norm(), 0.0, 1e-15);  // the strut's direction
  EXPECT_TRUE(std::isfinite(m.rate_b) && std::isfinite(m.extension_rate));     // no division by cos(theta_b)
  EXPECT_FALSE(std::isfinite(m.rate_a));                                       // divides by L cos(theta_b) = 0
  const auto positions_finite = [](const StrutState<double>& s) {
    return std::isfinite(s.angle_a) && std::isfinite(s.angle_b) && std::isfinite(s.extension) && std::isfinite(s.length) &&
           std::isfinite(s.cos_b) && s.rotation.allFinite() && s.cross_rotation.allFinite() && s.axis_a.allFinite() &&
           s.axis_b.allFinite() && s.tip.allFinite();
  };
  for (std::size_t j = 0; j < 3; ++j) EXPECT_TRUE(positions_finite(k.struts[j])) << "strut " << j;
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_TRUE(k.ball[b].allFinite()) << b;
    EXPECT_NEAR((k.ball[b] - ball_position<double>(leg, static_cast<int>(b), near.rotation)).norm(), 0.0, 1e-8) << b;
  }
}

TEST(LegKinematicsNode, AdjointIsTheCentralDifferences) {
  const std::vector<double> w = field_weights();
  for (std::size_t leg_index : {std::size_t{0}, std::size_t{1}}) {
    const LegModel& leg = lander().legs[leg_index];
    const FootSample<double> f = moving_foot(leg_index, 0.37);
    const TapeResult r = kinematics_gradient(leg_index, f, {}, true, w);
    const auto at = [&](int input, double delta) {
      FootSample<double> p = f;
      int i = 0;
      for_each_input<double>(p, [&](double& x) {
        if (i++ == input) x += delta;
      });
      LegKinematics<double> k;
      solve_leg_kinematics(leg, p, k);
      double sum = 0.0;
      std::size_t o = 0;
      for_each_field(k, [&](double& x) { sum += w[o++] * x; });
      return sum;
    };
    EXPECT_NEAR(at(-1, 0.0), r.weighted, 1e-12 * std::abs(r.weighted));
    for (int input = 0; input < 9; ++input) {
      const double h = 1e-5;
      const double fd = (at(input, h) - at(input, -h)) / (2 * h);
      EXPECT_NEAR(r.gradient(input), fd, 1e-6 * std::max(1.0, r.gradient.cwiseAbs().maxCoeff())) << "input " << input;
    }
  }
}

}  // namespace

