// Foot-force distribution (b): the wrench balance holds to round-off, the
// KKT conditions hold, no feasible distribution is cheaper, the result is
// symmetric for a symmetric pose, and with it the lander's momentum and
// energy balances close without any external wrench on the body. Plus the
// contact margins and the static stability margin, and the derivative of the
// forces by the implicit-function theorem against elimination in Jets.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <vector>

#include <ceres/jet.h>

#include "landergait/dynamics/foot_force_derivative.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"
#include "landergait/dynamics/ground_contact.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/sample_terms.hpp"
#include "landergait/kinematics/support_polygon.hpp"
#include "gait_fixtures.hpp"

using namespace landergait;
using namespace landergait::test;

namespace {

double weight(const LanderModel& m) { return lander_mass(m) * m.gravity_world.norm(); }

Eigen::VectorXd drive_forces(const DistributionProblem& p, const LanderSample<double>& s) {
  Eigen::VectorXd f(3 * p.stance_count);
  for (int k = 0; k < p.stance_count; ++k)
    for (int j = 0; j < 3; ++j)
      f(3 * k + j) = s.legs[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].dynamics.drive_force[static_cast<std::size_t>(j)];
  return f;
}

Eigen::VectorXd stance_forces(const DistributionProblem& p, const LanderSample<double>& s) {
  Eigen::VectorXd F(3 * p.stance_count);
  for (int k = 0; k < p.stance_count; ++k)
    F.segment<3>(3 * k) = s.feet[static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)])].force;
  return F;
}

}  // namespace

TEST(FootForceDistribution, BalancesTheWrenchAndSatisfiesKkt) {
  const LanderModel m = test_lander();
  DistributionOptions options;
  options.weights[1] = {{2.0, 0.5, 1.0}};  // unequal weights: a general problem
  for (double t : {0.1, 0.35, 0.6, 0.85}) {
    LanderSample<double> s;
    moving_sample(m, t, s);
    const DistributionSummary sum = distribute_foot_forces(m, options, s);
    EXPECT_EQ(sum.stance_count, 3);
    EXPECT_GT(sum.conditioning, 0.1);
    EXPECT_LT(sum.wrench_residual, 1e-9 * weight(m)) << "t = " << t;
    const DistributionProblem p = distribution_problem(m, options, s);
    const int n = 3 * p.stance_count;
    const Eigen::VectorXd F = stance_forces(p, s);
    // The maps are exact: the re-solved legs give f0 + J F.
    const Eigen::VectorXd f = drive_forces(p, s);
    const Eigen::MatrixXd J = p.drive_jacobian.topLeftCorner(n, n);
    const Eigen::VectorXd W = p.weights.head(n);
    EXPECT_LT((p.drive_at_zero.head(n) + J * F - f).norm(), 1e-9 * f.norm());
    const Eigen::MatrixXd A = p.balance.leftCols(n);
    EXPECT_LT((A * F - p.required).norm(), 1e-9 * weight(m));
    // KKT: the cost's gradient lies in the row space of A (grad + A^T lambda = 0).
    const Eigen::VectorXd grad = 2.0 * J.transpose() * W.asDiagonal() * f;
    const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel();
    ASSERT_EQ(N.cols(), n - 6);
    EXPECT_LT((N.transpose() * grad).norm(), 1e-9 * grad.norm()) << "t = " << t;
    // No feasible neighbour is cheaper.
    std::mt19937 rng(7);
    std::normal_distribution<double> z(0.0, 10.0);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd dz(N.cols());
      for (int k = 0; k < dz.size(); ++k) dz(k) = z(rng);
      const Eigen::VectorXd f2 = f + J * (N * dz);
      EXPECT_GT(f2.dot(W.asDiagonal() * f2), sum.cost);
    }
  }
}

