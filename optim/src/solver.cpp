#include "landergait/optim/solver.hpp"

#include <stdexcept>

#include "nlopt_algorithms.hpp"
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

void validate_solver_name(const std::string& solver) {
  if (backend_of(solver) == Backend::Nlopt) detail::parse_nlopt_chain(solver.substr(kNloptPrefix.size()));
}

std::vector<std::string> available_solvers() {
  std::vector<std::string> names{"ipopt"};
  for (const auto& key : detail::nlopt_algorithm_names()) {
    if (key == "mlsl")
      names.push_back("nlopt:mlsl(slsqp)");
    else if (key == "auglag" || key == "auglag_eq")
      names.push_back("nlopt:" + key + (key == "auglag" ? "(lbfgs)" : "(mma)"));
    else
      names.push_back("nlopt:" + key);
  }
  return names;
}

namespace {
RunRecord solve_direct(const std::string& solver, const Problem& problem, const SolverOptions& options) {
  switch (backend_of(solver)) {
    case Backend::Ipopt:
      return solve_ipopt(problem, options.ipopt, options.run);
    case Backend::Nlopt:
      return solve_nlopt(problem, solver.substr(kNloptPrefix.size()), options.nlopt, options.run);
  }
  throw std::logic_error("unhandled backend");
}
}  // namespace

RunRecord solve(const std::string& solver, const Problem& problem, const SolverOptions& options) {
  if (!options.screening.enabled || !detail::has_screenable_rows(problem)) return solve_direct(solver, problem, options);
  return detail::solve_screened(problem, options, [&](const Problem& p, const SolverOptions& o) {
    return solve_direct(solver, p, o);
  });
}

}  // namespace landergait::optim
