#include "landergait/optim/multistart.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "worker_processes.hpp"

namespace landergait::optim {

namespace {

RunRecord not_run(const std::string& solver, int k, std::uint64_t seed, Status status, const std::string& message) {
  RunRecord r;
  r.solver = solver;
  r.run_index = k;
  r.seed = seed;
  r.status = status;
  r.message = message;
  return r;
}

// better_run (run_record.hpp); -1 when no run has a point.
int pick_best(const std::vector<RunRecord>& runs) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(runs.size()); ++k)
    if (has_point(runs[static_cast<std::size_t>(k)]) &&
        (best < 0 || better_run(runs[static_cast<std::size_t>(k)], runs[static_cast<std::size_t>(best)])))
      best = k;
  return best;
}

}  // namespace

MultiStartResult run_multistart(const ProblemFactory& factory, const std::string& solver,
                                const SolverOptions& options, const MultiStartOptions& ms) {
  const SolverTraits traits = make_solver(solver)->traits();  // a typo should fail before any run starts
  if (!factory) throw std::invalid_argument("run_multistart needs a problem factory");
  if (ms.runs < 0) throw std::invalid_argument("run_multistart: runs must be >= 0");
  const int jobs = std::max(1, std::min(ms.jobs, ms.runs));

  const auto skipped = [&ms](int k) { return std::find(ms.skip_runs.begin(), ms.skip_runs.end(), k) != ms.skip_runs.end(); };
  std::mutex factory_mutex;  // so user factories need not be thread-safe
  const detail::RunTask task = [&](int k, const std::atomic<bool>* stop) -> RunRecord {
    const std::uint64_t seed = derive_run_seed(ms.base_seed, k);
    if (skipped(k)) return not_run(solver, k, seed, Status::Stopped, "not run: skipped (finished earlier)");
    if (stop && stop->load()) return not_run(solver, k, seed, Status::Stopped, "not started: stop flag was set");
    try {
      std::unique_ptr<Problem> problem;
      {
        const std::lock_guard<std::mutex> lock(factory_mutex);
        problem = factory();
      }
      if (!problem) return not_run(solver, k, seed, Status::InvalidInput, "problem factory returned null");
      SolverOptions o = options;
      o.run.seed = seed;
      o.run.run_index = k;
      o.run.stop = stop;
      o.run.start.reset();
      if (k > 0) o.run.start = draw_start_point(*problem, seed, ms.start_points);
      return solve(solver, *problem, o);
    } catch (const std::exception& e) {
      return not_run(solver, k, seed, Status::Failed, e.what());
    }
  };

  std::mutex hook_mutex;  // serialises on_run_finished
  std::exception_ptr hook_error;
  const auto finished = [&](const RunRecord& r) {
    if (!ms.on_run_finished || skipped(r.run_index)) return;
    const std::lock_guard<std::mutex> lock(hook_mutex);
    if (hook_error) return;
    try {
      ms.on_run_finished(r);
    } catch (...) {
      hook_error = std::current_exception();
    }
  };
  const auto fill_crashed = [&](RunRecord& r, int k) {  // a crashed worker's record lacks these
    if (!r.solver.empty()) return;
    r.solver = solver;
    r.seed = derive_run_seed(ms.base_seed, k);
  };

  MultiStartResult result;
  const bool ipopt = !traits.thread_safe;  // Ipopt: forked workers
  if (ipopt && jobs > 1 && ms.ipopt_parallelism == IpoptParallelism::Processes && !ms.on_run_finished) {
    result.runs = detail::run_in_worker_processes(ms.runs, jobs, task, options.run.stop);
    for (int k = 0; k < ms.runs; ++k) fill_crashed(result.runs[static_cast<std::size_t>(k)], k);
  } else if (ipopt && jobs > 1 && ms.ipopt_parallelism == IpoptParallelism::Processes) {
    // With a progress hook: `jobs` threads here, each forking one worker
    // process per run, so every record is seen as soon as its run ends. The
    // child runs exactly the task above; the parent threads take no lock the
    // child needs (the factory and the solver only run in the child). A
    // child forked by one thread while another thread is between pipe() and
    // fork() inherits that pipe's write end, which can only delay the other
    // run's end-of-file until this child exits, never change a record.
    result.runs.resize(static_cast<std::size_t>(ms.runs));
    std::atomic<int> next{0};
    const auto worker = [&] {
      for (int k = next++; k < ms.runs; k = next++) {
        RunRecord r;
        const std::atomic<bool>* stop = options.run.stop;
        if (skipped(k)) {
          r = task(k, stop);  // no worker process for a run that is not run
        } else if (stop && stop->load()) {
          r = not_run(solver, k, derive_run_seed(ms.base_seed, k), Status::Stopped, "not started: stop flag was set");
        } else {
          const detail::RunTask one = [&task, k](int, const std::atomic<bool>* s) { return task(k, s); };
          try {
            r = std::move(detail::run_in_worker_processes(1, 1, one, stop).front());
          } catch (const std::exception& e) {  // mmap or poll failed in this process
            r = not_run(solver, k, derive_run_seed(ms.base_seed, k), Status::Failed, e.what());
          }
          r.run_index = k;  // a crashed worker's record counts from 0
          fill_crashed(r, k);
        }
        result.runs[static_cast<std::size_t>(k)] = r;
        finished(r);
      }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
  } else {
    result.runs.resize(static_cast<std::size_t>(ms.runs));
    std::atomic<int> next{0};
    const auto worker = [&] {
      for (int k = next++; k < ms.runs; k = next++) {
        result.runs[static_cast<std::size_t>(k)] = task(k, options.run.stop);
        finished(result.runs[static_cast<std::size_t>(k)]);
      }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
  }
  if (hook_error) std::rethrow_exception(hook_error);
  result.best_run = pick_best(result.runs);
  return result;
}

}  // namespace landergait::optim

namespace landergait::optim {

std::vector<Basin> cluster_basins(std::vector<double> objectives, double relative_tolerance) {
  std::sort(objectives.begin(), objectives.end());
  std::vector<Basin> basins;
  for (double v : objectives) {
    if (basins.empty() || std::abs(v - basins.back().objective) > relative_tolerance * std::max(std::abs(basins.back().objective), 1e-300))
      basins.push_back({v, 0});
    basins.back().runs += 1;
  }
  return basins;
}

}  // namespace landergait::optim
