// The hand-written reverse sweeps (sample_cost_adjoint.hpp): the gradient of
// the per-sample energy integrand, the per-sample margin Jacobian and the
// sweep from any seeds, against forward mode (ceres::Jet<double, 9> through
// the same templated model; both exact: agreement to round-off), against
// central finite differences, on SIMD batches, through the evaluator, and run
// on a Jet scalar (forward over reverse: Hessian-vector products).
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <limits>
#include <sstream>
#include <type_traits>

#include "asymmetric_leg.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/sample_cost_adjoint.hpp"
#include "landergait/simd/simd_batch.hpp"
#include "numdiff.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::asymmetric_leg;
using landergait::test::reference_lander;

namespace {

using Jet9 = ceres::Jet<double, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using MarginJacobian = Eigen::Matrix<double, kMarginsPerSample, 9>;

constexpr std::array<EnergyMetric, 4> kMetrics{
    {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical}};

/// The leg on a Jet9 foot seeded in (p, v, a): forward mode, as energy_evaluator.cpp computed it.
void jet_sample(const Leg& leg, const FootSample<double>& foot, LegSample<Jet9>& wj) {
  FootSample<Jet9> fj;
  fj.time = Jet9(foot.time);
  for (int k = 0; k < 3; ++k) {
    fj.position(k) = Jet9(foot.position(k), k);
    fj.velocity(k) = Jet9(foot.velocity(k), 3 + k);
    fj.acceleration(k) = Jet9(foot.acceleration(k), 6 + k);
  }
  leg.evaluate(fj, wj);
}

/// The summed integrand and its gradient by forward mode.
double jet_gradient(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const FootSample<double>& foot,
                    Vec9& gradient) {
  LegSample<Jet9> wj;
  jet_sample(leg, foot, wj);
  SampleTerms<Jet9> cj;
  sample_terms(leg, metric, sm, wj, cj);
  const Jet9 e = cj.actuators[0].integrand + cj.actuators[1].integrand + cj.actuators[2].integrand;
  gradient = e.v;
  return e.a;
}

/// The margin Jacobian by forward mode from a Jet9 sample: row k = d margin_k / d(p, v, a).
void jet_margin_jacobian(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Jet9>& wj,
                         MarginJacobian& G) {
  SampleTerms<Jet9> cj;
  sample_terms(leg, metric, sm, wj, cj);
  for (int k = 0; k < kMarginsPerSample; ++k) G.row(k) = cj.margins[static_cast<std::size_t>(k)].v.transpose();
}

/// The same by the reverse sweeps, from a double primal.
void adjoint_margin_jacobian(const Leg& leg, const Smoothing& sm, const LegSample<double>& primal, MarginJacobian& G) {
  CostAdjointWorkspace<double> ws;
  sample_margin_jacobian(leg, sm, primal, G, ws);
}
void adjoint_margin_jacobian(const Leg& leg, const Smoothing& sm, const FootSample<double>& foot, MarginJacobian& G) {
  LegSample<double> primal;
  leg.evaluate(foot, primal);
  adjoint_margin_jacobian(leg, sm, primal, G);
}

/// The values a LegSample on another scalar carries (a Jet's value parts, one
/// lane of a batch) as a double LegSample: a double sweep from it starts from
/// the very numbers of the other scalar's primal, not from its own round-off.
template <class S, class Value> LegSample<double> primal_values(const LegSample<S>& w, const Value& value) {
  const auto put = [&](auto& to, const auto& from) {
    if constexpr (std::is_same_v<std::decay_t<decltype(from)>, S>) to = value(from);
    else to = from.unaryExpr(value);
  };
  LegSample<double> d;
  put(d.foot.time, w.foot.time);
  put(d.foot.position, w.foot.position);
  put(d.foot.velocity, w.foot.velocity);
  put(d.foot.acceleration, w.foot.acceleration);
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = w.kinematics.struts[j];
    StrutState<double>& t = d.kinematics.struts[j];
    put(t.angle_a, s.angle_a), put(t.angle_b, s.angle_b), put(t.extension, s.extension);
    put(t.rate_a, s.rate_a), put(t.rate_b, s.rate_b), put(t.extension_rate, s.extension_rate);
    put(t.acc_a, s.acc_a), put(t.acc_b, s.acc_b), put(t.extension_acc, s.extension_acc);
    put(t.length, s.length), put(t.cos_b, s.cos_b), put(t.rotation, s.rotation);
    put(t.cross_rotation, s.cross_rotation), put(t.axis_a, s.axis_a), put(t.axis_b, s.axis_b);
    put(t.omega, s.omega), put(t.alpha, s.alpha), put(t.tip, s.tip);
    put(t.tip_velocity, s.tip_velocity), put(t.tip_acceleration, s.tip_acceleration);
  }
  for (std::size_t a = 0; a < 2; ++a) {
    put(d.kinematics.ball[a], w.kinematics.ball[a]);
    put(d.kinematics.ball_velocity[a], w.kinematics.ball_velocity[a]);
    put(d.kinematics.ball_acceleration[a], w.kinematics.ball_acceleration[a]);
    put(d.dynamics.ball_force[a], w.dynamics.ball_force[a]);
  }
  for (std::size_t b = 0; b < kBodyCount; ++b) {
    const BodyMotion<S>& m = w.dynamics.bodies[b];
    BodyMotion<double>& n = d.dynamics.bodies[b];
    put(n.rotation, m.rotation), put(n.com, m.com), put(n.com_velocity, m.com_velocity);
    put(n.com_acceleration, m.com_acceleration), put(n.angular_velocity, m.angular_velocity);
    put(n.angular_acceleration, m.angular_acceleration);
    put(d.dynamics.inertial[b].force, w.dynamics.inertial[b].force);
    put(d.dynamics.inertial[b].moment, w.dynamics.inertial[b].moment);
  }
  for (std::size_t j = 0; j < 3; ++j) {
    put(d.dynamics.drive_force[j], w.dynamics.drive_force[j]);
    put(d.dynamics.prismatic_force[j], w.dynamics.prismatic_force[j]);
    put(d.dynamics.prismatic_moment[j], w.dynamics.prismatic_moment[j]);
    put(d.dynamics.hooke_force[j], w.dynamics.hooke_force[j]);
    put(d.dynamics.hooke_moment[j], w.dynamics.hooke_moment[j]);
    put(d.dynamics.base_force[j], w.dynamics.base_force[j]);
    put(d.dynamics.base_moment[j], w.dynamics.base_moment[j]);
  }
  put(d.dynamics.foot_force, w.dynamics.foot_force);
  put(d.dynamics.solve_conditioning, w.dynamics.solve_conditioning);
  return d;
}
const auto jet_value = [](const Jet9& x) { return x.a; };

