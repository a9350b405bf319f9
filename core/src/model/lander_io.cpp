#include "landergait/model/lander_io.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>

#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "landergait/common/format.hpp"

namespace landergait {

extern const char* const kReferenceLanderYaml;  // generated from data/reference_lander.yaml

namespace {

// Physically meaningful ranges (docs/lander-file.md, "Ranges"): wide enough
// for any walking lander from a toy to a crewed one, narrow enough that a
// mistyped exponent (1e300) is an error here and not a NaN in a result.
constexpr double kMaxLength = 100.0;         // m: lengths, positions, strokes
constexpr double kMaxMass = 1e5;             // kg
constexpr double kMaxInertia = 1e7;          // kg m^2, any tensor entry
constexpr double kMaxForce = 1e7;            // N: force limits, friction forces
constexpr double kMaxPower = 1e7;            // W
constexpr double kMaxSpeed = 100.0;          // m/s: Stribeck and brake speeds
constexpr double kMaxGravity = 100.0;        // m/s^2, any component
constexpr double kMaxAngle = 2.0 * M_PI;     // rad: azimuths, angle limits

void check_inertia(YamlReader& r, const std::string& key, double mass, const Mat3& I) {
  const double scale = std::max(1e-300, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) r.fail_at(key, "inertia tensor is not symmetric");
  if (mass == 0.0 && I.isZero(0.0)) return;  // an ideal massless body
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 ev = es.eigenvalues();  // ascending
  if (!(ev(0) > 0.0)) r.fail_at(key, "inertia tensor is not positive definite (smallest principal moment " + format_number(ev(0)) + " kg m^2)");
  if (ev(0) + ev(1) < ev(2) * (1.0 - 1e-12))
    r.fail_at(key, "principal moments " + format_number(ev(0)) + ", " + format_number(ev(1)) + ", " + format_number(ev(2)) +
                       " kg m^2 violate the triangle inequality (I1 + I2 >= I3)");
}

RigidBodyInertia read_inertia(YamlReader r) {
  RigidBodyInertia b;
  b.mass = r.number_in("mass", 0.0, kMaxMass, "kg");
  b.com = r.vec3_within("com", kMaxLength, "m");
  YamlReader in = r.child("inertia");
  if (in.is_sequence() && in.size() == 3 && in.at(0).is_scalar()) {
    b.inertia = in.as_vec3().asDiagonal();  // principal moments along the frame axes
  } else {
    b.inertia = in.as_mat3();
  }
  if (b.inertia.cwiseAbs().maxCoeff() > kMaxInertia)
    r.fail_at("inertia", "entry " + format_number(b.inertia.cwiseAbs().maxCoeff()) + " kg m^2 is out of range: entries must lie in [-" +
                             format_number(kMaxInertia) + ", " + format_number(kMaxInertia) + "]");
  if (b.mass == 0.0 && !b.inertia.isZero(0.0)) r.fail_at("inertia", "a massless body must have zero inertia");
  check_inertia(r, "inertia", b.mass, b.inertia);
  r.reject_unknown_keys();
  return b;
}

std::array<double, 2> read_interval(YamlReader& r, const std::string& key, const std::string& what, double bound,
                                    const std::string& unit) {
  const std::vector<double> v = r.numbers(key);
  if (v.size() != 2) r.fail_at(key, "expected [min, max]");
  for (double x : v) r.check_range(key, x, -bound, bound, unit);
  if (!(v[0] < v[1])) r.fail_at(key, what + " min " + format_number(v[0]) + " must be below max " + format_number(v[1]));
  return {v[0], v[1]};
}

void check_rotation(YamlReader& r, const std::string& key, const Mat3& R) {
  const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-9) r.fail_at(key, "rotation is not orthonormal (|R^T R - I| = " + format_number(err) + ")");
  if (R.determinant() < 0.0) r.fail_at(key, "rotation has determinant -1 (a reflection, not a rotation)");
}

/// Mount frame of a leg at azimuth psi with the paper's tilt theta0:
/// X0 outward and theta0 below horizontal, Y0 up-tilted, Z0 horizontal.
Mat3 mount_rotation(double azimuth, double tilt) {
  Mat3 R0;
  R0.col(0) = Vec3(std::cos(tilt), 0.0, -std::sin(tilt));
  R0.col(1) = Vec3(std::sin(tilt), 0.0, std::cos(tilt));
  R0.col(2) = Vec3(0.0, -1.0, 0.0);
  return rot_z(azimuth) * R0;
}

void read_hooke(YamlReader r, HookeJointModel& h, bool is_main) {
  if (!is_main) {
    h.position = r.vec3_within("position", kMaxLength, "m");
    h.rotation = r.mat3("rotation");
    check_rotation(r, "rotation", h.rotation);
  }
  h.first_angle_limits = read_interval(r, "first_angle_limits", "angle", kMaxAngle, "rad");
  h.second_angle_limits = read_interval(r, "second_angle_limits", "angle", kMaxAngle, "rad");
  for (double lim : {h.second_angle_limits[0], h.second_angle_limits[1]})
    if (std::abs(lim) >= M_PI / 2) r.fail_at("second_angle_limits", "must lie inside (-pi/2, pi/2): the Hooke joint locks at +-pi/2");
  if (r.has("force_offset")) h.force_offset = r.number_in("force_offset", -kMaxLength, kMaxLength, "m");
  h.cross = read_inertia(r.child("cross"));
  r.reject_unknown_keys();
}

/// The friction values one direction of motion has (extension, or an
/// asymmetric joint's retraction), each checked as it is read.
void read_friction_side(YamlReader& f, double& coulomb, double& static_force, double& stribeck_velocity, double& viscous,
                        const std::string& coulomb_name) {
  coulomb = f.number("coulomb");
  f.check_range("coulomb", coulomb, 0.0, kMaxForce, "N");
  static_force = f.number("static_force");
  f.check_range("static_force", static_force, coulomb, kMaxForce, "N (at least " + coulomb_name + ")");
  stribeck_velocity = f.number("stribeck_velocity");
  f.check_range("stribeck_velocity", stribeck_velocity, 0.0, kMaxSpeed, "m/s", true);
  viscous = f.number("viscous");
  f.check_range("viscous", viscous, 0.0, 1e7, "N s/m");
}

ActuatorModel read_actuator(YamlReader r) {
  ActuatorModel a;
  {
    YamlReader f = r.child("friction");
    FrictionModel& m = a.friction;
    read_friction_side(f, m.coulomb, m.static_force, m.stribeck_velocity, m.viscous, "the Coulomb force");
    m.stribeck_exponent = f.number("stribeck_exponent");
    f.check_range("stribeck_exponent", m.stribeck_exponent, 0.0, 10.0, "", true);
    m.load_coefficient = f.number("load_coefficient");
    f.check_range("load_coefficient", m.load_coefficient, 0.0, 1.0, "");
    if (f.has("retraction")) {
      // Optional: the values for v < 0 when they differ from extension's (docs/lander-file.md).
      YamlReader rf = f.child("retraction");
      FrictionSide<double>& s = m.retraction;
      m.asymmetric = true;
      read_friction_side(rf, s.coulomb, s.static_force, s.stribeck_velocity, s.viscous, "the retraction Coulomb force");
      rf.reject_unknown_keys();
    }
    f.reject_unknown_keys();
  }
  {
    YamlReader d = r.child("drive");
    DriveModel& m = a.drive;
    m.lead = d.number("lead");
    d.check_range("lead", m.lead, 0.0, 1.0, "m", true);
    m.gear_ratio = d.number("gear_ratio");
    d.check_range("gear_ratio", m.gear_ratio, 0.0, 1e4, "", true);
    m.efficiency_forward = d.number("efficiency_forward");
    d.check_range("efficiency_forward", m.efficiency_forward, 0.0, 1.0, "", true);
    m.efficiency_backward = d.number("efficiency_backward");
    d.check_range("efficiency_backward", m.efficiency_backward, 0.0, 1.0, "");
    m.torque_constant = d.number("torque_constant");
    d.check_range("torque_constant", m.torque_constant, 0.0, 100.0, "N m/A", true);
    m.resistance = d.number("resistance");
    d.check_range("resistance", m.resistance, 0.0, 1e4, "ohm");
    m.no_load_current = d.number("no_load_current");
    d.check_range("no_load_current", m.no_load_current, 0.0, 1e3, "A");
    m.holding_brake = d.flag_or("holding_brake", false);
    m.brake_speed = d.number_or("brake_speed", m.brake_speed);
    d.check_range("brake_speed", m.brake_speed, 0.0, kMaxSpeed, "m/s", true);
    m.regeneration_efficiency = d.number("regeneration_efficiency");
    d.check_range("regeneration_efficiency", m.regeneration_efficiency, 0.0, 1.0, "");
    d.reject_unknown_keys();
  }
  r.reject_unknown_keys();
  return a;
}

void read_strut(YamlReader r, LegModel& leg, std::size_t j) {
  StrutModel& s = leg.struts[j];
  s.fixed_length = r.number_in("fixed_length", 0.0, kMaxLength, "m", true);
  s.stroke_limits = read_interval(r, "stroke", "stroke", kMaxLength, "m");
  if (s.fixed_length + s.stroke_limits[0] <= 0.0) r.fail_at("stroke", "minimum strut length B + b_min must be positive");
  s.force_limit = r.number_in("force_limit", 0.0, kMaxForce, "N", true);
  s.power_limit = r.number_in("power_limit", 0.0, kMaxPower, "W", true);
  s.fixed_part = read_inertia(r.child("fixed_part"));
  s.sliding_part = read_inertia(r.child("sliding_part"));
  s.actuator = read_actuator(r.child("actuator"));
  read_hooke(r.child("hooke"), leg.hooke[j], j == 0);
  if (j > 0) leg.ball_in_o3[j - 1] = r.vec3_within("ball", kMaxLength, "m");
  r.reject_unknown_keys();
}

void read_leg_geometry(YamlReader r, LegModel& leg) {
  leg.home_foot = r.vec3_within("home_foot", kMaxLength, "m");
  read_strut(r.child("main"), leg, kMain);
  read_strut(r.child("aux_left"), leg, kAuxLeft);
  read_strut(r.child("aux_right"), leg, kAuxRight);
  r.reject_unknown_keys();
}

/// The first limit the leg's home pose violates, or "".
std::string home_pose_problem(const LanderModel& m, std::size_t i) {
  const LegModel& leg = m.legs[i];
  FootSample<double> f;
  f.position = leg.home_foot;
  LegKinematics<double> k;
  solve_leg_kinematics(leg, f, k);
  std::vector<LimitViolation> v;
  check_leg_limits(leg, m.limits, k, LegNumber::from_index(static_cast<int>(i)), 0.0, v);
  for (const StrutState<double>& st : k.struts)
    if (v.empty() && !(std::isfinite(st.extension) && std::isfinite(st.angle_a) && std::isfinite(st.angle_b)))
      return "the joint coordinates are not finite there";
  return v.empty() ? std::string() : v.front().describe();
}

std::string home_pose_message(const LanderModel& m, std::size_t i, const std::string& problem) {
  return "unreachable home pose of leg " + m.legs[i].name + ": " + problem +
         " (the pose follows from home_foot and the leg's geometry: strut lengths and strokes, Hooke positions, ball points)";
}

}  // namespace

