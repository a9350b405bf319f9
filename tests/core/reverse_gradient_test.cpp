// The cycle's energy gradient by a reverse sweep of a recorded pass
// (autodiff/tape_scalar.hpp), stage by stage against forward-mode Jets:
//   1. the tape scalar on Eigen code (an LU solve, the math functions);
//   2. the foot-force distribution's tape node against the implicit-function
//      Jet lanes (least squares with three and four feet, friction-aware with
//      facets held), in both input forms (the general problem, the cycle's
//      compact one);
//   3. the whole lander's dynamics on a moving, turning body (each leg's
//      moving-base Newton-Euler, stance inverse kinematics, the body balance);
//   4. the whole cycle: GaitCycleEvaluator::energy_gradient (reverse) against
//      evaluate_rows' Jet gradient, on shift and swing phases, shared and own
//      via points, level and sloped ground, least-squares and friction-aware.
// Finite differences of the reverse gradient: gait_cycle_test.cpp
// (GaitCycleGradient.MatchesCentralDifferencesOnEveryGaitParameter).
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/common/lu_solve.hpp"
#include "landergait/dynamics/taped_distribution.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/energy_model.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "cycle_gradient_check.hpp"
#include "gait_fixtures.hpp"

using namespace landergait;
using autodiff::Taped;
using autodiff::Tape;
using landergait::test::at_rest;
using landergait::test::default_gait;
using landergait::test::Jet4;
using landergait::test::reference_lander;

namespace {

/// d output / d inputs by one reverse sweep of `tape`.
Eigen::VectorXd reverse_gradient(Tape& tape, const Taped& output, const std::vector<Taped>& inputs) {
  tape.reset_adjoints();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(inputs.size()));
  if (output.constant()) return g;
  tape.adjoint[static_cast<std::size_t>(output.index)] = 1.0;
  tape.sweep(0);
  for (std::size_t i = 0; i < inputs.size(); ++i) g(static_cast<Eigen::Index>(i)) = tape.adjoint[static_cast<std::size_t>(inputs[i].index)];
  return g;
}

// Stage 1: a function of three inputs through a 3x3 LU solve and the math
// functions the model uses, in Jets and on the tape.
template <class S> S stage_one(const std::array<S, 3>& x) {
  using std::atan2;
  using std::exp;
  using std::sqrt;
  using std::tanh;
  Eigen::Matrix<S, 3, 3> A;
  A << S(4) + x[0], x[1], S(0.5), x[2] * x[0], S(3) - x[1], S(1), S(0.2), sqrt(x[2]), S(5);
  const Eigen::Matrix<S, 3, 1> b(tanh(x[0]), exp(x[1] / S(3)), atan2(x[2], x[0]));
  const Eigen::PartialPivLU<Eigen::Matrix<S, 3, 3>> lu(A);
  const Eigen::Matrix<S, 3, 1> y = lu_solve(lu, b);
  return y.norm() + y.dot(b) / (S(1) + x[2] * x[2]);
}

TEST(ReverseGradient, TapedScalarIsTheJetOnEigenCode) {
  using J3 = ceres::Jet<double, 3>;
  const std::array<double, 3> x{{0.7, -0.4, 1.3}};
  const J3 j = stage_one<J3>({{J3(x[0], 0), J3(x[1], 1), J3(x[2], 2)}});
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> in;
  for (double v : x) in.push_back(Taped::variable(v));
  const Taped y = stage_one<Taped>({{in[0], in[1], in[2]}});
  EXPECT_NEAR(y.a, j.a, 1e-15 * std::abs(j.a));
  const Eigen::VectorXd g = reverse_gradient(tape, y, in);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(g(i), j.v(i), 1e-14 * j.v.cwiseAbs().maxCoeff()) << i;
}

// Stage 2: the distribution's tape node.

