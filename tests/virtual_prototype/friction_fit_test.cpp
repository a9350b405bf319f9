// Friction identification against the test rig: the Simbody prototype with
// its own friction element generates the data, the fit (landergait/fitting)
// recovers the parameters, and the energy evaluator with the fitted
// parameters predicts the held-out motions' energy. docs/friction-fit.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/fitting/friction_fit.hpp"
#include "landergait/fitting/friction_report.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/friction_rig.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/kinematics/step_frame.hpp"

namespace landergait {
namespace {

using fitting::FrictionData;
using fitting::FrictionFitOptions;
using fitting::FrictionFitSummary;

const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}

/// The standard programme on leg 1, noise-free, generated once.
const FrictionData& rig_data() {
  static const FrictionData d = run_friction_rig(lander(), 0, standard_rig_motions(lander(), 0));
  return d;
}

FrictionFitOptions stribeck_with_load() {
  FrictionFitOptions o;
  o.form = fitting::FrictionForm::Stribeck;
  o.load_dependent = true;
  return o;
}

double relative_error(const fitting::ParameterEstimate& e) { return std::abs(e.value - e.truth) / std::abs(e.truth); }

/// The default lander with different retraction friction on every strut.
LanderModel asymmetric_lander() {
  LanderModel m = default_lander();
  for (LegModel& leg : m.legs)
    for (StrutModel& s : leg.struts) {
      FrictionModel& f = s.actuator.friction;
      f.asymmetric = true;
      f.retraction.coulomb = 0.6 * f.coulomb;
      f.retraction.static_force = 1.8 * f.static_force;
      f.retraction.stribeck_velocity = 2.0 * f.stribeck_velocity;
      f.retraction.viscous = 0.5 * f.viscous;
    }
  return m;
}

TEST(FrictionRig, AsymmetricElementAgreesWithTheProjectFrictionModel) {
  // Two independent implementations of the asymmetric truth: the rig's
  // Simbody element and core's friction_terms (exact form).
  const LanderModel m = asymmetric_lander();
  const FrictionData d = run_friction_rig(m, 0, standard_rig_motions(m, 0));
  const fitting::FrictionTruth truth = rig_truth(m, 0);
  Smoothing exact;
  exact.enabled = false;
  int retracting = 0, extending = 0;
  double largest_asymmetry = 0.0;
  for (const fitting::FrictionSample& s : d.samples) {
    const FrictionModel& t = *truth[static_cast<std::size_t>(s.actuator - 1)];
    const double measured = s.force - s.model_force;
    const double expected = friction_force(t, s.velocity, s.transverse_force, exact);
    EXPECT_NEAR(measured, expected, 1e-9 * (std::abs(expected) + 1.0)) << s.motion << ", t = " << s.time;
    FrictionModel symmetric = t;
    symmetric.asymmetric = false;
    if (s.velocity < 0.0) {
      ++retracting;
      largest_asymmetry = std::max(largest_asymmetry, std::abs(expected - friction_force(symmetric, s.velocity, s.transverse_force, exact)));
    } else if (s.velocity > 0.0) {
      ++extending;
      EXPECT_EQ(expected, friction_force(symmetric, s.velocity, s.transverse_force, exact));
    }
  }
  EXPECT_GT(retracting, 100);
  EXPECT_GT(extending, 100);
  EXPECT_GT(largest_asymmetry, 5.0);  // N: the retraction side really differs
}

TEST(FrictionRig, ElementAddsItsFrictionToTheDriveForceAndDissipatesIt) {
  PrototypeOptions with;
  with.joint_friction = true;
  VirtualPrototype rig(lander(), 0, with), plain(lander(), 0);
  const FootMotion motion = step_foot_motion(lander(), 0, fast_paper_swing_step(2.0));
  rig.set_foot_motion(motion);
  plain.set_foot_motion(motion);
  const fitting::FrictionTruth truth = rig_truth(lander(), 0);
  for (int i = 1; i < 40; ++i) {
    const double t = 0.05 * i;
    const PrototypeSample p = rig.evaluate(t), q = plain.evaluate(t);
    double friction_power = 0.0;
    for (std::size_t j = 0; j < 3; ++j) {
      const double v = p.extension_rate[j];
      const double scale = std::abs(p.drive_force[j]) + 1.0;
      // The frictionless pass is the prototype without the element.
      EXPECT_NEAR(p.frictionless_drive_force[j], q.drive_force[j], 1e-9 * scale) << "t = " << t;
      EXPECT_NEAR(p.drive_force[j] - p.frictionless_drive_force[j], p.joint_friction[j], 1e-9 * scale) << "t = " << t;
      EXPECT_GT(p.joint_friction[j] * v, 0.0) << "friction opposes the motion, t = " << t;
      EXPECT_NEAR(p.transverse_force[j], std::hypot(q.prismatic_force_link[j].y(), q.prismatic_force_link[j].z()), 1e-9 * scale);
      // The element's own equation, by hand.
      const FrictionModel& m = *truth[j];
      const double expected = (m.coulomb + (m.static_force - m.coulomb) * std::exp(-std::pow(std::abs(v) / m.stribeck_velocity, 2.0)) +
                               m.load_coefficient * p.transverse_force[j]) * (v > 0 ? 1.0 : -1.0) + m.viscous * v;
      EXPECT_NEAR(p.joint_friction[j], expected, 1e-12 * std::abs(expected));
      friction_power += p.joint_friction[j] * v;
    }
    // Energy balance: the drives' power is the bodies' mechanical power plus the heat.
    EXPECT_NEAR(p.actuator_power - p.mechanical_power, friction_power, 1e-9 * (std::abs(p.actuator_power) + 1.0)) << "t = " << t;
  }
}

TEST(FrictionFit, NoiseFreeRigDataGiveEveryParameterToOneMillionth) {
  for (fitting::FrictionForm form : {fitting::FrictionForm::Stribeck, fitting::FrictionForm::StribeckFreeExponent}) {
    FrictionFitOptions o = stribeck_with_load();
    o.form = form;
    FrictionFitSummary s = fitting::fit_friction(rig_data(), o);
    s.set_truth(rig_truth(lander(), 0));
    ASSERT_EQ(s.actuators.size(), 3u);
    for (const fitting::ActuatorFrictionFit& a : s.actuators) {
      EXPECT_TRUE(a.usable) << a.ceres_report;
      EXPECT_LT(a.rms_fit, 1e-6) << "actuator " << a.actuator;
      for (const fitting::ParameterEstimate& e : a.estimates) {
        if (!e.estimated) continue;
        EXPECT_LT(relative_error(e), 1e-6) << to_string(form) << ", actuator " << a.actuator << ", " << e.name << " = " << e.value
                                           << ", truth " << e.truth;
      }
    }
  }
}

TEST(FrictionFit, WithNoiseTheResidualIsTheNoiseAndTheIntervalsCoverTheTruth) {
  // Every third sample of the programme keeps 50 fits quick; coverage holds for any size.
  FrictionData thinned = rig_data();
  thinned.samples.clear();
  std::array<int, 3> seen{0, 0, 0};
  for (const fitting::FrictionSample& q : rig_data().samples)
    if (seen[static_cast<std::size_t>(q.actuator - 1)]++ % 3 == 0) thinned.samples.push_back(q);
  const double sigma = 2.0;  // N
  const int trials = 50;
  std::map<std::string, int> covered, total;
  int all_covered = 0, all_total = 0;
  for (int trial = 0; trial < trials; ++trial) {
    FrictionData d = thinned;
    add_rig_noise(d, {sigma, 0.0, 0.0, static_cast<std::uint64_t>(1000 + trial)});
    FrictionFitSummary s = fitting::fit_friction(d, stribeck_with_load());
    s.set_truth(rig_truth(lander(), 0));
    for (const fitting::ActuatorFrictionFit& a : s.actuators) {
      ASSERT_TRUE(a.covariance_available) << a.covariance_message;
      EXPECT_NEAR(a.rms_fit, sigma, 0.1 * sigma) << "trial " << trial << ", actuator " << a.actuator;
      for (const fitting::ParameterEstimate& e : a.estimates) {
        if (!e.estimated) continue;
        const std::string key = "actuator " + std::to_string(a.actuator) + " " + e.name;
        const bool in = e.lower_95 <= e.truth && e.truth <= e.upper_95;
        covered[key] += in;
        ++total[key];
        all_covered += in;
        ++all_total;
      }
    }
  }
  for (const auto& [key, n] : total) std::printf("  95 %% interval coverage, %s: %d/%d\n", key.c_str(), covered[key], n);
  const double coverage = static_cast<double>(all_covered) / all_total;
  std::printf("  95 %% interval coverage over %d trials, every parameter: %.1f %%\n", trials, 100.0 * coverage);
  EXPECT_GE(coverage, 0.90);
  EXPECT_LE(coverage, 0.99);
}

TEST(FrictionFit, RobustLossShrugsOffFivePercentOutliers) {
  // Errors in units of the standard error of the same data without outliers,
  // over the parameters that data identify.
  FrictionData clean_data = rig_data(), d = rig_data();
  add_rig_noise(clean_data, {2.0, 0.0, 0.0, 7});
  add_rig_noise(d, {2.0, 0.05, 100.0, 7});
  FrictionFitSummary clean = fitting::fit_friction(clean_data, stribeck_with_load());
  clean.set_truth(rig_truth(lander(), 0));
  const char* const losses[3] = {"squared", "huber:10", "cauchy:10"};
  std::array<FrictionFitSummary, 3> fits;
  for (std::size_t k = 0; k < 3; ++k) {
    FrictionFitOptions o = stribeck_with_load();
    fitting::parse_robust_loss(losses[k], o);
    fits[k] = fitting::fit_friction(d, o);
  }
  std::printf("  | actuator | parameter | truth | no outliers, squared | squared | huber:10 | cauchy:10 |\n");
  std::array<double, 3> worst{0.0, 0.0, 0.0};  // max |error| / sigma
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t p = 0; p < 6; ++p) {
      const fitting::ParameterEstimate& c = clean.actuators[a].estimates[p];
      if (!c.estimated) continue;
      std::printf("  | %zu | %s | %.6g | %.6g ± %.2g%s |", a + 1, c.name.c_str(), c.truth, c.value, c.std_error,
                  c.identifiable() ? "" : (" (" + c.flags() + ")").c_str());
      for (std::size_t k = 0; k < 3; ++k) {
        const double v = fits[k].actuators[a].estimates[p].value;
        const double z = std::abs(v - c.truth) / c.std_error;
        std::printf(" %.6g (%.1f σ) |", v, z);
        if (c.identifiable()) worst[k] = std::max(worst[k], z);
      }
      std::printf("\n");
    }
  std::printf("  worst error over the identifiable parameters: squared %.3g σ, huber %.3g σ, cauchy %.3g σ\n", worst[0], worst[1], worst[2]);
  EXPECT_LT(worst[1], 0.25 * worst[0]);
  EXPECT_LT(worst[2], 0.25 * worst[0]);
}

