#include "landergait/lander_io.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <sstream>

#include "landergait/leg_kinematics.hpp"
#include "landergait/leg_limits.hpp"
#include "landergait/yaml_reader.hpp"
#include "landergait/format.hpp"

namespace landergait {

extern const char* const kReferenceLanderYaml;  // generated from data/reference_lander.yaml

namespace {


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
  b.mass = r.number("mass");
  if (b.mass < 0.0) r.fail_at("mass", "negative mass " + format_number(b.mass) + " kg");
  b.com = r.vec3("com");
  YamlReader in = r.child("inertia");
  if (in.is_sequence() && in.size() == 3 && in.at(0).is_scalar()) {
    b.inertia = in.as_vec3().asDiagonal();  // principal moments along the frame axes
  } else {
    b.inertia = in.as_mat3();
  }
  if (b.mass == 0.0 && !b.inertia.isZero(0.0)) r.fail_at("inertia", "a massless body must have zero inertia");
  check_inertia(r, "inertia", b.mass, b.inertia);
  r.reject_unknown_keys();
  return b;
}

std::array<double, 2> read_interval(YamlReader& r, const std::string& key, const std::string& what) {
  const std::vector<double> v = r.numbers(key);
  if (v.size() != 2) r.fail_at(key, "expected [min, max]");
  if (!(v[0] < v[1])) r.fail_at(key, what + " min " + format_number(v[0]) + " must be below max " + format_number(v[1]));
  return {v[0], v[1]};
}

void check_rotation(YamlReader& r, const std::string& key, const Mat3& R) {
  const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-9) r.fail_at(key, "rotation is not orthonormal (|R^T R - I| = " + format_number(err) + ")");
  if (R.determinant() < 0.0) r.fail_at(key, "rotation has determinant -1 (a reflection, not a rotation)");
}

/// Mount frame of a leg at azimuth psi with the seed's tilt theta0:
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
    h.position = r.vec3("position");
    h.rotation = r.mat3("rotation");
    check_rotation(r, "rotation", h.rotation);
  }
  h.first_angle_limits = read_interval(r, "first_angle_limits", "angle");
  h.second_angle_limits = read_interval(r, "second_angle_limits", "angle");
  for (double lim : {h.second_angle_limits[0], h.second_angle_limits[1]})
    if (std::abs(lim) >= M_PI / 2) r.fail_at("second_angle_limits", "must lie inside (-pi/2, pi/2): the Hooke joint locks at +-pi/2");
  h.force_offset = r.number_or("force_offset", 0.0);
  h.cross = read_inertia(r.child("cross"));
  r.reject_unknown_keys();
}

void check_range(YamlReader& r, const std::string& key, double v, double lo, double hi, bool lo_open, const std::string& unit) {
  const bool below = lo_open ? !(v > lo) : !(v >= lo);
  if (below || !(v <= hi)) {
    r.fail_at(key, format_number(v) + (unit.empty() ? "" : " " + unit) + " is out of range: must lie in " + (lo_open ? "(" : "[") + format_number(lo) +
                       ", " + (std::isinf(hi) ? std::string("inf)") : format_number(hi) + "]"));
  }
}

