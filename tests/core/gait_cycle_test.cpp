// The crawl-gait cycle: the default gait of the reference lander balances
// at every sample, stays statically stable, returns every foot to its
// relative place one step on, and its frictionless actuator work equals the
// change of potential energy (level ground and a slope). Energy bookkeeping
// adds up; bad gaits get errors naming the phase, the leg and the time.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/common/input_error.hpp"
#include "numdiff.hpp"
#include "gait_fixtures.hpp"

using namespace landergait;
using landergait::test::default_gait;
using landergait::test::default_gait_text;
using landergait::test::reference_lander;

namespace {


/// The default gait text with the first occurrence of each `from` replaced, in turn.
std::string edited(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string t = default_gait_text();
  for (const auto& [from, to] : edits) {
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  }
  return t;
}
std::string edited(const std::string& from, const std::string& to) { return edited({{from, to}}); }

std::string error_of(const std::string& text) {
  try {
    const GaitSpec g = parse_gait(text, "bad.yaml", reference_lander());
    GaitCycleEvaluator(reference_lander(), g).evaluate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Simpson's rule over each phase of the frictionless actuator power.
double actuator_work(const GaitCycleResult& r) {
  double work = 0.0;
  for (const CyclePhase& p : r.phases) {
    const int n = p.last_sample - p.first_sample;
    const double h = (p.end - p.start) / n;
    for (int k = 0; k <= n; ++k) {
      const LanderSample<double>& s = r.samples[static_cast<std::size_t>(p.first_sample + k)].lander;
      double power = 0.0;
      for (const LegSample<double>& leg : s.legs)
        for (std::size_t j = 0; j < 3; ++j) power += leg.dynamics.drive_force[j] * leg.kinematics.struts[j].extension_rate;
      work += ((k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0)) * power * h / 3.0;
    }
  }
  return work;
}

}  // namespace

// Issue 15: a gait via point is built by name; positional {t, x, z} does not compile.
static_assert(!std::is_aggregate<GaitViaPoint>::value, "GaitViaPoint must not be an aggregate");
static_assert(!std::is_constructible<GaitViaPoint, double, double, double>::value,
              "GaitViaPoint must not take positional fractions");

TEST(GaitViaPoint, IsBuiltByName) {
  const GaitViaPoint p = GaitViaPoint::at(0.3).with_height(0.04).with_forward(0.2);
  EXPECT_EQ(p.time_fraction, 0.3);
  EXPECT_EQ(p.forward_fraction, 0.2);
  EXPECT_EQ(p.height, 0.04);
  const GaitViaPoint defaults;
  EXPECT_EQ(GaitViaPoint::at(0.3).forward_fraction, defaults.forward_fraction);  // unset fields keep their defaults
  EXPECT_EQ(GaitViaPoint::at(0.3).height, defaults.height);
}

TEST(GaitCycle, DefaultGaitBalancesAndStaysStable) {
  const GaitSpec g = default_gait();
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), g).evaluate();
  ASSERT_EQ(r.phases.size(), 8u);
  const double weight = r.mass * r.gravity;
  for (const CycleSample& s : r.samples) {
    EXPECT_LT(s.distribution.wrench_residual, 1e-9 * weight) << "t = " << s.lander.time;
    EXPECT_GT(s.stability_margin, 0.0) << "t = " << s.lander.time;
  }
  EXPECT_GT(r.min_stability_margin, 0.02);
  EXPECT_TRUE(r.contact_flags.empty());
  EXPECT_NEAR(r.distance, g.step_length, 1e-15);
  // One cycle returns every foot to its place relative to the body, one step on.
  const LanderSample<double>& first = r.samples.front().lander;
  const LanderSample<double>& last = r.samples.back().lander;
  const Vec3 step(g.step_length, 0, 0);
  EXPECT_LT((last.pose.position - first.pose.position - step).norm(), 1e-15);
  for (std::size_t i = 0; i < first.feet.size(); ++i) {
    EXPECT_LT((last.feet[i].position - first.feet[i].position - step).norm(), 1e-15);
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR(last.legs[i].kinematics.struts[j].extension, first.legs[i].kinematics.struts[j].extension, 1e-12);
  }
  // Phase times tile the cycle; phases carry their sample ranges.
  for (std::size_t p = 1; p < r.phases.size(); ++p) EXPECT_DOUBLE_EQ(r.phases[p].start, r.phases[p - 1].end);
  EXPECT_DOUBLE_EQ(r.phases.back().end, r.duration);
}

