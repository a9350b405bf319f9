// The solver registry and the built-in solvers (Ipopt, the NLopt algorithms).
// Built-ins are registered on first use, so a user's register_solver never
// races static initialisation.
#include "landergait/optim/solver_registry.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <stdexcept>

#include "landergait/optim/solver.hpp"
#include "nlopt_algorithms.hpp"

namespace landergait::optim {

namespace {

// Strips what std::isspace calls white space (the same idiom as core's CSV
// reader; the layers stay independent). The only trim in optim: names are
// trimmed here, at the registry, and parsed exactly below it).
std::string trim(const std::string& s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto b = std::find_if_not(s.begin(), s.end(), space);
  const auto e = std::find_if_not(s.rbegin(), s.rend(), space).base();
  return b < e ? std::string(b, e) : std::string();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// ---- typed reads of one settings entry --------------------------------------

[[noreturn]] void bad_value(const std::string& solver, const std::string& key, const std::string& what) {
  throw std::invalid_argument("solver '" + solver + "': option '" + key + "' " + what);
}

double number_of(const std::string& solver, const std::string& key, const nlohmann::json& v) {
  if (!v.is_number()) bad_value(solver, key, "must be a number, got " + v.dump());
  return v.get<double>();
}

double non_negative(const std::string& solver, const std::string& key, const nlohmann::json& v) {
  const double x = number_of(solver, key, v);
  if (!(x >= 0.0)) bad_value(solver, key, "must not be negative, got " + v.dump());
  return x;
}

long whole_at_least(const std::string& solver, const std::string& key, const nlohmann::json& v, long lowest) {
  if (!v.is_number_integer()) bad_value(solver, key, "must be a whole number, got " + v.dump());
  const long x = v.get<long>();
  if (x < lowest) bad_value(solver, key, "must be at least " + std::to_string(lowest) + ", got " + v.dump());
  return x;
}

[[noreturn]] void unknown_option(const Solver& s, const std::string& key, const std::string& why = "") {
  throw std::invalid_argument("solver '" + s.name() + "' does not accept the option '" + key + "'" + why +
                              " (it accepts: " + join(s.option_names()) + ")");
}

// Options every solver takes: the active-set screening of optim::solve.
bool apply_common(const std::string& solver, const std::string& key, const nlohmann::json& v, SolverOptions& o) {
  if (key != "screening") return false;
  if (!v.is_object()) bad_value(solver, key, "must be a map {enabled, near, max_rounds, warm_start}");
  for (const auto& [k, x] : v.items()) {
    if (k == "enabled") {
      if (!x.is_boolean()) bad_value(solver, "screening.enabled", "must be true or false");
      o.screening.enabled = x.get<bool>();
    } else if (k == "near") {
      o.screening.near = number_of(solver, "screening.near", x);
      if (!(o.screening.near > 0.0)) bad_value(solver, "screening.near", "must be positive");
    } else if (k == "max_rounds") {
      o.screening.max_rounds = static_cast<int>(whole_at_least(solver, "screening.max_rounds", x, 1));
    } else if (k == "warm_start") {
      if (!x.is_boolean()) bad_value(solver, "screening.warm_start", "must be true or false");
      o.screening.warm_start = x.get<bool>();
    } else {
      bad_value(solver, "screening." + k, "is unknown (screening takes enabled, near, max_rounds, warm_start)");
    }
  }
  return true;
}

nlohmann::json screening_values(const SolverOptions& o) {
  return {{"enabled", o.screening.enabled}, {"near", o.screening.near}, {"max_rounds", o.screening.max_rounds},
          {"warm_start", o.screening.warm_start}};
}

// ---- Ipopt ------------------------------------------------------------------

class IpoptSolver : public Solver {
 public:
  std::string name() const override { return "ipopt"; }
  SolverTraits traits() const override { return {true, false, false, false}; }
  std::vector<std::string> option_names() const override {
    std::vector<std::string> names;
    for (const IpoptOptionField& f : ipopt_option_fields()) names.emplace_back(f.name);
    for (const char* k : {"string_options", "numeric_options", "integer_options", "screening"}) names.emplace_back(k);
    return names;
  }
  void apply_options(const nlohmann::json& settings, SolverOptions& o) const override {
    if (!settings.is_object()) throw std::invalid_argument("solver 'ipopt': options must be a map");
    IpoptOptions& ip = o.ipopt;
    for (const auto& [key, v] : settings.items()) {
      if (apply_common(name(), key, v, o)) continue;
      const std::string& wanted = key;  // C++17 lambdas cannot capture a structured binding (clang)
      const auto field = std::find_if(ipopt_option_fields().begin(), ipopt_option_fields().end(),
                                      [&wanted](const IpoptOptionField& f) { return wanted == f.name; });
      if (field != ipopt_option_fields().end()) {
        if (field->number) ip.*field->number = number_of(name(), key, v);
        if (field->integer) ip.*field->integer = static_cast<int>(whole_at_least(name(), key, v, field->lowest));
        if (field->text) {
          if (!v.is_string()) bad_value(name(), key, "must be text, got " + v.dump());
          ip.*field->text = v.get<std::string>();
        }
        const std::string why = validate_ipopt_option(ip, *field);
        if (!why.empty()) bad_value(name(), key, why);
      } else if (key == "string_options" || key == "numeric_options" || key == "integer_options") {
        if (!v.is_object()) bad_value(name(), key, "must be a map of Ipopt option names to values");
        for (const auto& [k, x] : v.items()) {
          const std::string full = key + "." + k;
          if (key == "string_options") {
            if (!x.is_string()) bad_value(name(), full, "must be text, got " + x.dump());
            ip.string_options[k] = x.get<std::string>();
          } else if (key == "numeric_options") {
            ip.numeric_options[k] = number_of(name(), full, x);
          } else {
            if (!x.is_number_integer()) bad_value(name(), full, "must be a whole number, got " + x.dump());
            ip.integer_options[k] = x.get<int>();
          }
        }
      } else {
        unknown_option(*this, key);
      }
    }
    // Ipopt itself judges the free-form options (names and values).
    const std::string rejected = check_ipopt_options(ip);
    if (!rejected.empty()) throw std::invalid_argument("solver 'ipopt': Ipopt rejects the option " + rejected);
  }
  nlohmann::json option_values(const SolverOptions& o) const override {
    nlohmann::json j = to_json(o.ipopt);
    j.erase("serialize");  // not a study or suite option
    j["screening"] = screening_values(o);
    return j;
  }
  std::string constraint_handling() const override { return "inequality and equality rows, native (interior point)"; }
  RunRecord run(const Problem& problem, const SolverOptions& o) const override {
    return solve_ipopt(problem, o.ipopt, o.run);
  }
};

// ---- NLopt ------------------------------------------------------------------

class NloptSolver : public Solver {
 public:
  NloptSolver(std::string name, std::vector<const detail::NloptAlgorithmInfo*> chain)
      : name_(std::move(name)), chain_(std::move(chain)) {}
  std::string name() const override { return name_; }
  SolverTraits traits() const override {
    SolverTraits t{false, false, false, true};
    for (const auto* a : chain_) {
      t.uses_gradient = t.uses_gradient || a->uses_gradient;
      t.global = t.global || a->global;
      // The population methods draw from NLopt's RNG (DIRECT and MLSL's
      // low-discrepancy sequence are deterministic).
      t.stochastic = t.stochastic || a->algorithm == nlopt::GN_CRS2_LM || a->algorithm == nlopt::GN_ISRES ||
                     a->algorithm == nlopt::GN_ESCH;
    }
    return t;
  }
  std::vector<std::string> option_names() const override {
    std::vector<std::string> names{"ftol_rel", "ftol_abs", "xtol_rel", "xtol_abs", "constraint_tolerance"};
    if (any(&detail::NloptAlgorithmInfo::population)) names.emplace_back("population");
    if (derivative_free()) names.emplace_back("initial_step");
    if (may_have_subsidiary()) {
      for (const char* k : {"subsidiary_ftol_rel", "subsidiary_xtol_rel"}) names.emplace_back(k);
      if (chain_.size() > 1) names.emplace_back("subsidiary_max_evaluations");
    }
    names.emplace_back("screening");
    return names;
  }
  void apply_options(const nlohmann::json& settings, SolverOptions& o) const override {
    if (!settings.is_object()) throw std::invalid_argument("solver '" + name_ + "': options must be a map");
    const std::vector<std::string> accepted = option_names();
    NloptOptions& n = o.nlopt;
    for (const auto& [key, v] : settings.items()) {
      if (apply_common(name_, key, v, o)) continue;
      if (std::find(accepted.begin(), accepted.end(), key) == accepted.end()) {
        if (key == "population") unknown_option(*this, key, ": no algorithm in it has a population");
        if (key == "initial_step") unknown_option(*this, key, ": it is gradient-based");
        if (key.rfind("subsidiary_", 0) == 0) unknown_option(*this, key, ": it runs no subsidiary optimiser");
        unknown_option(*this, key);
      }
      if (key == "ftol_rel") n.ftol_rel = non_negative(name_, key, v);
      if (key == "ftol_abs") n.ftol_abs = non_negative(name_, key, v);
      if (key == "xtol_rel") n.xtol_rel = non_negative(name_, key, v);
      if (key == "xtol_abs") n.xtol_abs = non_negative(name_, key, v);
      if (key == "constraint_tolerance") n.constraint_tolerance = non_negative(name_, key, v);
      if (key == "population") n.population = static_cast<unsigned>(whole_at_least(name_, key, v, 0));
      if (key == "initial_step") n.initial_step = non_negative(name_, key, v);
      if (key == "subsidiary_ftol_rel") n.subsidiary_ftol_rel = non_negative(name_, key, v);
      if (key == "subsidiary_xtol_rel") n.subsidiary_xtol_rel = non_negative(name_, key, v);
      if (key == "subsidiary_max_evaluations") n.subsidiary_max_evaluations = whole_at_least(name_, key, v, 0);
    }
  }
  nlohmann::json option_values(const SolverOptions& o) const override {
    const nlohmann::json all = to_json(o.nlopt);
    nlohmann::json j = nlohmann::json::object();
    for (const std::string& k : option_names())
      if (all.contains(k)) j[k] = all[k];
    j["screening"] = screening_values(o);
    return j;
  }
  std::string constraint_handling() const override {
    const detail::NloptAlgorithmInfo& top = *chain_.front();
    if (top.inequality && top.equality) return "inequality and equality rows, native";
    if (top.inequality) return "inequality rows native, equality rows through AUGLAG_EQ";
    return "bounds only natively; constraint rows through AUGLAG (AUGLAG_EQ for equality rows only)";
  }
  RunRecord run(const Problem& problem, const SolverOptions& o) const override {
    return solve_nlopt(problem, name_.substr(6), o.nlopt, o.run);
  }

 private:
  bool any(bool detail::NloptAlgorithmInfo::*flag) const {
    for (const auto* a : chain_)
      if (a->*flag) return true;
    return false;
  }
  bool derivative_free() const {
    for (const auto* a : chain_)
      if (!a->uses_gradient && !a->subsidiary) return true;
    return false;
  }
  // A subsidiary runs for key(sub) and whenever constraints go through AUGLAG.
  bool may_have_subsidiary() const { return chain_.size() > 1 || !chain_.front()->inequality || !chain_.front()->equality; }

  std::string name_;
  std::vector<const detail::NloptAlgorithmInfo*> chain_;
};

// ---- the registry -----------------------------------------------------------

struct Registry {
  std::mutex mutex;
  std::map<std::string, SolverRegistration> solvers;
  std::vector<std::string> order;  // registration order, for listings
};

void add(Registry& r, SolverRegistration s) {
  const std::string key = s.key;
  if (s.example.empty()) s.example = key;
  r.solvers.emplace(key, std::move(s));
  r.order.push_back(key);
}

void register_builtin(Registry& r) {
  add(r, {"ipopt", "Ipopt interior point (MUMPS, limited-memory Hessian)",
          [](const std::string&, const std::string& argument) -> std::unique_ptr<Solver> {
            if (!argument.empty()) throw std::invalid_argument("solver 'ipopt' takes no argument in parentheses");
            return std::make_unique<IpoptSolver>();
          },
          "ipopt"});
  for (const std::string& algorithm : detail::nlopt_algorithm_names()) {
    const detail::NloptAlgorithmInfo& info = *detail::find_nlopt_algorithm(algorithm);
    std::string example = "nlopt:" + algorithm;
    if (info.subsidiary) example += algorithm == "mlsl" ? "(slsqp)" : algorithm == "auglag" ? "(lbfgs)" : "(mma)";
    const std::string description = std::string("NLopt ") + (info.global ? "global " : "local ") +
                                    (info.uses_gradient ? "gradient-based " : info.subsidiary ? "" : "derivative-free ") +
                                    "algorithm " + algorithm + (info.subsidiary ? " with a subsidiary solver" : "");
    add(r, {"nlopt:" + algorithm, description,
            [](const std::string& name, const std::string&) -> std::unique_ptr<Solver> {
              // The chain grammar checks the argument (nesting, local subsidiaries).
              return std::make_unique<NloptSolver>(name, detail::parse_nlopt_chain(name.substr(6)));
            },
            example});
  }
}

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed: solvers may be made during static destruction
    register_builtin(*made);
    return made;
  }();
  return *r;
}

}  // namespace

