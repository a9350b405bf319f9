// Reading study files: every key through YamlReader, so errors look like
// lander-file errors ("file:line: 'key.path': what") and unknown keys are
// rejected. The format: docs/studies.md.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "landergait/common/format.hpp"
#include "study_documents.hpp"
#include "study_reading.hpp"

namespace landergait::problems {

namespace {

namespace fs = std::filesystem;

using namespace detail;  // the shared checked reads and ranges (study_reading.hpp)
using detail::PointDocuments;

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string where(const YamlReader& r) {
  const YAML::Mark m = r.node().Mark();
  return r.file() + (m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string()) + ": '" + r.path() + "'";
}

// ---- lander, energy, problem: what a sweep point re-reads ---------------------

void read_lander_entry(YamlReader& r, PointDocuments& docs, detail::PointModel& m) {
  if (!r.has("lander")) {
    m.lander = default_lander();
    m.lander_source = "embedded";
    return;
  }
  YamlReader l = r.child("lander");
  if (l.is_map()) {
    m.lander = read_lander(l);  // errors name 'lander.<key>' in the study file
    m.lander_source = "inline";
    return;
  }
  if (!l.is_scalar()) l.fail("expected 'embedded', a lander file path (relative to the study file) or a lander map");
  const std::string name = l.as_text();
  if (name == "embedded") {
    YamlReader e = docs.open(name);
    m.lander = read_lander(e);
    m.lander_source = "embedded";
    return;
  }
  fs::path p(name);
  if (p.is_relative()) p = fs::path(docs.base_dir()) / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) l.fail("lander file '" + name + "' not found (looked for " + p.string() + ")");
  YamlReader f = docs.open(name);  // errors name the lander file, line and key
  m.lander = read_lander(f);
  m.lander_source = p.string();
}

/// The section goes to its type, which reads it strictly and checks it
/// against the lander (study_problem.hpp).
void read_problem(YamlReader& r, PointDocuments& docs, const std::string& source, const std::string& context,
                  const std::vector<std::pair<std::string, double>>& axis_values, detail::PointModel& m) {
  StudyProblemInputs inputs;
  inputs.lander = m.lander;
  inputs.energy = m.energy;
  inputs.base_dir = docs.base_dir();
  inputs.source = source;
  inputs.context = context;
  inputs.smoothing_location = m.smoothing_location;
  inputs.axis_values = axis_values;
  inputs.open_yaml = [&docs](const std::string& path) { return docs.open(path); };
  if (!r.has("problem")) {
    // No section: the default type with its defaults, as 'problem: TYPE'.
    YamlReader section(YAML::Node(std::string(kDefaultProblemType)), source, "problem");
    m.problem_type = kDefaultProblemType;
    m.problem = study_problem_type(m.problem_type).build(section, inputs);
    return;
  }
  YamlReader p = r.child("problem");
  if (p.is_scalar()) {
    m.problem_type = p.as_text();
  } else if (p.is_map()) {
    m.problem_type = p.text("type");
  } else {
    p.fail("expected a problem type (e.g. swing_via_points) or a map with 'type' and the problem's options");
  }
  const StudyProblemType* t = nullptr;
  try {
    t = &study_problem_type(m.problem_type);
  } catch (const InputError& e) {
    if (p.is_scalar()) p.fail(e.what());
    p.fail_at("type", e.what());
  }
  m.problem = t->build(p, inputs);
  // A key path that led into a file the type read otherwise would be lost.
  for (const std::string& f : docs.unread())
    throw InputError(context + ": a sweep's key path leads into " + f + ", but the problem type '" + m.problem_type +
                     "' does not read that file through StudyProblemInputs::open_yaml");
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
    if (!sm.is_map()) sm.fail("expected a map {enabled, power, velocity, force, brake}");
    smoothing_location = sm.file() + ":" + std::to_string(sm.node().Mark().line + 1);
    e.smoothing.enabled = sm.flag_or("enabled", e.smoothing.enabled);
    e.smoothing.power = positive(sm, "power", e.smoothing.power, "W", 1e7);
    e.smoothing.velocity = positive(sm, "velocity", e.smoothing.velocity, "m/s", 100.0);
    e.smoothing.force = positive(sm, "force", e.smoothing.force, "N", 1e7);
    e.smoothing.brake = positive(sm, "brake", e.smoothing.brake, "m/s", 100.0);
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
  if (!sc.is_map()) sc.fail("expected a map {enabled, near, max_rounds, warm_start}");
  o.enabled = sc.flag_or("enabled", o.enabled);
  o.near = positive(sc, "near", o.near, "");
  o.max_rounds = int_at_least(sc, "max_rounds", o.max_rounds, 1);
  o.warm_start = sc.flag_or("warm_start", o.warm_start);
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
  // Per start: its record (best point, history) and the solver's own copies of x.
  const double variables = static_cast<double>(s.problem->make_problem()->num_variables());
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
      check_memory(e, "starts", v.starts, 8.0 * (3.0 * variables + 200.0), "starts");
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

/// Values in (least, most] (a problem type's named axis).
std::vector<double> axis_list(YamlReader& w, const std::string& key, const std::string& unit, double least, double most) {
  YamlReader l = list(w, key, "value (" + unit + ")");
  std::vector<double> v;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const YamlReader e = l.at(i);
    const double x = e.as_number();
    if (least == 0.0 && !(x > 0.0)) e.fail("must be positive, got " + format_number(x) + " " + unit);
    if (!(x > least && x <= most))
      e.fail(format_number(x) + " " + unit + " is out of range: must lie in (" + format_number(least) + ", " + format_number(most) + "]");
    v.push_back(x);
  }
  return v;
}

std::vector<GravityValue> gravity_list(YamlReader& w) {
  YamlReader l = list(w, "gravity", "value (moon, mars, earth, a magnitude in m/s^2, or [gx, gy, gz])");
  std::vector<GravityValue> out;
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
    out.push_back(g);
  }
  return out;
}