TEST(GaitCycle, TheStepLengthParameterMovesEveryFootTheBodyAndTheClosingShift) {
  // On a 5-degree slope: the swing steps rise with the ground, and the cycle's distance is along it.
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  g.ground.slope = 5.0 * M_PI / 180.0;
  const std::vector<std::string> names = gait_parameter_names(g);
  const auto L = std::find(names.begin(), names.end(), "step_length") - names.begin();
  Eigen::VectorXd theta = gait_parameters(g);
  EXPECT_EQ(theta(L), g.step_length);
  theta(L) = 0.12;
  const GaitSpec longer = with_gait_parameters(g, theta);
  EXPECT_EQ(longer.step_length, 0.12);
  EXPECT_NEAR(longer.steps[3].shift_forward, 0.12 - g.step_length + g.steps[3].shift_forward, 1e-15);
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), longer).evaluate();
  const Vec3 step(0.12, 0, 0.12 * std::tan(g.ground.slope));
  EXPECT_NEAR(r.distance, step.norm(), 1e-15);
  const LanderSample<double>& first = r.samples.front().lander;
  const LanderSample<double>& last = r.samples.back().lander;
  EXPECT_LT((last.pose.position - first.pose.position - step).norm(), 1e-15);
  for (std::size_t i = 0; i < first.feet.size(); ++i) EXPECT_LT((last.feet[i].position - first.feet[i].position - step).norm(), 1e-15) << i;
  // A step length that is not positive is refused.
  theta(L) = 0.0;
  EXPECT_THROW(GaitCycleEvaluator(reference_lander(), with_gait_parameters(g, theta)), InputError);
}

TEST(GaitCycle, EnergyBookkeepingAddsUp) {
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), default_gait()).evaluate();
  for (const CycleEnergy& e : r.energy) {
    double legs = 0.0, actuators = 0.0, phases = 0.0;
    for (std::size_t i = 0; i < e.per_leg.size(); ++i) {
      legs += e.per_leg[i];
      for (double a : e.per_actuator[i]) actuators += a;
    }
    for (double p : e.per_phase) phases += p;
    EXPECT_NEAR(legs, e.total, 1e-12 * std::abs(e.total));
    EXPECT_NEAR(actuators, e.total, 1e-12 * std::abs(e.total));
    EXPECT_NEAR(phases, e.total, 1e-12 * std::abs(e.total));
    EXPECT_NEAR(e.per_metre, e.total / r.distance, 1e-12 * std::abs(e.per_metre));
    EXPECT_NEAR(e.dimensionless, e.total / (r.mass * r.gravity * r.distance), 1e-12 * std::abs(e.dimensionless));
  }
  EXPECT_GT(r.energy_of(EnergyMetric::Electrical).total, r.energy_of(EnergyMetric::PositiveWork).total);  // losses
  // Holding losses: with the body at rest a stance leg does no work, yet its
  // motors draw current against the load: R I^2 per actuator.
  const CyclePhase& swing = r.phases[1];  // rear_right swings, the others hold
  const std::size_t holder = 0;           // front_left stands through it
  const LegModel& leg = reference_lander().legs[holder];
  double holding = 0.0;
  for (int k = swing.first_sample; k <= swing.last_sample; ++k) {
    const CycleSample& s = r.samples[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < 3; ++j) {
      const ActuatorSample<double>& a = s.terms[holder].actuators[j];
      EXPECT_EQ(s.lander.legs[holder].kinematics.struts[j].extension_rate, 0.0);
      EXPECT_EQ(a.power, 0.0);
      EXPECT_NEAR(a.electrical, leg.struts[j].actuator.drive.resistance * a.current * a.current, 1e-15);
      holding += a.electrical;
    }
  }
  EXPECT_GT(holding, 0.0);
}

