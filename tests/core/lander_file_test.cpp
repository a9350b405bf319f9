// The lander file: the reference lander loads, symmetric placement is a
// 4-fold rotation, and every kind of bad input gets a clear error naming
// the file, the key path and what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>

#include "landergait/energy/energy_model.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/kinematics/leg_limits.hpp"

using namespace landergait;

namespace {

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Parse `text` and return the error message (empty if it parsed).
std::string error_of(const std::string& text) {
  try {
    parse_lander(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  const std::string msg = error_of(text);
  ASSERT_FALSE(msg.empty()) << "expected an error";
  EXPECT_EQ(msg.rfind("bad.yaml", 0), 0u) << msg;  // names the file first
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
}

const std::string& ref() { return default_lander_text(); }

}  // namespace

TEST(LanderFile, ReferenceLanderLoadsFromDataAndEmbedded) {
  const LanderModel a = load_lander(std::string(LANDERGAIT_DATA_DIR) + "/reference_lander.yaml");
  const LanderModel b = default_lander();
  EXPECT_EQ(a.name, "reference-lunar-lander");
  EXPECT_NEAR(a.gravity_world.z(), -1.62, 1e-15);
  EXPECT_NEAR(a.frame_tilt, 21.0 * M_PI / 180.0, 1e-15);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT((a.legs[i].mount_position - b.legs[i].mount_position).norm(), 1e-15);
  double mass = a.body.inertia.mass;
  for (const auto& leg : a.legs) {
    for (std::size_t j = 0; j < 3; ++j) mass += leg.struts[j].fixed_part.mass + leg.struts[j].sliding_part.mass + leg.hooke[j].cross.mass;
  }
  EXPECT_GT(mass, 300.0);  // a few hundred kilograms
  EXPECT_LT(mass, 500.0);
}

TEST(LanderFile, GravityInLegFrameIsPaperEquation14) {
  const LanderModel m = default_lander();
  const double g = 1.62, t0 = 21.0 * M_PI / 180.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((m.gravity_in_leg(LegNumber::from_index(i)) - Vec3(g * std::sin(t0), -g * std::cos(t0), 0.0)).norm(), 1e-14) << i;
  }
}

TEST(LanderFile, SymmetricPlacementIsAQuarterTurn) {
  const LanderModel m = default_lander();
  const Mat3 quarter = rot_z(M_PI / 2);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_LT((m.legs[i].mount_position - quarter * m.legs[i - 1].mount_position).norm(), 1e-14);
    EXPECT_LT((m.legs[i].mount_rotation - quarter * m.legs[i - 1].mount_rotation).norm(), 1e-14);
  }
  EXPECT_EQ(m.legs[0].name, "front_left");
  EXPECT_EQ(m.legs[3].name, "front_right");
}

TEST(LanderFile, GravityPresetsAndVector) {
  EXPECT_NEAR(parse_lander(replace_once(ref(), "gravity: moon", "gravity: mars"), "x").gravity_world.z(), -3.71, 1e-15);
  EXPECT_NEAR(parse_lander(replace_once(ref(), "gravity: moon", "gravity: earth"), "x").gravity_world.z(), -9.81, 1e-15);
  EXPECT_NEAR(parse_lander(replace_once(ref(), "gravity: moon", "gravity: [0, 0, -2.5]"), "x").gravity_world.z(), -2.5, 1e-15);
  expect_error(replace_once(ref(), "gravity: moon", "gravity: pluto"), {"'gravity'", "unknown gravity preset 'pluto'"});
}

