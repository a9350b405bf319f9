#pragma once
// Fixtures shared by the foot-force distribution, gait cycle and reverse
// gradient tests: the lander at rest on its home feet, the friction-aware
// distribution on tilted ground, a distribution problem whose data move in
// Jet lanes, and the default gait with its friction-aware slope and own via
// point variants.
#include <ceres/jet.h>

#include <cmath>
#include <random>

#include "landergait/dynamics/foot_force_derivative.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "moving_lander.hpp"
#include "test_support.hpp"

namespace landergait::test {

/// The lander at rest, level, on its home feet; `swing_leg` (if any) off the ground.
inline LanderSample<double> at_rest(const LanderModel& m, int swing_leg = -1) {
  LanderSample<double> s;
  const auto g = ground_points(m);
  for (std::size_t i = 0; i < g.size(); ++i) {
    s.feet[i].position = g[i];
    s.feet[i].stance = static_cast<int>(i) != swing_leg;
  }
  return s;
}

/// The friction-aware distribution on ground whose normal is tilted 20
/// degrees from gravity (mu = 0.45, at least 20 N per foot): at rest on four
/// feet, facets of the friction pyramids are held.
inline DistributionOptions tilted_friction_aware() {
  DistributionOptions o;
  o.ground.normal = Vec3(0, -std::sin(0.35), std::cos(0.35));
  o.ground.friction_coefficient = 0.45;
  o.min_normal_force = 20.0;
  o.method = DistributionMethod::FrictionAware;
  return o;
}

/// How many cone rows the friction-aware distribution holds at sample `s`.
inline int held_cone_rows(const LanderModel& m, const DistributionOptions& o, const LanderSample<double>& s) {
  ConeRows cones;
  ActiveSet active;
  distribution_active_set(distribution_problem(m, o, s), o, cones, active);
  return active.count;
}

using Jet4 = ceres::Jet<double, 4>;

/// Which entries of a moving_problem move.
enum class ProblemMotion {
  Everything,      ///< every entry of f0, J, A (n columns), b, zeros included
  StructureHeld,   ///< as distribution_problem's: zeros and A's identity blocks stay constant
};

/// A problem in Jets whose data (f0, J, A, b) move along four random
/// directions, each entry by about its size: the foot forces' derivative is
/// that of the KKT solution.
inline DistributionProblemT<Jet4> moving_problem(const DistributionProblem& p, unsigned seed, ProblemMotion motion) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  const bool held = motion == ProblemMotion::StructureHeld;
  const auto jet = [&](double v) {
    Jet4 j(v);
    if (held && v == 0.0) return j;
    for (int l = 0; l < 4; ++l) j.v(l) = z(rng) * (0.1 + std::abs(v));
    return j;
  };
  const int n = 3 * p.stance_count;
  DistributionProblemT<Jet4> q;
  q.stance_count = p.stance_count;
  q.stance_legs = p.stance_legs;
  q.weights = p.weights;
  q.moment_point = p.moment_point.cast<Jet4>();
  q.drive_at_zero.head(n) = p.drive_at_zero.head(n).unaryExpr(jet);
  if (held) {
    for (int k = 0; k < p.stance_count; ++k)
      q.drive_jacobian.block<3, 3>(3 * k, 3 * k) = p.drive_jacobian.block<3, 3>(3 * k, 3 * k).unaryExpr(jet);
    q.balance.topLeftCorner(3, n) = p.balance.topLeftCorner(3, n).cast<Jet4>();
    q.balance.bottomLeftCorner(3, n) = p.balance.bottomLeftCorner(3, n).unaryExpr(jet);
  } else {
    q.drive_jacobian.topLeftCorner(n, n) = p.drive_jacobian.topLeftCorner(n, n).unaryExpr(jet);
    q.balance.leftCols(n) = p.balance.leftCols(n).unaryExpr(jet);
  }
  q.required = p.required.unaryExpr(jet);
  return q;
}

/// data/gaits/crawl.yaml for the reference lander.
inline GaitSpec default_gait() { return parse_gait(default_gait_text(), "crawl.yaml", reference_lander()); }

/// `g` on a 10 degree slope with the friction-aware distribution (at least
/// 10 N per foot): cone rows are held at several samples of the default gait.
inline GaitSpec friction_aware_on_a_slope(GaitSpec g) {
  g.ground.slope = 10.0 * M_PI / 180.0;
  g.distribution.method = DistributionMethod::FrictionAware;
  g.distribution.min_normal_force = 10.0;
  return g;
}

/// `g` with own via points on two steps: five on step 2 (its swing has 20
/// local variables, more than one Jet pass), one on step 4; steps 1 and 3 keep
/// the shared ones.
inline GaitSpec with_own_via_points(GaitSpec g) {
  g.steps[1].own_via_points = true;
  g.steps[1].via_points = {GaitViaPoint::at(0.15).with_forward(0.03).with_height(0.015), GaitViaPoint::at(0.3).with_forward(0.2).with_height(0.04),
                          GaitViaPoint::at(0.5).with_forward(0.5).with_height(0.06), GaitViaPoint::at(0.7).with_forward(0.8).with_height(0.04),
                          GaitViaPoint::at(0.85).with_forward(0.97).with_height(0.015)};
  g.steps[3].own_via_points = true;
  g.steps[3].via_points = {GaitViaPoint::at(0.5).with_forward(0.5).with_height(0.05)};
  return g;
}

/// Cone rows (facets and normal forces) held over the evaluated cycle.
inline int held_cone_rows(const GaitSpec& g) {
  int active = 0;
  for (const CycleSample& s : GaitCycleEvaluator(reference_lander(), g).evaluate().samples)
    active += s.distribution.active_facets + s.distribution.active_normals;
  return active;
}

}  // namespace landergait::test
