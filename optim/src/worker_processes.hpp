#pragma once
// Runs tasks in forked worker processes, each sending its RunRecord back as
// JSON through a pipe. Used for parallel Ipopt, which is not thread-safe here.

#include <atomic>
#include <functional>
#include <vector>

#include "landergait/optim/run_record.hpp"

namespace landergait::optim::detail {

using RunTask = std::function<RunRecord(int run_index, const std::atomic<bool>* stop)>;

// At most `jobs` children at a time; results ordered by run index. The
// children see a stop flag in shared memory that mirrors *user_stop, so a
// Ctrl-C still ends each run gracefully with its best point. A child that
// dies yields a Failed record saying how. `on_finished` (if set) sees each
// record in this process as soon as its worker is reaped.
std::vector<RunRecord> run_in_worker_processes(int count, int jobs, const RunTask& task,
                                               const std::atomic<bool>* user_stop,
                                               const std::function<void(int run_index, const RunRecord&)>& on_finished = {});

}  // namespace landergait::optim::detail
