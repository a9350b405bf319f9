// Reading benchmark suites and problem files (docs/benchmarks.md, "The
// suite"). Every key goes through YamlReader; the problem section is read
// by its study problem type, so benchmark problems are exactly what studies run.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/benchmark.hpp"
#include "landergait/problems/provenance.hpp"
#include "landergait/common/yaml_reader.hpp"

namespace landergait::problems {

namespace {

namespace fs = std::filesystem;

/// A name that names files: letters, digits, '_', '-', '.'.
std::string file_name_key(YamlReader& r, const std::string& key) {
  const std::string s = r.text(key);
  if (s.empty() || s.size() > 80) r.fail_at(key, "must be 1 to 80 characters, got " + std::to_string(s.size()));
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      r.fail_at(key, "names files: use letters, digits, '_', '-' and '.' only, got '" + s + "'");
  return s;
}

int positive_integer(YamlReader& r, const std::string& key, int fallback, int most) {
  const int v = r.integer_or(key, fallback);
  if (v < 1 || v > most) r.fail_at(key, "must be 1.." + std::to_string(most) + ", got " + std::to_string(v));
  return v;
}

/// The 'lander' key; a lander file's path (as read) goes to `file`.
LanderModel read_lander_entry(YamlReader& r, const std::string& base_dir, std::string& file) {
  if (!r.has("lander")) return default_lander();
  YamlReader l = r.child("lander");
  if (l.is_map()) return read_lander(l);
  if (!l.is_scalar()) l.fail("expected 'embedded', a lander file path (relative to this file) or a lander map");
  if (l.as_text() == "embedded") return default_lander();
  fs::path p(l.as_text());
  if (p.is_relative()) p = fs::path(base_dir) / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) l.fail("lander file '" + l.as_text() + "' not found (looked for " + p.lexically_normal().string() + ")");
  file = p.lexically_normal().string();
  return load_lander(file);
}

/// YAML scalars, lists and maps as JSON (numbers stay numbers, true/false booleans).
nlohmann::json to_json_value(const YamlReader& r) {
  const YAML::Node& n = r.node();
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      j[k] = to_json_value(YamlReader(kv.second, r.file(), r.path() + "." + k));
    }
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (std::size_t i = 0; i < n.size(); ++i) j.push_back(to_json_value(r.at(i)));
    return j;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string s = n.Scalar();
  if (n.Tag() != "!" && (s == "true" || s == "false")) return s == "true";
  if (n.Tag() != "!") {
    try {
      std::size_t used = 0;
      const long long i = std::stoll(s, &used);
      if (used == s.size()) return i;
    } catch (const std::exception&) {
    }
    try {
      return r.as_number();
    } catch (const InputError&) {
    }
  }
  return s;
}

BestKnown read_best_known(YamlReader& r) {
  YamlReader b = r.child("best_known");
  if (!b.is_map()) b.fail("expected {objective, solver, seed, budget, date, how}");
  BestKnown k;
  k.objective = b.number("objective");
  k.solver = b.text("solver");
  k.seed = static_cast<std::uint64_t>(b.integer("seed"));
  k.budget = b.text("budget");
  k.date = b.text("date");
  k.how = b.text("how");
  b.reject_unknown_keys();
  return k;
}

