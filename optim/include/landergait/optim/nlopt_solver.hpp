#pragma once
// NLopt backend through its C++ API. Algorithms are chosen by name; see
// solver.hpp for the naming scheme ("nlopt:slsqp", "nlopt:mlsl(lbfgs)", ...).

#include <string>

#include <nlohmann/json.hpp>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_options.hpp"
#include "landergait/optim/run_record.hpp"

namespace landergait::optim {

struct NloptOptions {
  // Stopping tolerances of the top-level algorithm (0 disables one).
  double ftol_rel = 1e-10;
  double ftol_abs = 0.0;
  double xtol_rel = 1e-8;
  double xtol_abs = 0.0;
  // Tolerance NLopt applies to each constraint row it is given.
  double constraint_tolerance = 1e-8;
  // Population for CRS2 / ISRES / ESCH / MLSL; 0 keeps NLopt's default.
  unsigned population = 0;
  // Initial step for derivative-free algorithms; 0 keeps NLopt's heuristic.
  double initial_step = 0.0;
  // Subsidiary optimiser of AUGLAG / MLSL.
  double subsidiary_ftol_rel = 1e-10;
  double subsidiary_xtol_rel = 1e-8;
  // Per-subproblem evaluation cap when the subsidiary is itself global;
  // 0 means max(100, max_evaluations / 10).
  long subsidiary_max_evaluations = 0;
};

nlohmann::json to_json(const NloptOptions& options);

// `algorithm` is the part after "nlopt:", e.g. "slsqp", "auglag(lbfgs)", "mlsl(slsqp)".
// Unknown names throw std::invalid_argument; problem/callback errors come back
// in the record's status.
RunRecord solve_nlopt(const Problem& problem, const std::string& algorithm,
                      const NloptOptions& nlopt, const RunOptions& run);

}  // namespace landergait::optim
