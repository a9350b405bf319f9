// One leg's Newton-Euler as a single tape node (dynamics/leg_dynamics_node.hpp,
// core/src/dynamics/leg_dynamics_node.cpp) against independent references:
//   - the tape's node mechanism on a small hand-made node (sweep, rewind);
//   - the node's adjoint of every input (each matrix entry independent)
//     against the recorded tape of the template solve_leg_dynamics<Taped>,
//     seeded on every output the node makes, on a stance leg under a body
//     moving in all six coordinates, a swing leg under a moving body, foot
//     force nonzero and zero, a base at rest;
//   - every field the node does not make is a NaN with no tape index;
//   - central differences of the double forward on inputs of every kind;
//   - at rest, the swing kernel's reverse (leg_dynamics_adjoint.hpp);
//   - end to end: the moving lander on the tape (solve_lander_dynamics runs
//     this reverse inside the leg's node, dynamics/leg_solve_node.hpp)
//     against forward-mode Jets, and the whole cycle's reverse gradient
//     against evaluate_rows' Jet gradient.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <random>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/leg_dynamics_adjoint.hpp"
#include "landergait/dynamics/leg_dynamics_node.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "leg_motion_case.hpp"
#include "moving_lander.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

// ---- The tape's node mechanism ----

/// y0 = x0 x1, y1 = sin(x0) + x2 as a node: reverse by hand.
void small_reverse(const void*, const double* v, const std::int32_t* in, const double* ybar, double* a) {
  const double g[3] = {ybar[0] * v[1] + ybar[1] * std::cos(v[0]), ybar[0] * v[0], ybar[1]};
  for (int i = 0; i < 3; ++i)
    if (in[i] >= 0) a[in[i]] += g[i];
}
std::array<Taped, 2> small_node(const std::array<Taped, 3>& x) {
  const double v[3] = {x[0].a, x[1].a, x[2].a};
  const std::int32_t in[3] = {x[0].index, x[1].index, x[2].index};
  const int first = Tape::active()->node(&small_reverse, nullptr, v, 3, in, 3, 2);
  return {{Taped(v[0] * v[1], first), Taped(std::sin(v[0]) + v[2], first + 1)}};
}

TEST(LegDynamicsNode, TapeNodeIsTheRecordedOperations) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::array<Taped, 3> x{{Taped::variable(0.7), Taped::variable(-1.3), Taped::variable(2.1)}};
  const int shared = tape.size();
  for (int round = 0; round < 2; ++round) {  // rewound and recorded again
    const Taped u = x[0] * x[2];
    const std::array<Taped, 2> y = small_node({{u, x[1], Taped(0.5)}});
    const Taped z = y[0] * y[1] + sin(y[1]);
    EXPECT_EQ(tape.node_count(), 1u);
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(z.index)] = 1.0;
    tape.sweep(0);
    // The same function recorded operation by operation.
    Tape ref;
    const autodiff::ActiveTape on_ref(ref);
    const std::array<Taped, 3> r{{Taped::variable(0.7), Taped::variable(-1.3), Taped::variable(2.1)}};
    const Taped ru = r[0] * r[2];
    const Taped y0 = ru * r[1], y1 = sin(ru) + Taped(0.5);
    const Taped rz = y0 * y1 + sin(y1);
    ref.reset_adjoints();
    ref.adjoint[static_cast<std::size_t>(rz.index)] = 1.0;
    ref.sweep(0);
    EXPECT_DOUBLE_EQ(z.a, rz.a);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(tape.adjoint[static_cast<std::size_t>(x[i].index)], ref.adjoint[static_cast<std::size_t>(r[i].index)], 1e-15) << i;
    tape.rewind(shared);
    EXPECT_EQ(tape.node_count(), 0u);
  }
}

// ---- One leg: the node against the template on the tape ----

/// A leg's inputs in double: kinematics from the foot's motion (in O0), a base motion, gravity, a foot force.
struct LegCase {
  LegKinematics<double> k;
  BaseMotion<double> base;
  Vec3 foot = Vec3::Zero();
  bool moving = true;     ///< base motion and gravity are inputs (else constants, base at rest)
  bool has_force = true;  ///< foot force is an input (else constant zero)
};

LegCase leg_case(bool moving, bool swing, bool force) {
  const test::LegMotionCase m = test::leg_motion_case(moving, swing, force);
  LegCase c;
  solve_leg_kinematics(test::reference_lander().legs[1], m.foot, c.k);
  c.base = m.base;
  c.foot = m.force;
  c.moving = m.moving;
  c.has_force = m.has_force;
  return c;
}