/// The problem's entries as tape variables (constants where the Jet problem
/// has no derivative), with the Jet problem's four lanes as directions.
struct TapedProblem {
  DistributionProblemT<Taped> problem;
  std::vector<Taped> inputs;
  std::vector<Eigen::Vector4d> lanes;
};
TapedProblem tape_problem(const DistributionProblemT<Jet4>& q) {
  TapedProblem t;
  const auto put = [&](const Jet4& j) {
    if (j.v.isZero(0)) return Taped(j.a);
    t.inputs.push_back(Taped::variable(j.a));
    t.lanes.push_back(j.v);
    return t.inputs.back();
  };
  DistributionProblemT<Taped>& p = t.problem;
  p.stance_count = q.stance_count;
  p.stance_legs = q.stance_legs;
  p.weights = q.weights;
  p.moment_point = q.moment_point.unaryExpr([](const Jet4& j) { return Taped(j.a); });
  p.drive_at_zero = q.drive_at_zero.unaryExpr(put);
  p.drive_jacobian = q.drive_jacobian.unaryExpr(put);
  p.balance = q.balance.unaryExpr(put);
  p.required = q.required.unaryExpr(put);
  return t;
}

void expect_node_is_the_jet(const DistributionProblem& p, const DistributionOptions& o, unsigned seed) {
  const DistributionProblemT<Jet4> q = test::moving_problem(p, seed, test::ProblemMotion::StructureHeld);
  const auto jet = distributed_forces(q, o);
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const TapedProblem t = tape_problem(q);
  const auto F = distributed_forces(t.problem, o);
  ASSERT_EQ(F.size(), jet.size());
  Eigen::Vector4d lane_scale = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < jet.size(); ++i) lane_scale = lane_scale.cwiseMax(jet(i).v.cwiseAbs());
  for (Eigen::Index i = 0; i < F.size(); ++i) {
    EXPECT_EQ(F(i).a, jet(i).a) << "force " << i;  // the same double solve
    const Eigen::VectorXd g = reverse_gradient(tape, F(i), t.inputs);
    Eigen::Vector4d d = Eigen::Vector4d::Zero();
    for (std::size_t k = 0; k < t.inputs.size(); ++k) d += g(static_cast<Eigen::Index>(k)) * t.lanes[k];
    for (int l = 0; l < 4; ++l) EXPECT_NEAR(d(l), jet(i).v(l), 1e-12 * lane_scale(l)) << "force " << i << " lane " << l;
  }
}

TEST(ReverseGradient, DistributionNodeIsTheImplicitFunctionJet) {
  const LanderModel m = test::test_lander();
  DistributionOptions options;
  options.weights[1] = {{2.0, 0.5, 1.0}};
  for (double t : {0.1, 0.6}) {  // three feet down, the body moving
    LanderSample<double> s;
    test::moving_sample(m, t, s);
    expect_node_is_the_jet(distribution_problem(m, options, s), options, 21);
  }
  expect_node_is_the_jet(distribution_problem(m, options, at_rest(m)), options, 22);  // four feet
  const LanderModel& r = reference_lander();
  const DistributionOptions o = test::tilted_friction_aware();
  ASSERT_GT(test::held_cone_rows(r, o, at_rest(r)), 0);  // facets held
  expect_node_is_the_jet(distribution_problem(r, o, at_rest(r)), o, 23);
}

// Stage 2b: the same node on the cycle's compact problem
// (compact_distribution_problem.hpp): its inputs J's stance blocks, f0, the
// feet's positions, the moment point and b. Every output seeded, against the
// implicit-function Jet lanes with A made of the moving feet and moment point
// (1e-12) and central differences of the double solve (1e-6); built from a
// recorded lander, against the general problem and node (values exactly,
// derivatives to 1e-12). Three and four feet, least squares and
// friction-aware with cone rows held.

/// `s` with its body moved `shift` of the way to its stance feet's centroid
/// (horizontally): on three feet the mass centre then lies inside their
/// triangle, so the friction-aware distribution is feasible.
LanderSample<double> towards_the_stance_feet(LanderSample<double> s, double shift) {
  Vec3 c = Vec3::Zero();
  double count = 0;
  for (const auto& f : s.feet)
    if (f.stance) {
      c += f.position;
      ++count;
    }
  s.pose.position.head<2>() += shift * c.head<2>() / count;
  return s;
}