/// The held-out paper steps' energy: the evaluator's absolute work with the
/// fitted friction (on `lander`) against the trapezoid of the data's own
/// sum |F v|. Returns the relative error per motion (paper, fast-paper).
std::vector<double> held_out_energy_errors(const LanderModel& lander, const FrictionData& d, const FrictionFitSummary& s) {
  LanderModel fitted = lander;
  for (LegModel& leg : fitted.legs)
    for (const fitting::ActuatorFrictionFit& a : s.actuators) leg.struts[static_cast<std::size_t>(a.actuator - 1)].actuator.friction = a.parameters;
  EnergyOptions eo;
  eo.metric = EnergyMetric::AbsoluteWork;
  const LegEnergyEvaluator evaluator(fitted, LegNumber(1), eo);
  std::vector<double> errors;
  for (const auto& [name, path] : {std::make_pair(std::string("paper"), paper_swing_step()), std::make_pair(std::string("fast-paper"), fast_paper_swing_step(2.0))}) {
    const EnergyReport r = evaluator.evaluate(sample_in_leg(path, step_frame(lander, LegNumber(1)), kPaperSampleCount));
    double reference = 0.0;
    for (int j = 1; j <= 3; ++j) {
      std::vector<const fitting::FrictionSample*> x;
      for (const fitting::FrictionSample& q : d.samples)
        if (q.motion == name && q.actuator == j) x.push_back(&q);
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        reference += 0.5 * (x[i + 1]->time - x[i]->time) * (std::abs(x[i]->force * x[i]->velocity) + std::abs(x[i + 1]->force * x[i + 1]->velocity));
    }
    std::printf("  %s: evaluator with fitted friction %.6g J, held-out data %.6g J (%.3f %%)\n", name.c_str(), r.total_exact, reference,
                100 * (r.total_exact - reference) / reference);
    errors.push_back((r.total_exact - reference) / reference);
  }
  return errors;
}

