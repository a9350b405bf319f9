// A cycle sample reused from an earlier one is not reset (phase_motion,
// gait_motion.hpp): what one sample reads of the LanderSample is written in
// it, by phase_motion (pose, feet) or by the whole-lander solve (the rest).
// Here a sample is made after a sample of another phase (its swing leg stood
// there, or another leg swung) into a LanderSample whose every scalar is
// then poisoned (NaN, and on the tape an index into the rewound statements);
// its every field, its integrand and, on the tape, its reverse gradient must
// equal a fresh sample's to the last bit. A field left stale shows as a NaN
// or a stale tape index (a wrong gradient, silently).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_force_derivative.hpp"
#include "landergait/dynamics/leg_dynamics_node.hpp"
#include "landergait/dynamics/taped_distribution.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/kinematics/leg_kinematics_node.hpp"
#include "gait_fixtures.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

/// Calls f on every scalar of a LanderSample and b on every bool (the
/// layout test below checks that nothing is left out).
template <class S, class F, class B> void for_each_field(LanderSample<S>& s, F&& f, B&& b) {
  const auto vec = [&](auto& v) {
    for (int i = 0; i < 3; ++i) f(v[i]);
  };
  const auto mat = [&](auto& m) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) f(m(r, c));
  };
  const auto wrench = [&](Wrench<S>& w) {
    vec(w.force);
    vec(w.moment);
  };
  f(s.time);
  BodyPose<S>& pose = s.pose;
  for (Vec3T<S>* v : {&pose.position, &pose.velocity, &pose.acceleration, &pose.angular_velocity, &pose.angular_acceleration}) vec(*v);
  mat(pose.rotation);
  for (auto& foot : s.feet) {
    b(foot.stance);
    vec(foot.position);
    vec(foot.velocity);
    vec(foot.acceleration);
    vec(foot.force);
  }
  for (auto& base : s.bases) {
    mat(base.rotation);
    BaseMotion<S>& m = base.motion;
    for (Vec3T<S>* v : {&base.origin, &m.angular_velocity, &m.angular_acceleration, &m.velocity, &m.acceleration, &m.gravity}) vec(*v);
  }
  for (auto& leg : s.legs) {
    f(leg.foot.time);
    vec(leg.foot.position);
    vec(leg.foot.velocity);
    vec(leg.foot.acceleration);
    for (auto& st : leg.kinematics.struts) kinematics_node::for_each_strut_field(st, f);
    for (auto& v : leg.kinematics.ball) vec(v);
    for (auto& v : leg.kinematics.ball_velocity) vec(v);
    for (auto& v : leg.kinematics.ball_acceleration) vec(v);
    node_detail::for_each_output(leg.dynamics, f);
    node_detail::for_each_unmade(leg.dynamics, f);
    vec(leg.dynamics.foot_force);
    f(leg.dynamics.solve_conditioning);
    b(leg.dynamics.base_at_rest);
  }
  for (auto& w : s.leg_on_body) wrench(w);
  wrench(s.body_inertial);
  wrench(s.body_required);
}

TEST(SampleReuse, FieldWalkCoversTheWholeSample) {
  // Every scalar a double, every bool padded to one: a field added to the
  // sample and not to for_each_field changes the size.
  LanderSample<double> s;
  std::size_t scalars = 0, bools = 0;
  for_each_field(s, [&](double&) { ++scalars; }, [&](bool&) { ++bools; });
  EXPECT_EQ(sizeof(LanderSample<double>), sizeof(double) * (scalars + bools));
}

/// The cycle's sample (gait_cycle_gradient.cpp, sample_integrand): the
/// motion, the unloaded solve, the distribution's foot forces loaded onto
/// the drives, the twelve actuators' integrands.
template <class S>
S sample(const GaitCycleEvaluator& cycle, const std::array<Leg, kLegCount>& legs, const PhaseMotion<S>& p,
         const FootPath<S>* path, const S& tau, LanderSample<S>& s, std::array<SampleTerms<S>, kLegCount>& terms) {
  phase_motion(p, S(0), tau, path, s);
  const DistributionProblemT<S> problem = unloaded_distribution_problem<S>(cycle.lander(), cycle.gait().distribution, s);
  add_foot_forces_to_drives(problem, distributed_forces(problem, cycle.gait().distribution), s);
  S integrand(0);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    sample_terms(legs[i], EnergyMetric::Electrical, Smoothing(), s.legs[i], terms[i]);
    for (const auto& a : terms[i].actuators) integrand += a.integrand;
  }
  return integrand;
}

