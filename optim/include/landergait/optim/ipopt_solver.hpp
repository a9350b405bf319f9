#pragma once
// Ipopt backend (TNLP): exact first derivatives from Problem; Hessian: Ipopt's
// limited-memory approximation or our dense damped BFGS (DampedBfgs).

#include <map>
#include <string>
#include <vector>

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
  // "limited-memory" (Ipopt's L-BFGS), "dense-bfgs": a dense damped BFGS
  // matrix of the Lagrangian (LagrangianBfgs) supplied through eval_h, which
  // Ipopt sees as hessian_approximation=exact, or "auto": dense-bfgs up to
  // kDenseBfgsMaxVariables variables, else limited-memory. Dense BFGS took
  // 1.7 to 5.8 times fewer evaluations on the swing studies (docs/optimisation.md §9).
  std::string hessian_approximation = "auto";
  int limited_memory_max_history = 6;
  // Set explicitly: Ipopt 3.11 picks "adaptive" by itself only with its
  // limited-memory Hessian and "monotone" with any other, which with the
  // dense BFGS matrix cost 2.3x the evaluations and lost the best basin on
  // the default study (docs/optimisation.md §9).
  std::string mu_strategy = "adaptive";
  // "gradient-based" (Ipopt's default; measured best on the swing problem,
  // docs/optimisation.md), "user-scaling": the problem's own variable, row
  // and objective scales (Problem::variable_scales etc.), or "none".
  std::string nlp_scaling_method = "gradient-based";
  // Ipopt relaxes every inequality bound by this (relative, Ipopt's default
  // 1e-8). 0: the bounds as stated. With 1e-8 the swing problem's pinned
  // ground rows sit 1e-8 m inside the obstacle, worth 4.9e-4 J, and Ipopt and
  // SLSQP disagree at 1e-4 (docs/optimisation.md §9).
  double bound_relax_factor = 0.0;
  // MUMPS's work space above its own estimate, in percent (Ipopt's default
  // 1000). Each factorisation allocates it afresh, and on the swing problem's
  // small KKT systems touching 11x the estimate cost up to 40 % of a run's CPU. If
  // the estimate is short (fill-in from pivoting), Ipopt 3.11 doubles the
  // percentage and refactorises (MUMPS error -8/-9), so a small value is safe;
  // at least 1, since 0 would never grow (docs/optimisation.md §9).
  int mumps_mem_percent = 5;
  // Passed verbatim after the options above, for anything not listed.
  std::map<std::string, std::string> string_options;
  std::map<std::string, double> numeric_options;
  std::map<std::string, int> integer_options;
  // Hold a process-wide mutex for the whole solve. Debian's Ipopt 3.11.9 +
  // sequential MUMPS keeps global state (docs/optimisation.md): leave true
  // unless the linear solver is known thread-safe.
  bool serialize = true;
};

// The one table of named Ipopt options: to_json, the solver and the study
// reader all walk it, so an option is declared once. Numbers must be
// positive (or >= 0 with `zero_allowed`), integers at least `lowest`; `choices` (if any) lists the accepted texts.
struct IpoptOptionField {
  const char* name;
  double IpoptOptions::*number = nullptr;
  int IpoptOptions::*integer = nullptr;
  std::string IpoptOptions::*text = nullptr;
  int lowest = 0;
  std::vector<std::string> choices = {};
  bool zero_allowed = false;  // numbers: >= 0 instead of > 0
};

// "auto" chooses the dense BFGS matrix up to this many variables: its
// n(n+1)/2 Hessian entries stay negligible next to the Jacobian's in MUMPS.
constexpr int kDenseBfgsMaxVariables = 50;
// What `hessian_approximation` means for a problem of n variables: "limited-memory" or "dense-bfgs".
std::string resolved_hessian_approximation(const IpoptOptions& options, int n);
const std::vector<IpoptOptionField>& ipopt_option_fields();

// Empty when valid, else why `field` is not (checked once, by the solver and the study reader).
std::string validate_ipopt_option(const IpoptOptions& options, const IpoptOptionField& field);

nlohmann::json to_json(const IpoptOptions& options);

// Empty when Ipopt accepts every option (named and free-form), else what it
// rejected, e.g. "max_iterations=5". Asks Ipopt itself, without solving.
std::string check_ipopt_options(const IpoptOptions& options);

// Ipopt 3.11 reads the CPU clock (getrusage) at the start and end of every
// task of every iteration, with no option to stop it. The program's
// getrusage answers libipopt's calls from a per-thread cache refreshed once
// per tick of CLOCK_MONOTONIC_COARSE (a few ms), and every other caller's
// from the kernel (optim/src/ipopt_clock.cpp, docs/optimisation.md §9).
// These count libipopt's calls since the process started.
struct IpoptClockCalls {
  long cached = 0;  // answered from the cache
  long kernel = 0;  // passed on to the kernel (one per tick)
};
IpoptClockCalls ipopt_clock_calls();

// Never throws for problem or callback errors: they come back as the record's status.
RunRecord solve_ipopt(const Problem& problem, const IpoptOptions& ipopt, const RunOptions& run);

}  // namespace landergait::optim