TEST(FrictionFit, EnergyWithFittedParametersMatchesTheHeldOutData) {
  FrictionData d = rig_data();
  add_rig_noise(d, {2.0, 0.0, 0.0, 11});
  FrictionFitOptions o = stribeck_with_load();
  o.holdout = {"paper", "fast-paper"};
  for (double e : held_out_energy_errors(lander(), d, fitting::fit_friction(d, o))) EXPECT_LT(std::abs(e), 0.01);
}

TEST(FrictionFit, SweepsAloneGetTheStribeckTermsFlagged) {
  // Sweeps that never go slow: stroke velocities at least 10 v_s.
  FrictionData d = run_friction_rig(lander(), 0, sweep_rig_motions(lander(), 0));
  const double slow = 10.0 * lander().legs[0].struts[0].actuator.friction.stribeck_velocity;
  d.samples.erase(std::remove_if(d.samples.begin(), d.samples.end(), [slow](const fitting::FrictionSample& q) { return std::abs(q.velocity) < slow; }),
                  d.samples.end());
  add_rig_noise(d, {2.0, 0.0, 0.0, 3});
  FrictionFitOptions o;  // Stribeck, delta = 2
  const FrictionFitSummary s = fitting::fit_friction(d, o);
  for (const fitting::ActuatorFrictionFit& a : s.actuators) {
    EXPECT_FALSE(a.estimates[fitting::kStaticForce].identifiable()) << "actuator " << a.actuator << ": " << a.estimates[fitting::kStaticForce].flags();
    EXPECT_FALSE(a.estimates[fitting::kStribeckVelocity].identifiable()) << "actuator " << a.actuator;
    // The rest keep a covariance (with the null-space terms held fixed).
    EXPECT_TRUE(std::isfinite(a.estimates[fitting::kCoulomb].std_error)) << "actuator " << a.actuator << ": " << a.covariance_message;
    EXPECT_TRUE(std::isfinite(a.estimates[fitting::kViscous].std_error)) << "actuator " << a.actuator << ": " << a.covariance_message;
    EXPECT_FALSE(a.identifiable());
  }
  EXPECT_FALSE(s.identifiable());
  std::ostringstream report;
  fitting::write_friction_report(report, s);
  EXPECT_NE(report.str().find("**not identifiable**"), std::string::npos);
}