TEST(LanderFile, IndividualPlacementMatchesSymmetric) {
  const LanderModel sym = default_lander();
  // Build the same lander leg by leg.
  const std::string text = ref();
  const std::size_t legs_at = text.find("legs:");
  const std::size_t leg_at = text.find("  leg:\n", legs_at);
  std::string leg_block = text.substr(leg_at + 7);  // the template's body, indented by 4
  std::string indented;
  for (std::size_t pos = 0; pos < leg_block.size();) {
    const std::size_t nl = leg_block.find('\n', pos);
    const std::string line = leg_block.substr(pos, nl - pos);
    if (!line.empty()) indented += "    " + line + "\n";
    pos = nl == std::string::npos ? leg_block.size() : nl + 1;
  }
  std::string individual = text.substr(0, legs_at) + "legs:\n  placement: individual\n  list:\n";
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 p = sym.legs[i].mount_position;
    char buf[256];
    std::snprintf(buf, sizeof buf, "    - name: leg%zu\n      mount: {position: [%.17g, %.17g, %.17g], azimuth: %.17g}\n      leg:\n",
                  i + 1, p.x(), p.y(), p.z(), M_PI / 4 + M_PI / 2 * static_cast<double>(i));
    individual += buf + indented;
  }
  const LanderModel ind = parse_lander(individual, "individual.yaml");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((ind.legs[i].mount_rotation - sym.legs[i].mount_rotation).norm(), 1e-14);
    EXPECT_LT((ind.legs[i].hooke[1].rotation - sym.legs[i].hooke[1].rotation).norm(), 1e-15);
  }
}

TEST(LanderFileErrors, MalformedYaml) {
  expect_error("name: [unclosed\n", {"malformed YAML"});
}

TEST(LanderFileErrors, FileThatDoesNotExist) {
  try {
    load_lander("/nonexistent/lander.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lander.yaml: cannot open file"), std::string::npos);
  }
}

TEST(LanderFileErrors, MissingKey) {
  expect_error(replace_once(ref(), "      fixed_length: 1.0       # B1\n", ""), {"'legs.leg.main.fixed_length'", "missing key"});
}

TEST(LanderFileErrors, UnknownKey) {
  expect_error(replace_once(ref(), "      fixed_length: 1.0", "      fixed_lenght: 1.0"), {"'legs.leg.main.fixed_length'", "missing key", "'fixed_lenght'"});
  expect_error(replace_once(ref(), "name: reference-lunar-lander", "name: x\ncolour: red"), {"'colour'", "unknown key"});
  expect_error(replace_once(ref(), "      force_limit: 2000.0", "      force_limit: 2000.0\n      damping: 3"), {"'legs.leg.main.damping'", "unknown key"});
}

TEST(LanderFileErrors, WrongType) {
  expect_error(replace_once(ref(), "      fixed_length: 1.0", "      fixed_length: long"), {"'legs.leg.main.fixed_length'", "expected a number, got 'long'"});
  expect_error(replace_once(ref(), "    home_foot: [", "    home_foot: [0, "), {"'legs.leg.home_foot'", "expected a list of 3 numbers"});
}

TEST(LanderFileErrors, NotANumber) {
  expect_error(replace_once(ref(), "    mass: 320.0", "    mass: .nan"), {"'body.mass_properties.mass'", "finite"});
}

TEST(LanderFileErrors, NegativeMass) {
  expect_error(replace_once(ref(), "        mass: 6.0", "        mass: -6.0"), {"'legs.leg.main.fixed_part.mass'", "-6 kg is out of range: must lie in [0, 100000]"});
}

TEST(LanderFileErrors, InertiaNotSymmetricPositiveDefiniteOrTriangle) {
  expect_error(replace_once(ref(), "inertia: [0.012, 0.51, 0.51]", "inertia: [[0.012, 0.1, 0], [0, 0.51, 0], [0, 0, 0.51]]"),
               {"'legs.leg.main.fixed_part.inertia'", "not symmetric"});
  expect_error(replace_once(ref(), "inertia: [0.012, 0.51, 0.51]", "inertia: [-0.012, 0.51, 0.51]"),
               {"'legs.leg.main.fixed_part.inertia'", "not positive definite"});
  expect_error(replace_once(ref(), "inertia: [0.012, 0.51, 0.51]", "inertia: [0.012, 0.2, 0.51]"),
               {"'legs.leg.main.fixed_part.inertia'", "triangle inequality"});
}

TEST(LanderFileErrors, StrokeMinNotBelowMax) {
  expect_error(replace_once(ref(), "stroke: [0.25, 0.85]", "stroke: [0.85, 0.25]"), {"'legs.leg.main.stroke'", "stroke min 0.85 must be below max 0.25"});
}

