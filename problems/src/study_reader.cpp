// Reading study files: every key through YamlReader, so errors look like
// lander-file errors ("file:line: 'key.path': what") and unknown keys are
// rejected. The format: docs/studies.md.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include "landergait/energy_evaluator.hpp"
#include "landergait/input_error.hpp"
#include "landergait/lander_io.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/yaml_reader.hpp"
#include "landergait/format.hpp"

namespace landergait::problems {

namespace {

namespace fs = std::filesystem;

// Physically meaningful ranges (docs/studies.md, "Ranges"): a walking
// lander's step, not a mistyped exponent.
constexpr double kMaxDuration = 3600.0;  // s, one swing step
constexpr double kMaxDistance = 10.0;    // m: step length, heights, obstacle positions, margins
constexpr double kMaxGravity = 100.0;    // m/s^2
constexpr int kMaxSamples = 1000000;
constexpr int kMaxStarts = 100000;

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string where(const YamlReader& r) {
  const YAML::Mark m = r.node().Mark();
  return r.file() + (m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string()) + ": '" + r.path() + "'";
}

double positive(YamlReader& r, const std::string& key, double fallback, const std::string& unit,
                double most = std::numeric_limits<double>::max()) {
  const double v = r.number_or(key, fallback);
  if (!(v > 0.0)) r.fail_at(key, "must be positive, got " + format_number(v) + (unit.empty() ? "" : " " + unit));
  r.check_range(key, v, 0.0, most, unit, true);
  return v;
}

double non_negative(YamlReader& r, const std::string& key, double fallback, const std::string& unit,
                    double most = std::numeric_limits<double>::max()) {
  const double v = r.number_or(key, fallback);
  if (!(v >= 0.0)) r.fail_at(key, "must not be negative, got " + format_number(v) + (unit.empty() ? "" : " " + unit));
  r.check_range(key, v, 0.0, most, unit);
  return v;
}

/// Refuses a count whose memory would not fit: the message says how much it needs.
void check_memory(YamlReader& r, const std::string& key, double count, double bytes_each, const std::string& what) {
  const double pages = static_cast<double>(::sysconf(_SC_PHYS_PAGES)), page = static_cast<double>(::sysconf(_SC_PAGESIZE));
  const double budget = pages > 0 && page > 0 ? 0.5 * pages * page : 4e9;  // half the machine's memory
  const double need = count * bytes_each;
  if (need > budget)
    r.fail_at(key, format_number(count) + " " + what + " would need about " + format_bytes(need) + " of memory (" +
                       format_bytes(bytes_each) + " each); the limit is half this machine's memory, " + format_bytes(budget));
}

int int_at_least(YamlReader& r, const std::string& key, int fallback, int lowest) {
  const int v = r.integer_or(key, fallback);
  if (v < lowest) r.fail_at(key, "must be at least " + std::to_string(lowest) + ", got " + std::to_string(v));
  return v;
}

/// A key that must hold a list: null, a scalar or an empty list are errors.
/// `what` names one element, e.g. "value (m)".
YamlReader list(YamlReader& r, const std::string& key, const std::string& what) {
  if (r.has(key) && r.node()[key].IsNull()) r.fail_at(key, "empty: give a list with at least one " + what);
  YamlReader c = r.child(key);
  if (!c.is_sequence()) c.fail("expected a list, each element a " + what);
  if (c.size() == 0) c.fail("empty list: give at least one " + what);
  return c;
}

// ---- lander -----------------------------------------------------------------

void read_lander_entry(YamlReader& r, const std::string& base_dir, Study& s) {
  if (!r.has("lander")) {
    s.lander = default_lander();
    s.lander_source = "embedded";
    return;
  }
  YamlReader l = r.child("lander");
  if (l.is_map()) {
    s.lander = read_lander(l);  // errors name 'lander.<key>' in the study file
    s.lander_source = "inline";
    return;
  }
  if (!l.is_scalar()) l.fail("expected 'embedded', a lander file path (relative to the study file) or a lander map");
  const std::string name = l.as_text();
  if (name == "embedded") {
    s.lander = default_lander();
    s.lander_source = "embedded";
    return;
  }
  fs::path p(name);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) l.fail("lander file '" + name + "' not found (looked for " + p.string() + ")");
  s.lander = load_lander(p.string());  // errors name the lander file, line and key
  s.lander_source = p.string();
}

// ---- problem ----------------------------------------------------------------

Obstacle read_obstacle(YamlReader o) {
  if (!o.is_map() || o.size() != 1) o.fail("expected one of {box: [x_start, x_end, height]} or {profile: {x: [...], h: [...]}}");
  try {
    if (o.has("box")) {
      const std::vector<double> b = o.numbers("box");
      if (b.size() != 3) o.fail_at("box", "expected [x_start, x_end, height] (m), got " + std::to_string(b.size()) + " numbers");
      if (!(b[1] > b[0])) o.fail_at("box", "x_end " + format_number(b[1]) + " m must exceed x_start " + format_number(b[0]) + " m");
      if (!(b[2] > 0.0)) o.fail_at("box", "height must be positive, got " + format_number(b[2]) + " m");
      for (double v : b) o.check_range("box", v, -kMaxDistance, kMaxDistance, "m");
      o.reject_unknown_keys();
      return Obstacle::box(b[0], b[1], b[2]);
    }
    if (o.has("profile")) {
      YamlReader p = o.child("profile");
      if (!p.is_map()) p.fail("expected {x: [...], h: [...]} (m)");
      const std::vector<double> x = p.numbers("x"), h = p.numbers("h");
      if (x.size() < 2) p.fail_at("x", "need at least 2 points, got " + std::to_string(x.size()));
      if (h.size() != x.size())
        p.fail_at("h", "has " + std::to_string(h.size()) + " heights for " + std::to_string(x.size()) + " x values");
      for (std::size_t i = 1; i < x.size(); ++i)
        if (!(x[i] > x[i - 1]))
          p.fail_at("x", "must increase strictly: x[" + std::to_string(i) + "] = " + format_number(x[i]) + " m after " + format_number(x[i - 1]) + " m");
      for (std::size_t i = 0; i < h.size(); ++i)
        if (h[i] < 0.0) p.fail_at("h", "h[" + std::to_string(i) + "] = " + format_number(h[i]) + " m is below the ground (0)");
      for (std::size_t i = 0; i < x.size(); ++i) {
        p.check_range("x", x[i], -kMaxDistance, kMaxDistance, "m");
        p.check_range("h", h[i], 0.0, kMaxDistance, "m");
      }
      p.reject_unknown_keys();
      o.reject_unknown_keys();
      return Obstacle::profile(x, h);
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(o.file(), 0) == 0) throw;  // already located
    o.fail(what);
  }
  const std::string key = o.node().begin()->first.as<std::string>();
  o.fail("unknown obstacle kind '" + key + "' (box or profile)");
}

std::vector<FootViaPoint<double>> read_start(YamlReader& p) {
  YamlReader l = list(p, "start", "via point {time: s, forward: m, height: m}");
  std::vector<FootViaPoint<double>> v;
  for (std::size_t i = 0; i < l.size(); ++i) {
    YamlReader e = l.at(i);
    if (!e.is_map()) e.fail("expected {time: s, forward: m, height: m}");
    // The problem keeps the via points in the step's vertical plane: a
    // lateral start value would be dropped by the first candidate.
    if (e.has("lateral"))
      e.fail_at("lateral", "not supported: the swing problem's via points lie in the step's vertical plane (lateral 0); remove the key");
    FootViaPoint<double> q;
    q.time = e.number_in("time", 0.0, kMaxDuration, "s");
    q.forward = e.number_in("forward", -kMaxDistance, kMaxDistance, "m");
    q.height = e.number_in("height", -kMaxDistance, kMaxDistance, "m");
    e.reject_unknown_keys();
    v.push_back(q);
  }
  return v;
}

void read_problem(YamlReader& r, Study& s) {
  SwingProblemOptions& o = s.problem;
  if (!r.has("problem")) return;
  YamlReader p = r.child("problem");
  if (p.is_scalar()) {
    if (p.as_text() != "swing_via_points") p.fail("unknown problem '" + p.as_text() + "' (known: swing_via_points)");
    return;
  }
  if (!p.is_map()) p.fail("expected a map with 'type: swing_via_points' and the problem's options");
  const std::string type = p.text("type");
  if (type != "swing_via_points") p.fail_at("type", "unknown problem '" + type + "' (known: swing_via_points)");

  const int leg = p.integer_or("leg", o.leg + 1);
  if (leg < 1 || leg > 4) p.fail_at("leg", "must be 1..4, got " + std::to_string(leg));
  o.leg = leg - 1;
  o.via_points = p.integer_or("via_points", o.via_points);
  if (o.via_points < 1 || o.via_points > 20) p.fail_at("via_points", "must be 1..20, got " + std::to_string(o.via_points));
  o.duration = positive(p, "duration", o.duration, "s", kMaxDuration);
  o.optimise_duration = p.flag_or("optimise_duration", o.optimise_duration);
  if (p.has("duration_bounds")) {
    const std::vector<double> b = p.numbers("duration_bounds");
    if (b.size() != 2) p.fail_at("duration_bounds", "expected [min, max] (s)");
    if (!(b[0] > 0.0 && b[0] < b[1])) p.fail_at("duration_bounds", "need 0 < min < max, got [" + format_number(b[0]) + ", " + format_number(b[1]) + "] s");
    p.check_range("duration_bounds", b[1], 0.0, kMaxDuration, "s (max)", true);
    o.duration_min = b[0];
    o.duration_max = b[1];
  }
  o.optimise_forward = p.flag_or("optimise_forward", o.optimise_forward);
  o.step_length = positive(p, "step_length", o.step_length, "m", kMaxDistance);
  o.samples = int_at_least(p, "samples", o.samples, 3);
  // Per sample: the trajectory and its derivatives with respect to every
  // variable (10 numbers each), the kinematics, forces and report rows.
  const double variables = 3.0 * o.via_points + 1.0;
  check_memory(p, "samples", o.samples, 8.0 * (10.0 * variables + 400.0), "samples");
  if (o.samples > kMaxSamples) p.check_range("samples", o.samples, 3, kMaxSamples, "");
  o.min_time_gap = positive(p, "min_time_gap", o.min_time_gap, "");
  if (!(o.min_time_gap * (o.via_points + 1) < 1.0))
    p.fail_at("min_time_gap", "must be below 1/(K+1) = " + format_number(1.0 / (o.via_points + 1)) + " of the duration, got " + format_number(o.min_time_gap));
  o.max_height = positive(p, "max_height", o.max_height, "m", kMaxDistance);
  if (p.has("obstacles")) {
    YamlReader l = p.child("obstacles");
    if (!l.is_sequence()) l.fail("expected a list of {box: [...]} or {profile: {...}}");
    std::vector<Obstacle> obstacles;
    for (std::size_t i = 0; i < l.size(); ++i) obstacles.push_back(read_obstacle(l.at(i)));
    o.ground = GroundProfile(std::move(obstacles));
  }
  o.clearance = non_negative(p, "clearance", o.clearance, "m", kMaxDistance);
  o.stroke_margin = non_negative(p, "stroke_margin", o.stroke_margin, "m", kMaxDistance);
  o.angle_margin = non_negative(p, "angle_margin", o.angle_margin, "rad", M_PI / 2);
  o.force_limits = p.flag_or("force_limits", o.force_limits);
  o.power_limits = p.flag_or("power_limits", o.power_limits);
  o.limit_samples = p.integer_or("limit_samples", o.limit_samples);
  if (o.limit_samples > o.samples)
    p.fail_at("limit_samples", "must not exceed samples (" + std::to_string(o.samples) + "), got " + std::to_string(o.limit_samples));
  if (o.limit_samples < 0 || o.limit_samples == 1)
    p.fail_at("limit_samples", "must be 0 (every sample) or at least 2, got " + std::to_string(o.limit_samples));
  if (p.has("start")) {
    o.start = read_start(p);
    if (static_cast<int>(o.start.size()) != o.via_points)
      p.fail_at("start", "has " + std::to_string(o.start.size()) + " via points, but via_points is " + std::to_string(o.via_points));
  }
  p.reject_unknown_keys();
  // Whatever is left (the start path itself, limits that need the lander):
  try {
    SwingSetup check(s.lander, o);
  } catch (const InputError& e) {
    p.fail(e.what());
  }
}

void read_energy(YamlReader& r, EnergyOptions& e, std::string& smoothing_location) {
  if (!r.has("energy")) return;
  YamlReader en = r.child("energy");
  if (!en.is_map()) en.fail("expected a map with 'metric' and optionally 'smoothing'");
  if (en.has("metric")) {
    const std::string m = en.text("metric");
    try {
      e.metric = metric_from_name(m);
    } catch (const InputError& x) {
      en.fail_at("metric", x.what());
    }
  }
  if (en.has("smoothing")) {
    YamlReader sm = en.child("smoothing");
    if (!sm.is_map()) sm.fail("expected a map {enabled, power, velocity, force}");
    smoothing_location = sm.file() + ":" + std::to_string(sm.node().Mark().line + 1);
    e.smoothing.enabled = sm.flag_or("enabled", e.smoothing.enabled);
    e.smoothing.power = positive(sm, "power", e.smoothing.power, "W", 1e7);
    e.smoothing.velocity = positive(sm, "velocity", e.smoothing.velocity, "m/s", 100.0);
    e.smoothing.force = positive(sm, "force", e.smoothing.force, "N", 1e7);
    sm.reject_unknown_keys();
  }
  en.reject_unknown_keys();
}

// ---- solvers ----------------------------------------------------------------

// Free-form Ipopt options of one kind: a map of option name to `read(m, key)`.
template <class T, class Read>
void read_option_map(YamlReader& i, const std::string& key, const std::string& what, std::map<std::string, T>& out, Read read) {
  if (!i.has(key)) return;
  YamlReader m = i.child(key);
  if (!m.is_map()) m.fail("expected a map of option: " + what);
  for (const auto& kv : m.node()) {
    const std::string k = kv.first.as<std::string>();
    out[k] = read(m, k);
  }
}

void read_ipopt(YamlReader i, optim::IpoptOptions& o) {
  if (!i.is_map()) i.fail("expected a map of Ipopt settings");
  // The named options come from the solver's own table and are validated by it.
  for (const optim::IpoptOptionField& f : optim::ipopt_option_fields()) {
    if (!i.has(f.name)) continue;
    if (f.number) o.*f.number = i.number(f.name);
    if (f.integer) o.*f.integer = i.integer(f.name);
    if (f.text) o.*f.text = i.text(f.name);
    const std::string why = optim::validate_ipopt_option(o, f);
    if (!why.empty()) i.fail_at(f.name, why);
  }
  read_option_map(i, "string_options", "text", o.string_options, [](YamlReader& m, const std::string& k) { return m.text(k); });
  read_option_map(i, "numeric_options", "number", o.numeric_options, [](YamlReader& m, const std::string& k) { return m.number(k); });
  read_option_map(i, "integer_options", "whole number", o.integer_options,
                  [](YamlReader& m, const std::string& k) { return m.integer(k); });
  i.reject_unknown_keys();
}

void read_screening(YamlReader sc, optim::ScreeningOptions& o) {
  if (!sc.is_map()) sc.fail("expected a map {enabled, near, max_rounds}");
  o.enabled = sc.flag_or("enabled", o.enabled);
  o.near = positive(sc, "near", o.near, "");
  o.max_rounds = int_at_least(sc, "max_rounds", o.max_rounds, 1);
  sc.reject_unknown_keys();
}

void read_nlopt(YamlReader n, optim::NloptOptions& o) {
  if (!n.is_map()) n.fail("expected a map of NLopt settings");
  o.ftol_rel = non_negative(n, "ftol_rel", o.ftol_rel, "");
  o.ftol_abs = non_negative(n, "ftol_abs", o.ftol_abs, "J");
  o.xtol_rel = non_negative(n, "xtol_rel", o.xtol_rel, "");
  o.xtol_abs = non_negative(n, "xtol_abs", o.xtol_abs, "");
  o.constraint_tolerance = non_negative(n, "constraint_tolerance", o.constraint_tolerance, "");
  o.population = static_cast<unsigned>(int_at_least(n, "population", static_cast<int>(o.population), 0));
  o.initial_step = non_negative(n, "initial_step", o.initial_step, "");
  o.subsidiary_ftol_rel = non_negative(n, "subsidiary_ftol_rel", o.subsidiary_ftol_rel, "");
  o.subsidiary_xtol_rel = non_negative(n, "subsidiary_xtol_rel", o.subsidiary_xtol_rel, "");
  o.subsidiary_max_evaluations = int_at_least(n, "subsidiary_max_evaluations", static_cast<int>(o.subsidiary_max_evaluations), 0);
  n.reject_unknown_keys();
}

void check_solver_name(const YamlReader& at, const std::string& key, const std::string& name) {
  try {
    optim::validate_solver_name(name);
  } catch (const std::invalid_argument& e) {
    const std::string what = std::string(e.what()) + "; known solvers: " + join(optim::available_solvers(), ", ") +
                             " (nlopt:mlsl(LOCAL), nlopt:auglag(SUB), nlopt:auglag_eq(SUB) take any local algorithm)";
    if (key.empty()) at.fail(what);
    at.fail_at(key, what);
  }
}

void read_solvers(YamlReader& r, Study& s, int default_seed) {
  YamlReader l = list(r, "solvers", "solver (a name such as ipopt or nlopt:slsqp, or a map with 'name')");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < l.size(); ++i) {
    YamlReader e = l.at(i);
    StudySolver v;
    v.seed = static_cast<std::uint64_t>(default_seed);
    v.location = where(e);
    if (e.is_scalar()) {
      v.name = e.as_text();
      check_solver_name(e, "", v.name);
    } else if (e.is_map()) {
      v.name = e.text("name");
      check_solver_name(e, "name", v.name);
      v.label = e.text_or("label", v.name);
      v.starts = int_at_least(e, "starts", v.starts, 1);
      check_memory(e, "starts", v.starts, 8.0 * (2.0 * s.problem.via_points * 3.0 + 200.0), "starts");
      e.check_range("starts", v.starts, 1, kMaxStarts, "");
      v.seed = static_cast<std::uint64_t>(int_at_least(e, "seed", default_seed, 0));
      optim::RunOptions& run = v.options.run;
      run.max_evaluations = int_at_least(e, "max_evaluations", 0, 0);
      run.max_wall_time = non_negative(e, "max_wall_time", 0.0, "s", 1e7);
      run.feasibility_tolerance = positive(e, "feasibility_tolerance", run.feasibility_tolerance, "");
      const bool ipopt = optim::backend_of(v.name) == optim::Backend::Ipopt;
      if (e.has("ipopt")) {
        if (!ipopt) e.fail_at("ipopt", "Ipopt settings for the NLopt solver '" + v.name + "' (use 'nlopt:')");
        read_ipopt(e.child("ipopt"), v.options.ipopt);
      }
      if (e.has("nlopt")) {
        if (ipopt) e.fail_at("nlopt", "NLopt settings for the Ipopt solver (use 'ipopt:')");
        read_nlopt(e.child("nlopt"), v.options.nlopt);
      }
      if (e.has("screening")) read_screening(e.child("screening"), v.options.screening);
      e.reject_unknown_keys();
    } else {
      e.fail("expected a solver name (e.g. ipopt, nlopt:slsqp) or a map with 'name'");
    }
    if (v.label.empty()) v.label = v.name;
    if (!labels.insert(v.label).second)
      e.fail("solver label '" + v.label + "' is used twice: give each entry a distinct 'label'");
    s.solvers.push_back(std::move(v));
  }
}