bool gravity_preset(const std::string& name, Vec3& g) {
  if (name == "moon") g = Vec3(0, 0, -1.62);
  else if (name == "mars") g = Vec3(0, 0, -3.71);
  else if (name == "earth") g = Vec3(0, 0, -9.81);
  else return false;
  return true;
}

LanderModel read_lander(YamlReader& r) {
  LanderModel m;
  m.source = r.file();
  m.name = r.text("name");
  {
    YamlReader g = r.child("gravity");
    if (g.is_scalar()) {
      if (!gravity_preset(g.as_text(), m.gravity_world))
        g.fail("unknown gravity preset '" + g.as_text() + "' (moon, mars, earth, or a vector [gx, gy, gz] in m/s^2)");
    } else {
      m.gravity_world = g.as_vec3();
      if (m.gravity_world.cwiseAbs().maxCoeff() > kMaxGravity)
        g.fail("component " + format_number(m.gravity_world.cwiseAbs().maxCoeff()) + " m/s^2 is out of range: components must lie in [-" +
               format_number(kMaxGravity) + ", " + format_number(kMaxGravity) + "]");
    }
  }
  m.frame_tilt = r.number("frame_tilt");
  if (std::abs(m.frame_tilt) >= M_PI / 2) r.fail_at("frame_tilt", "must lie inside (-pi/2, pi/2) rad");
  if (r.has("limits")) {
    YamlReader l = r.child("limits");
    m.limits.max_condition_number = l.number_or("max_condition_number", m.limits.max_condition_number);
    m.limits.min_hooke_cos = l.number_or("min_hooke_cos", m.limits.min_hooke_cos);
    l.check_range("max_condition_number", m.limits.max_condition_number, 1.0, 1e12, "", true);
    if (!(m.limits.min_hooke_cos > 0.0 && m.limits.min_hooke_cos < 1.0)) l.fail_at("min_hooke_cos", "must lie in (0, 1)");
    l.reject_unknown_keys();
  }
  {
    YamlReader b = r.child("body");
    m.body.top_half_width = b.number_in("top_half_width", 0.0, kMaxLength, "m", true);
    m.body.bottom_half_width = b.number_in("bottom_half_width", 0.0, kMaxLength, "m", true);
    m.body.height = b.number_in("height", 0.0, kMaxLength, "m", true);
    m.body.inertia = read_inertia(b.child("mass_properties"));
    b.reject_unknown_keys();
  }
  {
    YamlReader legs = r.child("legs");
    const std::string placement = legs.text("placement");
    if (placement == "symmetric") {
      const double azimuth = legs.number_in("first_azimuth", -kMaxAngle, kMaxAngle, "rad");
      const Vec3 mount = legs.vec3_within("mount_position", kMaxLength, "m");
      std::array<std::string, 4> names{{"leg1", "leg2", "leg3", "leg4"}};
      YamlReader leg_reader = legs.child("leg");
      if (legs.has("names")) {
        YamlReader n = legs.child("names");
        if (!n.is_sequence() || n.size() != 4) n.fail("expected a list of 4 names");
        for (std::size_t i = 0; i < 4; ++i) names[i] = n.at(i).as_text();
      }
      for (std::size_t i = 0; i < 4; ++i) {
        LegModel& leg = m.legs[i];
        if (i == 0) {
          read_leg_geometry(leg_reader, leg);
        } else {
          leg = m.legs[0];
        }
        const double turn = M_PI / 2 * static_cast<double>(i);
        leg.name = names[i];
        leg.mount_position = rot_z(turn) * mount;
        leg.mount_rotation = mount_rotation(azimuth + turn, m.frame_tilt);
        const std::string problem = home_pose_problem(m, i);
        if (!problem.empty()) leg_reader.fail(home_pose_message(m, i, problem));
      }
    } else if (placement == "individual") {
      YamlReader list = legs.child("list");
      if (!list.is_sequence() || list.size() != 4) list.fail("expected a list of exactly 4 legs");
      for (std::size_t i = 0; i < 4; ++i) {
        YamlReader l = list.at(i);
        LegModel& leg = m.legs[i];
        leg.name = l.text("name");
        YamlReader mount = l.child("mount");
        leg.mount_position = mount.vec3_within("position", kMaxLength, "m");
        if (mount.has("azimuth") == mount.has("rotation")) mount.fail("give exactly one of 'azimuth' (rad) or 'rotation'");
        if (mount.has("azimuth")) {
          leg.mount_rotation = mount_rotation(mount.number_in("azimuth", -kMaxAngle, kMaxAngle, "rad"), m.frame_tilt);
        } else {
          leg.mount_rotation = mount.mat3("rotation");
          check_rotation(mount, "rotation", leg.mount_rotation);
        }
        mount.reject_unknown_keys();
        YamlReader leg_reader = l.child("leg");
        read_leg_geometry(leg_reader, leg);
        l.reject_unknown_keys();
        const std::string problem = home_pose_problem(m, i);
        if (!problem.empty()) leg_reader.fail(home_pose_message(m, i, problem));
      }
    } else {
      legs.fail_at("placement", "expected 'symmetric' or 'individual', got '" + placement + "'");
    }
    legs.reject_unknown_keys();
  }
  r.reject_unknown_keys();
  return m;  // the home poses are checked above, where a message can name the leg's line
}

void validate_lander(const LanderModel& m) {
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string problem = home_pose_problem(m, i);
    if (!problem.empty()) throw InputError(m.source + ": 'legs': " + home_pose_message(m, i, problem));
  }
}

LanderModel load_lander(const std::string& path) {
  YamlReader r = YamlReader::from_file(path);
  return read_lander(r);
}

LanderModel parse_lander(const std::string& text, const std::string& source) {
  YamlReader r = YamlReader::from_string(text, source);
  return read_lander(r);
}

const std::string& default_lander_text() {
  static const std::string text(kReferenceLanderYaml);
  return text;
}

LanderModel default_lander() { return parse_lander(default_lander_text(), "<embedded reference_lander.yaml>"); }

}  // namespace landergait