/// The compact problem's data of a double problem `p` and its sample `s`
/// (the stance feet's positions, the body's origin), every entry moving
/// along four random directions by about its size; J's off-diagonal blocks
/// and A's constants are not data.
struct MovingData {
  int stance_count = 0;
  std::array<int, kLegCount> stance_legs{};
  Eigen::Matrix<double, 12, 1> weights;
  std::vector<double> values;      ///< per block J_k (row by row, each row then f0_k's entry), then p_k; m; b
  std::vector<Eigen::Vector4d> lanes;
};
MovingData moving_data(const DistributionProblem& p, const LanderSample<double>& s, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  MovingData d;
  d.stance_count = p.stance_count;
  d.stance_legs = p.stance_legs;
  d.weights = p.weights;
  const auto put = [&](double v) {
    d.values.push_back(v);
    Eigen::Vector4d l;
    for (int k = 0; k < 4; ++k) l(k) = z(rng) * (0.1 + std::abs(v));
    d.lanes.push_back(l);
  };
  for (int k = 0; k < p.stance_count; ++k)
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) put(p.drive_jacobian(3 * k + b, 3 * k + a));
      put(p.drive_at_zero(3 * k + b));
    }
  for (int k = 0; k < p.stance_count; ++k)
    for (int j = 0; j < 3; ++j) put(s.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].position(j));
  for (int j = 0; j < 3; ++j) put(s.pose.position(j));
  for (int r = 0; r < 6; ++r) put(p.required(r));
  return d;
}

/// The compact problem of `d`'s entries made scalars by `make(index)`.
template <class Make> autodiff::CompactDistributionProblem compact_problem(const MovingData& d, const Make& make) {
  autodiff::CompactDistributionProblem q;
  q.stance_count = d.stance_count;
  q.stance_legs = d.stance_legs;
  q.weights = d.weights;
  std::size_t i = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(d.stance_count); ++k)
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) q.drive_jacobian[k](b, a) = make(i++);
      q.drive_at_zero[k](b) = make(i++);
    }
  for (std::size_t k = 0; k < static_cast<std::size_t>(d.stance_count); ++k)
    for (int j = 0; j < 3; ++j) q.foot_positions[k](j) = make(i++);
  for (int j = 0; j < 3; ++j) q.moment_point(j) = make(i++);
  for (int r = 0; r < 6; ++r) q.required(r) = make(i++);
  return q;
}

/// The same problem in Jets, as DistributionProblemT: A made of the feet and
/// the moment point by unloaded_distribution_problem's own [r]x.
DistributionProblemT<Jet4> jet_problem(const MovingData& d) {
  std::size_t i = 0;
  const auto next = [&] {
    Jet4 j(d.values[i]);
    j.v = d.lanes[i++];
    return j;
  };
  DistributionProblemT<Jet4> q;
  q.stance_count = d.stance_count;
  q.stance_legs = d.stance_legs;
  q.weights = d.weights;
  for (int k = 0; k < d.stance_count; ++k)
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) q.drive_jacobian(3 * k + b, 3 * k + a) = next();
      q.drive_at_zero(3 * k + b) = next();
    }
  std::array<Vec3T<Jet4>, kLegCount> feet;
  for (int k = 0; k < d.stance_count; ++k)
    for (int j = 0; j < 3; ++j) feet[static_cast<std::size_t>(k)](j) = next();
  for (int j = 0; j < 3; ++j) q.moment_point(j) = next();
  for (int r = 0; r < 6; ++r) q.required(r) = next();
  for (int k = 0; k < d.stance_count; ++k) {
    const Vec3T<Jet4> r = feet[static_cast<std::size_t>(k)] - q.moment_point;
    q.balance.block<3, 3>(0, 3 * k).setIdentity();
    Mat3T<Jet4> rx;
    rx << Jet4(0), -r.z(), r.y(), r.z(), Jet4(0), -r.x(), -r.y(), r.x(), Jet4(0);
    q.balance.block<3, 3>(3, 3 * k) = rx;
  }
  return q;
}