// ---- sweeps -----------------------------------------------------------------

std::vector<double> positive_list(YamlReader& w, const std::string& key, const std::string& unit, double most) {
  YamlReader l = list(w, key, "value (" + unit + ")");
  std::vector<double> v;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const YamlReader e = l.at(i);
    const double x = e.as_number();
    if (!(x > 0.0)) e.fail("must be positive, got " + format_number(x) + " " + unit);
    if (!(x <= most)) e.fail(format_number(x) + " " + unit + " is out of range: must lie in (0, " + format_number(most) + "]");
    v.push_back(x);
  }
  return v;
}

void read_sweeps(YamlReader& r, Study& s) {
  if (!r.has("sweeps")) return;
  YamlReader w = r.child("sweeps");
  if (!w.is_map()) w.fail("expected a map of sweep axes (gravity, step_length, obstacle_height, duration)");
  if (w.size() == 0) w.fail("no sweep axes: give gravity, step_length, obstacle_height or duration (or drop 'sweeps')");
  if (w.has("gravity")) {
    YamlReader l = list(w, "gravity", "value (moon, mars, earth, a magnitude in m/s^2, or [gx, gy, gz])");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const YamlReader e = l.at(i);
      GravityValue g;
      if (e.is_sequence()) {
        g.vector = e.as_vec3();
        if (!(g.vector.norm() <= kMaxGravity))
          e.fail("gravity " + format_number(g.vector.norm()) + " m/s^2 is out of range: must lie in [0, " + format_number(kMaxGravity) + "]");
        g.label = format_number(g.vector.norm());
      } else if (e.is_scalar() && gravity_preset(e.as_text(), g.vector)) {
        g.label = e.as_text();
      } else if (e.is_scalar()) {
        double m = 0.0;
        try {
          m = e.as_number();
        } catch (const InputError&) {
          e.fail("unknown gravity '" + e.as_text() + "' (moon, mars, earth, a magnitude in m/s^2, or [gx, gy, gz])");
        }
        if (!(m > 0.0)) e.fail("gravity magnitude must be positive, got " + format_number(m) + " m/s^2");
        if (!(m <= kMaxGravity)) e.fail(format_number(m) + " m/s^2 is out of range: must lie in (0, " + format_number(kMaxGravity) + "]");
        g.vector = Vec3(0.0, 0.0, -m);
        g.label = format_number(m);
      } else {
        e.fail("expected moon, mars, earth, a magnitude in m/s^2, or [gx, gy, gz]");
      }
      s.sweeps.gravity.push_back(g);
    }
  }
  if (w.has("step_length")) s.sweeps.step_length = positive_list(w, "step_length", "m", kMaxDistance);
  if (w.has("obstacle_height")) {
    s.sweeps.obstacle_height = positive_list(w, "obstacle_height", "m", kMaxDistance);
    double tallest = 0.0;
    for (const Obstacle& o : s.problem.ground.obstacles())
      for (double h : o.h) tallest = std::max(tallest, h);
    if (!(tallest > 0.0)) w.fail_at("obstacle_height", "sweeps the obstacles' height, but the problem has no obstacle above the ground");
  }
  if (w.has("duration")) s.sweeps.duration = positive_list(w, "duration", "s", kMaxDuration);
  w.reject_unknown_keys();
}

}  // namespace

