#pragma once
// Active-set screening (ScreeningOptions in solver.hpp): a Problem that views
// a subset of another's screenable rows, and the outer loop that grows the
// subset until every row holds at the best point.

#include <functional>

#include "landergait/optim/solver.hpp"

namespace landergait::optim::detail {

bool has_screenable_rows(const Problem& problem);

using DirectSolve = std::function<RunRecord(const Problem&, const SolverOptions&)>;
RunRecord solve_screened(const Problem& problem, const SolverOptions& options, const DirectSolve& solve);

}  // namespace landergait::optim::detail