std::vector<BenchmarkSolver> read_solvers(YamlReader& r) {
  YamlReader l = r.child("solvers");
  if (!l.is_sequence() || l.size() == 0) l.fail("expected a non-empty list of solver names or {name, options} maps");
  std::vector<BenchmarkSolver> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < l.size(); ++i) {
    YamlReader e = l.at(i);
    BenchmarkSolver s;
    if (e.is_scalar()) {
      s.name = e.as_text();
    } else if (e.is_map()) {
      s.name = e.text("name");
      if (e.has("options")) {
        YamlReader o = e.child("options");
        if (!o.is_map()) o.fail("expected a map of the solver's own settings");
        s.options = to_json_value(o);
      }
      e.reject_unknown_keys();
    } else {
      e.fail("expected a solver name (e.g. ipopt, nlopt:slsqp) or {name, options}");
    }
    try {
      optim::SolverOptions scratch;
      optim::make_solver(s.name)->apply_options(s.options, scratch);  // unknown names and options fail here
    } catch (const std::invalid_argument& x) {
      e.fail(x.what());
    }
    if (!seen.insert(s.name).second) e.fail("solver '" + s.name + "' is listed twice");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

BenchmarkProblem load_benchmark_problem(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": cannot open benchmark problem file");
  YamlReader r = YamlReader::from_file(path);
  BenchmarkProblem p;
  p.source = path;
  p.name = file_name_key(r, "name");
  p.version = positive_integer(r, "version", 1, 1000000);
  p.description = r.text("description");
  const fs::path dir = fs::path(path).parent_path();
  const std::string base_dir = dir.empty() ? "." : dir.string();

  p.sha256 = sha256_of_file(path);
  StudyProblemInputs inputs;
  std::string lander_file;
  inputs.lander = read_lander_entry(r, base_dir, lander_file);
  if (!lander_file.empty()) p.input_files.emplace_back("lander", lander_file);
  if (r.has("gravity")) {
    YamlReader g = r.child("gravity");
    Vec3 v;
    if (g.is_sequence()) {
      v = g.as_vec3();
    } else if (!gravity_preset(g.as_text(), v)) {
      g.fail("unknown gravity '" + g.as_text() + "' (moon, mars, earth or [gx, gy, gz] in m/s^2)");
    }
    if (!(v.norm() <= 100.0)) g.fail("gravity " + format_number(v.norm()) + " m/s^2 is out of range [0, 100]");
    inputs.lander.gravity_world = v;
  }
  if (r.has("energy")) {
    YamlReader e = r.child("energy");
    if (!e.is_map()) e.fail("expected {metric: NAME}");
    try {
      inputs.energy.metric = metric_from_name(e.text("metric"));
    } catch (const InputError& x) {
      if (std::string(x.what()).rfind(path, 0) == 0) throw;
      e.fail_at("metric", x.what());
    }
    e.reject_unknown_keys();
  }
  inputs.base_dir = base_dir;
  inputs.context = path;
  inputs.source = path;
  // The files the problem section names (a gait file) are read through here, so they are known.
  inputs.open_yaml = [&p, &base_dir](const std::string& file) {
    const fs::path f = fs::path(file).is_relative() ? fs::path(base_dir) / file : fs::path(file);
    const std::string read = f.lexically_normal().string();
    if (std::find_if(p.input_files.begin(), p.input_files.end(), [&](const auto& i) { return i.second == read; }) == p.input_files.end())
      p.input_files.emplace_back("problem file", read);
    return YamlReader::from_file(read);
  };
  YamlReader section = r.child("problem");
  if (!section.is_map()) section.fail("expected a map with 'type' and the problem type's own keys");
  p.type = section.text("type");
  p.study_problem = study_problem_type(p.type).build(section, inputs);
  p.study_problem->check(path);
  inputs.open_yaml = nullptr;  // valid during build() only

  const std::unique_ptr<optim::Problem> built = p.study_problem->make_problem();
  p.dimension = r.integer("dimension");
  if (p.dimension != built->num_variables())
    r.fail_at("dimension", "says " + std::to_string(p.dimension) + ", but the problem has " + std::to_string(built->num_variables()) + " variables");
  p.constraints = r.integer("constraints");
  if (p.constraints != built->num_constraints())
    r.fail_at("constraints", "says " + std::to_string(p.constraints) + ", but the problem has " + std::to_string(built->num_constraints()) + " constraint rows");
  p.best = read_best_known(r);
  const Eigen::VectorXd x0 = p.study_problem->reference_point();
  p.reference_objective = built->objective(x0);
  p.reference_name = p.study_problem->reference_name();
  if (!std::isfinite(p.reference_objective)) r.fail("the reference point (" + p.reference_name + ") gives a non-finite objective");
  if (!(p.best.objective < p.reference_objective))
    r.fail_at("best_known", "objective " + format_number(p.best.objective) + " must be below f_0 = " + format_number(p.reference_objective) +
                                " (the objective at the " + p.reference_name + " point): targets are f_best + tau (f_0 - f_best)");
  r.reject_unknown_keys();
  std::shared_ptr<const StudyProblem> sp = p.study_problem;
  p.factory = [sp] { return sp->make_problem(); };
  return p;
}

BenchmarkSuite load_benchmark_suite(const std::string& path) {
  std::error_code ec;
  fs::path file(path);
  if (fs::is_directory(file, ec)) file /= "suite.yaml";
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": cannot open benchmark suite file");
  YamlReader r = YamlReader::from_file(file.string());
  BenchmarkSuite s;
  s.source = file.string();
  s.name = file_name_key(r, "name");
  s.version = positive_integer(r, "version", 1, 1000000);
  s.description = r.text_or("description", "");
  YamlReader l = r.child("problems");
  if (!l.is_sequence() || l.size() == 0) l.fail("expected a non-empty list of problem files (relative to this file)");
  std::set<std::string> names;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const YamlReader e = l.at(i);
    fs::path p(e.as_text());
    if (p.is_relative()) p = file.parent_path() / p;
    BenchmarkProblem bp = load_benchmark_problem(p.lexically_normal().string());
    if (!names.insert(bp.name).second) e.fail("problem name '" + bp.name + "' is used twice");
    s.problems.push_back(std::move(bp));
  }
  s.solvers = read_solvers(r);
  s.runs = positive_integer(r, "runs", s.runs, 100000);
  if (r.has("budgets")) {
    s.budgets = r.numbers("budgets");
    if (s.budgets.empty()) r.fail_at("budgets", "give at least one budget (multiples of n + 1 evaluations)");
    for (double b : s.budgets)
      if (!(b > 0.0) || b > 1e7) r.fail_at("budgets", "each must lie in (0, 1e7] multiples of n + 1, got " + format_number(b));
  }
  s.max_wall_time = r.number_or("max_wall_time", s.max_wall_time);
  r.check_range("max_wall_time", s.max_wall_time, 0.0, 1e6, "s");
  s.feasibility_tolerance = r.number_or("feasibility_tolerance", s.feasibility_tolerance);
  r.check_range("feasibility_tolerance", s.feasibility_tolerance, 0.0, 1.0, "", true);
  const int seed = r.integer_or("seed", 1);
  if (seed < 0) r.fail_at("seed", "must not be negative");
  s.seed = static_cast<std::uint64_t>(seed);
  r.reject_unknown_keys();
  return s;
}

}  // namespace landergait::problems
