// One leg's energy terms as a single tape node (energy/sample_terms_node.hpp,
// core/src/energy/sample_terms_node.cpp) against independent references:
//   - the node's adjoint of every input (each frame entry independent)
//     against the recorded tape of the template sample_terms<Taped>, both
//     seeded on every output the node makes (the three integrands: all a
//     recorded pass reads), for every metric, smoothing on and off, on the
//     reference leg and on one with asymmetric friction, a Stribeck exponent
//     other than 2, a holding brake and regeneration; motoring, at rates
//     inside the sign's width and the brake's band, at rest, braking
//     (powers negative) and within the smoothing's width; and the
//     template's adjoints of what the node does not take (extensions, Hooke
//     angles, the frames' x columns) are zero;
//   - central differences of the double sample_terms' integrands on every input;
//   - the node's outputs are the double path's values; every field it does
//     not make is a quiet NaN with no tape index; a sample with no input on
//     the tape records nothing;
//   - end to end: the cycle's reverse gradient (the node wired by ADL) against
//     evaluate_rows' Jet gradient on a lander whose actuators have all of the
//     above, for every metric (reverse_gradient_test.cpp does the reference lander).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/sample_terms_node.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "cycle_gradient_check.hpp"
#include "gait_fixtures.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

constexpr std::array<EnergyMetric, 4> kMetrics{
    {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical}};

/// Every branch of actuator_sample: asymmetric friction, Stribeck exponent
/// 1.5 on one strut, a holding brake, regeneration.
ActuatorModel featured(ActuatorModel a, std::size_t j) {
  a.friction.asymmetric = true;
  a.friction.retraction.coulomb = 0.7 * a.friction.coulomb;
  a.friction.retraction.static_force = 0.8 * a.friction.static_force;
  a.friction.retraction.stribeck_velocity = 1.5 * a.friction.stribeck_velocity;
  a.friction.retraction.viscous = 1.3 * a.friction.viscous;
  if (j == 1) a.friction.stribeck_exponent = 1.5;
  a.drive.holding_brake = true;
  a.drive.brake_speed = 1e-5;
  a.drive.regeneration_efficiency = 0.6;
  a.drive.no_load_current = 0.2;
  return a;
}
LegModel featured_leg(LegModel leg) {
  for (std::size_t j = 0; j < 3; ++j) leg.struts[j].actuator = featured(leg.struts[j].actuator, j);
  return leg;
}

enum class Regime { Moving, Slow, AtRest, Braking, NearZeroPower };
const char* regime_name(Regime r) {
  switch (r) {
    case Regime::Moving: return "moving";
    case Regime::Slow: return "slow";
    case Regime::AtRest: return "at rest";
    case Regime::Braking: return "braking";
    case Regime::NearZeroPower: return "near zero power";
  }
  return "";
}
constexpr std::array<Regime, 5> kRegimes{
    {Regime::Moving, Regime::Slow, Regime::AtRest, Regime::Braking, Regime::NearZeroPower}};

/// A stance leg under a moving body with a foot force, then the rates and
/// drive forces set for the regime (the node's inputs are independent).
LegSample<double> leg_sample(const Leg& leg, Regime regime, const Smoothing& sm) {
  FootSample<double> f;
  f.position = leg.model().home_foot + Vec3(0.03, -0.02, 0.04);
  f.velocity = Vec3(0.3, -0.1, 0.2);
  f.acceleration = Vec3(-1.1, 0.7, 2.3);
  BaseMotion<double> base;
  base.angular_velocity = Vec3(0.11, -0.07, 0.19);
  base.angular_acceleration = Vec3(-0.4, 0.3, 0.25);
  base.velocity = Vec3(0.05, 0.02, -0.03);
  base.acceleration = Vec3(0.3, -0.2, 0.45);
  base.gravity = Vec3(0.1, -0.2, -1.62);
  LegSample<double> s;
  leg.evaluate(f, base, Vec3(12.0, -7.0, 95.0), s);
  for (std::size_t j = 0; j < 3; ++j) {
    double& v = s.kinematics.struts[j].extension_rate;
    double& drive = s.dynamics.drive_force[j];
    switch (regime) {
      case Regime::Moving: break;
      case Regime::Slow:  // inside the sign's width; strut 2 inside the brake's band
        v = std::array<double, 3>{{3e-5, -2e-5, 6e-6}}[j];
        break;
      case Regime::AtRest:  // every rate zero: the signs, the brake and P = 0 at their kinks
        v = 0.0;
        break;
      case Regime::Braking:  // the drive force against the motion: P < 0
        drive = -std::copysign(std::abs(drive) + 20.0, v);
        break;
      case Regime::NearZeroPower: {  // |F v| within the power smoothing's width, both signs
        v = std::array<double, 3>{{2e-4, -3e-4, 4e-4}}[j];
        const StrutState<double>& st = s.kinematics.struts[j];
        const Vec3 F = st.rotation.transpose() * s.dynamics.prismatic_force[j];
        const ActuatorSample<double> a = actuator_sample(leg.model().struts[j].actuator, EnergyMetric::NetWork, sm, 0.0,
                                                         v, F.y(), F.z());
        drive = -a.friction + std::array<double, 3>{{1.5, 2.0, -2.5}}[j];  // F = f + friction
        break;
      }
    }
  }
  return s;
}