ActuatorModel read_actuator(YamlReader r) {
  const double inf = std::numeric_limits<double>::infinity();
  ActuatorModel a;
  {
    YamlReader f = r.child("friction");
    FrictionModel& m = a.friction;
    m.coulomb = f.number("coulomb");
    check_range(f, "coulomb", m.coulomb, 0.0, inf, false, "N");
    m.static_force = f.number("static_force");
    check_range(f, "static_force", m.static_force, m.coulomb, inf, false, "N (at least the Coulomb force)");
    m.stribeck_velocity = f.number("stribeck_velocity");
    check_range(f, "stribeck_velocity", m.stribeck_velocity, 0.0, inf, true, "m/s");
    m.stribeck_exponent = f.number("stribeck_exponent");
    check_range(f, "stribeck_exponent", m.stribeck_exponent, 0.0, 10.0, true, "");
    m.viscous = f.number("viscous");
    check_range(f, "viscous", m.viscous, 0.0, inf, false, "N s/m");
    m.load_coefficient = f.number("load_coefficient");
    check_range(f, "load_coefficient", m.load_coefficient, 0.0, 1.0, false, "");
    if (f.has("retraction")) {
      // Optional: the values for v < 0 when they differ from extension's (docs/lander-file.md).
      YamlReader rf = f.child("retraction");
      FrictionSide<double>& s = m.retraction;
      m.asymmetric = true;
      s.coulomb = rf.number("coulomb");
      check_range(rf, "coulomb", s.coulomb, 0.0, inf, false, "N");
      s.static_force = rf.number("static_force");
      check_range(rf, "static_force", s.static_force, s.coulomb, inf, false, "N (at least the retraction Coulomb force)");
      s.stribeck_velocity = rf.number("stribeck_velocity");
      check_range(rf, "stribeck_velocity", s.stribeck_velocity, 0.0, inf, true, "m/s");
      s.viscous = rf.number("viscous");
      check_range(rf, "viscous", s.viscous, 0.0, inf, false, "N s/m");
      rf.reject_unknown_keys();
    }
    f.reject_unknown_keys();
  }
  {
    YamlReader d = r.child("drive");
    DriveModel& m = a.drive;
    m.lead = d.number("lead");
    check_range(d, "lead", m.lead, 0.0, inf, true, "m");
    m.gear_ratio = d.number("gear_ratio");
    check_range(d, "gear_ratio", m.gear_ratio, 0.0, inf, true, "");
    m.efficiency_forward = d.number("efficiency_forward");
    check_range(d, "efficiency_forward", m.efficiency_forward, 0.0, 1.0, true, "");
    m.efficiency_backward = d.number("efficiency_backward");
    check_range(d, "efficiency_backward", m.efficiency_backward, 0.0, 1.0, false, "");
    m.torque_constant = d.number("torque_constant");
    check_range(d, "torque_constant", m.torque_constant, 0.0, inf, true, "N m/A");
    m.resistance = d.number("resistance");
    check_range(d, "resistance", m.resistance, 0.0, inf, false, "ohm");
    m.no_load_current = d.number("no_load_current");
    check_range(d, "no_load_current", m.no_load_current, 0.0, inf, false, "A");
    m.holding_brake = d.flag_or("holding_brake", false);
    m.brake_speed = d.number_or("brake_speed", m.brake_speed);
    check_range(d, "brake_speed", m.brake_speed, 0.0, inf, true, "m/s");
    m.regeneration_efficiency = d.number("regeneration_efficiency");
    check_range(d, "regeneration_efficiency", m.regeneration_efficiency, 0.0, 1.0, false, "");
    d.reject_unknown_keys();
  }
  r.reject_unknown_keys();
  return a;
}

void read_strut(YamlReader r, LegModel& leg, std::size_t j) {
  StrutModel& s = leg.struts[j];
  s.fixed_length = r.number("fixed_length");
  if (!(s.fixed_length > 0.0)) r.fail_at("fixed_length", "must be positive, got " + format_number(s.fixed_length) + " m");
  s.stroke_limits = read_interval(r, "stroke", "stroke");
  if (s.fixed_length + s.stroke_limits[0] <= 0.0) r.fail_at("stroke", "minimum strut length B + b_min must be positive");
  s.force_limit = r.number("force_limit");
  if (!(s.force_limit > 0.0)) r.fail_at("force_limit", "must be positive, got " + format_number(s.force_limit) + " N");
  s.power_limit = r.number("power_limit");
  if (!(s.power_limit > 0.0)) r.fail_at("power_limit", "must be positive, got " + format_number(s.power_limit) + " W");
  s.fixed_part = read_inertia(r.child("fixed_part"));
  s.sliding_part = read_inertia(r.child("sliding_part"));
  s.actuator = read_actuator(r.child("actuator"));
  read_hooke(r.child("hooke"), leg.hooke[j], j == 0);
  if (j > 0) leg.ball_in_o3[j - 1] = r.vec3("ball");
  r.reject_unknown_keys();
}

void read_leg_geometry(YamlReader r, LegModel& leg) {
  leg.home_foot = r.vec3("home_foot");
  read_strut(r.child("main"), leg, kMain);
  read_strut(r.child("aux_left"), leg, kAuxLeft);
  read_strut(r.child("aux_right"), leg, kAuxRight);
  r.reject_unknown_keys();
}