/// The case's inputs on the active tape (independent variables), as the node's layout.
struct TapedInputs {
  LegKinematics<Taped> k;
  BaseMotion<Taped> base;
  Vec3T<Taped> foot = Vec3T<Taped>::Zero();
  std::vector<std::int32_t> index;  ///< per input, -1 for a constant
};

TapedInputs taped_inputs(const LegCase& c) {
  TapedInputs t;
  LegKinematics<double> k = c.k;
  BaseMotion<double> base = c.base;
  Vec3 foot = c.foot;
  std::vector<double> v;
  node_detail::for_each_input(k, base, foot, [&](double& x) { v.push_back(x); });
  std::size_t i = 0;
  const std::size_t base_begin = 3 * 41 + 6, foot_begin = base_begin + 15;
  node_detail::for_each_input(t.k, t.base, t.foot, [&](Taped& x) {
    const bool constant = (i >= base_begin && i < foot_begin && !c.moving) || (i >= foot_begin && !c.has_force);
    x = constant ? Taped(v[i]) : Taped::variable(v[i]);
    t.index.push_back(x.index);
    ++i;
  });
  return t;
}

/// Fixed pseudo-random weights, one per output.
std::vector<double> output_weights() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> w(node_detail::kOutputCount);
  for (double& x : w) x = u(rng);
  return w;
}

/// sum_o w_o out_o on the tape.
Taped weighted(LegDynamics<Taped>& d, const std::vector<double>& w) {
  Taped sum(0.0);
  std::size_t o = 0;
  node_detail::for_each_output(d, [&](Taped& x) { sum += Taped(w[o++]) * x; });
  return sum;
}
double weighted(LegDynamics<double>& d, const std::vector<double>& w) {
  double sum = 0.0;
  std::size_t o = 0;
  node_detail::for_each_output(d, [&](double& x) { sum += w[o++] * x; });
  return sum;
}

/// The weighted outputs' value and adjoints of every input (0 for constants),
/// by the node (node = true) or by the template's recorded operations.
std::pair<double, Eigen::VectorXd> leg_gradient(const LegCase& c, bool node, const std::vector<double>& w) {
  const LegModel& leg = test::reference_lander().legs[1];
  Tape tape;
  const autodiff::ActiveTape on(tape);
  TapedInputs in = taped_inputs(c);
  LegDynamics<Taped> d;
  if (node)
    autodiff::solve_leg_dynamics(leg, in.k, in.base, in.foot, d);
  else
    landergait::solve_leg_dynamics<Taped>(leg, in.k, in.base, in.foot, d);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  const Taped y = weighted(d, w);
  tape.reset_adjoints();
  tape.adjoint[static_cast<std::size_t>(y.index)] = 1.0;
  tape.sweep(0);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(node_detail::kInputCount);
  for (std::size_t i = 0; i < in.index.size(); ++i)
    if (in.index[i] >= 0) g(static_cast<Eigen::Index>(i)) = tape.adjoint[static_cast<std::size_t>(in.index[i])];
  return {y.a, g};
}

/// `reached`: how many inputs at least the seeded outputs depend on.
void expect_node_is_the_tape(const LegCase& c, int reached = node_detail::kInputCount / 2) {
  const std::vector<double> w = output_weights();
  const auto [ref_value, ref] = leg_gradient(c, false, w);
  const auto [value, g] = leg_gradient(c, true, w);
  EXPECT_NEAR(value, ref_value, 1e-13 * std::abs(ref_value));
  const double scale = ref.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  int nonzero = 0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    EXPECT_NEAR(g(i), ref(i), 1e-12 * scale) << "input " << i;
    nonzero += ref(i) != 0.0;
  }
  EXPECT_GT(nonzero, reached);
}

TEST(LegDynamicsNode, StanceLegUnderABodyMovingInSixCoordinatesIsTheTape) {
  expect_node_is_the_tape(leg_case(true, false, true));
}
TEST(LegDynamicsNode, SwingLegUnderAMovingBodyIsTheTape) { expect_node_is_the_tape(leg_case(true, true, false)); }
TEST(LegDynamicsNode, ZeroFootForceOnTheTapeIsTheTape) {
  LegCase c = leg_case(true, false, true);
  c.foot.setZero();  // a value of zero that still carries derivatives
  expect_node_is_the_tape(c);
}
TEST(LegDynamicsNode, BaseAtRestIsTheTape) {
  expect_node_is_the_tape(leg_case(false, true, false));
  // A stance leg at rest with its foot at rest: no rates, so the joint forces
  // (the node's outputs) depend on neither the rates nor, through them, most
  // of the frames' entries (66 of the 132 inputs on the tape).
  expect_node_is_the_tape(leg_case(false, false, true), node_detail::kInputCount / 3);
}