TEST(GaitCycle, SlippingFeetAreFlaggedWithLegTimeAndMargin) {
  // The least-squares distribution leans on friction (|F_t| / F_n up to ~0.77
  // for the default gait): with mu = 0.5 the stance feet slip, and say so.
  GaitSpec g = default_gait();
  g.ground.friction_coefficient = 0.5;
  g.samples_per_phase = 4;
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), g).evaluate();
  ASSERT_EQ(g.distribution.method, DistributionMethod::LeastSquares);
  ASSERT_FALSE(r.contact_flags.empty());
  for (const ContactFlag& f : r.contact_flags) {
    EXPECT_TRUE(f.slipping);
    EXPECT_FALSE(f.pulling);
    EXPECT_LT(f.margins.friction_margin, 0.0);
    EXPECT_NEAR(f.margins.friction_margin, 0.5 * f.margins.normal_force - f.margins.tangential_force, 1e-9);
  }
}

TEST(GaitCycle, FrictionAwareEqualsLeastSquaresWhereNoConeBinds) {
  // Level ground, mu = 2: no facet or minimum normal force is active, and
  // every sample's foot forces are least squares' to 1e-12.
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  g.ground.friction_coefficient = 2.0;
  const GaitCycleResult ls = GaitCycleEvaluator(reference_lander(), g).evaluate();
  g.distribution.method = DistributionMethod::FrictionAware;
  const GaitCycleResult fa = GaitCycleEvaluator(reference_lander(), g).evaluate();
  ASSERT_EQ(ls.samples.size(), fa.samples.size());
  const double weight = fa.mass * fa.gravity;
  for (std::size_t k = 0; k < fa.samples.size(); ++k) {
    EXPECT_EQ(fa.samples[k].distribution.active_facets + fa.samples[k].distribution.active_normals, 0);
    for (std::size_t i = 0; i < kLegCount; ++i)
      EXPECT_LE((fa.samples[k].lander.feet[i].force - ls.samples[k].lander.feet[i].force).norm(), 1e-12 * weight);
  }
  EXPECT_NEAR(fa.energy_of(EnergyMetric::Electrical).total, ls.energy_of(EnergyMetric::Electrical).total,
              1e-12 * ls.energy_of(EnergyMetric::Electrical).total);
}

TEST(GaitCycle, FrictionAwareFeetHoldOnATenDegreeSlopeWithKkt) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 8;
  g.ground.slope = 10.0 * M_PI / 180.0;
  const GaitCycleResult ls = GaitCycleEvaluator(reference_lander(), g).evaluate();
  EXPECT_FALSE(ls.contact_flags.empty());  // least squares slips here
  g.distribution.method = DistributionMethod::FrictionAware;
  g.distribution.min_normal_force = 10.0;
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), g).evaluate();
  EXPECT_TRUE(r.contact_flags.empty());
  LanderModel lander = reference_lander();
  lander.gravity_world = g.gravity;
  DistributionOptions o = g.distribution;
  o.ground.normal = g.ground.normal();
  o.ground.friction_coefficient = g.ground.friction_coefficient;
  const double weight = r.mass * r.gravity;
  int active = 0;
  for (const CycleSample& cs : r.samples) {
    const LanderSample<double>& s = cs.lander;
    EXPECT_LT(cs.distribution.wrench_residual, 1e-9 * weight) << "t = " << s.time;
    for (std::size_t i = 0; i < kLegCount; ++i)
      if (s.feet[i].stance) {
        EXPECT_GE(cs.contacts[i].friction_margin, -1e-9 * weight) << "t = " << s.time << ", leg " << i;  // round-off at a pyramid edge
        EXPECT_GE(cs.contacts[i].normal_force, o.min_normal_force - 1e-9 * weight) << "t = " << s.time << ", leg " << i;
      }
    // KKT of the QP at this sample: stationarity, feasibility, complementarity, multipliers >= 0.
    const DistributionProblem p = distribution_problem(lander, o, s);
    const ConeRows cones = cone_rows(p.stance_count, o);
    const ActiveSetSearch search = find_active_set(p, cones, o);
    ASSERT_TRUE(search.feasible);
    active += search.active.count;
    const DistributionSolution x = solve_distribution(p, cones, search.active);
    const int n = 3 * p.stance_count;
    for (int k = 0; k < p.stance_count; ++k)
      EXPECT_LE((x.forces.segment<3>(3 * k) - s.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].force).norm(), 1e-9 * weight);
    const Eigen::MatrixXd J = p.drive_jacobian.topLeftCorner(n, n);
    const Eigen::VectorXd w = p.weights.head(n);
    const Eigen::VectorXd grad = 2.0 * J.transpose() * w.asDiagonal() * (p.drive_at_zero.head(n) + J * x.forces);
    Eigen::VectorXd dual = p.balance.leftCols(n).transpose() * x.balance_multipliers;
    const double nu_scale = std::max(1.0, x.cone_multipliers.size() ? x.cone_multipliers.cwiseAbs().maxCoeff() : 0.0);
    for (int j = 0; j < search.active.count; ++j) {
      const int row = search.active.rows[static_cast<std::size_t>(j)];
      dual += cones.C.row(row).head(n).transpose() * x.cone_multipliers(j);
      EXPECT_GE(x.cone_multipliers(j), -1e-9 * nu_scale) << "t = " << s.time << ", row " << row;
      EXPECT_NEAR(cones.C.row(row).head(n).dot(x.forces), cones.d(row), 1e-9 * weight) << "t = " << s.time << ", row " << row;
    }
    EXPECT_LE((grad - dual).norm(), 1e-9 * grad.norm()) << "t = " << s.time;
    EXPECT_GE((cones.C.leftCols(n) * x.forces - cones.d).minCoeff(), -1e-9 * weight) << "t = " << s.time;
  }
  EXPECT_GT(active, 0);
}