TEST(FrictionFit, FittedLanderIsTheOldFileWithNewFrictionNumbers) {
  namespace fs = std::filesystem;
  const FrictionFitSummary s = fitting::fit_friction(rig_data(), stribeck_with_load());
  const std::string in = std::string(LANDERGAIT_DATA_DIR) + "/reference_lander.yaml";
  const fs::path out = fs::temp_directory_path() / "landergait_fitted_lander_test.yaml";
  fitting::write_fitted_lander(in, out.string(), s);
  const LanderModel back = load_lander(out.string());
  for (const fitting::ActuatorFrictionFit& a : s.actuators)
    for (const LegModel& leg : back.legs) EXPECT_EQ(leg.struts[static_cast<std::size_t>(a.actuator - 1)].actuator.friction.viscous, a.parameters.viscous);
  std::ifstream x(in), y(out);
  std::string lx, ly;
  int changed = 0;
  while (std::getline(x, lx)) {
    ASSERT_TRUE(static_cast<bool>(std::getline(y, ly)));
    if (lx != ly) {
      ++changed;
      EXPECT_NE(lx.find("friction:"), std::string::npos) << "unexpected change: " << lx;
    }
  }
  EXPECT_FALSE(static_cast<bool>(std::getline(y, ly)));
  EXPECT_EQ(changed, 3);
  fs::remove(out);
}