/// The largest difference in any row relative to that row's largest reference
/// entry (a row that is zero in `ref` must be zero in `got`); `row` names it.
double worst_row_difference(const Eigen::MatrixXd& got, const Eigen::MatrixXd& ref, Eigen::Index& row) {
  double worst = 0.0;
  row = 0;
  for (Eigen::Index k = 0; k < ref.rows(); ++k) {
    const double scale = ref.row(k).cwiseAbs().maxCoeff();
    const double err = (got.row(k) - ref.row(k)).cwiseAbs().maxCoeff();
    const double rel = scale > 0 ? err / scale : (err > 0 ? std::numeric_limits<double>::infinity() : 0.0);
    if (!(rel <= worst)) {
      worst = rel;
      row = k;
    }
  }
  return worst;
}

/// The same by the reverse sweep.
double adjoint_gradient(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const FootSample<double>& foot,
                        Vec9& gradient) {
  LegSample<double> primal;
  CostAdjointWorkspace<double> ws;
  leg.evaluate(foot, primal);
  return sample_cost_gradient(leg, metric, sm, primal, gradient, ws);
}

/// The summed integrand from the double primal and actuator_sample.
double primal_value(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const FootSample<double>& foot) {
  LegSample<double> s;
  leg.evaluate(foot, s);
  double e = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<double>& st = s.kinematics.struts[j];
    const Vec3 F = st.rotation.transpose() * s.dynamics.prismatic_force[j];
    e += actuator_sample(leg.model().struts[j].actuator, metric, sm, s.dynamics.drive_force[j], st.extension_rate,
                         F.y(), F.z())
             .integrand;
  }
  return e;
}

/// Every friction and drive term nonzero (Stribeck with a non-quadratic
/// exponent, a load-dependent term, no-load current, partial regeneration).
LanderModel full_friction(LanderModel m, bool brake) {
  for (auto& leg : m.legs)
    for (auto& s : leg.struts) {
      FrictionModel& f = s.actuator.friction;
      f.coulomb = 12.0;
      f.static_force = 20.0;
      f.stribeck_velocity = 3e-3;
      f.stribeck_exponent = 1.3;
      f.viscous = 120.0;
      f.load_coefficient = 0.08;
      DriveModel& d = s.actuator.drive;
      d.no_load_current = 0.2;
      d.regeneration_efficiency = 0.35;
      d.holding_brake = brake;
      d.brake_speed = 2e-3;
    }
  return m;
}

/// full_friction with different retraction values for every side term
/// (Coulomb, Stribeck peak and velocity, viscous).
LanderModel asymmetric_friction(LanderModel m, bool brake) {
  m = full_friction(m, brake);
  for (auto& leg : m.legs)
    for (auto& s : leg.struts) {
      FrictionModel& f = s.actuator.friction;
      f.asymmetric = true;
      f.retraction.coulomb = 7.0;
      f.retraction.static_force = 25.0;
      f.retraction.stribeck_velocity = 5e-3;
      f.retraction.viscous = 60.0;
    }
  return m;
}