void expect_compact_node_is_the_jet(const DistributionProblem& p, const LanderSample<double>& s, const DistributionOptions& o,
                                    unsigned seed) {
  const MovingData d = moving_data(p, s, seed);
  const auto jet = distributed_forces(jet_problem(d), o);
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> inputs;
  const autodiff::CompactDistributionProblem q = compact_problem(d, [&](std::size_t i) {
    inputs.push_back(Taped::variable(d.values[i]));
    return inputs.back();
  });
  // Its values are the double problem's entry for entry: the forces are the evaluation's.
  const DistributionProblem v = q.values();
  EXPECT_EQ(v.drive_jacobian, p.drive_jacobian);
  EXPECT_EQ(v.drive_at_zero, p.drive_at_zero);
  EXPECT_EQ(v.balance, p.balance);
  EXPECT_EQ(v.required, p.required);
  const auto values = distributed_forces(p, o);
  const auto F = distributed_forces(q, o);
  ASSERT_EQ(F.size(), jet.size());
  Eigen::Vector4d lane_scale = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < jet.size(); ++i) lane_scale = lane_scale.cwiseMax(jet(i).v.cwiseAbs());
  // Central differences of the double solve along each lane.
  const double h = 1e-6;
  std::array<Eigen::VectorXd, 4> central;
  for (int l = 0; l < 4; ++l) {
    const auto at = [&](double step) {
      return distributed_forces(compact_problem(d, [&](std::size_t i) { return Taped(d.values[i] + step * d.lanes[i](l)); }).values(), o);
    };
    central[static_cast<std::size_t>(l)] = (at(h) - at(-h)) / (2 * h);
  }
  for (Eigen::Index i = 0; i < F.size(); ++i) {
    EXPECT_EQ(F(i).a, values(i)) << "force " << i;
    EXPECT_EQ(F(i).a, jet(i).a) << "force " << i;
    const Eigen::VectorXd g = reverse_gradient(tape, F(i), inputs);
    Eigen::Vector4d dF = Eigen::Vector4d::Zero();
    for (std::size_t k = 0; k < inputs.size(); ++k) dF += g(static_cast<Eigen::Index>(k)) * d.lanes[k];
    for (int l = 0; l < 4; ++l) {
      EXPECT_NEAR(dF(l), jet(i).v(l), 1e-12 * lane_scale(l)) << "force " << i << " lane " << l;
      EXPECT_NEAR(dF(l), central[static_cast<std::size_t>(l)](i), 1e-6 * lane_scale(l)) << "force " << i << " lane " << l;
    }
  }
}

TEST(ReverseGradient, CompactDistributionNodeIsTheImplicitFunctionJetAndTheCentralDifferences) {
  // Least squares: three feet on a moving body, four at rest.
  const LanderModel m = test::test_lander();
  DistributionOptions weighted;
  weighted.weights[3] = {{0.5, 1.0, 2.0}};
  std::vector<LanderSample<double>> samples(2);
  test::moving_sample(m, 0.2, samples[0]);
  samples.push_back(at_rest(m));
  test::moving_sample(m, 0.7, samples[1]);
  for (std::size_t k = 0; k < samples.size(); ++k)
    expect_compact_node_is_the_jet(distribution_problem(m, weighted, samples[k]), samples[k], weighted, 31 + static_cast<unsigned>(k));
  // Friction-aware with facets held: four feet, and three with the body moved towards them.
  const LanderModel& r = reference_lander();
  const DistributionOptions o = test::tilted_friction_aware();
  for (int swing : {-1, 0, 2}) {
    const LanderSample<double> s = towards_the_stance_feet(at_rest(r, swing), swing < 0 ? 0.0 : 0.5);
    ASSERT_GT(test::held_cone_rows(r, o, s), 0) << "swing " << swing;
    expect_compact_node_is_the_jet(distribution_problem(r, o, s), s, o, 40 + static_cast<unsigned>(swing));
  }
}

