#pragma once
// One entry point for every solver, chosen by name from the registry
// (solver_registry.hpp; users add their own there). Built in:
//   "ipopt"
//   "nlopt:slsqp" "nlopt:mma" "nlopt:ccsaq" "nlopt:lbfgs"            gradient-based local
//   "nlopt:cobyla" "nlopt:bobyqa" "nlopt:neldermead" "nlopt:sbplx"   derivative-free local
//   "nlopt:direct_l" "nlopt:crs2_lm" "nlopt:isres" "nlopt:esch"      global (finite bounds, budget)
//   "nlopt:mlsl(LOCAL)"                                              G_MLSL_LDS with a local solver
//   "nlopt:auglag(SUB)" "nlopt:auglag_eq(SUB)"                       explicit augmented Lagrangian
// Constraints an algorithm cannot take natively are routed through AUGLAG
// (or AUGLAG_EQ for equality rows only); RunRecord::constraint_handling says which.

#include <string>
#include <vector>

#include "landergait/optim/ipopt_solver.hpp"
#include "landergait/optim/nlopt_solver.hpp"
#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_options.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/solver_registry.hpp"

namespace landergait::optim {

// Active-set screening of sampled path constraints (ConstraintSet::screenable):
// the NLP holds only the rows near or beyond their bounds; after each solve
// every row is checked at the best point, the violated and near ones join,
// and the solve restarts from there, until no row is violated (or max_rounds).
struct ScreeningOptions {
  bool enabled = true;
  // A row is "near" when its distance to a bound is below near * its scale
  // (ConstraintSet::row_scales, 1 by default).
  double near = 0.1;
  int max_rounds = 6;
  // Each round after the first continues from the last round's solver state
  // (WarmStart: Ipopt's dense BFGS matrix), not only from its point. Off by
  // default: on the default study it saved one run's evaluations and cost
  // another's, and moved the optima by 1e-6 (docs/optimisation.md §9).
  bool warm_start = false;
};

struct SolverOptions {
  RunOptions run;
  IpoptOptions ipopt;
  NloptOptions nlopt;
  ScreeningOptions screening;
};

// The built-in families (whose settings live in SolverOptions::ipopt / nlopt).
enum class Backend { Ipopt, Nlopt };

// Throws std::invalid_argument for a name of neither family.
Backend backend_of(const std::string& solver);
// Checks a name against the registry without running anything (make_solver's exceptions).
void validate_solver_name(const std::string& solver);
// One full name per registered solver (MLSL/AUGLAG shown with an example subsidiary).
std::vector<std::string> available_solvers();

// With screening enabled and screenable sets present, the record is the
// last round's, with evaluation counts and wall time summed over the rounds,
// the best point's violation and feasibility judged on every row, and
// options["screening"] = {rounds, rows: NLP rows per round, of: all rows}.
RunRecord solve(const std::string& solver, const Problem& problem, const SolverOptions& options);
RunRecord solve(const Solver& solver, const Problem& problem, const SolverOptions& options);

}  // namespace landergait::optim