TEST(GaitCycle, FrictionlessActuatorWorkIsTheChangeOfPotentialEnergy) {
  // The cycle is rest to rest: no kinetic energy change. On a slope the body
  // (and the lander) rises by tan(slope) * step along the walking direction.
  for (double slope : {0.0, 0.04}) {
    GaitSpec g = default_gait();
    g.samples_per_phase = 400;
    g.ground.slope = slope;
    const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), g).evaluate();
    const double rise = std::tan(slope) * g.step_length;
    const double change = r.mass * r.gravity * rise;
    EXPECT_NEAR(actuator_work(r), change, 1e-6) << "slope " << slope;
    const Vec3 c0 = r.samples.front().mass_centre, c1 = r.samples.back().mass_centre;
    EXPECT_NEAR(c1.z() - c0.z(), rise, 1e-12);
  }
}

TEST(GaitCycle, GivenFootForcesAreUsed) {
  // The paper's way (a): the feet get given forces; the body then needs an external wrench.
  CycleOptions options;
  options.foot_forces = [](LegNumber leg, double) { return Vec3(0, 0, 200.0 + 10.0 * leg.index()); };
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  const GaitCycleResult r = GaitCycleEvaluator(reference_lander(), g, options).evaluate();
  const LanderSample<double>& s = r.samples[7].lander;
  for (std::size_t i = 0; i < s.feet.size(); ++i)
    if (s.feet[i].stance) {
      EXPECT_EQ(s.feet[i].force, Vec3(0, 0, 200.0 + 10.0 * static_cast<double>(i)));
    }
  EXPECT_GT(s.body_required.force.norm(), 1.0);
}