LanderModel with_brake(LanderModel m, bool brake) {
  for (auto& leg : m.legs)
    for (auto& s : leg.struts) s.actuator.drive.holding_brake = brake;
  return m;
}

struct Stats {
  int samples = 0;
  double worst_gradient = 0.0;  // relative to the largest gradient component (for the margins: of each row)
  double worst_value = 0.0;
};

/// Calls check(metric, smoothing, i, description) for every metric, smoothing
/// on and off, and every sample i of `tr`.
template <class Check>
void for_every_metric_smoothing_and_sample(const FootTrajectory& tr, const std::string& what, const Check& check) {
  for (EnergyMetric metric : kMetrics) {
    for (bool smooth : {true, false}) {
      Smoothing sm;
      sm.enabled = smooth;
      for (std::size_t i = 0; i < tr.size(); ++i) {
        std::ostringstream where;
        where << what << ", " << metric_name(metric) << (smooth ? ", smooth" : ", exact") << ", sample " << i
              << " t = " << tr[i].time;
        check(metric, sm, i, where.str());
      }
    }
  }
}

/// Compare the reverse sweep with forward mode at every sample of `tr`.
void compare_along(const Leg& leg, const FootTrajectory& tr, const std::string& what, Stats& stats) {
  for_every_metric_smoothing_and_sample(tr, what, [&](EnergyMetric metric, const Smoothing& sm, std::size_t i,
                                                       const std::string& where) {
    Vec9 gj, ga;
    const double vj = jet_gradient(leg, metric, sm, tr[i], gj);
    const double va = adjoint_gradient(leg, metric, sm, tr[i], ga);
    const double scale = gj.cwiseAbs().maxCoeff();
    const double err = (ga - gj).cwiseAbs().maxCoeff();
    const double verr = std::abs(va - vj);
    const double vp = primal_value(leg, metric, sm, tr[i]);
    std::ostringstream said;
    said << where << "\n jet     " << gj.transpose() << "\n adjoint " << ga.transpose();
    ASSERT_TRUE(ga.allFinite()) << said.str();
    ASSERT_LE(err, 1e-10 * scale) << said.str();
    ASSERT_LE(verr, 1e-12 * std::abs(vj)) << said.str();
    ASSERT_LE(std::abs(va - vp), 1e-12 * std::abs(vp)) << said.str();
    ++stats.samples;
    if (scale > 0) stats.worst_gradient = std::max(stats.worst_gradient, err / scale);
    if (vj != 0) stats.worst_value = std::max(stats.worst_value, verr / std::abs(vj));
  });
}

struct MarginStats {
  int samples = 0;
  double same_primal = 0.0;  // worst row difference relative to the row's largest entry
  double own_primal = 0.0;
};

/// Compare the margin Jacobian with forward mode at every sample of `tr`, row
/// by row relative to the row's largest entry. The Jet reference runs
/// sample_terms with each metric; the sweep takes none (no margin reads it).
/// From the Jet's own primal values the sweep agrees to 1e-12. From the double
/// primal (as the evaluator runs it) the rows also carry that primal's
/// round-off: a force or power margin's slope d|F|/dF = F / sqrt(F^2 + eps^2)
/// near F = 0 (drive force and friction cancelling) inherits the relative
/// round-off of F itself, so 1e-10 there, as for the cost gradient.
void compare_margins_along(const Leg& leg, const FootTrajectory& tr, const std::string& what, MarginStats& stats) {
  for_every_metric_smoothing_and_sample(tr, what, [&](EnergyMetric metric, const Smoothing& sm, std::size_t i,
                                                       const std::string& where) {
    LegSample<Jet9> wj;
    jet_sample(leg, tr[i], wj);
    MarginJacobian gj, gs, ga;
    jet_margin_jacobian(leg, metric, sm, wj, gj);
    adjoint_margin_jacobian(leg, sm, primal_values(wj, jet_value), gs);
    adjoint_margin_jacobian(leg, sm, tr[i], ga);
    for (const bool same : {true, false}) {
      const MarginJacobian& g = same ? gs : ga;
      Eigen::Index row = 0;
      const double rel = worst_row_difference(g, gj, row);
      ASSERT_TRUE(g.allFinite()) << where;
      ASSERT_LE(rel, same ? 1e-12 : 1e-10)
          << where << (same ? ", the Jet's primal" : ", own primal") << ", margin "
          << margin_names()[static_cast<std::size_t>(row)] << "\n jet     " << gj.row(row) << "\n adjoint "
          << g.row(row);
      double& worst = same ? stats.same_primal : stats.own_primal;
      worst = std::max(worst, rel);
    }
    ++stats.samples;
  });
}