// ---- the asymmetric fit (separate extension and retraction Fc, Fs, vs, c) ----

const LanderModel& asymmetric() {
  static const LanderModel m = asymmetric_lander();
  return m;
}
const FrictionData& asymmetric_rig_data() {
  static const FrictionData d = run_friction_rig(asymmetric(), 0, standard_rig_motions(asymmetric(), 0));
  return d;
}
FrictionFitOptions asymmetric_fit() {
  FrictionFitOptions o = stribeck_with_load();
  o.asymmetric = true;
  return o;
}

TEST(FrictionFit, AsymmetricParameterSetDescribesTenParameters) {
  const std::vector<fitting::FrictionParameterInfo> sym = fitting::friction_parameter_set(stribeck_with_load());
  const std::vector<fitting::FrictionParameterInfo> asym = fitting::friction_parameter_set(asymmetric_fit());
  ASSERT_EQ(sym.size(), static_cast<std::size_t>(fitting::kSymmetricParameterCount));
  ASSERT_EQ(asym.size(), static_cast<std::size_t>(fitting::kAsymmetricParameterCount));
  EXPECT_EQ(asym[fitting::kRetractionStaticForce].name, "retraction.static_force");
  EXPECT_EQ(asym[fitting::kRetractionStaticForce].direction, fitting::FrictionDirection::Retraction);
  EXPECT_EQ(asym[fitting::kCoulomb].direction, fitting::FrictionDirection::Extension);
  EXPECT_EQ(asym[fitting::kStribeckExponent].direction, fitting::FrictionDirection::Both);  // shared
  EXPECT_FALSE(asym[fitting::kStribeckExponent].estimated);  // fixed at 2 by the Stribeck form
  EXPECT_EQ(sym[fitting::kCoulomb].direction, fitting::FrictionDirection::Both);
}

TEST(FrictionFit, AsymmetricNoiseFreeRigDataGiveEveryParameterToOneMillionth) {
  for (fitting::FrictionForm form : {fitting::FrictionForm::Stribeck, fitting::FrictionForm::StribeckFreeExponent}) {
    FrictionFitOptions o = asymmetric_fit();
    o.form = form;
    FrictionFitSummary s = fitting::fit_friction(asymmetric_rig_data(), o);
    s.set_truth(rig_truth(asymmetric(), 0));
    ASSERT_EQ(s.actuators.size(), 3u);
    for (const fitting::ActuatorFrictionFit& a : s.actuators) {
      EXPECT_TRUE(a.usable) << a.ceres_report;
      EXPECT_TRUE(a.parameters.asymmetric);
      ASSERT_EQ(a.estimates.size(), static_cast<std::size_t>(fitting::kAsymmetricParameterCount));
      EXPECT_EQ(a.correlation.rows(), fitting::kAsymmetricParameterCount);
      EXPECT_LT(a.rms_fit, 1e-6) << "actuator " << a.actuator;
      for (const fitting::ParameterEstimate& e : a.estimates) {
        if (!e.estimated) continue;
        EXPECT_LT(relative_error(e), 1e-6) << to_string(form) << ", actuator " << a.actuator << ", " << e.name << " = " << e.value
                                           << ", truth " << e.truth;
      }
      // The retraction side really differs from extension, and the fit sees it.
      EXPECT_GT(std::abs(a.estimate("retraction.static_force").value - a.estimate("static_force").value), 1.0);
    }
  }
}