/// Phases of the default gait from its motion: shift k (four feet down) and swing k.
struct Phases {
  std::vector<PhaseMotion<double>> motions;
  explicit Phases(const GaitCycleEvaluator& cycle) {
    const GaitSpec& g = cycle.gait();
    double t = 0.0;
    for (int k = 0; k < 2; ++k) {
      const GaitStep& step = g.steps[static_cast<std::size_t>(k)];
      const LanderSample<double> at = cycle.motion_at(t);
      PhaseMotion<double> shift;
      shift.duration = step.shift_duration;
      shift.body_from = at.pose.position;
      shift.body_to = cycle.motion_at(t + step.shift_duration).pose.position;
      for (std::size_t i = 0; i < kLegCount; ++i) shift.feet[i] = at.feet[i].position;
      motions.push_back(shift);
      t += step.shift_duration;
      PhaseMotion<double> swing = shift;
      swing.swing_leg = step.leg.index();
      swing.duration = step.swing_duration;
      swing.body_from = swing.body_to = shift.body_to;
      swing.swing_step = Vec3(g.step_length, 0.0, g.ground.rise(g.step_length, 0.0));
      for (const GaitViaPoint& v : step_via_points(g, k)) swing.via.push_back({v.time_fraction, v.forward_fraction, v.height});
      motions.push_back(swing);
      t += step.swing_duration;
    }
  }
};

std::array<Leg, kLegCount> legs_of(const LanderModel& m) {
  return {{Leg(m, LegNumber(1)), Leg(m, LegNumber(2)), Leg(m, LegNumber(3)), Leg(m, LegNumber(4))}};
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }
/// The same bits, or both NaN: on the tape the fields the Newton-Euler node
/// and the energy terms' node do not make are NaN (the taped run compares
/// their tape indices too, so a stale NaN field still shows).
bool same_value(double x, double y) { return same_bits(x, y) || (std::isnan(x) && std::isnan(y)); }

/// (earlier phase, its sample's time fraction, later phase): a swing after a
/// shift (the swing leg stood), a shift after a swing, a swing of another leg.
const std::array<std::array<int, 2>, 3> kOrders{{{{0, 1}}, {{1, 2}}, {{1, 3}}}};

TEST(SampleReuse, DoubleSampleAfterAnotherPhaseIsFreshToTheLastBit) {
  const GaitCycleEvaluator cycle(test::reference_lander(), test::default_gait());
  const auto legs = legs_of(cycle.lander());
  const Phases phases(cycle);
  for (const auto& order : kOrders) {
    const PhaseMotion<double>& before = phases.motions[static_cast<std::size_t>(order[0])];
    const PhaseMotion<double>& after = phases.motions[static_cast<std::size_t>(order[1])];
    std::optional<FootPath<double>> before_path, after_path;
    if (before.swing_leg >= 0) before_path.emplace(swing_foot_path(before));
    if (after.swing_leg >= 0) after_path.emplace(swing_foot_path(after));
    const double tau = 0.37 * after.duration;
    std::array<SampleTerms<double>, kLegCount> terms;
    LanderSample<double> fresh;
    const double expected = sample(cycle, legs, after, after_path ? &*after_path : nullptr, tau, fresh, terms);
    LanderSample<double> reused;
    sample(cycle, legs, before, before_path ? &*before_path : nullptr, 0.6 * before.duration, reused, terms);
    const double poison = std::numeric_limits<double>::quiet_NaN();
    for_each_field(reused, [&](double& x) { x = poison; }, [](bool& x) { x = !x; });
    const double got = sample(cycle, legs, after, after_path ? &*after_path : nullptr, tau, reused, terms);
    EXPECT_TRUE(same_bits(got, expected)) << order[0] << " -> " << order[1];
    std::vector<double> a, b;
    std::vector<bool> fa, fb;
    for_each_field(fresh, [&](double& x) { a.push_back(x); }, [&](bool& x) { fa.push_back(x); });
    for_each_field(reused, [&](double& x) { b.push_back(x); }, [&](bool& x) { fb.push_back(x); });
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << "scalar " << i << ": " << a[i] << " vs " << b[i];
    EXPECT_EQ(fa, fb);
  }
}

/// The phase's motion on the tape: every scalar an independent variable.
PhaseMotion<Taped> taped_motion(const PhaseMotion<double>& m, std::vector<Taped>& inputs) {
  const auto var = [&](double v) {
    inputs.push_back(Taped::variable(v));
    return inputs.back();
  };
  const auto vec = [&](const Vec3& v) { return Vec3T<Taped>(var(v.x()), var(v.y()), var(v.z())); };
  PhaseMotion<Taped> p;
  p.swing_leg = m.swing_leg;
  p.duration = var(m.duration);
  p.body_from = vec(m.body_from);
  p.body_to = vec(m.body_to);
  for (std::size_t i = 0; i < kLegCount; ++i) p.feet[i] = vec(m.feet[i]);
  p.swing_step = vec(m.swing_step);
  for (const auto& v : m.via) p.via.push_back({var(v[0]), var(v[1]), var(v[2])});
  return p;
}