FootTrajectory every_kth(const FootTrajectory& tr, std::size_t k) {
  FootTrajectory out;
  for (std::size_t i = 0; i < tr.size(); i += k) out.push_back(tr[i]);
  if (out.back().time != tr.back().time) out.push_back(tr.back());
  return out;
}

/// The foot held still (v = a = 0 exactly): the rates are exactly zero, so the
/// exact terms sit on their branch points (sgn 0 = 0, P = -0 for a negative drive force).
FootTrajectory exactly_at_rest(const Vec3& home) {
  FootTrajectory out(3);
  const std::array<Vec3, 3> offsets{{Vec3::Zero(), Vec3(0.04, -0.03, 0.02), Vec3(-0.05, 0.06, -0.03)}};
  for (std::size_t i = 0; i < 3; ++i) {
    out[i].time = static_cast<double>(i);
    out[i].position = home + offsets[i];
  }
  return out;
}

/// Calls check(leg, trajectory, description) for the reference and the full
/// friction model, brake on and off, all four legs, along the 100 s paper step
/// (slow: rates near the smoothing scales), the fast 2 s step (ends at rest
/// included) and the foot exactly at rest.
template <class Check> void for_every_model_leg_and_step(const Check& check) {
  const LanderModel& base = reference_lander();
  for (int variant = 0; variant < 4; ++variant) {
    const bool full = variant >= 2, brake = variant % 2 == 1;
    const LanderModel m = full ? full_friction(base, brake) : with_brake(base, brake);
    for (int leg_index = 0; leg_index < 4; ++leg_index) {
      const Leg leg(m, LegNumber::from_index(leg_index));
      const StepFrame frame = step_frame(m, LegNumber::from_index(leg_index));
      std::ostringstream what;
      what << (full ? "full friction" : "reference friction") << (brake ? ", brake" : "") << ", leg " << leg_index;
      check(leg, every_kth(sample_in_leg(paper_swing_step(), frame, 400), 7), what.str() + ", paper step");
      check(leg, sample_in_leg(fast_paper_swing_step(2.0), frame, 81), what.str() + ", fast step");
      check(leg, exactly_at_rest(m.legs[static_cast<std::size_t>(leg_index)].home_foot), what.str() + ", at rest");
    }
  }
}

/// The same on the asymmetric leg (both friction models, brake on and off)
/// along the 2 s and the 0.7 s steps.
template <class Check> void for_the_asymmetric_leg(const Check& check) {
  const LanderModel& base = reference_lander();
  for (bool full : {false, true}) {
    for (bool brake : {false, true}) {
      const LanderModel m = full ? full_friction(base, brake) : with_brake(base, brake);
      const Leg leg(asymmetric_leg(m.legs[0]), m.gravity_in_leg(LegNumber(1)), LegNumber(1));
      const StepFrame frame = step_frame(m, LegNumber(1));
      check(leg, sample_in_leg(fast_paper_swing_step(2.0), frame, 101), "asymmetric leg, fast step");
      check(leg, sample_in_leg(fast_paper_swing_step(0.7), frame, 41), "asymmetric leg, 0.7 s step");
    }
  }
}

}  // namespace

TEST(SampleCostAdjoint, MatchesForwardModeOnEveryLegMetricSmoothingBrakeAndFrictionModel) {
  Stats stats;
  for_every_model_leg_and_step([&](const Leg& leg, const FootTrajectory& tr, const std::string& what) {
    compare_along(leg, tr, what, stats);
  });
  std::cout << stats.samples << " samples: worst gradient difference " << stats.worst_gradient
            << " of the largest component, worst value difference " << stats.worst_value << " relative\n";
}

TEST(SampleCostAdjoint, MatchesForwardModeOnTheAsymmetricLeg) {
  Stats stats;
  for_the_asymmetric_leg([&](const Leg& leg, const FootTrajectory& tr, const std::string& what) {
    compare_along(leg, tr, what, stats);
  });
  std::cout << stats.samples << " samples: worst gradient difference " << stats.worst_gradient
            << " of the largest component\n";
}

TEST(SampleCostAdjoint, MatchesForwardModeWithAsymmetricFriction) {
  Stats stats;
  for (bool brake : {false, true}) {
    const LanderModel m = asymmetric_friction(reference_lander(), brake);
    for (int leg_index = 0; leg_index < 4; ++leg_index) {
      const Leg leg(m, LegNumber::from_index(leg_index));
      const StepFrame frame = step_frame(m, LegNumber::from_index(leg_index));
      const std::string what = std::string("asymmetric friction") + (brake ? ", brake" : "") + ", leg " + std::to_string(leg_index);
      compare_along(leg, every_kth(sample_in_leg(paper_swing_step(), frame, 400), 7), what + ", paper step", stats);
      compare_along(leg, sample_in_leg(fast_paper_swing_step(2.0), frame, 81), what + ", fast step", stats);
      compare_along(leg, exactly_at_rest(m.legs[static_cast<std::size_t>(leg_index)].home_foot), what + ", at rest", stats);
    }
  }
  std::cout << stats.samples << " samples: worst gradient difference " << stats.worst_gradient
            << " of the largest component, worst value difference " << stats.worst_value << " relative\n";
}

