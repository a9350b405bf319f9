#include "record_finish.hpp"

#include <cstdio>

namespace landergait::optim::detail {

void finish_record(const EvaluationTracker& tracker, Status backend_status, RunRecord& r) {
  tracker.fill(r);
  switch (tracker.stop_reason()) {
    case StopReason::Exception:
      r.status = Status::Failed;
      r.message = tracker.failure_message();
      return;
    case StopReason::MaxEvaluations:
      r.status = Status::MaxEvaluations;
      r.message = "objective-evaluation budget of " + std::to_string(tracker.options().max_evaluations) + " used up";
      return;
    case StopReason::MaxTime:
      r.status = Status::MaxTime;
      r.message = "wall-time budget used up";
      return;
    case StopReason::UserStop:
      r.status = Status::Stopped;
      r.message = "stopped by the stop flag";
      return;
    case StopReason::None:
      break;
  }
  r.status = settle_status(backend_status, r.feasible);
  if (r.status == Status::FeasibleUnconverged) {
    char buf[160];
    const std::string said = r.solver_status.empty() ? std::string(to_string(backend_status)) : r.solver_status;
    std::snprintf(buf, sizeof buf, "solver gave up (%s), but its best point is feasible (violation %.3g)",
                  said.c_str(), r.max_violation);
    r.message = buf;
  } else if (is_converged(backend_status) && !r.feasible) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "solver reported convergence, but no evaluated point is within the feasibility "
                  "tolerance %.3g (least violation %.3g)",
                  tracker.options().feasibility_tolerance, r.max_violation);
    r.status = Status::Infeasible;
    r.message = buf;
  }
}

RunRecord invalid_input_record(const EvaluationTracker& tracker, RunRecord r, const std::string& message) {
  tracker.fill(r);
  r.status = Status::InvalidInput;
  r.message = message;
  return r;
}

}  // namespace landergait::optim::detail