std::vector<double> input_values(const LegSample<double>& s) {
  LegSample<double> copy = s;
  std::vector<double> v;
  terms_node_detail::for_each_input(copy, [&](double& x) { v.push_back(x); });
  return v;
}
LegSample<double> with_inputs(LegSample<double> s, const std::vector<double>& v) {
  std::size_t i = 0;
  terms_node_detail::for_each_input(s, [&](double& x) { x = v[i++]; });
  return s;
}

/// Calls f(x) for every scalar sample_terms reads that the node does not
/// take (only the margins read them): each strut's extension, Hooke angles
/// and the frame's x column.
template <class L, class F> void for_each_margin_only_input(L& ws, F&& f) {
  for (auto& s : ws.kinematics.struts) {
    f(s.extension);
    f(s.angle_a);
    f(s.angle_b);
    for (int r = 0; r < 3; ++r) f(s.rotation(r, 0));
  }
}

/// Fixed pseudo-random weights, one per output.
std::vector<double> output_weights() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> w(terms_node_detail::kOutputCount);
  for (double& x : w) x = u(rng);
  return w;
}

double weighted(SampleTerms<double>& t, const std::vector<double>& w) {
  double sum = 0.0;
  std::size_t o = 0;
  terms_node_detail::for_each_output(t, [&](double& x) { sum += w[o++] * x; });
  return sum;
}

struct Recorded {
  std::vector<double> outputs;
  Eigen::VectorXd gradient;       ///< of the weighted outputs w.r.t. every input the node takes
  Eigen::VectorXd margin_inputs;  ///< ... w.r.t. what only the margins read (for_each_margin_only_input)
  SampleTerms<Taped> terms;
  std::size_t nodes = 0;
  int statements = 0;
};

/// The terms recorded by the node (node = true) or by the template's
/// operations, swept with every output the node makes seeded. Everything
/// sample_terms reads is a variable.
Recorded record(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<double>& s, bool node,
                const std::vector<double>& w) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> v = input_values(s);
  LegSample<double> primal = s;
  LegSample<Taped> ws;
  std::vector<std::int32_t> index, margin_index;
  std::size_t i = 0;
  terms_node_detail::for_each_input(ws, [&](Taped& x) {
    x = Taped::variable(v[i++]);
    index.push_back(x.index);
  });
  std::vector<double> mv;
  for_each_margin_only_input(primal, [&](double& x) { mv.push_back(x); });
  i = 0;
  for_each_margin_only_input(ws, [&](Taped& x) {
    x = Taped::variable(mv[i++]);
    margin_index.push_back(x.index);
  });
  const int inputs = tape.size();
  Recorded r;
  if (node)
    sample_terms(leg, metric, sm, ws, r.terms);  // ADL: autodiff::sample_terms
  else
    landergait::sample_terms<Taped>(leg, metric, sm, ws, r.terms);
  r.nodes = tape.node_count();
  r.statements = tape.size() - inputs;
  index.insert(index.end(), margin_index.begin(), margin_index.end());
  test::SeededSweep swept = test::sweep_seeded_outputs(
      tape, [&](auto&& f) { terms_node_detail::for_each_output(r.terms, f); }, [&](std::size_t o) { return w[o]; }, index);
  r.outputs = std::move(swept.outputs);
  r.gradient = swept.gradient.head(terms_node_detail::kInputCount);
  r.margin_inputs = swept.gradient.tail(static_cast<Eigen::Index>(margin_index.size()));
  return r;
}