TEST(LegDynamicsNode, NodeMakesOnlyWhatARecordedPassReads) {
  const LegModel& leg = test::reference_lander().legs[1];
  for (const LegCase& c : {leg_case(true, false, true), leg_case(true, true, false), leg_case(false, true, false)}) {
    Tape tape;
    const autodiff::ActiveTape on(tape);
    TapedInputs in = taped_inputs(c);
    LegDynamics<Taped> d;
    autodiff::solve_leg_dynamics(leg, in.k, in.base, in.foot, d);
    LegDynamics<double> ref;
    landergait::solve_leg_dynamics(leg, c.k, c.base, c.foot, ref);
    std::vector<double> expected;
    node_detail::for_each_output(ref, [&](double& x) { expected.push_back(x); });
    std::size_t o = 0;
    node_detail::for_each_output(d, [&](Taped& x) {
      EXPECT_EQ(x.a, expected[o]) << "output " << o;
      EXPECT_FALSE(x.constant()) << "output " << o;
      ++o;
    });
    int unmade = 0;
    node_detail::for_each_unmade(d, [&](Taped& x) { test::expect_unmade(x, unmade++); });
    EXPECT_EQ(unmade, kBodyCount * (9 + 15) + kBodyCount * 6 + 9 + 6 + 9 + 9);  // frames and motions, inertial wrenches, joints
    for (int i = 0; i < 3; ++i) EXPECT_EQ(d.foot_force[i].index, in.foot[i].index);  // the input itself
  }
}

// ---- Central differences of the double forward ----

TEST(LegDynamicsNode, AdjointIsTheCentralDifferences) {
  const LegModel& leg = test::reference_lander().legs[1];
  const std::vector<double> w = output_weights();
  for (const LegCase& c : {leg_case(true, false, true), leg_case(true, true, false)}) {
    const auto [value, g] = leg_gradient(c, true, w);
    const auto at = [&](int input, double delta) {
      LegCase p = c;
      int i = 0;
      node_detail::for_each_input(p.k, p.base, p.foot, [&](double& x) {
        if (i++ == input) x += delta;
      });
      LegDynamics<double> d;
      landergait::solve_leg_dynamics(leg, p.k, p.base, p.foot, d);
      return weighted(d, w);
    };
    // One of each kind: frame entries, axes, rates, end-point motion, balls, base motion, gravity, foot force.
    EXPECT_NEAR(at(-1, 0.0), value, 1e-12 * std::abs(value));
    for (int input : {0, 4, 11, 19, 22, 25, 28, 31, 35, 38, 39, 40, 41 + 13, 82 + 30, 123, 127, 129, 132, 135, 138, 141, 144}) {
      if (input >= 144 && !c.has_force) continue;  // a constant: no adjoint
      const double h = 1e-5;
      const double fd = (at(input, h) - at(input, -h)) / (2 * h);
      EXPECT_NEAR(g(input), fd, 1e-6 * std::max(1.0, g.cwiseAbs().maxCoeff())) << "input " << input;
    }
  }
}

// ---- At rest: the swing kernel's reverse ----