/// On a recorded lander `s` (its one input `x`): the compact problem against
/// the general one, both unloaded from `s`; the values entry for entry, the
/// forces and the loaded drive forces exactly, each one's derivative w.r.t.
/// x to 1e-12.
void expect_compact_is_the_general(const LanderModel& m, const DistributionOptions& o, Tape& tape, const Taped& x,
                                   const LanderSample<Taped>& s) {
  const double t = x.a;
  LanderSample<Taped> general_sample = s, compact_sample = s;
  const DistributionProblemT<Taped> general = unloaded_distribution_problem<Taped>(m, o, general_sample);
  const autodiff::CompactDistributionProblem compact = autodiff::unloaded_compact_problem(m, o, compact_sample);
  const DistributionProblem v = compact.values();
  const auto value = [](const Taped& y) { return y.a; };
  EXPECT_EQ(v.stance_count, general.stance_count);
  EXPECT_EQ(v.stance_legs, general.stance_legs);
  EXPECT_EQ(v.weights, general.weights);
  EXPECT_EQ(v.moment_point, general.moment_point.unaryExpr(value));
  EXPECT_EQ(v.drive_at_zero, general.drive_at_zero.unaryExpr(value));
  EXPECT_EQ(v.drive_jacobian, general.drive_jacobian.unaryExpr(value));
  EXPECT_EQ(v.balance, general.balance.unaryExpr(value));
  EXPECT_EQ(v.required, general.required.unaryExpr(value));
  if (o.method == DistributionMethod::FrictionAware) {
    ConeRows cones;
    ActiveSet active;
    distribution_active_set(v, o, cones, active);
    ASSERT_GT(active.count, 0) << "t = " << t;  // cone rows held
  }
  const auto Fg = distributed_forces(general, o);
  const auto Fc = distributed_forces(compact, o);
  ASSERT_EQ(Fc.size(), Fg.size());
  add_foot_forces_to_drives(general, Fg, general_sample);
  add_foot_forces_to_drives(compact, Fc, compact_sample);  // the compact problem's (ADL)
  std::vector<std::pair<Taped, Taped>> outputs;
  for (Eigen::Index i = 0; i < Fc.size(); ++i) outputs.emplace_back(Fc(i), Fg(i));
  for (std::size_t i = 0; i < kLegCount; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      outputs.emplace_back(compact_sample.legs[i].dynamics.drive_force[j], general_sample.legs[i].dynamics.drive_force[j]);
  double scale = 0.0;
  std::vector<double> dg;
  for (const auto& out : outputs) {
    dg.push_back(reverse_gradient(tape, out.second, {x})(0));
    scale = std::max(scale, std::abs(dg.back()));
  }
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    EXPECT_EQ(outputs[i].first.a, outputs[i].second.a) << "output " << i << " t = " << t;
    EXPECT_NEAR(reverse_gradient(tape, outputs[i].first, {x})(0), dg[i], 1e-12 * scale) << "output " << i << " t = " << t;
  }
}

TEST(ReverseGradient, CompactDistributionProblemIsTheGeneralOneOnARecordedLander) {
  // Least squares on a moving body (the time the input), three and four feet down.
  const LanderModel m = test::test_lander();
  DistributionOptions options;
  options.weights[2] = {{0.5, 2.0, 1.0}};
  for (double t : {0.15, 0.55})
    for (bool four : {false, true}) {
      Tape tape;
      const autodiff::ActiveTape on(tape);
      const Taped x = Taped::variable(t);
      LanderSample<Taped> s;
      test::moving_sample(m, x, s);
      s.feet[0].stance = s.feet[0].stance || four;
      expect_compact_is_the_general(m, options, tape, x, s);
    }
  // Friction-aware with cone rows held, the lander at rest on tilted ground
  // with its body moved towards the stance feet (the body's x the input).
  const LanderModel& r = reference_lander();
  const DistributionOptions friction = test::tilted_friction_aware();
  for (int swing : {-1, 0, 2}) {
    const LanderSample<double> rest = towards_the_stance_feet(at_rest(r, swing), swing < 0 ? 0.0 : 0.5);
    Tape tape;
    const autodiff::ActiveTape on(tape);
    const Taped x = Taped::variable(rest.pose.position.x());
    LanderSample<Taped> s;
    for (std::size_t i = 0; i < kLegCount; ++i) {
      s.feet[i].position = rest.feet[i].position.cast<Taped>();
      s.feet[i].stance = rest.feet[i].stance;
    }
    s.pose.position = Vec3T<Taped>(x, Taped(rest.pose.position.y()), Taped(rest.pose.position.z()));
    expect_compact_is_the_general(r, friction, tape, x, s);
  }
}