namespace {

/// The affine load (add_foot_forces_to_drives on the unloaded solve) against
/// the legs re-solved with the distribution's forces: the drive forces, the
/// prismatic joints' transverse forces and every actuator's energy integrand
/// (each metric, exact and smoothed terms) agree to round-off.
void expect_affine_load_is_the_re_solved(const LanderModel& m, const DistributionOptions& o, LanderSample<double> s) {
  LanderSample<double> affine = s;
  const DistributionProblem p = unloaded_distribution_problem(m, o, affine);
  const auto F = distributed_forces(p, o);
  add_foot_forces_to_drives(p, F, affine);
  LanderSample<double> solved = affine;
  solve_lander_dynamics(m, solved);
  double force_scale = 0.0;
  for (const LegSample<double>& l : solved.legs)
    for (double f : l.dynamics.drive_force) force_scale = std::max(force_scale, std::abs(f));
  ASSERT_GT(force_scale, 0.0);
  Smoothing exact;
  exact.enabled = false;
  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    const Leg leg(m, LegNumber(static_cast<int>(i) + 1));
    const LegSample<double>& a = affine.legs[i];
    const LegSample<double>& r = solved.legs[i];
    EXPECT_LT((a.dynamics.foot_force - r.dynamics.foot_force).norm(), 1e-12 * force_scale) << "leg " << i;
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(a.dynamics.drive_force[j], r.dynamics.drive_force[j], 1e-12 * force_scale) << "leg " << i << " strut " << j;
      const Mat3& R = r.kinematics.struts[j].rotation;
      const Vec3 fa = R.transpose() * a.dynamics.prismatic_force[j], fr = R.transpose() * r.dynamics.prismatic_force[j];
      EXPECT_LT((fa - fr).norm(), 1e-12 * force_scale) << "leg " << i << " strut " << j;
    }
    for (EnergyMetric metric : {EnergyMetric::Electrical, EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork})
      for (const Smoothing& sm : {exact, Smoothing()}) {
        SampleTerms<double> ta, tr;
        sample_terms(leg, metric, sm, a, ta);
        sample_terms(leg, metric, sm, r, tr);
        for (std::size_t j = 0; j < 3; ++j)
          EXPECT_NEAR(ta.actuators[j].integrand, tr.actuators[j].integrand, 1e-12 * std::max(1.0, std::abs(tr.actuators[j].integrand)))
              << "leg " << i << " strut " << j << " " << metric_name(metric) << (sm.enabled ? " smoothed" : " exact");
      }
  }
}

}  // namespace

TEST(FootForceDistribution, AffineLoadIsTheReSolvedLegs) {
  const LanderModel m = test_lander();
  DistributionOptions options;
  options.weights[1] = {{2.0, 0.5, 1.0}};
  for (double t : {0.1, 0.35, 0.6, 0.85}) {
    // Three feet on a body that sways and turns on all six coordinates.
    LanderSample<double> s;
    moving_sample(m, t, s);
    expect_affine_load_is_the_re_solved(m, options, s);
    // Four feet on the moving body: leg 0 down at its ground point.
    s.feet[0].stance = true;
    s.feet[0].position = ground_points(m)[0];
    expect_affine_load_is_the_re_solved(m, options, s);
  }
  // Friction-aware with cone rows held: four feet at rest on ground tilted
  // 20 degrees; the moving body on ground tilted 11.5 degrees, three and four feet.
  const LanderModel& r = reference_lander();
  DistributionOptions o = tilted_friction_aware();
  EXPECT_GT(held_cone_rows(r, o, at_rest(r)), 0);
  expect_affine_load_is_the_re_solved(r, o, at_rest(r));
  o.ground.normal = Vec3(0, -std::sin(0.2), std::cos(0.2));
  o.ground.friction_coefficient = 0.8;
  LanderSample<double> s;
  moving_sample(m, 0.7, s);
  EXPECT_GT(held_cone_rows(m, o, s), 0);
  expect_affine_load_is_the_re_solved(m, o, s);
  s.feet[0].stance = true;
  s.feet[0].position = ground_points(m)[0];
  expect_affine_load_is_the_re_solved(m, o, s);
}

TEST(FootForceDistribution, SymmetricPoseAndEqualWeightsGiveSymmetricForces) {
  const LanderModel& m = reference_lander();
  LanderSample<double> s = at_rest(m);
  const DistributionSummary sum = distribute_foot_forces(m, DistributionOptions(), s);
  EXPECT_EQ(sum.stance_count, 4);
  const double G = weight(m);
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    total += s.feet[i].force;
    // The legs sit at azimuths 45 + 90 i degrees: each foot's force is foot 0's turned by 90 i degrees.
    const Vec3 expected = rot_z(M_PI / 2 * static_cast<double>(i)) * s.feet[0].force;
    EXPECT_LT((s.feet[i].force - expected).norm(), 1e-9 * G) << "leg " << i;
    EXPECT_NEAR(s.feet[i].force.z(), G / 4, 1e-9 * G);
  }
  // At rest the feet carry the lander's weight.
  EXPECT_LT((total + lander_mass(m) * m.gravity_world).norm(), 1e-9 * G);
}

