#include "landergait/optim/ipopt_solver.hpp"

#include <algorithm>
#include <mutex>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpoptConfig.h>

#include "ipopt_clock.hpp"
#include "ipopt_tnlp.hpp"
#include "ipopt_worker.hpp"
#include "json_number.hpp"
#include "landergait/optim/warm_start.hpp"
#include "record_finish.hpp"

namespace landergait::optim {

const std::vector<IpoptOptionField>& ipopt_option_fields() {
  using O = IpoptOptions;
  static const std::vector<IpoptOptionField> fields = {
      {"tol", &O::tol},
      {"acceptable_tol", &O::acceptable_tol},
      {"acceptable_iter", nullptr, &O::acceptable_iter, nullptr, 0},
      {"constr_viol_tol", &O::constr_viol_tol},
      {"max_iter", nullptr, &O::max_iter, nullptr, 0},
      {"print_level", nullptr, &O::print_level, nullptr, 0},
      {"linear_solver", nullptr, nullptr, &O::linear_solver},
      // Problem provides no Hessian: Ipopt's own limited-memory approximation,
      // or a dense damped BFGS matrix of ours through eval_h (docs/optimisation.md §9).
      {"hessian_approximation", nullptr, nullptr, &O::hessian_approximation, 0, {"auto", "limited-memory", "dense-bfgs"}},
      {"limited_memory_max_history", nullptr, &O::limited_memory_max_history, nullptr, 1},
      {"mu_strategy", nullptr, nullptr, &O::mu_strategy, 0, {"adaptive", "monotone"}},
      {"nlp_scaling_method", nullptr, nullptr, &O::nlp_scaling_method, 0, {"user-scaling", "gradient-based", "none"}},
      {"bound_relax_factor", &O::bound_relax_factor, nullptr, nullptr, 0, {}, true},
      {"mumps_mem_percent", nullptr, &O::mumps_mem_percent, nullptr, 1},
  };
  return fields;
}

std::string validate_ipopt_option(const IpoptOptions& o, const IpoptOptionField& f) {
  if (f.number && f.zero_allowed && !(o.*f.number >= 0.0))
    return "must be zero or positive, got " + std::to_string(o.*f.number);
  if (f.number && !f.zero_allowed && !(o.*f.number > 0.0)) return "must be positive, got " + std::to_string(o.*f.number);
  if (f.integer && o.*f.integer < f.lowest)
    return "must be at least " + std::to_string(f.lowest) + ", got " + std::to_string(o.*f.integer);
  if (f.text && !f.choices.empty() &&
      std::find(f.choices.begin(), f.choices.end(), o.*f.text) == f.choices.end()) {
    std::string list;
    for (const auto& c : f.choices) list += (list.empty() ? "'" : ", '") + c + "'";
    return "must be one of " + list + ", got '" + o.*f.text + "'";
  }
  return {};
}

nlohmann::json to_json(const IpoptOptions& o) {
  using detail::number_to_json;
  nlohmann::json j = nlohmann::json::object();
  for (const IpoptOptionField& f : ipopt_option_fields()) {
    if (f.number) j[f.name] = number_to_json(o.*f.number);
    if (f.integer) j[f.name] = o.*f.integer;
    if (f.text) j[f.name] = o.*f.text;
  }
  nlohmann::json numeric = nlohmann::json::object();
  for (const auto& [k, v] : o.numeric_options) numeric[k] = number_to_json(v);
  j["string_options"] = o.string_options;
  j["numeric_options"] = numeric;
  j["integer_options"] = o.integer_options;
  j["serialize"] = o.serialize;
  return j;
}

namespace {

// One lock for every in-process Ipopt solve: MUMPS (sequential, as linked by
// Debian's Ipopt 3.11.9) keeps module-level global state, and Ipopt 3.11 has
// no lock of its own (3.14 added one). See docs/optimisation.md.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

// Set in forked worker processes, which are single-threaded: there the lock
// is pointless, and a copy of it taken while another parent thread held it
// would never be released.
bool g_single_threaded_worker = false;

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

Status map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Feasible_Point_Found:  // square problem solved
      return Status::Converged;
    case Ipopt::Solved_To_Acceptable_Level: return Status::AcceptableConverged;
    case Ipopt::Infeasible_Problem_Detected: return Status::Infeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return Status::RoundoffLimited;
    case Ipopt::Diverging_Iterates: return Status::Diverged;
    case Ipopt::User_Requested_Stop: return Status::Stopped;
    case Ipopt::Maximum_Iterations_Exceeded: return Status::MaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded: return Status::MaxTime;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      return Status::InvalidInput;
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Invalid_Number_Detected:
    case Ipopt::Unrecoverable_Exception:
    case Ipopt::NonIpopt_Exception_Thrown:
    case Ipopt::Insufficient_Memory:
    case Ipopt::Internal_Error:
      return Status::Failed;
  }
  return Status::Failed;
}