Study parse_study(const std::string& text, const std::string& source, const std::string& base_dir) {
  YamlReader r = YamlReader::from_string(text, source);
  Study s;
  s.source = source;
  s.name = r.text_or("name", fs::path(source).stem().string());
  // The name is the default results folder: one safe path component.
  if (s.name.empty()) r.fail_at("name", "must not be empty");
  if (s.name.size() > 100) r.fail_at("name", "names the results folder: at most 100 characters, got " + std::to_string(s.name.size()));
  for (char c : s.name)
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      r.fail_at("name", "names the results folder: no '/', '\\' or control characters in it");
  if (s.name == "." || s.name == ".." || s.name.front() == '-')
    r.fail_at("name", "names the results folder: must be one folder name, not '.', '..' or starting with '-', got '" + s.name + "'");
  s.description = r.text_or("description", "");
  read_lander_entry(r, base_dir, s);
  // The energy model first: the problem check below builds an evaluator with it.
  read_energy(r, s.problem.energy, s.smoothing_location);
  read_problem(r, s);
  const int seed = int_at_least(r, "seed", 0, 0);
  read_solvers(r, s, seed);
  s.jobs = int_at_least(r, "jobs", 1, 1);
  s.agreement_tolerance = positive(r, "agreement_tolerance", s.agreement_tolerance, "");
  s.plots = r.flag_or("plots", true);
  read_sweeps(r, s);
  r.reject_unknown_keys();
  return s;
}

Study load_study(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, expected a study file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": cannot open file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  const fs::path dir = fs::path(path).parent_path();
  return parse_study(text.str(), path, dir.empty() ? "." : dir.string());
}

}  // namespace landergait::problems
