#include "landergait/fitting/friction_data.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "landergait/energy/energy_model.hpp"

namespace landergait::fitting {

namespace {

enum Column { kMotion, kTime, kLeg, kActuator, kStroke, kVelocity, kForce, kCurrent, kModelForce, kTransverse, kColumnCount };
const char* const kNames[kColumnCount] = {"motion", "time", "leg", "actuator", "stroke", "stroke_velocity",
                                          "force", "current", "model_force", "transverse_force"};

std::string strip(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(strip(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

class RowError {
 public:
  RowError(const std::string& source, std::size_t line) : where_(source + ":" + std::to_string(line)) {}
  [[noreturn]] void fail(int column, const std::string& name, const std::string& what) const {
    throw InputError(where_ + ": column " + std::to_string(column + 1) + " (" + name + "): " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + ": " + what); }

 private:
  std::string where_;
};

}  // namespace

std::vector<std::string> FrictionData::motions() const {
  std::vector<std::string> out;
  for (const FrictionSample& s : samples)
    if (out.empty() || (out.back() != s.motion && std::find(out.begin(), out.end(), s.motion) == out.end()))
      out.push_back(s.motion);
  return out;
}

std::optional<double> force_from_current(const DriveModel& d, double current, double velocity) {
  const double k = d.lead / (2.0 * M_PI * d.gear_ratio);  // m per motor radian
  const double omega = velocity / k;
  // The exact dead band of the energy model (no width: smoothing off).
  if (d.holding_brake && brake_release(velocity, d.brake_speed, 1.0, false).released == 0.0) return std::nullopt;
  const double sgn = omega > 0.0 ? 1.0 : (omega < 0.0 ? -1.0 : 0.0);
  const double torque = d.torque_constant * (current - d.no_load_current * sgn);
  // Motoring (torque and speed agree): F k / eta_f = torque; back-driven: F k eta_b = torque.
  if (torque * omega >= 0.0) return torque * d.efficiency_forward / k;
  if (d.efficiency_backward <= 0.0) return std::nullopt;
  return torque / (k * d.efficiency_backward);
}

FrictionData parse_friction_csv(std::istream& in, const std::string& source, const LanderModel& lander) {
  FrictionData data;
  data.source = source;
  std::string line;
  std::size_t line_no = 0;
  std::array<int, kColumnCount> index;
  index.fill(-1);
  std::size_t columns = 0;
  // Header: the first line that is neither empty nor a comment.
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = strip(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    columns = cells.size();
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string name = strip(cells[c].substr(0, cells[c].find('[')));  // units allowed: time[s]
      int k = 0;
      while (k < kColumnCount && name != kNames[k]) ++k;
      RowError err(source, line_no);
      if (k == kColumnCount)
        err.fail(static_cast<int>(c), name, "unknown column; expected motion, time, leg, actuator, stroke, stroke_velocity, force or current, model_force, transverse_force");
      if (index[static_cast<std::size_t>(k)] >= 0) err.fail(static_cast<int>(c), name, "column given twice");
      index[static_cast<std::size_t>(k)] = static_cast<int>(c);
    }
    break;
  }
  if (columns == 0) throw InputError(source + ": no header line (expected time,leg,actuator,stroke,stroke_velocity,force,...)");
  for (int k : {kTime, kLeg, kActuator, kStroke, kVelocity})
    if (index[static_cast<std::size_t>(k)] < 0)
      throw InputError(source + ":" + std::to_string(line_no) + ": missing column '" + kNames[k] + "'");
  const bool has_force = index[kForce] >= 0, has_current = index[kCurrent] >= 0;
  if (has_force == has_current)
    throw InputError(source + ":" + std::to_string(line_no) + ": give exactly one of the columns 'force' and 'current'");
  data.from_current = has_current;
  data.has_model_force = index[kModelForce] >= 0;
  data.has_transverse_force = index[kTransverse] >= 0;

  // The last time of each series (motion, leg, actuator): times increase strictly within one.
  std::map<std::tuple<std::string, int, int>, double> last_time;
  const auto legs = static_cast<int>(lander.legs.size());
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = strip(line);
    if (t.empty() || t[0] == '#') continue;
    const RowError err(source, line_no);
    const std::vector<std::string> cells = split(t);
    if (cells.size() != columns)
      err.fail("has " + std::to_string(cells.size()) + " fields, the header has " + std::to_string(columns));
    auto number = [&](int k) {
      const int c = index[static_cast<std::size_t>(k)];
      const std::string& cell = cells[static_cast<std::size_t>(c)];
      if (cell.empty()) err.fail(c, kNames[k], "empty field");
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size() || errno == ERANGE) err.fail(c, kNames[k], "'" + cell + "' is not a number");
      if (!std::isfinite(v)) err.fail(c, kNames[k], "'" + cell + "' is not finite");
      return v;
    };
    auto integer = [&](int k, int lo, int hi, const std::string& what) {
      const double v = number(k);
      if (v != std::floor(v) || v < lo || v > hi)
        err.fail(index[static_cast<std::size_t>(k)], kNames[k], "unknown " + what + " '" + cells[static_cast<std::size_t>(index[static_cast<std::size_t>(k)])] +
                                                                    "': expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
      return static_cast<int>(v);
    };
    FrictionSample s;
    s.line = line_no;
    if (index[kMotion] >= 0) {
      s.motion = cells[static_cast<std::size_t>(index[kMotion])];
      if (s.motion.empty()) err.fail(index[kMotion], "motion", "empty motion name");
    } else {
      s.motion = "data";
    }
    s.time = number(kTime);
    s.leg = integer(kLeg, 1, legs, "leg");
    s.actuator = integer(kActuator, 1, 3, "actuator");
    s.stroke = number(kStroke);
    s.velocity = number(kVelocity);
    if (has_force) {
      s.force = number(kForce);
    } else {
      const double current = number(kCurrent);
      const DriveModel& drive = lander.legs[static_cast<std::size_t>(s.leg - 1)].struts[static_cast<std::size_t>(s.actuator - 1)].actuator.drive;
      const std::optional<double> f = force_from_current(drive, current, s.velocity);
      if (!f)
        err.fail(index[kCurrent], "current", "the current does not determine the force here (a holding brake at rest, or a back-driven motor with zero backward efficiency)");
      s.force = *f;
    }
    if (data.has_model_force) s.model_force = number(kModelForce);
    if (data.has_transverse_force) {
      s.transverse_force = number(kTransverse);
      if (s.transverse_force < 0.0) err.fail(index[kTransverse], "transverse_force", "a magnitude, must not be negative");
    }
    const auto key = std::make_tuple(s.motion, s.leg, s.actuator);
    const auto it = last_time.find(key);
    if (it != last_time.end() && !(s.time > it->second))
      err.fail(index[kTime], "time", "times must increase strictly within motion '" + s.motion + "', leg " + std::to_string(s.leg) +
                                         ", actuator " + std::to_string(s.actuator) + " (" + format_number(s.time) + " s after " + format_number(it->second) + " s)");
    last_time[key] = s.time;
    data.samples.push_back(std::move(s));
  }
  if (data.samples.empty()) throw InputError(source + ": no data rows after the header");
  return data;
}

FrictionData read_friction_csv(const std::string& path, const LanderModel& lander) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return parse_friction_csv(in, path, lander);
}

void write_friction_csv(std::ostream& out, const FrictionData& data) {
  out << "motion,time[s],leg,actuator,stroke[m],stroke_velocity[m/s],force[N],model_force[N],transverse_force[N]\n";
  char buf[512];
  for (const FrictionSample& s : data.samples) {
    std::snprintf(buf, sizeof buf, ",%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.time, s.leg, s.actuator, s.stroke,
                  s.velocity, s.force, s.model_force, s.transverse_force);
    out << s.motion << buf;
  }
}

std::string friction_flow_map(const FrictionModel& m) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "{coulomb: %.17g, static_force: %.17g, stribeck_velocity: %.17g, stribeck_exponent: %.17g, viscous: %.17g, load_coefficient: %.17g}",
                m.coulomb, m.static_force, m.stribeck_velocity, m.stribeck_exponent, m.viscous, m.load_coefficient);
  std::string out = buf;
  if (m.asymmetric) {  // the retraction block, inside the map (docs/lander-file.md)
    std::snprintf(buf, sizeof buf, ", retraction: {coulomb: %.17g, static_force: %.17g, stribeck_velocity: %.17g, viscous: %.17g}}",
                  m.retraction.coulomb, m.retraction.static_force, m.retraction.stribeck_velocity, m.retraction.viscous);
    out.pop_back();
    out += buf;
  }
  return out;
}