// What Ipopt is told for a named text option: our dense BFGS is, to Ipopt, an
// exact Hessian ("auto" is resolved before a solve; an options check sees "exact").
std::string ipopt_value(const IpoptOptionField& f, const std::string& value) {
  if (f.text == &IpoptOptions::hessian_approximation && (value == "dense-bfgs" || value == "auto")) return "exact";
  return value;
}

// Sets every option on `opts`; empty when all were accepted, else the first rejected "key=value".
std::string set_options(Ipopt::OptionsList& opts, const IpoptOptions& o) {
  std::string rejected;
  const auto str = [&](const std::string& k, const std::string& v) {
    if (!opts.SetStringValue(k, v) && rejected.empty()) rejected = k + "=" + v;
  };
  const auto num = [&](const std::string& k, double v) {
    if (!opts.SetNumericValue(k, v) && rejected.empty()) rejected = k + "=" + std::to_string(v);
  };
  const auto integer = [&](const std::string& k, int v) {
    if (!opts.SetIntegerValue(k, v) && rejected.empty()) rejected = k + "=" + std::to_string(v);
  };
  str("sb", "yes");
  for (const IpoptOptionField& f : ipopt_option_fields()) {
    if (f.number) num(f.name, o.*f.number);
    if (f.integer) integer(f.name, o.*f.integer);
    if (f.text) str(f.name, ipopt_value(f, o.*f.text));
  }
  for (const auto& [k, v] : o.string_options) str(k, v);
  for (const auto& [k, v] : o.numeric_options) num(k, v);
  for (const auto& [k, v] : o.integer_options) integer(k, v);
  return rejected;
}