TEST(SampleCostAdjoint, MatchesCentralFiniteDifferences) {
  const LanderModel m = full_friction(reference_lander(), true);
  // Smoothing scaled so the integrand is smooth on the difference steps.
  Smoothing sm;
  sm.velocity = 1e-3;
  sm.power = 1e-2;
  const LanderModel asym = asymmetric_friction(reference_lander(), true);
  double worst = 0.0;
  for (int variant = 0; variant < 3; ++variant) {
    // 0: leg 1, 1: the asymmetric leg, 2: leg 1 with asymmetric friction
    const Leg leg = variant == 0 ? Leg(m, LegNumber(2)) : variant == 1 ? Leg(asymmetric_leg(m.legs[0]), m.gravity_in_leg(LegNumber(1)), LegNumber(1)) : Leg(asym, LegNumber(2));
    const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, leg.number()), 13);
    for (EnergyMetric metric : kMetrics) {
      for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
        Vec9 g;
        adjoint_gradient(leg, metric, sm, tr[i], g);
        Vec9 fd;
        for (int k = 0; k < 9; ++k) {
          // Fourth-order central difference: positions in m, velocities in m/s, accelerations in m/s^2.
          const double h = k < 3 ? 1e-6 : (k < 6 ? 1e-6 : 1e-4);
          auto at = [&](double t) {
            FootSample<double> f = tr[i];
            if (k < 3) f.position(k) += t;
            else if (k < 6) f.velocity(k - 3) += t;
            else f.acceleration(k - 6) += t;
            return primal_value(leg, metric, sm, f);
          };
          fd(k) = numdiff::central_derivative(at, 0.0, h, numdiff::Stencil::FivePoint);
        }
        const double scale = g.cwiseAbs().maxCoeff();
        const double err = (g - fd).cwiseAbs().maxCoeff();
        worst = std::max(worst, err / scale);
        EXPECT_LE(err, 1e-6 * scale) << metric_name(metric) << ", leg variant " << variant << ", t = " << tr[i].time
                                     << "\n adjoint " << g.transpose() << "\n fd      " << fd.transpose();
      }
    }
  }
  std::cout << "worst finite-difference mismatch " << worst << " of the largest component\n";
}

TEST(SampleCostAdjoint, MatchesDifferencesAndForwardModeAcrossTheBrakesBand) {
  // Each sample gets its own braked lander: a width of a fifth of the
  // slowest strut's rate there, and each strut's dead band v_b placed so its
  // rate sits at x = (v_b^2 - v^2) / (2 v_b w) = 0.9, 0 and -1.1 of the
  // brake's smooth step (inside, at and outside the band's edge), where the
  // step's slope enters the gradient. Electrical metric (the brake acts on the current).
  const LanderModel base = full_friction(reference_lander(), true);
  Smoothing sm;
  sm.velocity = 1e-3;
  sm.power = 1e-2;
  const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(base, LegNumber(2)), 13);
  double worst_fd = 0.0, worst_jet = 0.0;
  int tested = 0;
  for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
    LegSample<double> s;
    Leg(base, LegNumber(2)).evaluate(tr[i], s);
    LanderModel m = base;
    const std::array<double, 3> x{{0.9, 0.0, -1.1}};
    double slowest = 1e300;
    for (std::size_t j = 0; j < 3; ++j) slowest = std::min(slowest, std::abs(s.kinematics.struts[j].extension_rate));
    if (slowest < 1e-4) continue;  // a strut (nearly) at rest: no step to place
    ++tested;
    sm.brake = 0.2 * slowest;
    for (std::size_t j = 0; j < 3; ++j) {
      DriveModel& d = m.legs[1].struts[j].actuator.drive;
      const double v = s.kinematics.struts[j].extension_rate, tw = x[j] * sm.brake;
      d.brake_speed = tw + std::sqrt(tw * tw + v * v);  // the root v_b > 0 of v_b^2 - 2 x w v_b - v^2 = 0
      const double e = 1.0 - brake_release(s.kinematics.struts[j].extension_rate, d.brake_speed, sm.brake, true).released;
      ASSERT_GT(e, 0.05) << "strut " << j << " at t = " << tr[i].time << " is outside the step";
      ASSERT_LT(e, 0.95) << "strut " << j << " at t = " << tr[i].time << " is outside the step";
    }
    const Leg leg(m, LegNumber(2));
    Vec9 g, gj, fd;
    const double value = adjoint_gradient(leg, EnergyMetric::Electrical, sm, tr[i], g);
    EXPECT_NEAR(jet_gradient(leg, EnergyMetric::Electrical, sm, tr[i], gj), value, 1e-12 * std::abs(value));
    for (int k = 0; k < 9; ++k) {
      const double h = k < 6 ? 1e-6 : 1e-4;  // m, m/s; m/s^2
      auto at = [&](double t) {
        FootSample<double> f = tr[i];
        if (k < 3) f.position(k) += t;
        else if (k < 6) f.velocity(k - 3) += t;
        else f.acceleration(k - 6) += t;
        return primal_value(leg, EnergyMetric::Electrical, sm, f);
      };
      fd(k) = numdiff::central_derivative(at, 0.0, h, numdiff::Stencil::FivePoint);
    }
    const double scale = g.cwiseAbs().maxCoeff();
    worst_fd = std::max(worst_fd, (g - fd).cwiseAbs().maxCoeff() / scale);
    worst_jet = std::max(worst_jet, (g - gj).cwiseAbs().maxCoeff() / scale);
    EXPECT_LE((g - fd).cwiseAbs().maxCoeff(), 1e-6 * scale) << "t = " << tr[i].time << "\n adjoint " << g.transpose()
                                                            << "\n fd      " << fd.transpose();
    EXPECT_LE((g - gj).cwiseAbs().maxCoeff(), 1e-10 * scale) << "t = " << tr[i].time << "\n adjoint " << g.transpose()
                                                             << "\n jet     " << gj.transpose();
    // The brake's slope is a large part of the gradient here: without the
    // brake (same widths) the gradient's rate components differ by far more than the tolerances.
    LanderModel free = m;
    for (auto& st : free.legs[1].struts) st.actuator.drive.holding_brake = false;
    Vec9 g_free;
    adjoint_gradient(Leg(free, LegNumber(2)), EnergyMetric::Electrical, sm, tr[i], g_free);
    EXPECT_GT((g - g_free).cwiseAbs().maxCoeff(), 1e-2 * scale) << "t = " << tr[i].time;
  }
  EXPECT_GE(tested, 8);
  std::cout << tested << " samples across the brake's band: worst finite-difference mismatch " << worst_fd << ", worst Jet mismatch " << worst_jet
            << " of the largest component\n";
}