TEST(LanderFileErrors, RotationNotOrthonormal) {
  const std::string key = "        rotation: [[0.933657080504595";
  expect_error(replace_once(ref(), key, "        rotation: [[0.95"), {"'legs.leg.aux_left.hooke.rotation'", "not orthonormal"});
}

TEST(LanderFileErrors, UnreachableHomePose) {
  expect_error(replace_once(ref(), "stroke: [0.25, 0.85]", "stroke: [0.65, 0.85]"), {"unreachable home pose", "stroke b1 (min)", "front_left"});
}

TEST(ReferenceLander, PaperSwingStepIsReachableWithStrokeMargin) {
  // The paper's step (0.1 m forward, 0.05 m up) from the standing pose,
  // checked on a grid over the step's box in the step frame for every leg.
  const LanderModel m = default_lander();
  for (std::size_t i = 0; i < 4; ++i) {
    const LegModel& leg = m.legs[i];
    const Mat3 Rt = leg.mount_rotation.transpose();
    double worst = 1e9;
    for (double x = 0.0; x <= 0.1 + 1e-12; x += 0.01) {
      for (double z = 0.0; z <= 0.05 + 1e-12; z += 0.005) {
        FootSample<double> f;
        f.position = leg.home_foot + Rt * Vec3(x, 0.0, z);
        LegKinematics<double> k;
        solve_leg_kinematics(leg, f, k);
        std::vector<LimitViolation> v;
        check_leg_limits(leg, m.limits, k, LegNumber::from_index(static_cast<int>(i)), 0.0, v);
        EXPECT_TRUE(v.empty()) << v.front().describe();
        const LegMargins mg = leg_margins(leg, k);
        for (std::size_t j = 0; j < 3; ++j) worst = std::min({worst, mg.stroke_lower[j], mg.stroke_upper[j]});
      }
    }
    EXPECT_GT(worst, 0.05) << "stroke margin of leg " << i + 1 << " (m)";
  }
}

TEST(LanderFileErrors, ActuatorParameterOutOfRange) {
  expect_error(replace_once(ref(), "efficiency_forward: 0.9, efficiency_backward: 0.8, torque_constant: 0.05",
                            "efficiency_forward: 1.3, efficiency_backward: 0.8, torque_constant: 0.05"),
               {"'legs.leg.main.actuator.drive.efficiency_forward'", "out of range"});
  expect_error(replace_once(ref(), "friction: {coulomb: 15.0, static_force: 22.0", "friction: {coulomb: 15.0, static_force: 12.0"),
               {"'legs.leg.main.actuator.friction.static_force'", "at least the Coulomb force"});
  expect_error(replace_once(ref(), "stribeck_velocity: 0.002, stribeck_exponent: 2.0, viscous: 150.0", "stribeck_velocity: 0.0, stribeck_exponent: 2.0, viscous: 150.0"),
               {"'legs.leg.main.actuator.friction.stribeck_velocity'", "out of range"});
}

TEST(LanderFileErrors, HoldingBrakeKeys) {
  const std::string brake = "resistance: 0.5, no_load_current: 0.15, holding_brake: false";
  const LanderModel braked = parse_lander(
      replace_once(ref(), brake, "resistance: 0.5, no_load_current: 0.15, holding_brake: true, brake_speed: 2.0e-4"), "lander.yaml");
  EXPECT_TRUE(braked.legs[2].struts[kMain].actuator.drive.holding_brake);
  EXPECT_EQ(braked.legs[2].struts[kMain].actuator.drive.brake_speed, 2e-4);
  EXPECT_TRUE(braked.has_holding_brake());
  EXPECT_FALSE(parse_lander(ref(), "lander.yaml").has_holding_brake());
  for (const char* bad : {"0", "-1e-5", "1e300"})
    expect_error(replace_once(ref(), brake, "resistance: 0.5, no_load_current: 0.15, holding_brake: true, brake_speed: " + std::string(bad)),
                 {"'legs.leg.main.actuator.drive.brake_speed'", "out of range: must lie in (0, 100]"});
  expect_error(replace_once(ref(), brake, "resistance: 0.5, no_load_current: 0.15, holding_brake: maybe"),
               {"'legs.leg.main.actuator.drive.holding_brake'"});
  expect_error(replace_once(ref(), brake, "resistance: 0.5, no_load_current: 0.15, holding_brake: true, brake_width: 1e-6"),
               {"'legs.leg.main.actuator.drive.brake_width'", "unknown key"});
}

