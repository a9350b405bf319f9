#pragma once
// Turns a backend's own verdict plus what the tracker saw into the final record.

#include "landergait/optim/evaluation_tracker.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/status.hpp"

namespace landergait::optim::detail {

// Copies the tracker's results into r and settles r.status:
//  - a tracker stop reason (exception, budget, time, stop flag) overrides the
//    backend, whose status is then only a consequence of our forced stop;
//  - otherwise settle_status(backend, feasible) (status.hpp).
void finish_record(const EvaluationTracker& tracker, Status backend_status, RunRecord& r);

// Record for input rejected before any solver ran.
RunRecord invalid_input_record(const EvaluationTracker& tracker, RunRecord r, const std::string& message);

}  // namespace landergait::optim::detail
