#pragma once
// The project's own run status, independent of the solver backend.

#include <iosfwd>
#include <string>
#include <string_view>

namespace landergait::optim {

enum class Status {
  Converged,            // solver's own convergence test passed
  AcceptableConverged,  // Ipopt "solved to acceptable level"
  MaxEvaluations,       // objective-evaluation budget used up
  MaxIterations,        // solver iteration limit (Ipopt max_iter)
  MaxTime,              // wall-time budget used up
  Infeasible,           // solver reports infeasibility, or "converged" to a point violating the constraints
  Diverged,             // iterates diverging
  RoundoffLimited,      // progress halted by round-off (point may still be useful)
  Stopped,              // stop flag raised (e.g. Ctrl-C)
  Failed,               // solver error or exception from a user callback
  FeasibleUnconverged,  // solver gave up (failed, diverged, "infeasible"), yet its best point is feasible;
                        // RunRecord::solver_status keeps what the solver said
  InvalidInput,         // problem/options rejected before or by the solver
};

std::string_view to_string(Status status);
// Inverse of to_string; throws std::invalid_argument for unknown text.
Status status_from_string(std::string_view text);
// Converged or AcceptableConverged.
bool is_converged(Status status);
// The run's status from the backend's verdict and whether the best point is
// feasible: "converged" but infeasible -> Infeasible; Infeasible, Failed or
// Diverged with a feasible best point -> FeasibleUnconverged; else the verdict.
Status settle_status(Status backend, bool feasible);
// Prints to_string(status) (also makes test failures readable).
std::ostream& operator<<(std::ostream& out, Status status);

}  // namespace landergait::optim