RunRecord solve_unlocked(const Problem& problem, const IpoptOptions& asked, const RunOptions& run) {
  detail::arm_ipopt_clock();  // Ipopt's per-task timing without a system call each (ipopt_clock.cpp)
  EvaluationTracker tracker(problem, run);
  IpoptOptions o = asked;
  o.hessian_approximation = resolved_hessian_approximation(asked, problem.num_variables());
  RunRecord r;
  r.solver = "ipopt";
  r.algorithm = std::string("Ipopt ") + IPOPT_VERSION + " (" + o.linear_solver + ", " + o.hessian_approximation + ")";
  r.constraint_handling = problem.num_constraints() > 0 ? "ipopt" : "none";
  r.options = {{"run", to_json(run)}, {"ipopt", to_json(asked)}};

  if (run.start && run.start->size() != problem.num_variables())
    return detail::invalid_input_record(tracker, r, "start point has the wrong size");
  for (const IpoptOptionField& f : ipopt_option_fields()) {
    const std::string why = validate_ipopt_option(o, f);
    if (!why.empty()) return detail::invalid_input_record(tracker, r, std::string("Ipopt option ") + f.name + " " + why);
  }

  try {
    // No console journal unless output was asked for; "sb" drops the banner.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(o.print_level > 0);
    const std::string rejected = set_options(*app->Options(), o);
    if (!rejected.empty()) return detail::invalid_input_record(tracker, r, "Ipopt rejected option " + rejected);

    // "" skips reading ./ipopt.opt, which would make runs depend on the cwd.
    Ipopt::ApplicationReturnStatus init = app->Initialize(std::string());
    if (init != Ipopt::Solve_Succeeded) {
      r.solver_status = status_name(init);
      return detail::invalid_input_record(tracker, r, std::string("Ipopt initialisation failed: ") + status_name(init));
    }
    WarmStart* warm = run.warm_start.get();
    const DampedBfgs* warm_hessian =
        warm && warm->lagrangian_hessian && warm->lagrangian_hessian->updates() > 0 ? &*warm->lagrangian_hessian : nullptr;
    Ipopt::SmartPtr<detail::TrackedTnlp> tnlp =
        new detail::TrackedTnlp(tracker, o.hessian_approximation == "dense-bfgs", warm_hessian);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    r.solver_status = status_name(status);
    detail::finish_record(tracker, map_status(status), r);
    if (r.message.empty())
      r.message = std::string("Ipopt: ") + status_name(status) + " after " + std::to_string(tnlp->iterations()) +
                  " iterations";
    if (const LagrangianBfgs* bfgs = tnlp->bfgs()) {
      const bool warmed = warm_hessian != nullptr;
      r.message += std::string(" (dense BFGS") + (warmed ? ", warm from the last round" : "") + ": " +
                   std::to_string(bfgs->lagrangian().updates()) + " updates, " +
                   std::to_string(bfgs->lagrangian().damped_updates()) + " damped";
      if (warm) warm->lagrangian_hessian = bfgs->lagrangian();  // for the next round
      if (bfgs->restoration().updates() > 0)
        r.message += "; restoration phase: " + std::to_string(bfgs->restoration().updates()) + " updates";
      r.message += ")";
    }
  } catch (const Ipopt::IpoptException& e) {  // not a std::exception
    tracker.fail("Ipopt threw: " + e.Message());
    detail::finish_record(tracker, Status::Failed, r);
  } catch (const std::exception& e) {
    tracker.fail(std::string("Ipopt threw: ") + e.what());
    detail::finish_record(tracker, Status::Failed, r);
  } catch (...) {
    tracker.fail("Ipopt threw an unknown exception");
    detail::finish_record(tracker, Status::Failed, r);
  }
  return r;
}

}  // namespace

namespace detail {
void mark_single_threaded_worker() { g_single_threaded_worker = true; }
}  // namespace detail

std::string resolved_hessian_approximation(const IpoptOptions& o, int n) {
  if (o.hessian_approximation != "auto") return o.hessian_approximation;
  return n <= kDenseBfgsMaxVariables ? "dense-bfgs" : "limited-memory";
}

std::string check_ipopt_options(const IpoptOptions& o) {
  for (const IpoptOptionField& f : ipopt_option_fields()) {
    const std::string why = validate_ipopt_option(o, f);
    if (!why.empty()) return std::string(f.name) + " " + why;
  }
  std::unique_lock<std::mutex> lock(ipopt_mutex(), std::defer_lock);
  if (!g_single_threaded_worker) lock.lock();
  try {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    return set_options(*app->Options(), o);
  } catch (const Ipopt::IpoptException& e) {
    return "Ipopt threw: " + e.Message();
  }
}

RunRecord solve_ipopt(const Problem& problem, const IpoptOptions& ipopt, const RunOptions& run) {
  std::unique_lock<std::mutex> lock(ipopt_mutex(), std::defer_lock);
  if (ipopt.serialize && !g_single_threaded_worker) lock.lock();
  return solve_unlocked(problem, ipopt, run);
}

}  // namespace landergait::optim