FrictionTruth read_friction_truth(const std::string& path) {
  YamlReader r = YamlReader::from_file(path);
  FrictionTruth truth;
  for (std::size_t j = 0; j < 3; ++j) {
    const std::string key = "actuator_" + std::to_string(j + 1);
    if (!r.has(key)) continue;
    YamlReader f = r.child(key);
    FrictionModel m;
    m.coulomb = f.number("coulomb");
    m.static_force = f.number("static_force");
    m.stribeck_velocity = f.number("stribeck_velocity");
    m.stribeck_exponent = f.number("stribeck_exponent");
    m.viscous = f.number("viscous");
    m.load_coefficient = f.number("load_coefficient");
    if (f.has("retraction")) {
      YamlReader rf = f.child("retraction");
      m.asymmetric = true;
      m.retraction.coulomb = rf.number("coulomb");
      m.retraction.static_force = rf.number("static_force");
      m.retraction.stribeck_velocity = rf.number("stribeck_velocity");
      m.retraction.viscous = rf.number("viscous");
      rf.reject_unknown_keys();
    }
    f.reject_unknown_keys();
    truth[j] = m;
  }
  r.reject_unknown_keys();
  return truth;
}

void write_friction_truth(std::ostream& out, const FrictionTruth& truth) {
  out << "# True friction of the rig (docs/friction-fit.md): actuator 1 main, 2 aux left, 3 aux right.\n";
  for (std::size_t j = 0; j < 3; ++j)
    if (truth[j]) out << "actuator_" << j + 1 << ": " << friction_flow_map(*truth[j]) << "\n";
}

}  // namespace landergait::fitting