nlohmann::json Solver::option_values(const SolverOptions&) const { return nlohmann::json::object(); }

void split_solver_name(const std::string& name, std::string& key, std::string& argument) {
  const std::string t = trim(name);
  const auto open = t.find('(');
  if (open == std::string::npos) {
    key = t;
    argument.clear();
    return;
  }
  if (t.back() != ')') throw std::invalid_argument("solver '" + name + "': unbalanced parentheses");
  key = trim(t.substr(0, open));
  argument = trim(t.substr(open + 1, t.size() - open - 2));
}

void register_solver(SolverRegistration s) {
  if (s.key.empty() || s.key.find_first_of("() \t,") != std::string::npos)
    throw std::invalid_argument("register_solver: the key '" + s.key + "' must be non-empty, without spaces, commas or parentheses");
  if (!s.make) throw std::invalid_argument("register_solver: '" + s.key + "' has no factory");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (r.solvers.count(s.key)) throw std::invalid_argument("register_solver: the solver '" + s.key + "' is already registered");
  add(r, std::move(s));
}

std::unique_ptr<Solver> make_solver(const std::string& name) {
  std::string key, argument;
  split_solver_name(name, key, argument);
  SolverFactory make;
  {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.solvers.find(key);
    if (it == r.solvers.end()) {
      std::vector<std::string> known;
      for (const auto& k : r.order) known.push_back(r.solvers.at(k).example);
      throw std::invalid_argument("unknown solver '" + name + "' (known: " + join(known) + ")");
    }
    make = it->second.make;
  }
  std::unique_ptr<Solver> solver = make(trim(name), argument);
  if (!solver) throw std::invalid_argument("solver '" + name + "': its factory returned nothing");
  return solver;
}

std::vector<std::string> registered_solver_keys() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.order;
}

std::vector<std::string> registered_solver_examples() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& k : r.order) names.push_back(r.solvers.at(k).example);
  return names;
}

std::string solver_description(const std::string& key) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.solvers.find(key);
  return it == r.solvers.end() ? std::string() : it->second.description;
}

}  // namespace landergait::optim