TEST(SampleCostAdjoint, RunsOnAJetScalarGivingHessianVectorProducts) {
  // Branch-free and generic in the scalar: with a Jet<double, 1> primal the
  // sweep returns the gradient (value parts) and H d (derivative parts).
  using J1 = ceres::Jet<double, 1>;
  const LanderModel m = full_friction(reference_lander(), false);
  Smoothing sm;
  sm.velocity = 1e-3;
  sm.power = 1e-2;
  const Leg leg(m, LegNumber(3));
  const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(3)), 9);
  Vec9 dir;
  dir << 0.3, -0.2, 0.5, 0.1, 0.4, -0.3, 2.0, -1.0, 1.5;
  for (EnergyMetric metric : kMetrics) {
    for (std::size_t i = 2; i + 2 < tr.size(); ++i) {
      FootSample<J1> f;
      for (int k = 0; k < 3; ++k) {
        f.position(k) = J1(tr[i].position(k), 0);
        f.position(k).v(0) = dir(k);
        f.velocity(k) = J1(tr[i].velocity(k), 0);
        f.velocity(k).v(0) = dir(3 + k);
        f.acceleration(k) = J1(tr[i].acceleration(k), 0);
        f.acceleration(k).v(0) = dir(6 + k);
      }
      LegSample<J1> primal;
      leg.evaluate(f, primal);
      CostAdjointWorkspace<J1> ws;
      Eigen::Matrix<J1, 9, 1> g;
      const J1 value = sample_cost_gradient(leg, metric, sm, primal, g, ws);
      Vec9 gd, ga, hv;
      const double vd = adjoint_gradient(leg, metric, sm, tr[i], gd);
      for (int k = 0; k < 9; ++k) {
        ga(k) = g(k).a;
        hv(k) = g(k).v(0);
      }
      EXPECT_NEAR(value.a, vd, 1e-12 * std::abs(vd));
      EXPECT_LE((ga - gd).cwiseAbs().maxCoeff(), 1e-12 * gd.cwiseAbs().maxCoeff());
      // H d by central differences of the gradient along d.
      const double h = 1e-6;
      auto grad_at = [&](double t) {
        FootSample<double> s = tr[i];
        s.position += t * dir.head<3>();
        s.velocity += t * dir.segment<3>(3);
        s.acceleration += t * dir.tail<3>();
        Vec9 out;
        adjoint_gradient(leg, metric, sm, s, out);
        return out;
      };
      const Vec9 hfd = numdiff::central_derivative(grad_at, 0.0, h, numdiff::Stencil::FivePoint);
      EXPECT_LE((hv - hfd).cwiseAbs().maxCoeff(), 1e-5 * hfd.cwiseAbs().maxCoeff())
          << metric_name(metric) << ", t = " << tr[i].time << "\n Hd " << hv.transpose() << "\n fd " << hfd.transpose();
    }
  }
}