bool is_key_path(const std::string& key) { return key.find_first_of(".[") != std::string::npos; }

void check_sweep_count(YamlReader& w, const Study& s);

/// Axes in nesting order: gravity, the problem type's own axes in its order,
/// then key paths in file order.
void read_sweeps(YamlReader& r, Study& s) {
  if (!r.has("sweeps")) return;
  YamlReader w = r.child("sweeps");
  const std::vector<StudySweepAxis> own = study_problem_type(s.problem_type).sweep_axes();
  std::string names = "gravity";
  for (const StudySweepAxis& a : own) names += ", " + a.name;
  if (!w.is_map()) w.fail("expected a map of sweep axes (" + names + ") or key paths (e.g. lander.body.mass_properties.mass)");
  if (w.size() == 0) w.fail("no sweep axes: give " + names + " or a key path (or drop 'sweeps')");
  const auto location = [&w](const std::string& key) {
    const YAML::Mark m = w.node()[key].Mark();
    return w.file() + (m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string()) + ": 'sweeps." + key + "'";
  };
  if (w.has("gravity")) {
    SweepAxis a;
    a.kind = SweepAxis::Kind::Gravity;
    a.name = "gravity";
    a.unit = "m/s^2";
    a.gravity = gravity_list(w);
    a.location = location("gravity");
    s.sweeps.axes.push_back(std::move(a));
  }
  for (const StudySweepAxis& t : own) {
    if (!w.has(t.name)) continue;
    SweepAxis a;
    a.kind = SweepAxis::Kind::ProblemAxis;
    a.name = t.name;
    a.unit = t.unit;
    a.values = axis_list(w, t.name, t.unit, t.lowest, t.highest);
    a.labels = t.labels;
    a.location = location(t.name);
    if (!t.labels.empty()) {
      YamlReader l = w.child(t.name);
      for (std::size_t i = 0; i < a.values.size(); ++i)
        if (a.values[i] != std::floor(a.values[i]) || a.values[i] > static_cast<double>(t.labels.size()))
          l.at(i).fail("expected a choice number 1.." + std::to_string(t.labels.size()) + ", got " + format_number(a.values[i]));
    }
    s.sweeps.axes.push_back(std::move(a));
  }
  for (const auto& kv : w.node()) {
    const std::string key = kv.first.as<std::string>();
    if (!is_key_path(key)) continue;
    SweepAxis a;
    a.kind = SweepAxis::Kind::KeyPath;
    a.name = key;
    YamlReader l = list(w, key, "number (the value of '" + key + "' at a sweep point)");
    for (std::size_t i = 0; i < l.size(); ++i) a.values.push_back(l.at(i).as_number());
    a.location = location(key);
    s.sweeps.axes.push_back(std::move(a));
  }
  for (const auto& kv : w.node()) {
    const std::string key = kv.first.as<std::string>();
    if (key == "gravity" || is_key_path(key)) continue;
    bool known = false;
    for (const StudySweepAxis& t : own) known = known || t.name == key;
    if (!known)
      w.fail_at(key, "unknown key: not a sweep axis of " + s.problem_type + " (" + names +
                         ") nor a key path such as lander.body.mass_properties.mass or problem.duration (under " + kKeyPathRoots + ")");
  }
  check_sweep_count(w, s);
}