std::string label(EnergyMetric metric, const Smoothing& sm, Regime regime, bool featured_leg) {
  return metric_name(metric) + (sm.enabled ? ", smooth, " : ", exact, ") + regime_name(regime) +
         (featured_leg ? ", featured leg" : ", reference leg");
}

void expect_node_is_the_tape(const Leg& leg, bool featured_leg) {
  const std::vector<double> w = output_weights();
  for (const bool smooth : {true, false}) {
    Smoothing sm;
    sm.enabled = smooth;
    for (const Regime regime : kRegimes) {
      const LegSample<double> s = leg_sample(leg, regime, sm);
      for (const EnergyMetric metric : kMetrics) {
        // Exact |P| at P = -0 (a rate of exactly zero, F < 0) included: the
        // node, the recorded Taped abs and evaluate_rows' Jet all take
        // ceres::abs's slope there, copysign(1, P) = -1.
        const std::string what = label(metric, sm, regime, featured_leg);
        const Recorded ref = record(leg, metric, sm, s, false, w);
        const Recorded got = record(leg, metric, sm, s, true, w);
        EXPECT_EQ(ref.nodes, 0u);
        EXPECT_EQ(got.nodes, 1u);
        EXPECT_EQ(got.statements, terms_node_detail::kOutputCount) << what;
        ASSERT_EQ(got.outputs.size(), ref.outputs.size());
        for (std::size_t o = 0; o < ref.outputs.size(); ++o)
          EXPECT_NEAR(got.outputs[o], ref.outputs[o], 1e-14 * std::max(1.0, std::abs(ref.outputs[o]))) << what << ", output " << o;
        // At rest P = 0, where some integrands have slope 0 (|P| smoothed, [P > 0],
        // a holding brake's zero current): there the node's gradient must be zero too.
        const double scale = ref.gradient.cwiseAbs().maxCoeff();
        if (regime != Regime::AtRest) {
          ASSERT_GT(scale, 0.0) << what;
        }
        for (Eigen::Index i = 0; i < ref.gradient.size(); ++i)
          EXPECT_NEAR(got.gradient(i), ref.gradient(i), 1e-12 * scale) << what << ", input " << i;
        // The integrands do not depend on what the node leaves out.
        for (Eigen::Index i = 0; i < ref.margin_inputs.size(); ++i)
          EXPECT_EQ(ref.margin_inputs(i), 0.0) << what << ", margin-only input " << i;
      }
    }
  }
}

TEST(EnergyTermsNode, IntegrandAdjointsAreTheRecordedTemplateOnTheReferenceLeg) {
  const Leg leg(test::reference_lander(), LegNumber(2));
  expect_node_is_the_tape(leg, false);
}

TEST(EnergyTermsNode, IntegrandAdjointsAreTheRecordedTemplateWithAsymmetricFrictionBrakeAndRegeneration) {
  const Leg leg(featured_leg(test::reference_lander().legs[1]), Vec3(0.1, -0.2, -1.62), LegNumber(2));
  expect_node_is_the_tape(leg, true);
}

/// The node's input adjoints against central differences (h = 1e-6 of each
/// input's scale) of the double sample_terms' weighted integrands, smoothing
/// on, every input. Not at rest: there h is a sixteenth of the smoothed
/// power's width in the rate (1e-3 W over F ~ 60 N), and the differences'
/// own error, (h / width)^2, is above 1e-6 (the template test covers it).
TEST(EnergyTermsNode, IntegrandAdjointsAreCentralDifferences) {
  const std::vector<double> w = output_weights();
  const Smoothing sm;
  for (const bool feat : {false, true}) {
    const Leg leg = feat ? Leg(featured_leg(test::reference_lander().legs[1]), Vec3(0.1, -0.2, -1.62), LegNumber(2))
                         : Leg(test::reference_lander(), LegNumber(2));
    for (const Regime regime : {Regime::Moving, Regime::Braking}) {
      const LegSample<double> s = leg_sample(leg, regime, sm);
      const std::vector<double> x = input_values(s);
      for (const EnergyMetric metric : kMetrics) {
        SCOPED_TRACE(label(metric, sm, regime, feat));
        const Recorded got = record(leg, metric, sm, s, true, w);
        test::expect_central_differences(x, got.gradient, [&](const std::vector<double>& xi) {
          SampleTerms<double> t;
          sample_terms(leg, metric, sm, with_inputs(s, xi), t);
          return weighted(t, w);
        });
      }
    }
  }
}