/// The swing kernel's reverse (rotation adjoints as rotation vectors)
/// against the node's entry-wise adjoints mapped the same way.
TEST(LegDynamicsNode, AtRestIsTheSwingKernelsReverse) {
  const Leg leg(test::reference_lander(), LegNumber(2));
  const LegModel& m = leg.model();
  const LegCase c = leg_case(false, true, false);
  LegSample<double> primal;
  primal.kinematics = c.k;
  landergait::solve_leg_dynamics(m, c.k, c.base, c.foot, primal.dynamics);
  LegSeeds<double> seeds;
  for (std::size_t j = 0; j < 3; ++j) seeds[j] = {1.0 + 0.3 * static_cast<double>(j), -0.7 + 0.2 * static_cast<double>(j), 0.4, 0.0, 0.0, 0.0, 0.0};
  LegDynamicsAdjointWorkspace<double> ws;
  adjoint_detail::dynamics_adjoint(leg, primal, seeds, ws);
  // The same seeds on the node's outputs: drive forces and the prismatic forces' transverse parts.
  LegDynamics<double> seed;
  zero_outputs(seed);
  LegKinematics<double> kb;
  BaseMotion<double> bb;
  Vec3 fb;
  zero_inputs(kb, bb, fb);
  for (std::size_t j = 0; j < 3; ++j) {
    const Mat3& R = c.k.struts[j].rotation;
    seed.drive_force[j] = seeds[j].drive_force;
    seed.prismatic_force[j] = seeds[j].transverse_y * R.col(1) + seeds[j].transverse_z * R.col(2);
    // (y, z) . P also moves with the frame: its entries' adjoints.
    kb.struts[j].rotation.col(1) += seeds[j].transverse_y * primal.dynamics.prismatic_force[j];
    kb.struts[j].rotation.col(2) += seeds[j].transverse_z * primal.dynamics.prismatic_force[j];
  }
  leg_dynamics_reverse(m, c.k, c.base, c.foot, primal.dynamics, seed, kb, bb, fb);
  const auto vee = [](const Mat3& A) { return Vec3(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1)); };
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<double>& s = c.k.struts[j];
    const StrutState<double>& b = kb.struts[j];
    // dR = [d theta] R: tau = vee(R_bar R^T - R R_bar^T), and zb = R e_z; C = R_base Rz(theta_a): d theta_a about za.
    Vec3 tau = vee(b.rotation * s.rotation.transpose()) + s.axis_b.cross(b.axis_b);
    double angle_a = s.axis_a.dot(vee(b.cross_rotation * s.cross_rotation.transpose()));
    Vec3 tip = b.tip;
    if (j > 0) tip += kb.ball[j - 1];  // the ball centre is the auxiliary strut's end point
    const StrutAdjoint<double>& r = ws.struts[j];
    const double scale = 1.0 + r.tau.norm() + r.tip.norm() + r.omega.norm() + r.alpha.norm();
    EXPECT_NEAR((tau - r.tau).norm(), 0.0, 1e-12 * scale) << j;
    EXPECT_NEAR(angle_a, r.angle_a, 1e-12 * scale) << j;
    EXPECT_NEAR(b.rate_a, r.rate_a, 1e-12 * scale) << j;
    EXPECT_NEAR(b.acc_a, r.acc_a, 1e-12 * scale) << j;
    EXPECT_NEAR((b.omega - r.omega).norm(), 0.0, 1e-12 * scale) << j;
    EXPECT_NEAR((b.alpha - r.alpha).norm(), 0.0, 1e-12 * scale) << j;
    EXPECT_NEAR((tip - r.tip).norm(), 0.0, 1e-12 * scale) << j;
    EXPECT_NEAR((b.tip_acceleration - r.tip_acceleration).norm(), 0.0, 1e-12 * scale) << j;
  }
}

// ---- End to end: the node wired into the whole lander and the cycle ----

/// A scalar of the moving lander's sample that reads every output kind the
/// node makes (the others are NaN on the tape: NodeMakesOnlyWhatARecordedPassReads).
template <class S> S lander_output(const LanderModel& m, const S& t) {
  LanderSample<S> s;
  test::moving_sample(m, t, s);
  S out(0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLegCount); ++i) {
    const LegDynamics<S>& d = s.legs[i].dynamics;
    for (std::size_t j = 0; j < 3; ++j)
      out += S(1.0 + 0.1 * static_cast<double>(3 * i + j)) * d.drive_force[j] + d.base_moment[j].sum() + S(0.5) * d.base_force[j].sum() +
             S(0.3) * d.prismatic_force[j].sum();
    out += s.leg_on_body[i].moment.sum();
  }
  out += s.body_required.force.sum() + s.body_required.moment.sum();
  return out;
}

TEST(LegDynamicsNode, MovingLanderOnTheTapeIsTheJet) {
  const LanderModel m = test::test_lander();
  test::expect_moving_lander_tape_is_the_jet([&](const auto& t) { return lander_output(m, t); });
}

TEST(LegDynamicsNode, CycleReverseGradientIsTheJetWithFiveSamples) {
  GaitSpec g = parse_gait(test::default_gait_text(), "crawl.yaml", test::reference_lander());
  g.samples_per_phase = 5;
  const GaitCycleEvaluator cycle(test::reference_lander(), g);
  CycleRowOptions o;
  o.support_edges = o.contact = o.conditioning = o.clearance = false;
  o.leg_margins.clear();
  const CycleRowLayout layout = cycle.row_layout(o);
  const Smoothing sm;
  const CycleRowsResult jet = cycle.evaluate_rows(EnergyMetric::Electrical, sm, layout, true);
  const CycleEnergyGradient rev = cycle.energy_gradient(EnergyMetric::Electrical, sm);
  EXPECT_NEAR(rev.value, jet.energy, 1e-12 * std::abs(jet.energy));
  ASSERT_EQ(rev.gradient.size(), jet.energy_gradient.size());
  const double scale = jet.energy_gradient.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index k = 0; k < rev.gradient.size(); ++k) EXPECT_NEAR(rev.gradient(k), jet.energy_gradient(k), 1e-10 * scale) << k;
}

}  // namespace
