#include "landergait/optim/parallel_runs.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

#include "worker_processes.hpp"

namespace landergait::optim {

std::vector<RunRecord> run_parallel(int count, const ParallelTask& task, const ParallelRunOptions& o) {
  const int jobs = std::max(1, std::min(o.jobs, count));
  std::mutex hook_mutex;
  std::exception_ptr hook_error;
  const auto finished = [&](int index, const RunRecord& r) {
    if (!o.on_finished) return;
    const std::lock_guard<std::mutex> lock(hook_mutex);
    if (hook_error) return;
    try {
      o.on_finished(index, r);
    } catch (...) {
      hook_error = std::current_exception();
    }
  };
  std::vector<RunRecord> results;
  if (o.processes) {
    results = detail::run_in_worker_processes(count, jobs, task, o.stop, finished);
  } else {
    results.resize(static_cast<std::size_t>(std::max(count, 0)));
    std::atomic<int> next{0};
    const auto worker = [&] {
      for (int k = next++; k < count; k = next++) {
        results[static_cast<std::size_t>(k)] = task(k, o.stop);
        finished(k, results[static_cast<std::size_t>(k)]);
      }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
  }
  if (hook_error) std::rethrow_exception(hook_error);
  return results;
}

}  // namespace landergait::optim
