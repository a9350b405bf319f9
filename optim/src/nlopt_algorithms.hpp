#pragma once
// The NLopt algorithms we expose, what each can do, and the name grammar
// "key" | "key(sub)" for MLSL/AUGLAG (nesting allowed: "auglag(mlsl(lbfgs))").

#include <string>
#include <string_view>
#include <vector>

#include <nlopt.hpp>

namespace landergait::optim::detail {

struct NloptAlgorithmInfo {
  std::string_view key;
  nlopt::algorithm algorithm;
  bool uses_gradient;     // of its own (MLSL/AUGLAG: depends on the subsidiary)
  bool global;            // needs finite bounds and an evaluation or time budget
  bool inequality;        // native nonlinear inequality constraints
  bool equality;          // native nonlinear equality constraints
  bool subsidiary;        // takes a subsidiary optimiser: key(sub)
  bool local_subsidiary;  // the subsidiary must be a local algorithm (MLSL)
  bool population;        // honours set_population
};

const NloptAlgorithmInfo* find_nlopt_algorithm(std::string_view key);
std::vector<std::string> nlopt_algorithm_names();

// Outermost first; names are exact (no white space: make_solver trims the
// whole name). Throws std::invalid_argument naming the problem.
std::vector<const NloptAlgorithmInfo*> parse_nlopt_chain(const std::string& text);

// "AUGLAG(LD_LBFGS)" style description of a chain.
std::string describe_chain(const std::vector<const NloptAlgorithmInfo*>& chain);

}  // namespace landergait::optim::detail