TEST(FootForceDistribution, ThreeFeetAtRestCarryTheWeight) {
  const LanderModel& m = reference_lander();
  for (int swing = 0; swing < kLegCount; ++swing) {
    LanderSample<double> s = at_rest(m, swing);
    distribute_foot_forces(m, DistributionOptions(), s);
    Vec3 total = Vec3::Zero(), moment = Vec3::Zero();
    for (const LanderFoot<double>& f : s.feet) {
      total += f.force;
      moment += f.position.cross(f.force);
    }
    const Vec3 weight_force = lander_mass(m) * m.gravity_world;
    EXPECT_LT((total + weight_force).norm(), 1e-9 * weight_force.norm());
    EXPECT_LT((moment + lander_mass_centre(m, s).cross(weight_force)).norm(), 1e-9 * weight_force.norm());
    EXPECT_TRUE(s.feet[static_cast<std::size_t>(swing)].force.isZero());
  }
}

TEST(FootForceDistribution, MomentumBalanceClosesWithoutAnExternalWrench) {
  const LanderModel m = test_lander();
  const double M = lander_mass(m);
  for (double t : {0.2, 0.55, 0.9}) {
    LanderSample<double> s;
    moving_sample(m, t, s);
    distribute_foot_forces(m, DistributionOptions(), s);
    std::array<Vec3, kLegCount> forces;
    for (std::size_t i = 0; i < forces.size(); ++i) forces[i] = s.feet[i].force;
    LanderSample<J1> sj;
    moving_sample(m, J1(t, 0), sj, &forces);
    const Totals<J1> tot = totals(m, sj);
    Vec3 force = M * m.gravity_world, moment = lander_mass_centre(m, s).cross(M * m.gravity_world);
    for (const LanderFoot<double>& f : s.feet) {
      force += f.force;
      moment += f.position.cross(f.force);
    }
    EXPECT_LT((derivative(tot.momentum) - force).norm(), 1e-9 * weight(m)) << "t = " << t;
    EXPECT_LT((derivative(tot.angular_momentum) - moment).norm(), 1e-9 * weight(m)) << "t = " << t;
  }
}

TEST(FootForceDistribution, ActuatorWorkIsTheChangeOfEnergy) {
  // With the distribution no external wrench acts on the body and the
  // stance feet do not move: the frictionless actuators alone change the energy.
  const LanderModel m = test_lander();
  const int n = 1000;
  const double h = kDuration / n;
  double work = 0.0;
  LanderSample<double> first, last;
  for (int k = 0; k <= n; ++k) {
    LanderSample<double> s;
    moving_sample(m, k * h, s);
    distribute_foot_forces(m, DistributionOptions(), s);
    double p = 0.0;
    for (const LegSample<double>& leg : s.legs)
      for (std::size_t j = 0; j < 3; ++j) p += leg.dynamics.drive_force[j] * leg.kinematics.struts[j].extension_rate;
    work += ((k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0)) * p * h / 3.0;
    if (k == 0) first = s;
    if (k == n) last = s;
  }
  const Totals<double> a = totals(m, first), b = totals(m, last);
  EXPECT_NEAR(work, (b.kinetic + b.potential) - (a.kinetic + a.potential), 1e-6);
}

