#include "landergait/optim/solver.hpp"

#include <stdexcept>

#include "screened_problem.hpp"

namespace landergait::optim {

namespace {
constexpr std::string_view kNloptPrefix = "nlopt:";

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}
}  // namespace

Backend backend_of(const std::string& solver) {
  if (solver == "ipopt") return Backend::Ipopt;
  if (starts_with(solver, kNloptPrefix)) return Backend::Nlopt;
  throw std::invalid_argument("unknown solver '" + solver + "': use \"ipopt\" or \"nlopt:<algorithm>\"");
}

void validate_solver_name(const std::string& solver) { make_solver(solver); }

std::vector<std::string> available_solvers() { return registered_solver_examples(); }

RunRecord solve(const Solver& solver, const Problem& problem, const SolverOptions& options) {
  if (!options.screening.enabled || !detail::has_screenable_rows(problem)) return solver.run(problem, options);
  return detail::solve_screened(problem, options, [&](const Problem& p, const SolverOptions& o) { return solver.run(p, o); });
}

RunRecord solve(const std::string& solver, const Problem& problem, const SolverOptions& options) {
  return solve(*make_solver(solver), problem, options);
}

}  // namespace landergait::optim