namespace {
void print(const MarginStats& stats) {
  std::cout << stats.samples << " samples: worst margin Jacobian row difference " << stats.same_primal
            << " of the row's largest entry (the Jet's primal), " << stats.own_primal << " (own primal)\n";
}
}  // namespace

TEST(SampleMarginJacobian, MatchesForwardModeOnEveryLegMetricSmoothingBrakeAndFrictionModel) {
  MarginStats stats;
  for_every_model_leg_and_step([&](const Leg& leg, const FootTrajectory& tr, const std::string& what) {
    compare_margins_along(leg, tr, what, stats);
  });
  print(stats);
}

TEST(SampleMarginJacobian, MatchesForwardModeOnTheAsymmetricLeg) {
  MarginStats stats;
  for_the_asymmetric_leg([&](const Leg& leg, const FootTrajectory& tr, const std::string& what) {
    compare_margins_along(leg, tr, what, stats);
  });
  print(stats);
}

namespace {

/// W samples at a time in SIMD lanes: each lane's margin Jacobian is the
/// one-sample sweep's from that lane's primal values.
template <int W>
void compare_batch_lanes(const Leg& leg, const FootTrajectory& tr, const Smoothing& sm, double& worst) {
  using B = Batch<W>;
  for (std::size_t i0 = 0; i0 + W <= tr.size(); i0 += W) {
    FootSample<B> fb;
    for (int l = 0; l < W; ++l) {
      const FootSample<double>& f = tr[i0 + static_cast<std::size_t>(l)];
      fb.time.set(l, f.time);
      for (int k = 0; k < 3; ++k) {
        fb.position(k).set(l, f.position(k));
        fb.velocity(k).set(l, f.velocity(k));
        fb.acceleration(k).set(l, f.acceleration(k));
      }
    }
    LegSample<B> wb;
    leg.evaluate(fb, wb);
    Eigen::Matrix<B, kMarginsPerSample, 9> gb;
    CostAdjointWorkspace<B> ws;
    sample_margin_jacobian(leg, sm, wb, gb, ws);
    for (int l = 0; l < W; ++l) {
      MarginJacobian gd, gl;
      adjoint_margin_jacobian(leg, sm, primal_values(wb, [l](const B& x) { return x[l]; }), gd);
      for (int k = 0; k < kMarginsPerSample; ++k)
        for (int c = 0; c < 9; ++c) gl(k, c) = gb(k, c)[l];
      Eigen::Index row = 0;
      const double rel = worst_row_difference(gl, gd, row);
      ASSERT_LE(rel, 1e-14) << W << " lanes, lane " << l << ", block " << i0 << ", margin " << row;
      worst = std::max(worst, rel);
    }
  }
}

/// The outputs a sweep can be seeded at for strut j, in StrutSeed's order.
template <class S> std::array<S, 7> strut_outputs(const LegSample<S>& w, std::size_t j) {
  const StrutState<S>& s = w.kinematics.struts[j];
  const Vec3T<S> F = s.rotation.transpose() * w.dynamics.prismatic_force[j];
  return {{w.dynamics.drive_force[j], F.y(), F.z(), s.extension_rate, s.extension, s.angle_a, s.angle_b}};
}
const std::array<double StrutSeed<double>::*, 7> kSeedFields{
    {&StrutSeed<double>::drive_force, &StrutSeed<double>::transverse_y, &StrutSeed<double>::transverse_z,
     &StrutSeed<double>::extension_rate, &StrutSeed<double>::extension, &StrutSeed<double>::angle_a,
     &StrutSeed<double>::angle_b}};

}  // namespace

TEST(SampleMarginJacobian, RunsOnSimdBatchesLaneByLane) {
  const LanderModel m = full_friction(reference_lander(), true);
  const LanderModel asym = asymmetric_friction(reference_lander(), true);
  double worst = 0.0;
  for (int variant = 0; variant < 3; ++variant) {
    // 0: leg 1, 1: the asymmetric leg, 2: leg 1 with asymmetric friction
    const Leg leg = variant == 0 ? Leg(m, LegNumber(2)) : variant == 1 ? Leg(asymmetric_leg(m.legs[0]), m.gravity_in_leg(LegNumber(1)), LegNumber(1)) : Leg(asym, LegNumber(2));
    const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, leg.number()), 41);
    for (bool smooth : {true, false}) {
      Smoothing sm;
      sm.enabled = smooth;
      compare_batch_lanes<2>(leg, tr, sm, worst);
      compare_batch_lanes<4>(leg, tr, sm, worst);
      compare_batch_lanes<8>(leg, tr, sm, worst);
    }
  }
  std::cout << "worst lane difference " << worst << " of the row's largest entry\n";
}

