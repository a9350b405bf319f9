#pragma once
// Independent runs of any kind spread over `jobs` worker processes (or
// threads), each record seen as soon as its run ends. Processes isolate
// solvers that are not thread-safe (Debian's Ipopt + MUMPS) and crashes;
// a run's record depends only on its task, never on jobs or scheduling.

#include <atomic>
#include <functional>
#include <vector>

#include "landergait/optim/run_record.hpp"

namespace landergait::optim {

// Runs task(index, stop) for one index; `stop` mirrors ParallelRunOptions::stop.
using ParallelTask = std::function<RunRecord(int index, const std::atomic<bool>* stop)>;

struct ParallelRunOptions {
  int jobs = 1;
  bool processes = true;  // fork a worker per run (its record comes back as JSON); false: threads
  const std::atomic<bool>* stop = nullptr;
  // Called once per run in this process, calls never overlap, in completion
  // order; `index` is the task's. An exception thrown here is rethrown once
  // every started run has ended (later records are not passed on).
  std::function<void(int index, const RunRecord&)> on_finished;
};

// Records ordered by index. A worker that dies gives a Failed record saying how.
std::vector<RunRecord> run_parallel(int count, const ParallelTask& task, const ParallelRunOptions& options);

}  // namespace landergait::optim