TEST(FootForceDistribution, TwoFeetCannotBalanceTheLander) {
  const LanderModel& m = reference_lander();
  LanderSample<double> s = at_rest(m);
  s.time = 1.25;
  s.feet[0].stance = false;
  s.feet[2].stance = false;
  try {
    distribute_foot_forces(m, DistributionOptions(), s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 1.25 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 stance feet"), std::string::npos) << e.what();
  }
  DistributionOptions bad;
  bad.weights[3][1] = 0.0;
  LanderSample<double> r = at_rest(m);
  EXPECT_THROW(distribute_foot_forces(m, bad, r), InputError);
}

TEST(FootForceDistribution, FrictionAwareWithoutActiveConesIsLeastSquares) {
  // Four feet at rest on level ground with a wide cone: nothing binds, the
  // same KKT solve. (With three feet at rest the centre of mass lies over a
  // diagonal and the third foot carries nothing: its minimum normal force binds.)
  const LanderModel& m = reference_lander();
  LanderSample<double> ls = at_rest(m), fa = at_rest(m);
  DistributionOptions o;
  o.ground.friction_coefficient = 2.0;
  distribute_foot_forces(m, o, ls);
  o.method = DistributionMethod::FrictionAware;
  const DistributionSummary sum = distribute_foot_forces(m, o, fa);
  EXPECT_EQ(sum.active_facets + sum.active_normals, 0);
  for (std::size_t i = 0; i < fa.feet.size(); ++i) EXPECT_LE((fa.feet[i].force - ls.feet[i].force).norm(), 1e-12 * weight(m)) << "leg " << i;
}

TEST(FootForceDistribution, FrictionAwareHoldsTheLanderOnTiltedGroundWithKkt) {
  // The ground normal tilted 20 degrees from gravity: least squares slips at
  // mu = 0.45; the friction-aware forces stay inside the pyramids, balance the
  // lander and meet the KKT conditions.
  const LanderModel& m = reference_lander();
  DistributionOptions o = tilted_friction_aware();
  o.method = DistributionMethod::LeastSquares;
  LanderSample<double> ls = at_rest(m);
  distribute_foot_forces(m, o, ls);
  std::vector<ContactFlag> flags;
  flag_contacts(ls, o.ground, flags);
  EXPECT_FALSE(flags.empty());
  o.method = DistributionMethod::FrictionAware;
  LanderSample<double> s = at_rest(m);
  const DistributionSummary sum = distribute_foot_forces(m, o, s);
  EXPECT_GT(sum.active_facets, 0);
  EXPECT_LT(sum.wrench_residual, 1e-9 * weight(m));
  for (const LanderFoot<double>& f : s.feet)
    if (f.stance) {
      const ContactMargins c = contact_margins(f.force, o.ground);
      EXPECT_GE(c.friction_margin, -1e-9 * weight(m));  // 0 to round-off at a pyramid edge (on the cone)
      EXPECT_GE(c.normal_force, o.min_normal_force - 1e-9 * weight(m));
    }
  const DistributionProblem p = distribution_problem(m, o, s);
  const ConeRows cones = cone_rows(p.stance_count, o);
  const ActiveSetSearch search = find_active_set(p, cones, o);
  const DistributionSolution x = solve_distribution(p, cones, search.active);
  const int n = 3 * p.stance_count;
  const Eigen::MatrixXd J = p.drive_jacobian.topLeftCorner(n, n);
  const Eigen::VectorXd w = p.weights.head(n);
  const Eigen::VectorXd grad = 2.0 * J.transpose() * w.asDiagonal() * (p.drive_at_zero.head(n) + J * x.forces);
  Eigen::VectorXd dual = p.balance.leftCols(n).transpose() * x.balance_multipliers;
  for (int j = 0; j < search.active.count; ++j) {
    const int row = search.active.rows[static_cast<std::size_t>(j)];
    dual += cones.C.row(row).head(n).transpose() * x.cone_multipliers(j);
    EXPECT_GE(x.cone_multipliers(j), 0.0) << "row " << row;
    EXPECT_NEAR(cones.C.row(row).head(n).dot(x.forces), cones.d(row), 1e-9 * weight(m)) << "row " << row;
  }
  EXPECT_LE((grad - dual).norm(), 1e-9 * grad.norm());
  EXPECT_GE((cones.C.leftCols(n) * x.forces - cones.d).minCoeff(), -1e-9 * weight(m));
}

TEST(FootForceDistribution, NoFrictionAwareDistributionNamesTimeAndLegs) {
  // mu = 0.05 on ground tilted 10 degrees: no feet can hold the weight.
  const LanderModel& m = reference_lander();
  DistributionOptions o;
  o.method = DistributionMethod::FrictionAware;
  o.ground.normal = Vec3(0, -std::sin(0.1745), std::cos(0.1745));
  o.ground.friction_coefficient = 0.05;
  LanderSample<double> s = at_rest(m, 3);
  s.time = 2.5;
  try {
    distribute_foot_forces(m, o, s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& part : std::vector<std::string>{"t = 2.5 s", "'" + m.legs[0].name + "'", "'" + m.legs[2].name + "'", "friction cones", "mu = 0.05"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " not in: " << what;
  }
  o.friction_facets = 2;
  EXPECT_THROW(distribute_foot_forces(m, o, s), InputError);
}

TEST(GroundContact, MarginsAndFlags) {
  GroundContact ground;
  ground.friction_coefficient = 0.4;
  const ContactMargins c = contact_margins(Vec3(30, 40, 200), ground);
  EXPECT_DOUBLE_EQ(c.normal_force, 200);
  EXPECT_DOUBLE_EQ(c.tangential_force, 50);
  EXPECT_DOUBLE_EQ(c.friction_margin, 0.4 * 200 - 50);
  // A 10 degree slope about x: the normal turns, so a vertical force has a tangential part.
  GroundContact slope;
  slope.normal = Vec3(0, -std::sin(0.1745), std::cos(0.1745));
  const ContactMargins v = contact_margins(Vec3(0, 0, 100), slope);
  EXPECT_NEAR(v.tangential_force, 100 * std::sin(0.1745), 1e-12);
  LanderSample<double> s;
  s.time = 0.5;
  s.feet[0].force = Vec3(0, 0, -1);   // pulls
  s.feet[1].force = Vec3(60, 0, 100);  // slips (mu = 0.4)
  s.feet[2].force = Vec3(0, 0, 100);
  s.feet[3].stance = false;
  s.feet[3].force = Vec3(0, 0, -5);   // swing feet are not flagged
  std::vector<ContactFlag> flags;
  flag_contacts(s, ground, flags);
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].leg, LegNumber(1));
  EXPECT_TRUE(flags[0].pulling);
  EXPECT_EQ(flags[1].leg, LegNumber(2));
  EXPECT_TRUE(flags[1].slipping);
  EXPECT_FALSE(flags[1].pulling);
  EXPECT_DOUBLE_EQ(flags[1].time, 0.5);
  EXPECT_DOUBLE_EQ(flags[1].margins.friction_margin, 40 - 60);
}

TEST(SupportPolygon, SignedDistanceToTheNearestEdge) {
  const Vec3 g(0, 0, -1.62);
  const std::vector<Vec3> square{{1, 1, 0}, {-1, 1, 0.1}, {-1, -1, 0}, {1, -1, -0.1}};
  EXPECT_NEAR(static_stability_margin(square, Vec3(0, 0, 2), g), 1.0, 1e-15);
  EXPECT_NEAR(static_stability_margin(square, Vec3(0.7, 0.2, 2), g), 0.3, 1e-15);
  EXPECT_NEAR(static_stability_margin(square, Vec3(1.5, 0, 2), g), -0.5, 1e-15);
  EXPECT_NEAR(static_stability_margin(square, Vec3(2, 2, 0), g), -std::sqrt(2.0), 1e-15);
  // Three feet: the triangle, in any order.
  const std::vector<Vec3> tri{{-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  EXPECT_NEAR(static_stability_margin(tri, Vec3(-0.5, 0.5, 1), g), 0.5, 1e-15);
  EXPECT_NEAR(static_stability_margin(tri, Vec3(0.5, -0.5, 1), g), -std::sqrt(0.5), 1e-15);
  // Projection along a tilted gravity: a mass centre above the edge moves inside.
  const Vec3 tilted(-0.3, 0, -1);
  EXPECT_GT(static_stability_margin(square, Vec3(1.0, 0, 1.0), tilted), 0.0);
  // Two feet span no area: never positive.
  EXPECT_LT(static_stability_margin({{1, 0, 0}, {-1, 0, 0}}, Vec3(0, 0.2, 1), g), 0.0);
}

namespace {

/// The implicit-function lanes (foot_force_derivative.hpp) against Gaussian
/// elimination in Jets with the same active set: equal to round-off.
void expect_derivatives_agree(const DistributionProblem& p, const DistributionOptions& o, unsigned seed) {
  const DistributionProblemT<Jet4> q = moving_problem(p, seed, ProblemMotion::Everything);
  ConeRows cones;
  ActiveSet active;
  distribution_active_set(p, o, cones, active);
  const auto ift = distributed_forces(q, o);
  const auto eliminated = solve_distribution(q, cones, active).forces;
  ASSERT_EQ(ift.size(), eliminated.size());
  double value_scale = 0.0;
  Eigen::Vector4d lane_scale = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < ift.size(); ++i) {
    value_scale = std::max(value_scale, std::abs(eliminated(i).a));
    lane_scale = lane_scale.cwiseMax(eliminated(i).v.cwiseAbs());
  }
  for (Eigen::Index i = 0; i < ift.size(); ++i) {
    EXPECT_NEAR(ift(i).a, eliminated(i).a, 1e-12 * value_scale) << "force " << i;
    for (int l = 0; l < 4; ++l) EXPECT_NEAR(ift(i).v(l), eliminated(i).v(l), 1e-12 * lane_scale(l)) << "force " << i << " lane " << l;
  }
}

}  // namespace

TEST(FootForceDistribution, ImplicitFunctionDerivativeIsTheJetElimination) {
  const LanderModel m = test_lander();
  DistributionOptions options;
  options.weights[1] = {{2.0, 0.5, 1.0}};
  for (double t : {0.1, 0.6}) {
    LanderSample<double> s;
    moving_sample(m, t, s);
    expect_derivatives_agree(distribution_problem(m, options, s), options, 11);
  }
  // Four feet down, and the friction-aware method with facets held.
  expect_derivatives_agree(distribution_problem(m, options, at_rest(m)), options, 12);
  const LanderModel& r = reference_lander();
  const DistributionOptions o = tilted_friction_aware();
  EXPECT_GT(held_cone_rows(r, o, at_rest(r)), 0);
  expect_derivatives_agree(distribution_problem(r, o, at_rest(r)), o, 13);
}