void check_home_pose(const LanderModel& m, std::size_t i) {
  const LegModel& leg = m.legs[i];
  FootSample<double> f;
  f.position = leg.home_foot;
  LegKinematics<double> k;
  solve_leg_kinematics(leg, f, k);
  std::vector<LimitViolation> v;
  check_leg_limits(leg, m.limits, k, static_cast<int>(i), 0.0, v);
  if (!v.empty()) {
    throw InputError(m.source + ": 'legs' (" + leg.name + ".home_foot): unreachable home pose: " + v.front().describe());
  }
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
    }
  }
  m.frame_tilt = r.number("frame_tilt");
  if (std::abs(m.frame_tilt) >= M_PI / 2) r.fail_at("frame_tilt", "must lie inside (-pi/2, pi/2) rad");
  if (r.has("limits")) {
    YamlReader l = r.child("limits");
    m.limits.max_condition_number = l.number_or("max_condition_number", m.limits.max_condition_number);
    m.limits.min_hooke_cos = l.number_or("min_hooke_cos", m.limits.min_hooke_cos);
    if (!(m.limits.max_condition_number > 1.0)) l.fail_at("max_condition_number", "must exceed 1");
    if (!(m.limits.min_hooke_cos > 0.0 && m.limits.min_hooke_cos < 1.0)) l.fail_at("min_hooke_cos", "must lie in (0, 1)");
    l.reject_unknown_keys();
  }
  {
    YamlReader b = r.child("body");
    m.body.top_half_width = b.number("top_half_width");
    m.body.bottom_half_width = b.number("bottom_half_width");
    m.body.height = b.number("height");
    for (const char* k : {"top_half_width", "bottom_half_width", "height"})
      if (!(b.number(k) > 0.0)) b.fail_at(k, "must be positive");
    m.body.inertia = read_inertia(b.child("mass_properties"));
    b.reject_unknown_keys();
  }
  {
    YamlReader legs = r.child("legs");
    const std::string placement = legs.text("placement");
    if (placement == "symmetric") {
      const double azimuth = legs.number("first_azimuth");
      const Vec3 mount = legs.vec3("mount_position");
      std::array<std::string, 4> names{{"leg1", "leg2", "leg3", "leg4"}};
      if (legs.has("names")) {
        YamlReader n = legs.child("names");
        if (!n.is_sequence() || n.size() != 4) n.fail("expected a list of 4 names");
        for (std::size_t i = 0; i < 4; ++i) names[i] = n.at(i).as_text();
      }
      for (std::size_t i = 0; i < 4; ++i) {
        LegModel& leg = m.legs[i];
        if (i == 0) {
          read_leg_geometry(legs.child("leg"), leg);
        } else {
          leg = m.legs[0];
        }
        const double turn = M_PI / 2 * static_cast<double>(i);
        leg.name = names[i];
        leg.mount_position = rot_z(turn) * mount;
        leg.mount_rotation = mount_rotation(azimuth + turn, m.frame_tilt);
      }
    } else if (placement == "individual") {
      YamlReader list = legs.child("list");
      if (!list.is_sequence() || list.size() != 4) list.fail("expected a list of exactly 4 legs");
      for (std::size_t i = 0; i < 4; ++i) {
        YamlReader l = list.at(i);
        LegModel& leg = m.legs[i];
        leg.name = l.text("name");
        YamlReader mount = l.child("mount");
        leg.mount_position = mount.vec3("position");
        if (mount.has("azimuth") == mount.has("rotation")) mount.fail("give exactly one of 'azimuth' (rad) or 'rotation'");
        if (mount.has("azimuth")) {
          leg.mount_rotation = mount_rotation(mount.number("azimuth"), m.frame_tilt);
        } else {
          leg.mount_rotation = mount.mat3("rotation");
          check_rotation(mount, "rotation", leg.mount_rotation);
        }
        mount.reject_unknown_keys();
        read_leg_geometry(l.child("leg"), leg);
        l.reject_unknown_keys();
      }
    } else {
      legs.fail_at("placement", "expected 'symmetric' or 'individual', got '" + placement + "'");
    }
    legs.reject_unknown_keys();
  }
  r.reject_unknown_keys();
  validate_lander(m);
  return m;
}

void validate_lander(const LanderModel& m) {
  for (std::size_t i = 0; i < 4; ++i) check_home_pose(m, i);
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