TEST(FrictionFit, SymmetricFitOfAsymmetricDataShowsTheMisfit) {
  // The paper steps held out. The asymmetric fit explains the data (to the
  // noise) and predicts the held-out energy; a symmetric fit of the same
  // data cannot. Noise-free first (tolerances from numerics), then with
  // sigma = 2 N (the seed of EnergyWithFittedParametersMatchesTheHeldOutData:
  // the held-out data's own noisy |F v| moves their energy by up to about 1 %
  // between noise seeds, so the 1 % bound is for one realisation).
  FrictionFitOptions asym = asymmetric_fit(), sym = stribeck_with_load();
  asym.holdout = sym.holdout = {"paper", "fast-paper"};
  for (const double sigma : {0.0, 2.0}) {
    FrictionData d = asymmetric_rig_data();
    add_rig_noise(d, {sigma, 0.0, 0.0, 11});
    FrictionFitSummary a = fitting::fit_friction(d, asym), s = fitting::fit_friction(d, sym);
    a.set_truth(rig_truth(asymmetric(), 0));
    s.set_truth(rig_truth(asymmetric(), 0));
    std::printf("  noise sigma = %g N\n", sigma);
    for (std::size_t j = 0; j < 3; ++j) {
      std::printf("  actuator %zu: RMS residual fit / held out: asymmetric %.3g / %.3g N, symmetric %.3g / %.3g N\n", j + 1, a.actuators[j].rms_fit,
                  a.actuators[j].rms_holdout, s.actuators[j].rms_fit, s.actuators[j].rms_holdout);
      if (sigma == 0.0) {
        EXPECT_LT(a.actuators[j].rms_fit, 1e-6) << "actuator " << j + 1;
        EXPECT_LT(a.actuators[j].rms_holdout, 1e-6) << "actuator " << j + 1;
        EXPECT_GT(s.actuators[j].rms_fit, 2.0) << "actuator " << j + 1;  // N
      } else {
        EXPECT_NEAR(a.actuators[j].rms_fit, sigma, 0.1 * sigma) << "actuator " << j + 1;
        EXPECT_GT(s.actuators[j].rms_fit, 2.0 * sigma) << "actuator " << j + 1;
        EXPECT_GT(s.actuators[j].rms_holdout, 2.0 * a.actuators[j].rms_holdout) << "actuator " << j + 1;
      }
      // A symmetric fit of asymmetric truth has no true per-direction values.
      EXPECT_TRUE(std::isnan(s.actuators[j].estimate("coulomb").truth));
      EXPECT_TRUE(std::isfinite(s.actuators[j].estimate("load_coefficient").truth));
      EXPECT_TRUE(std::isfinite(a.actuators[j].estimate("retraction.coulomb").truth));
    }
    std::printf("  held-out energy, asymmetric fit:\n");
    const std::vector<double> ea = held_out_energy_errors(asymmetric(), d, a);
    std::printf("  held-out energy, symmetric fit:\n");
    const std::vector<double> es = held_out_energy_errors(asymmetric(), d, s);
    for (std::size_t m = 0; m < ea.size(); ++m) {
      EXPECT_LT(std::abs(ea[m]), sigma == 0.0 ? 1e-4 : 0.01) << "motion " << m;  // noise-free: the trapezoid against the evaluator
      EXPECT_GT(std::abs(es[m]), 0.05) << "motion " << m;
    }
  }
}