TEST(GaitCycle, BadGaitsNamePhaseLegAndTime) {
  auto has = [](const std::string& msg, const std::vector<std::string>& parts) {
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  };
  has(error_of(edited("leg: rear_right,", "leg: rear_middle,")), {"bad.yaml", "unknown leg 'rear_middle'", "front_left"});
  has(error_of(edited("leg: front_left,", "leg: rear_right,")), {"swings twice"});
  has(error_of(edited("shift_duration: 4.0", "shift_duration: 0.0")), {"shift_duration", "must be positive"});
  has(error_of(edited("swing_duration: 8.0", "swing_duration: -1")), {"swing_duration", "must be positive"});
  has(error_of(edited("[0.025,  0.30]", "[0.035,  0.30]")), {"forward shifts add up to 0.11"});
  has(error_of(edited("[0.025,  0.30]", "[0.025,  0.20]")), {"sideways shifts add up to -0.1"});
  has(error_of(edited("{time: 0.8,", "{time: 1.2,")), {"via_points", "time", "inside (0, 1)"});
  has(error_of(edited("samples_per_phase: 40", "samples_per_phase: 40\nspeed: 3")), {"speed", "unknown key"});
  has(error_of(edited("samples_per_phase: 40", "samples_per_phase: 40\ndistribution: friction")),
      {"distribution", "unknown distribution 'friction'", "friction-aware"});
  has(error_of(edited("samples_per_phase: 40", "samples_per_phase: 40\ndistribution_facets: 2")), {"distribution_facets", "[3, 32]"});
  has(error_of(edited("samples_per_phase: 40", "samples_per_phase: 40\ndistribution_min_normal_force: -1")),
      {"distribution_min_normal_force", ">= 0 N"});
  // The centre of mass outside the triangle: shifts the wrong way.
  has(error_of(edited({{"start_offset: [0.0, -0.15]", "start_offset: [0.0, 0.15]"},
                       {"[0.025,  0.30]", "[0.025, -0.3X]"},
                       {"[0.025, -0.30]", "[0.025,  0.30]"},
                       {"-0.3X", "-0.30"}})),
      {"phase 'swing 1 (rear_right)'", "leg 'rear_right' swinging", "t = ", "outside the support polygon"});
  // A body shift too far for the legs.
  has(error_of(edited("start_offset: [0.0, -0.15]", "start_offset: [0.0, -0.95]")),
      {"phase 'shift 1'", "leg '", "t = 0 s", "outside the leg's workspace"});
  // A swing foot below the ground, on a slope.
  has(error_of(edited({{"slope: 0.0 ", "slope: 0.05 "}, {"height: 0.02}", "height: -0.02}"}})),
      {"phase 'swing 1 (rear_right)'", "leg 'rear_right'", "t = ", "sinks"});
  // A slope too steep for the legs to reach the ground.
  has(error_of(edited("slope: 0.0 ", "slope: 0.6 ")), {"phase 'shift 1'", "outside the leg's workspace"});
}

TEST(GaitCycleGradient, MatchesCentralDifferencesOnEveryGaitParameter) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 8;
  Smoothing sm;  // the smoothed terms the gradient is for (defaults of the swing evaluator)
  for (EnergyMetric metric : {EnergyMetric::Electrical, EnergyMetric::PositiveWork}) {
    const GaitCycleEvaluator cycle(reference_lander(), g);
    const CycleEnergyGradient grad = cycle.energy_gradient(metric, sm);
    EXPECT_NEAR(grad.value, cycle.smoothed_energy(metric, sm), 1e-9 * std::abs(grad.value));
    const Eigen::VectorXd theta = gait_parameters(g);
    ASSERT_EQ(grad.gradient.size(), theta.size());
    ASSERT_EQ(grad.names.size(), static_cast<std::size_t>(theta.size()));
    const double scale = grad.gradient.cwiseAbs().maxCoeff();
    const Eigen::VectorXd fd = numdiff::central_gradient(
        [&](const Eigen::VectorXd& t) {
          return GaitCycleEvaluator(reference_lander(), with_gait_parameters(g, t)).smoothed_energy(metric, sm);
        },
        theta, numdiff::relative_step(1e-6));
    const numdiff::Mismatch worst = numdiff::worst_mismatch(
        grad.gradient, fd, [&](Eigen::Index, Eigen::Index, double, double d) { return 1e-6 * scale + 1e-6 * std::abs(d); });
    EXPECT_TRUE(worst.ok()) << worst << ": " << grad.names[static_cast<std::size_t>(worst.row)] << " (" << metric_name(metric) << ")";
    // Every kind of parameter matters.
    for (const char* name : {"start_sideways", "shift_forward2", "shift_duration1", "swing_duration3", "step_length", "via_height2"}) {
      const auto at = std::find(grad.names.begin(), grad.names.end(), name) - grad.names.begin();
      EXPECT_GT(std::abs(grad.gradient(at)), 1e-6 * scale) << name;
    }
  }
}