// ---- hostile but fair input (issue 16): YAML strictness, ranges, messages ----

TEST(YamlStrictness, DuplicateKeyIsAnError) {
  expect_error(replace_once(ref(), "    mass: 320.0\n", "    mass: 320.0\n    mass: -5\n"),
                      {"bad.yaml:16:5: key 'mass' given twice in the same map"});
}

TEST(YamlStrictness, ExtraDocumentIsAnError) {
  const std::string lines = std::to_string(std::count(ref().begin(), ref().end(), '\n') + 1);
  expect_error(ref() + "---\nname: second\n", {"bad.yaml:" + lines + ": a second YAML document ('---' or '...'): a file holds one"});
  expect_error(ref() + "---\nname: [unclosed\n", {"a second YAML document"});  // a malformed second one
  expect_error(ref() + "...\nname: after the end\n", {"a second YAML document"});
  EXPECT_EQ(error_of("---\n" + ref() + "...\n# a comment after the end\n"), "");  // explicit markers of one document
}

TEST(YamlStrictness, InputsThatHangYamlCppLoadAllGiveAnError) {
  // yaml-cpp 0.7's LoadAll loops forever on these (found by lander_fuzzer).
  EXPECT_NE(error_of(",a\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(error_of(", [1]\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(error_of(", [-0.262552537083917, 0,moon\n").find("bad.yaml"), std::string::npos);
}

TEST(YamlStrictness, ComplexKeyIsAFileLineError) {
  expect_error(ref() + "? [1, 2]\n: 3\n", {"a key must be a plain name, not a list or map"});
}

TEST(YamlStrictness, EmptyFileAndAliasCycleAreErrors) {
  EXPECT_NE(error_of("").find("bad.yaml: empty file"), std::string::npos) << error_of("");
  EXPECT_NE(error_of("# only a comment\n").find("empty file"), std::string::npos);
  // Nesting deeper than any real input (and alias expansion) is bounded.
  std::string deep = "name: " + std::string(200, '[') + std::string(200, ']') + "\n";
  EXPECT_NE(error_of(deep).find("nested deeper than 64 levels"), std::string::npos) << error_of(deep);
}

TEST(YamlStrictness, ByteOrderMarkIsAccepted) {
  EXPECT_EQ(error_of("\xEF\xBB\xBF" + ref()), "");
}

TEST(LanderRanges, HugeValuesAreRefusedWithTheirRange) {
  expect_error(replace_once(ref(), "    mass: 320.0", "    mass: 1e300"),
                      {"'body.mass_properties.mass': 1e+300 kg is out of range: must lie in [0, 100000]"});
  expect_error(replace_once(ref(), "    com: [0.0, 0.0, 0.0]", "    com: [1e300, 0, 0]"),
                      {"'body.mass_properties.com'", "out of range"});
  expect_error(replace_once(ref(), "      fixed_length: 1.0", "      fixed_length: 1e300"),
                      {"'legs.leg.main.fixed_length': 1e+300 m is out of range: must lie in (0, 100]"});
  expect_error(replace_once(ref(), "lead: 0.004", "lead: 1e300"), {"'legs.leg.main.actuator.drive.lead'", "out of range"});
  expect_error(replace_once(ref(), "gear_ratio: 5.0", "gear_ratio: 1e300"), {"'legs.leg.main.actuator.drive.gear_ratio'", "out of range"});
  expect_error(replace_once(ref(), "      force_limit: 2000.0", "      force_limit: 1e300"), {"'legs.leg.main.force_limit'", "out of range"});
  expect_error(replace_once(ref(), "gravity: moon", "gravity: [0, 0, -1e300]"), {"'gravity'", "out of range"});
}

TEST(LanderMessages, EmptyValueSaysSoOnItsOwnLine) {
  const std::string text = replace_once(ref(), "frame_tilt: 0.36651914291880922", "frame_tilt:");
  expect_error(text, {"bad.yaml:6: 'frame_tilt': no value given"});
  EXPECT_EQ(error_of(text).find("typo"), std::string::npos);
}

TEST(LanderMessages, UnderflowIsNotCalledNotANumber) {
  expect_error(replace_once(ref(), "    mass: 320.0", "    mass: 1e-400"),
                      {"'body.mass_properties.mass': too small for a double (underflows to 0): '1e-400'"});
}

TEST(LanderMessages, UnreachableHomePoseNamesTheLegsLineAndItsCauses) {
  // The value changed is a ball point, not home_foot: the message names the
  // leg's map (with its line) and every input the home pose follows from.
  expect_error(replace_once(ref(), "      ball: [0.0, -0.06, -0.04]", "      ball: [0.0, -0.9, -0.04]"),
                      {"'legs.leg': unreachable home pose of leg front_left", "ball points"});
}

TEST(LanderMessages, AFolderIsNamedAsOne) {
  try {
    load_lander(std::filesystem::temp_directory_path().string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": is a folder, expected a YAML file"), std::string::npos) << e.what();
  }
}

namespace {
const std::string kMainFriction = "viscous: 150.0, load_coefficient: 0.05}";
std::string with_main_retraction(const std::string& block) {
  return replace_once(ref(), kMainFriction, "viscous: 150.0, load_coefficient: 0.05, retraction: " + block + "}");
}
}  // namespace

TEST(LanderFile, OptionalRetractionFrictionIsReadAndDefaultsToSymmetric) {
  const LanderModel sym = parse_lander(ref(), "ref.yaml");
  for (const LegModel& leg : sym.legs)
    for (const StrutModel& s : leg.struts) EXPECT_FALSE(s.actuator.friction.asymmetric);
  const LanderModel m =
      parse_lander(with_main_retraction("{coulomb: 9.5, static_force: 30.25, stribeck_velocity: 0.004, viscous: 80.0}"), "asym.yaml");
  const FrictionModel& f = m.legs[0].struts[0].actuator.friction;
  ASSERT_TRUE(f.asymmetric);
  EXPECT_EQ(f.coulomb, 15.0);  // extension unchanged
  EXPECT_EQ(f.viscous, 150.0);
  EXPECT_EQ(f.retraction.coulomb, 9.5);
  EXPECT_EQ(f.retraction.static_force, 30.25);
  EXPECT_EQ(f.retraction.stribeck_velocity, 0.004);
  EXPECT_EQ(f.retraction.viscous, 80.0);
  EXPECT_FALSE(m.legs[0].struts[1].actuator.friction.asymmetric);
  // Retraction (v < 0) uses the retraction values, extension the others (exact form).
  Smoothing exact;
  exact.enabled = false;
  const double v = -0.003;  // inside the retraction Stribeck range
  const double expected = -(9.5 + (30.25 - 9.5) * std::exp(-std::pow(v / 0.004, 2.0))) + 80.0 * v;
  EXPECT_NEAR(friction_force(f, v, 0.0, exact), expected, 1e-14 * std::abs(expected));
  EXPECT_EQ(friction_force(f, 2.0, 0.0, exact), friction_force(sym.legs[0].struts[0].actuator.friction, 2.0, 0.0, exact));
}

TEST(LanderFileErrors, RetractionFrictionIsStrict) {
  expect_error(with_main_retraction("{coulomb: 9.5, static_force: 5.0, stribeck_velocity: 0.004, viscous: 80.0}"),
               {"'legs.leg.main.actuator.friction.retraction.static_force'", "at least the retraction Coulomb force"});
  expect_error(with_main_retraction("{coulomb: 9.5, static_force: 30.0, viscous: 80.0}"),
               {"legs.leg.main.actuator.friction.retraction", "stribeck_velocity"});
  expect_error(with_main_retraction("{coulomb: 9.5, static_force: 30.0, stribeck_velocity: 0.004, viscous: 80.0, stribeck_exponent: 2.0}"),
               {"legs.leg.main.actuator.friction.retraction", "stribeck_exponent"});
  expect_error(with_main_retraction("{coulomb: -1.0, static_force: 30.0, stribeck_velocity: 0.004, viscous: 80.0}"),
               {"'legs.leg.main.actuator.friction.retraction.coulomb'", "out of range"});
}