/// A lander file's text with every strut's friction as read by load_lander.
std::vector<FrictionModel> frictions(const std::string& path) {
  std::vector<FrictionModel> out;
  for (const LegModel& leg : load_lander(path).legs)
    for (const StrutModel& s : leg.struts) out.push_back(s.actuator.friction);
  return out;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}
void expect_same(const FrictionModel& x, const FrictionModel& y, const std::string& what) {
  EXPECT_EQ(x.asymmetric, y.asymmetric) << what;
  for (const fitting::FrictionParameterInfo& p : fitting::friction_parameter_set(asymmetric_fit())) {
    if (!x.asymmetric && p.direction == fitting::FrictionDirection::Retraction) continue;
    EXPECT_EQ(fitting::friction_parameter(x, p), fitting::friction_parameter(y, p)) << what << ": " << p.name;
  }
}

TEST(FrictionFit, FittedLanderRoundTripsAsymmetricAndSymmetricFits) {
  namespace fs = std::filesystem;
  const FrictionFitSummary asym = fitting::fit_friction(asymmetric_rig_data(), asymmetric_fit());
  const FrictionFitSummary sym = fitting::fit_friction(rig_data(), stribeck_with_load());
  const fs::path dir = fs::temp_directory_path() / "landergait_fitted_lander_round_trip";
  fs::create_directories(dir);
  const std::string reference = std::string(LANDERGAIT_DATA_DIR) + "/reference_lander.yaml";
  // The reference lander with the main strut's friction as a block map (the others stay flow maps).
  const std::string block = (dir / "block.yaml").string();
  {
    std::string text = slurp(reference);
    const std::string flow = "friction: {coulomb: 15.0, static_force: 22.0, stribeck_velocity: 0.002, stribeck_exponent: 2.0, viscous: 150.0, load_coefficient: 0.05}";
    const std::size_t at = text.find(flow);
    ASSERT_NE(at, std::string::npos);
    const std::string indent(at - text.rfind('\n', at) - 1 + 2, ' ');
    text.replace(at, flow.size(), "friction:   # block style\n" + indent + "coulomb: 15.0\n" + indent + "static_force: 22.0\n" + indent +
                                      "stribeck_velocity: 0.002\n" + indent + "stribeck_exponent: 2.0  # shared\n" + indent + "viscous: 150.0\n" +
                                      indent + "load_coefficient: 0.05");
    std::ofstream(block) << text;
    ASSERT_NO_THROW(load_lander(block));
  }
  for (const std::string& start : {reference, block}) {
    const std::string stem = (dir / fs::path(start).stem()).string();
    auto check = [](const std::string& path, const FrictionFitSummary& s) {
      const std::vector<FrictionModel> back = frictions(path);
      for (std::size_t i = 0; i < back.size(); ++i) expect_same(back[i], s.actuators[i % 3].parameters, path + ", strut " + std::to_string(i));
    };
    // Asymmetric into a symmetric lander: a retraction block is added.
    fitting::write_fitted_lander(start, stem + "_asym.yaml", asym);
    check(stem + "_asym.yaml", asym);
    // Asymmetric into an asymmetric lander: its retraction numbers are replaced in place.
    fitting::write_fitted_lander(stem + "_asym.yaml", stem + "_asym2.yaml", asym);
    check(stem + "_asym2.yaml", asym);
    EXPECT_EQ(slurp(stem + "_asym.yaml"), slurp(stem + "_asym2.yaml"));
    // Symmetric into the asymmetric lander: the retraction block goes, and
    // the file is byte for byte the symmetric fit written into the start.
    fitting::write_fitted_lander(stem + "_asym.yaml", stem + "_sym_from_asym.yaml", sym);
    check(stem + "_sym_from_asym.yaml", sym);
    fitting::write_fitted_lander(start, stem + "_sym.yaml", sym);
    check(stem + "_sym.yaml", sym);
    EXPECT_EQ(slurp(stem + "_sym_from_asym.yaml"), slurp(stem + "_sym.yaml")) << start;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace landergait