// The evaluator's margin Jacobian rows (any lane of a SIMD block, a partial
// last block) are forward mode's (24 x 9) times the trajectory's (9 x P);
// from the evaluator's own primal, so to the bound of compare_margins_along.
TEST(SampleMarginJacobian, EvaluatorRowsAreForwardModeThroughTheTrajectoryJacobian) {
  const LanderModel m = full_friction(reference_lander(), true);
  const ParametrizedTrajectory tr = parametrize_in_leg(fast_paper_swing_step(2.0), step_frame(m, LegNumber(3)), 41);
  double worst = 0.0;
  for (bool smooth : {true, false}) {
    EnergyOptions o;
    o.margin_jacobian = true;
    o.smoothing.enabled = smooth;
    o.jacobian_samples = {0, 3, 5, 6, 7, 12, 21, 38, 39, 40};
    const LegEnergyEvaluator ev(m, LegNumber(3), o);
    const EnergyReport r = ev.evaluate(tr);
    ASSERT_EQ(r.margin_jacobian.rows(), kMarginsPerSample * static_cast<Eigen::Index>(o.jacobian_samples.size()));
    for (std::size_t k = 0; k < o.jacobian_samples.size(); ++k) {
      const auto i = static_cast<std::size_t>(o.jacobian_samples[k]);
      LegSample<Jet9> wj;
      jet_sample(ev.leg(), tr.samples[i], wj);
      MarginJacobian gj;
      jet_margin_jacobian(ev.leg(), o.metric, o.smoothing, wj, gj);
      const auto row = static_cast<Eigen::Index>(3 * i);
      const Eigen::MatrixXd ref = gj.leftCols<3>() * tr.d_position.middleRows<3>(row) +
                                  gj.middleCols<3>(3) * tr.d_velocity.middleRows<3>(row) +
                                  gj.rightCols<3>() * tr.d_acceleration.middleRows<3>(row);
      Eigen::Index bad = 0;
      const double rel = worst_row_difference(
          r.margin_jacobian.middleRows<kMarginsPerSample>(kMarginsPerSample * static_cast<Eigen::Index>(k)), ref, bad);
      ASSERT_LE(rel, 1e-10) << (smooth ? "smooth" : "exact") << ", sample " << i << ", margin "
                            << margin_names()[static_cast<std::size_t>(bad)];
      worst = std::max(worst, rel);
    }
  }
  std::cout << "worst evaluator row difference " << worst << " of the row's largest entry\n";
}

// One-hot seeds on each of the 21 outputs (7 per strut): the sweep (from the
// Jet's primal values) gives each output's forward-mode gradient, and the
// kinematic sweep gives the full sweep's for the rate and position outputs.
TEST(LegReverseSweep, MatchesForwardModeForEveryStrutOutput) {
  const LanderModel& m = reference_lander();
  double worst = 0.0;
  for (int variant = 0; variant < 5; ++variant) {
    const Leg leg = variant < 4 ? Leg(m, LegNumber::from_index(variant)) : Leg(asymmetric_leg(m.legs[0]), m.gravity_in_leg(LegNumber(1)), LegNumber(1));
    const FootTrajectory tr = sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, leg.number()), 41);
    for (std::size_t i = 0; i < tr.size(); ++i) {
      LegSample<Jet9> wj;
      jet_sample(leg, tr[i], wj);
      const LegSample<double> primal = primal_values(wj, jet_value);
      CostAdjointWorkspace<double> ws;
      Eigen::Matrix<double, 21, 9> ref, got;
      for (std::size_t j = 0; j < 3; ++j) {
        const std::array<Jet9, 7> out = strut_outputs(wj, j);
        for (std::size_t k = 0; k < 7; ++k) {
          const auto r = static_cast<Eigen::Index>(7 * j + k);
          ref.row(r) = out[k].v.transpose();
          LegSeeds<double> seeds{};
          seeds[j].*kSeedFields[k] = 1.0;
          Vec9 g;
          leg_reverse_sweep(leg, primal, seeds, g, ws);
          got.row(r) = g.transpose();
          if (k >= 3) {
            Vec9 gk;
            leg_kinematic_reverse_sweep(primal.kinematics, seeds, gk, ws);
            EXPECT_TRUE(gk == g) << "kinematic sweep, leg variant " << variant << ", sample " << i << ", output " << r;
          }
        }
      }
      Eigen::Index bad = 0;
      const double rel = worst_row_difference(got, ref, bad);
      ASSERT_LE(rel, 1e-12) << "leg variant " << variant << ", sample " << i << ", output " << bad << "\n jet   "
                            << ref.row(bad) << "\n sweep " << got.row(bad);
      worst = std::max(worst, rel);
    }
  }
  std::cout << "worst output gradient difference " << worst << " of the row's largest entry\n";
}
