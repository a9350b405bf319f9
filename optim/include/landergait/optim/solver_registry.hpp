#pragma once
// Solvers by name: a map from a key ("ipopt", "nlopt:slsqp", "nlopt:mlsl")
// to a factory, so a user adds a solver from C++ without editing an enum.
// A full solver name is "key" or "key(argument)": "nlopt:mlsl(slsqp)" is the
// key "nlopt:mlsl" with the argument "slsqp". Each solver validates its own
// options: a key it does not accept is an error before anything runs.
// Built in: Ipopt and the NLopt algorithms of solver.hpp. docs/optimisation.md.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_record.hpp"

namespace landergait::optim {

struct SolverOptions;

struct SolverTraits {
  bool uses_gradient = true;  // asks for gradients / Jacobians
  bool stochastic = false;    // draws random numbers from RunOptions::seed (beyond its start point)
  bool global = false;        // needs finite bounds and an evaluation or time budget
  bool thread_safe = true;    // false: parallel runs go to forked worker processes (Ipopt + MUMPS)
};

class Solver {
 public:
  virtual ~Solver() = default;
  /// The full name as requested, e.g. "nlopt:mlsl(slsqp)".
  virtual std::string name() const = 0;
  virtual SolverTraits traits() const = 0;
  /// The keys apply_options accepts (for messages and listings).
  virtual std::vector<std::string> option_names() const = 0;
  /// Applies this solver's settings, a flat JSON object such as
  /// {"tol": 1e-6, "max_iter": 200}, to `options`. Throws
  /// std::invalid_argument naming the key when the solver does not accept
  /// it or its value: the check that runs before any run starts.
  virtual void apply_options(const nlohmann::json& settings, SolverOptions& options) const = 0;
  /// The values in `options` of the keys apply_options accepts, as a flat
  /// JSON object in its terms (defaults from SolverOptions{}; the options as
  /// run for a record's provenance). Default: empty (not known).
  virtual nlohmann::json option_values(const SolverOptions& options) const;
  /// How it takes the problem's constraint rows, one line for listings
  /// (e.g. "inequality and equality, native"). Default: "not stated".
  virtual std::string constraint_handling() const { return "not stated"; }
  /// One solve, without active-set screening (optim::solve adds it).
  /// Never throws for problem or callback errors: they are the record's status.
  virtual RunRecord run(const Problem& problem, const SolverOptions& options) const = 0;
};

/// Builds a solver for the full name; `argument` is the text inside the
/// parentheses (empty without). Throws std::invalid_argument for a bad argument.
using SolverFactory = std::function<std::unique_ptr<Solver>(const std::string& name, const std::string& argument)>;

struct SolverRegistration {
  std::string key;          // "nlopt:slsqp", "nlopt:mlsl", "my:solver"
  std::string description;  // one line for listings
  SolverFactory make;
  std::string example;      // a full name for listings; default: the key
};

/// Adds a solver. Throws std::invalid_argument when the key is taken or malformed.
void register_solver(SolverRegistration registration);
/// The solver of that full name. Throws std::invalid_argument for an unknown
/// key (listing the known ones) or an argument the factory refuses.
std::unique_ptr<Solver> make_solver(const std::string& name);
/// Registered keys in registration order (ipopt, NLopt's algorithms, then
/// the user's), and one example full name per key.
std::vector<std::string> registered_solver_keys();
std::vector<std::string> registered_solver_examples();
std::string solver_description(const std::string& key);

/// Every registered solver with its kind, constraint handling and options
/// with defaults (what `lander-gait solvers --json` prints):
/// {"solvers": [{key, example, takes_subsidiary, description, kind,
/// gradient_based, global, stochastic, thread_safe, constraints, options}],
/// "common_options": {max_evaluations, max_wall_time, feasibility_tolerance}}.
nlohmann::json describe_registered_solvers();

/// Splits "key(argument)" (outer parentheses only; spaces trimmed).
void split_solver_name(const std::string& name, std::string& key, std::string& argument);

}  // namespace landergait::optim