/// A problem's options that ask for every value of one of its type's
/// labelled axes ('leg_order: all'): that axis swept over all of them,
/// after gravity and before the type's other axes and key paths.
void add_implied_sweeps(YamlReader& r, Study& s) {
  const std::vector<std::string> implied = s.problem->implied_sweeps();
  if (implied.empty()) return;
  const std::vector<StudySweepAxis> own = study_problem_type(s.problem_type).sweep_axes();
  for (const std::string& name : implied) {
    const auto t = std::find_if(own.begin(), own.end(), [&](const StudySweepAxis& a) { return a.name == name && !a.labels.empty(); });
    if (t == own.end()) throw std::logic_error("problem type " + s.problem_type + " implies an unknown sweep axis " + name);
    if (s.sweeps.find(name))
      r.child("sweeps").fail_at(name, "the problem's options already sweep '" + name + "' over every value (e.g. 'leg_order: all'); drop one");
    SweepAxis a;
    a.kind = SweepAxis::Kind::ProblemAxis;
    a.name = t->name;
    a.unit = t->unit;
    a.labels = t->labels;
    for (std::size_t k = 1; k <= t->labels.size(); ++k) a.values.push_back(static_cast<double>(k));
    a.location = r.file() + ": 'problem." + name + "'";
    auto at = s.sweeps.axes.begin();
    while (at != s.sweeps.axes.end() && at->kind == SweepAxis::Kind::Gravity) ++at;
    s.sweeps.axes.insert(at, std::move(a));
  }
  check_sweep_count(r, s);
}

void check_sweep_count(YamlReader& w, const Study& s) {
  double count = 1.0;
  for (const SweepAxis& a : s.sweeps.axes) count *= static_cast<double>(a.size());
  if (count > static_cast<double>(kMaxSweepPoints))
    w.fail(format_number(count) + " sweep points: at most " + std::to_string(kMaxSweepPoints) + " (each runs every solver's starts)");
}

}  // namespace

namespace detail {

PointModel read_point(PointDocuments& docs, const std::string& source, const std::string& context, const SweepPoint* point) {
  YamlReader r = docs.study();
  PointModel m;
  read_lander_entry(r, docs, m);
  if (point && point->find("gravity")) m.lander.gravity_world = point->gravity.vector;
  // The energy model first: the problem's checks build an evaluator with it.
  read_energy(r, m.energy, m.smoothing_location);
  std::vector<std::pair<std::string, double>> axis_values;
  if (point)
    for (const SweepValue& v : point->values)
      if (v.kind == SweepAxis::Kind::ProblemAxis) axis_values.emplace_back(v.axis, v.value);
  read_problem(r, docs, source, context, axis_values, m);
  return m;
}

}  // namespace detail

Study parse_study(const std::string& text, const std::string& source, const std::string& base_dir) {
  detail::PointDocuments docs(text, source, base_dir);
  YamlReader r = docs.study();
  Study s;
  s.source = source;
  s.base_dir = base_dir;
  s.text = text;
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
  {
    detail::PointModel m = detail::read_point(docs, source, source, nullptr);
    // The same reader marks the keys it read: read them here too, for reject_unknown_keys.
    for (const char* key : {"lander", "energy", "problem"})
      if (r.has(key)) (void)r.child(key);
    s.lander = std::move(m.lander);
    s.lander_source = std::move(m.lander_source);
    s.energy = m.energy;
    s.smoothing_location = std::move(m.smoothing_location);
    s.problem_type = std::move(m.problem_type);
    s.problem = std::move(m.problem);
  }
  s.input_files = docs.read_files();
  const int seed = int_at_least(r, "seed", 0, 0);
  read_solvers(r, s, seed);
  s.jobs = int_at_least(r, "jobs", 1, 1);
  s.agreement_tolerance = positive(r, "agreement_tolerance", s.agreement_tolerance, "");
  s.plots = r.flag_or("plots", true);
  read_sweeps(r, s);
  add_implied_sweeps(r, s);
  r.reject_unknown_keys();
  // Each key path once on the file as it is: one that leaves the study's
  // sections, meets a value that is not a map or list, or ends at a value
  // that is not a number is an error of the file itself. What the values do
  // (ranges, keys the reader does not know) is checked per sweep point by
  // validate_study, before anything runs.
  for (const SweepAxis& a : s.sweeps.axes) {
    if (a.kind != SweepAxis::Kind::KeyPath) continue;
    try {
      detail::PointDocuments trial(text, source, base_dir);
      trial.apply(a.name, a.values.front());
    } catch (const InputError& e) {
      throw InputError(a.location + ": " + e.what());
    }
  }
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
