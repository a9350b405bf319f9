#include "landergait/optim/ipopt_solver.hpp"

#include <mutex>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpoptConfig.h>

#include "ipopt_tnlp.hpp"
#include "ipopt_worker.hpp"
#include "json_number.hpp"
#include "record_finish.hpp"

namespace landergait::optim {

nlohmann::json to_json(const IpoptOptions& o) {
  using detail::number_to_json;
  nlohmann::json numeric = nlohmann::json::object();
  for (const auto& [k, v] : o.numeric_options) numeric[k] = number_to_json(v);
  return {
      {"tol", number_to_json(o.tol)},
      {"acceptable_tol", number_to_json(o.acceptable_tol)},
      {"acceptable_iter", o.acceptable_iter},
      {"constr_viol_tol", number_to_json(o.constr_viol_tol)},
      {"max_iter", o.max_iter},
      {"print_level", o.print_level},
      {"linear_solver", o.linear_solver},
      {"hessian_approximation", o.hessian_approximation},
      {"limited_memory_max_history", o.limited_memory_max_history},
      {"string_options", o.string_options},
      {"numeric_options", numeric},
      {"integer_options", o.integer_options},
      {"serialize", o.serialize},
  };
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

RunRecord solve_unlocked(const Problem& problem, const IpoptOptions& o, const RunOptions& run) {
  EvaluationTracker tracker(problem, run);
  RunRecord r;
  r.solver = "ipopt";
  r.algorithm = std::string("Ipopt ") + IPOPT_VERSION + " (" + o.linear_solver + ", " + o.hessian_approximation + ")";
  r.constraint_handling = problem.num_constraints() > 0 ? "ipopt" : "none";
  r.options = {{"run", to_json(run)}, {"ipopt", to_json(o)}};

  if (run.start && run.start->size() != problem.num_variables())
    return detail::invalid_input_record(tracker, r, "start point has the wrong size");
  if (o.hessian_approximation != "limited-memory")
    return detail::invalid_input_record(
        tracker, r, "Problem provides no Hessian: hessian_approximation must be \"limited-memory\"");

  try {
    // No console journal unless output was asked for; "sb" drops the banner.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(o.print_level > 0);
    Ipopt::OptionsList& opts = *app->Options();
    bool ok = true;
    std::string rejected;
    const auto str = [&](const std::string& k, const std::string& v) {
      if (!opts.SetStringValue(k, v) && ok) { ok = false; rejected = k + "=" + v; }
    };
    const auto num = [&](const std::string& k, double v) {
      if (!opts.SetNumericValue(k, v) && ok) { ok = false; rejected = k + "=" + std::to_string(v); }
    };
    const auto integer = [&](const std::string& k, int v) {
      if (!opts.SetIntegerValue(k, v) && ok) { ok = false; rejected = k + "=" + std::to_string(v); }
    };
    str("sb", "yes");
    integer("print_level", o.print_level);
    num("tol", o.tol);
    num("acceptable_tol", o.acceptable_tol);
    integer("acceptable_iter", o.acceptable_iter);
    num("constr_viol_tol", o.constr_viol_tol);
    integer("max_iter", o.max_iter);
    str("linear_solver", o.linear_solver);
    str("hessian_approximation", o.hessian_approximation);
    integer("limited_memory_max_history", o.limited_memory_max_history);
    for (const auto& [k, v] : o.string_options) str(k, v);
    for (const auto& [k, v] : o.numeric_options) num(k, v);
    for (const auto& [k, v] : o.integer_options) integer(k, v);
    if (!ok) return detail::invalid_input_record(tracker, r, "Ipopt rejected option " + rejected);

    // "" skips reading ./ipopt.opt, which would make runs depend on the cwd.
    Ipopt::ApplicationReturnStatus init = app->Initialize(std::string());
    if (init != Ipopt::Solve_Succeeded) {
      r.solver_status = status_name(init);
      return detail::invalid_input_record(tracker, r, std::string("Ipopt initialisation failed: ") + status_name(init));
    }
    Ipopt::SmartPtr<detail::TrackedTnlp> tnlp = new detail::TrackedTnlp(tracker);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    r.solver_status = status_name(status);
    detail::finish_record(tracker, map_status(status), r);
    if (r.message.empty())
      r.message = std::string("Ipopt: ") + status_name(status) + " after " + std::to_string(tnlp->iterations()) +
                  " iterations";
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

RunRecord solve_ipopt(const Problem& problem, const IpoptOptions& ipopt, const RunOptions& run) {
  std::unique_lock<std::mutex> lock(ipopt_mutex(), std::defer_lock);
  if (ipopt.serialize && !g_single_threaded_worker) lock.lock();
  return solve_unlocked(problem, ipopt, run);
}

}  // namespace landergait::optim
