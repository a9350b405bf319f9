#pragma once
// Ipopt backend (TNLP): exact first derivatives from Problem, limited-memory Hessian.

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_options.hpp"
#include "landergait/optim/run_record.hpp"

namespace landergait::optim {

struct IpoptOptions {
  double tol = 1e-8;
  double acceptable_tol = 1e-6;
  int acceptable_iter = 15;
  // Below RunOptions::feasibility_tolerance so that "Converged" implies feasible.
  double constr_viol_tol = 1e-7;
  int max_iter = 3000;
  int print_level = 0;  // 0: silent; >0 also creates the console journal
  std::string linear_solver = "mumps";
  std::string hessian_approximation = "limited-memory";
  int limited_memory_max_history = 6;
  // Passed verbatim after the options above, for anything not listed.
  std::map<std::string, std::string> string_options;
  std::map<std::string, double> numeric_options;
  std::map<std::string, int> integer_options;
  // Hold a process-wide mutex for the whole solve. Debian's Ipopt 3.11.9 +
  // sequential MUMPS keeps global state (docs/optimisation.md): leave true
  // unless the linear solver is known thread-safe.
  bool serialize = true;
};

nlohmann::json to_json(const IpoptOptions& options);

// Never throws for problem or callback errors: they come back as the record's status.
RunRecord solve_ipopt(const Problem& problem, const IpoptOptions& ipopt, const RunOptions& run);

}  // namespace landergait::optim
