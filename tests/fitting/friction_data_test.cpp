// The friction reference-data reader and the fit's input checks: every bad
// input is a clear InputError (file, line, column, what), never a crash or a
// silently precise answer. The fit on rig data is tested in
// tests/virtual_prototype/friction_fit_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "landergait/energy/energy_model.hpp"
#include "landergait/fitting/friction_data.hpp"
#include "landergait/fitting/friction_fit.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"

namespace landergait::fitting {
namespace {

const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}

FrictionData parse(const std::string& text) {
  std::istringstream in(text);
  return parse_friction_csv(in, "data.csv", lander());
}

/// The message of the InputError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = "motion,time[s],leg,actuator,stroke[m],stroke_velocity[m/s],force[N],model_force[N]\n";

TEST(FrictionData, ReadsEveryColumnAndSkipsCommentsAndBlankLines) {
  const FrictionData d = parse("# rig data\n" + kHeader + "a,0,1,1,0.5,0.01,30,12\n\n# more\na,0.1,1,1,0.5,-0.01,-5,12\nb,0,2,3,0.3,0.02,7,1\n");
  ASSERT_EQ(d.samples.size(), 3u);
  EXPECT_TRUE(d.has_model_force);
  EXPECT_FALSE(d.has_transverse_force);
  EXPECT_EQ(d.samples[1].line, 6u);  // comment, header, row, blank, comment, row
  EXPECT_EQ(d.samples[1].velocity, -0.01);
  EXPECT_EQ(d.samples[2].leg, 2);
  EXPECT_EQ(d.samples[2].actuator, 3);
  EXPECT_EQ(d.motions(), (std::vector<std::string>{"a", "b"}));
}

TEST(FrictionData, WritesWhatItReads) {
  const FrictionData d = parse("motion,time,leg,actuator,stroke,stroke_velocity,force,model_force,transverse_force\n"
                               "m,0.1,1,2,0.3,0.0123456789012345,-17.25,3.5,44.125\n");
  std::ostringstream out;
  write_friction_csv(out, d);
  const FrictionData back = parse(out.str());
  ASSERT_EQ(back.samples.size(), 1u);
  EXPECT_EQ(back.samples[0].velocity, d.samples[0].velocity);
  EXPECT_EQ(back.samples[0].force, d.samples[0].force);
  EXPECT_EQ(back.samples[0].transverse_force, 44.125);
}

TEST(FrictionData, BadInputNamesFileLineColumnAndWhat) {
  EXPECT_NE(error_of(kHeader + "a,0,1,1,0.5,nan,30,12\n").find("data.csv:2: column 6 (stroke_velocity): 'nan' is not finite"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,0,1,1,0.5,0.1,3x,12\n").find("data.csv:2: column 7 (force): '3x' is not a number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,1,1,1,0.5,0.1,3,1\na,0.5,1,1,0.5,0.1,3,1\n").find("data.csv:3: column 2 (time): times must increase strictly"),
            std::string::npos);
  EXPECT_NE(error_of("time,leg,actuator,stroke,force\n0,1,1,0.5,3\n").find("missing column 'stroke_velocity'"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,0,1,4,0.5,0.1,3,1\n").find("column 4 (actuator): unknown actuator '4'"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,0,5,1,0.5,0.1,3,1\n").find("column 3 (leg): unknown leg '5'"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,0,1,1,0.5,0.1,3\n").find("data.csv:2: has 7 fields, the header has 8"), std::string::npos);
  EXPECT_NE(error_of("time,leg,actuator,stroke,stroke_velocity,force,speed\n").find("column 7 (speed): unknown column"), std::string::npos);
  EXPECT_NE(error_of("time,leg,actuator,stroke,stroke_velocity,force,current\n").find("exactly one of the columns 'force' and 'current'"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader).find("no data rows"), std::string::npos);
  EXPECT_NE(error_of("").find("no header line"), std::string::npos);
}

/// force_from_current inverts the drive model of energy_model.hpp: the
/// current actuator_sample computes for a force gives that force back.
TEST(FrictionData, CurrentConvertsBackToTheForceTheDriveModelDraws) {
  ActuatorModel a = lander().legs[0].struts[0].actuator;
  a.friction = FrictionModel{};
  Smoothing exact;
  exact.enabled = false;
  for (double f : {-800.0, -30.0, 25.0, 600.0})
    for (double v : {-0.05, -0.001, 0.002, 0.1}) {
      const ActuatorSample<double> s = actuator_sample(a, EnergyMetric::Electrical, exact, f, v, 0.0, 0.0);
      const std::optional<double> back = force_from_current(a.drive, s.current, v);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(*back, f, 1e-9 * std::abs(f)) << "F = " << f << " N, v = " << v << " m/s";
    }
  DriveModel braked = a.drive;
  braked.holding_brake = true;
  EXPECT_FALSE(force_from_current(braked, 1.0, 0.0).has_value());
}

/// Rows of actuator 1 along velocities vs, with friction from `m` (so the fit has something to find).
std::string rows(const std::vector<double>& vs, const FrictionModel& m) {
  std::ostringstream out;
  out << kHeader;
  Smoothing exact;
  exact.enabled = false;
  for (std::size_t i = 0; i < vs.size(); ++i)
    out << "a," << i << ",1,1,0.5," << vs[i] << "," << 10.0 + friction_force(m, vs[i], 0.0, exact) << ",10\n";
  return out.str();
}

std::string fit_error(const std::string& text, const FrictionFitOptions& o = {}) {
  try {
    fit_friction(parse(text), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FrictionFitInput, TooFewSamplesOneSignedVelocityMissingLoadAndUnknownHoldoutAreErrors) {
  const FrictionModel m{15.0, 22.0, 0.002, 2.0, 150.0, 0.0};
  EXPECT_NE(fit_error(rows({0.01, -0.01, 0.02}, m)).find("actuator 1: too few samples for the model: 3 to fit 4 parameters"), std::string::npos);
  std::vector<double> one_sign;
  for (int i = 1; i <= 40; ++i) one_sign.push_back(0.001 * i);
  EXPECT_NE(fit_error(rows(one_sign, m)).find("the stroke velocity never changes sign"), std::string::npos);
  std::vector<double> both = one_sign;
  for (double v : one_sign) both.push_back(-v);
  FrictionFitOptions load;
  load.load_dependent = true;
  EXPECT_NE(fit_error(rows(both, m), load).find("needs a transverse_force column"), std::string::npos);
  FrictionFitOptions hold;
  hold.holdout = {"nope"};
  EXPECT_NE(fit_error(rows(both, m), hold).find("holdout motion 'nope' is not in the data"), std::string::npos);
  EXPECT_EQ(fit_error(rows(both, m)), "");
}

TEST(FrictionFitInput, LossAndModelNamesAreChecked) {
  FrictionFitOptions o;
  parse_robust_loss("huber:20", o);
  EXPECT_EQ(o.loss, RobustLoss::Huber);
  EXPECT_EQ(o.loss_scale, 20.0);
  parse_robust_loss("cauchy:2.5", o);
  EXPECT_EQ(o.loss, RobustLoss::Cauchy);
  EXPECT_THROW(parse_robust_loss("huber", o), InputError);
  EXPECT_THROW(parse_robust_loss("huber:-1", o), InputError);
  EXPECT_THROW(parse_robust_loss("tukey:3", o), InputError);
  EXPECT_EQ(parse_friction_form("stribeck-free-exponent"), FrictionForm::StribeckFreeExponent);
  EXPECT_THROW(parse_friction_form("lugre"), InputError);
}

}  // namespace
}  // namespace landergait::fitting