/// On a recorded pass, every SampleTerms field the node does not make is a
/// quiet NaN with no tape index, and the ones it makes are on the tape.
TEST(EnergyTermsNode, UnmadeFieldsAreNaNWithNoTapeIndex) {
  const Leg leg(test::reference_lander(), LegNumber(2));
  const std::vector<double> w = output_weights();
  for (const bool smooth : {true, false}) {
    Smoothing sm;
    sm.enabled = smooth;
    for (const EnergyMetric metric : kMetrics) {
      Recorded r = record(leg, metric, sm, leg_sample(leg, Regime::Moving, sm), true, w);
      int unmade = 0;
      terms_node_detail::for_each_unmade(r.terms, [&](Taped& x) {
        EXPECT_TRUE(std::isnan(x.a)) << metric_name(metric) << ", unmade field " << unmade;
        EXPECT_TRUE(x.constant()) << metric_name(metric) << ", unmade field " << unmade;
        ++unmade;
      });
      EXPECT_EQ(unmade, terms_node_detail::kUnmadeCount);
      terms_node_detail::for_each_output(r.terms, [&](Taped& x) {
        EXPECT_FALSE(std::isnan(x.a));
        EXPECT_FALSE(x.constant());
      });
    }
  }
  // The made and the unmade fields are every scalar of a SampleTerms.
  EXPECT_EQ(sizeof(SampleTerms<double>),
            sizeof(double) * static_cast<std::size_t>(terms_node_detail::kOutputCount + terms_node_detail::kUnmadeCount));
}

TEST(EnergyTermsNode, ConstantInputsRecordNothing) {
  const Leg leg(test::reference_lander(), LegNumber(2));
  const Smoothing sm;
  const LegSample<double> s = leg_sample(leg, Regime::Moving, sm);
  for (const EnergyMetric metric : kMetrics) {
    Tape tape;
    const autodiff::ActiveTape on(tape);
    LegSample<Taped> ws;
    const std::vector<double> v = input_values(s);
    std::size_t i = 0;
    terms_node_detail::for_each_input(ws, [&](Taped& x) { x = Taped(v[i++]); });
    SampleTerms<Taped> t;
    sample_terms(leg, metric, sm, ws, t);
    EXPECT_EQ(tape.size(), 0);
    EXPECT_EQ(tape.node_count(), 0u);
    SampleTerms<double> d;
    sample_terms(leg, metric, sm, s, d);
    std::vector<double> expected;
    terms_node_detail::for_each_output(d, [&](double& x) { expected.push_back(x); });
    std::size_t o = 0;
    terms_node_detail::for_each_output(t, [&](Taped& x) {
      EXPECT_TRUE(x.constant());
      EXPECT_EQ(x.a, expected[o]) << metric_name(metric) << ", output " << o;
      ++o;
    });
  }
}

/// End to end on a lander whose twelve actuators have asymmetric friction, a
/// holding brake and regeneration: the cycle's reverse gradient (every
/// sample's terms through the node) against evaluate_rows' Jet gradient on
/// every gait parameter, to 1e-10 of the largest entry, for every metric.
TEST(EnergyTermsNode, CycleReverseGradientIsTheJetWithEveryActuatorBranch) {
  LanderModel lander = test::reference_lander();
  for (LegModel& leg : lander.legs) leg = featured_leg(leg);
  GaitSpec g = test::default_gait();
  g.samples_per_phase = 5;
  test::expect_cycle_reverse_is_the_jet(lander, g);
}

}  // namespace