TEST(GaitCycleGradient, SmoothedEnergyWithExactTermsIsTheEvaluatedEnergy) {
  // One source: the value the gradient differentiates is the cycle evaluator's
  // energy. (smoothed_energy loads the unloaded legs with the foot forces by
  // their affine maps; evaluate() re-solves them.) Level ground with least
  // squares, and friction-aware on a 10 degree slope with cone rows held.
  GaitSpec level = default_gait();
  level.samples_per_phase = 6;
  const GaitSpec slope = test::friction_aware_on_a_slope(level);
  EXPECT_GT(test::held_cone_rows(slope), 0);
  for (const GaitSpec& g : {level, slope}) {
    const GaitCycleEvaluator cycle(reference_lander(), g);
    const GaitCycleResult r = cycle.evaluate();
    Smoothing exact;
    exact.enabled = false;
    for (EnergyMetric m : kEnergyMetrics)
      EXPECT_NEAR(cycle.smoothed_energy(m, exact), r.energy_of(m).total, 1e-12 * std::abs(r.energy_of(m).total)) << metric_name(m);
  }
}

TEST(GaitCycleGradient, SmoothedEnergyTendsToTheExactOneAsEveryWidthShrinks) {
  // The baseline crawl (every phase 5 s): while one leg swings, the other
  // three hold the lander at rest (v = 0 exactly on 492 of 1056 strut samples).
  // Every smoothed term must tend to its exact one there too: a motoring step
  // that is 1/2 at P = 0 left the electrical energy 1.85 % above the exact one
  // at every width (issue 9). Each width divided by 100 divides the gap by
  // about 100 or more (first order in the widths), until round-off (1e-11) is reached.
  GaitSpec g = default_gait();
  g.samples_per_phase = 10;
  for (GaitStep& s : g.steps) s.shift_duration = s.swing_duration = 5.0;
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const GaitCycleResult r = cycle.evaluate();
  for (EnergyMetric m : kEnergyMetrics) {
    const double exact = r.energy_of(m).total;
    double previous = std::numeric_limits<double>::infinity();
    for (double w : {1e-4, 1e-6, 1e-8, 1e-10}) {
      Smoothing sm;
      sm.velocity = w;      // m/s
      sm.power = 10.0 * w;  // W
      sm.force = w;         // N
      const double gap = std::abs(cycle.smoothed_energy(m, sm) - exact) / exact;
      EXPECT_LE(gap, 20.0 * w) << metric_name(m) << " at velocity width " << w;
      if (previous > 1e-9) {
        EXPECT_LT(gap, 0.05 * previous) << metric_name(m) << " at velocity width " << w;
      }
      previous = gap;
    }
    EXPECT_LT(previous, 1e-9) << metric_name(m);
  }
}

TEST(GaitCycleGradient, MotoringStepCountsAHeldLoadAsBackDrivenInBothVersions) {
  // smooth::motoring: 0 at P = 0 for every width (the plain tanh step is 1/2), 1 well above, 0 well below;
  // the exact one counts a rate inside the sign's dead band (1e-8 of the velocity width) as rest.
  for (double eps : {1e-3, 1e-6, 1e-9}) {
    EXPECT_EQ(smooth::motoring(0.0, 0.0, eps, 1e-4, true), 0.0);
    EXPECT_NEAR(smooth::motoring(10 * eps, 1e-3, eps, 1e-4, true), 1.0, 1e-8);
    EXPECT_NEAR(smooth::motoring(-10 * eps, -1e-3, eps, 1e-4, true), 0.0, 1e-8);
    EXPECT_LT(smooth::motoring(1e-2 * eps, 1e-9, eps, 1e-4, true), 1e-4);
  }
  EXPECT_EQ(smooth::motoring(3e-11, 1e-13, 1e-3, 1e-4, false), 0.0);  // round-off rate: rest
  EXPECT_EQ(smooth::motoring(3e-6, 1e-8, 1e-3, 1e-4, false), 1.0);    // moving, motoring
  EXPECT_EQ(smooth::motoring(-3e-6, 1e-8, 1e-3, 1e-4, false), 0.0);   // moving, back-driven
}