// Stage 3: the whole lander on a body that sways and turns, one leg swinging;
// the derivative with respect to time of a mix of every result a recorded
// pass reads (the Newton-Euler node makes no other: leg_dynamics_node.hpp).
template <class S> S stage_three(const LanderModel& m, const S& t) {
  LanderSample<S> s;
  test::moving_sample(m, t, s);
  S out = s.body_required.force.sum() + s.body_required.moment.sum();
  for (std::size_t i = 0; i < kLegCount; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      out += S(1.0 + 0.1 * static_cast<double>(3 * i + j)) * s.legs[i].dynamics.drive_force[j] +
             s.legs[i].dynamics.prismatic_force[j].sum() + S(10) * s.legs[i].kinematics.struts[j].extension_rate;
  return out;
}

TEST(ReverseGradient, MovingLanderDynamicsAreTheJet) {
  const LanderModel m = test::test_lander();
  for (double t : {0.15, 0.55, 0.9}) {
    const test::J1 j = stage_three(m, test::J1(t, 0));
    Tape tape;
    const autodiff::ActiveTape on(tape);
    const Taped x = Taped::variable(t);
    const Taped y = stage_three(m, x);
    EXPECT_NEAR(y.a, j.a, 1e-13 * std::abs(j.a));
    const Eigen::VectorXd g = reverse_gradient(tape, y, {x});
    EXPECT_NEAR(g(0), j.v(0), 1e-11 * std::abs(j.v(0))) << "t = " << t;
  }
}

// Stage 4: the cycle.
/// Reverse (energy_gradient) against Jet (evaluate_rows) on every gait
/// parameter, to 1e-10 of the gradient's largest entry, for every metric.
void expect_reverse_is_the_jet(const GaitSpec& g, const Smoothing& sm = Smoothing()) {
  test::expect_cycle_reverse_is_the_jet(reference_lander(), g, sm);
}

TEST(ReverseGradient, CycleGradientIsTheJetOnLevelGroundLeastSquares) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 6;
  expect_reverse_is_the_jet(g);
}

/// How close the cycle's actuators come to a kink of the exact mode's
/// integrands at a sample (relative to each quantity's largest value over
/// the cycle), over the actuators that move there; `at_rest` counts those
/// inside the sign's dead band (a rate zero up to round-off).
struct KinkDistances {
  double rate = HUGE_VAL;        ///< |v|: sgn(v), the friction's sign
  double brake_edge = HUGE_VAL;  ///< ||v| - v_b|: the holding brake's dead band
  double force = HUGE_VAL;       ///< |F|: the power's sign (motoring, max(P, 0), |P|)
  double electrical = HUGE_VAL;  ///< |V I|: the battery's max(VI, 0)
  double transverse = HUGE_VAL;  ///< |F_perp|: the friction load's |.|
  int at_rest = 0, moving = 0;
};
KinkDistances kink_distances(const GaitSpec& g, const Smoothing& sm) {
  const LanderModel& m = reference_lander();
  struct Values { double v, F, P, VI, Fp; const DriveModel* drive; };
  std::vector<Values> all;
  double v_max = 0, F_max = 0, VI_max = 0, Fp_max = 0;
  for (const CycleSample& c : GaitCycleEvaluator(m, g).evaluate().samples)
    for (std::size_t i = 0; i < kLegCount; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        const LegSample<double>& leg = c.lander.legs[i];
        const StrutState<double>& st = leg.kinematics.struts[j];
        const Vec3 F = st.rotation.transpose() * leg.dynamics.prismatic_force[j];
        const ActuatorModel& act = m.legs[i].struts[j].actuator;
        const ActuatorSample<double> a =
            actuator_sample(act, EnergyMetric::Electrical, sm, leg.dynamics.drive_force[j], st.extension_rate, F.y(), F.z());
        all.push_back({st.extension_rate, a.force, a.power, a.electrical, std::hypot(F.y(), F.z()), &act.drive});
        v_max = std::max(v_max, std::abs(st.extension_rate));
        F_max = std::max(F_max, std::abs(a.force));
        VI_max = std::max(VI_max, std::abs(a.electrical));
        Fp_max = std::max(Fp_max, all.back().Fp);
      }
  KinkDistances d;
  for (const Values& x : all) {
    d.transverse = std::min(d.transverse, x.Fp / Fp_max);
    if (std::abs(x.v) <= 1e-8 * sm.velocity) {  // smooth::sign's dead band
      ++d.at_rest;
      continue;
    }
    ++d.moving;
    d.rate = std::min(d.rate, std::abs(x.v) / v_max);
    if (x.drive->holding_brake) d.brake_edge = std::min(d.brake_edge, std::abs(std::abs(x.v) - x.drive->brake_speed) / v_max);
    d.force = std::min(d.force, std::abs(x.F) / F_max);
    d.electrical = std::min(d.electrical, std::abs(x.VI) / VI_max);
  }
  return d;
}