/// One run on a fresh tape: both phases' motions (and swing paths) shared;
/// a sample of `before` recorded, swept and rewound; then the sample of
/// `after` into `s` and its terms (reused: the same LanderSample and
/// SampleTerms, poisoned), swept.
struct TapedRun {
  std::vector<double> values;          ///< every scalar of the sample and its terms after the later one
  std::vector<std::int32_t> indices;   ///< their tape statements
  std::vector<double> gradient;        ///< d integrand / d every input of both motions
  double integrand = 0.0;
};

TapedRun taped_run(const GaitCycleEvaluator& cycle, const PhaseMotion<double>& before_m, const PhaseMotion<double>& after_m, bool reuse) {
  const auto legs = legs_of(cycle.lander());
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> inputs;
  const PhaseMotion<Taped> before = taped_motion(before_m, inputs);
  const PhaseMotion<Taped> after = taped_motion(after_m, inputs);
  std::optional<FootPath<Taped>> before_path, after_path;
  if (before.swing_leg >= 0) before_path.emplace(swing_foot_path(before));
  if (after.swing_leg >= 0) after_path.emplace(swing_foot_path(after));
  const int shared = tape.size();
  tape.reset_adjoints();
  std::array<SampleTerms<Taped>, kLegCount> first_terms, second_terms;
  LanderSample<Taped> first, second;
  const Taped e0 = sample(cycle, legs, before, before_path ? &*before_path : nullptr, before.duration * Taped(0.6), first, first_terms);
  tape.extend_adjoints();
  tape.adjoint[static_cast<std::size_t>(e0.index)] = 1.0;
  tape.sweep(shared);
  const int rewound = tape.size() - shared;
  tape.rewind(shared);
  tape.reset_adjoints();
  LanderSample<Taped>& s = reuse ? first : second;
  std::array<SampleTerms<Taped>, kLegCount>& terms = reuse ? first_terms : second_terms;
  if (reuse) {
    // NaN values, and indices into the rewound statements (re-used by the next sample).
    int k = 0;
    const auto poison = [&](Taped& x) { x = Taped(std::numeric_limits<double>::quiet_NaN(), shared + (k++ * 7919) % rewound); };
    for_each_field(s, poison, [](bool& x) { x = !x; });
    for (SampleTerms<Taped>& t : terms) {
      for (ActuatorSample<Taped>& a : t.actuators)
        for (Taped* x : {&a.friction, &a.force, &a.power, &a.current, &a.electrical, &a.integrand}) poison(*x);
      for (Taped& x : t.margins) poison(x);
    }
  }
  const Taped e = sample(cycle, legs, after, after_path ? &*after_path : nullptr, after.duration * Taped(0.37), s, terms);
  tape.extend_adjoints();
  tape.adjoint[static_cast<std::size_t>(e.index)] = 1.0;
  tape.sweep(0);
  TapedRun r;
  r.integrand = e.a;
  const auto keep = [&](const Taped& x) {
    r.values.push_back(x.a);
    r.indices.push_back(x.index);
  };
  for_each_field(s, keep, [](bool&) {});
  for (const SampleTerms<Taped>& t : terms) {
    for (const ActuatorSample<Taped>& a : t.actuators)
      for (const Taped* x : {&a.friction, &a.force, &a.power, &a.current, &a.electrical, &a.integrand}) keep(*x);
    for (const Taped& x : t.margins) keep(x);
  }
  for (const Taped& x : inputs) r.gradient.push_back(tape.adjoint[static_cast<std::size_t>(x.index)]);
  return r;
}

TEST(SampleReuse, TapedSampleAfterAnotherPhaseIsFreshToTheLastBit) {
  const GaitCycleEvaluator cycle(test::reference_lander(), test::default_gait());
  const Phases phases(cycle);
  for (const auto& order : kOrders) {
    const PhaseMotion<double>& before = phases.motions[static_cast<std::size_t>(order[0])];
    const PhaseMotion<double>& after = phases.motions[static_cast<std::size_t>(order[1])];
    const TapedRun fresh = taped_run(cycle, before, after, false);
    const TapedRun reused = taped_run(cycle, before, after, true);
    EXPECT_TRUE(same_bits(fresh.integrand, reused.integrand)) << order[0] << " -> " << order[1];
    ASSERT_EQ(fresh.values.size(), reused.values.size());
    for (std::size_t i = 0; i < fresh.values.size(); ++i) {
      EXPECT_TRUE(same_value(fresh.values[i], reused.values[i])) << "scalar " << i;
      EXPECT_EQ(fresh.indices[i], reused.indices[i]) << "scalar " << i;
    }
    ASSERT_EQ(fresh.gradient.size(), reused.gradient.size());
    double norm = 0.0;
    for (std::size_t i = 0; i < fresh.gradient.size(); ++i) {
      EXPECT_TRUE(same_bits(fresh.gradient[i], reused.gradient[i])) << "input " << i << ": " << fresh.gradient[i] << " vs " << reused.gradient[i];
      norm += std::abs(fresh.gradient[i]);
    }
    EXPECT_GT(norm, 0.0);
  }
}

}  // namespace