TEST(ReverseGradient, CycleGradientIsTheJetWithSmoothingOff) {
  // The exact mode (Smoothing::enabled = false: exact sign, max, |.|, the
  // brake's dead band) end to end: sample_cost_adjoint's derivative of the
  // branch taken against the Jet's. The default gait at 6 samples a phase:
  // no moving actuator sits at a kink at a sample (each quantity at least
  // 1e-6 of its largest value away from it; measured: |v| 3.3e-3, |F|
  // 5.6e-3, |VI| 3.4e-4, |F_perp| 2.4e-2; the reference drives have no
  // holding brake).
  // The actuators at rest at a sample (the phases' ends, where the paths
  // start and stop with zero rate, and the stance legs while the body
  // stands during a swing) are at rest for every gait parameter: their rate
  // has no derivative, so the kinks at v = 0 are not crossed there and both
  // gradients take the same branch.
  GaitSpec g = default_gait();
  g.samples_per_phase = 6;
  Smoothing exact;
  exact.enabled = false;
  const KinkDistances d = kink_distances(g, exact);
  EXPECT_GT(d.moving, 0);
  EXPECT_GT(d.at_rest, 0);
  for (double x : {d.rate, d.brake_edge, d.force, d.electrical, d.transverse}) EXPECT_GT(x, 1e-6);
  expect_reverse_is_the_jet(g, exact);
}

TEST(ReverseGradient, CycleGradientIsTheJetFrictionAwareOnASlope) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 6;
  g = test::friction_aware_on_a_slope(g);
  EXPECT_GT(test::held_cone_rows(g), 0);
  expect_reverse_is_the_jet(g);
}

TEST(ReverseGradient, CycleGradientIsTheJetWithOwnAndNoViaPointsOnASideSlope) {
  // Step 2: five own via points (20 locals, two Jet passes); step 4: one;
  // steps 1 and 3 the shared ones; the ground rises sideways.
  GaitSpec g = default_gait();
  g.samples_per_phase = 5;
  g.ground.slope = 4.0 * M_PI / 180.0;
  g.ground.slope_direction = 0.5 * M_PI;
  g = test::with_own_via_points(g);
  expect_reverse_is_the_jet(g);
  // No via points at all: every swing is the plain quintic step.
  GaitSpec none = default_gait();
  none.samples_per_phase = 5;
  none.swing_via_points.clear();
  expect_reverse_is_the_jet(none);
}

}  // namespace

namespace {

TEST(ReverseGradient, NoDistributionIsAClearErrorAndTheTapeRecovers) {
  // Friction-aware on 10 degrees with mu = 0.05: no foot forces stay in the
  // cones. The recorded pass throws the distribution's InputError mid-phase;
  // the next gradient on the same thread starts a clean tape.
  GaitSpec bad = default_gait();
  bad.samples_per_phase = 4;
  bad.ground.slope = 10.0 * M_PI / 180.0;
  bad.ground.friction_coefficient = 0.05;
  bad.distribution.method = DistributionMethod::FrictionAware;
  const GaitCycleEvaluator cycle(reference_lander(), bad);
  try {
    cycle.energy_gradient(EnergyMetric::Electrical, Smoothing());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction cones"), std::string::npos) << e.what();
  }
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  expect_reverse_is_the_jet(g);
}

}  // namespace
