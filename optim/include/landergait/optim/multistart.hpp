#pragma once
// Independent runs from N starting points, optionally in parallel. Results are
// a function of (base_seed, run index) only: never of `jobs` or scheduling.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/solver.hpp"

namespace landergait::optim {

struct StartPointOptions {
  // A component with an infinite bound is drawn from
  // [start_i - w, start_i + w] clipped to its finite bound (if any), where
  // w = infinite_bound_spread * max(|start_i|, 1).
  double infinite_bound_spread = 1.0;
};

// How parallel Ipopt runs are isolated (Ipopt 3.11.9 + MUMPS is not thread-safe).
enum class IpoptParallelism {
  Processes,  // fork one worker process per run, result back as JSON through a pipe
  Threads,    // threads; each solve still takes Ipopt's process-wide lock unless IpoptOptions::serialize=false
};

struct MultiStartOptions {
  int runs = 8;
  int jobs = 1;                 // worker threads/processes; results do not depend on it
  std::uint64_t base_seed = 0;  // run k uses derive_run_seed(base_seed, k)
  StartPointOptions start_points;
  IpoptParallelism ipopt_parallelism = IpoptParallelism::Processes;
  // Progress hook: called once per run as it finishes, with its final record
  // (the one that ends up in MultiStartResult::runs). Calls never overlap; they
  // come from the calling thread or a runner thread (for Ipopt worker
  // processes: a thread of this process, never the child). Their order is
  // completion order, which may depend on jobs and timing; the records do not.
  // An exception thrown by the hook is rethrown by run_multistart once every
  // run has finished (the hook is not called again after it threw).
  std::function<void(const RunRecord&)> on_run_finished;
  // Run indices not to run (a resumed study: finished earlier). They are
  // not passed to on_run_finished and come back as Stopped, "not run".
  std::vector<int> skip_runs;
};

struct MultiStartResult {
  std::vector<RunRecord> runs;  // ordered by run index
  int best_run = -1;            // feasible first, then lowest objective, then lowest index
  const RunRecord* best() const { return best_run < 0 ? nullptr : &runs[static_cast<std::size_t>(best_run)]; }
};

// Final objectives of a multi-start grouped into basins: sorted ascending,
// a value joins the current basin while it lies within `relative_tolerance`
// of the basin's lowest value (|v - lowest| <= tol * max(|lowest|, tiny)),
// else it opens the next one. basins[0] is the best.
struct Basin {
  double objective = 0.0;  // the basin's lowest value
  int runs = 0;            // how many runs ended in it
};
std::vector<Basin> cluster_basins(std::vector<double> objectives, double relative_tolerance);

// splitmix64(splitmix64(base_seed) + run_index): a function of these two only.
std::uint64_t derive_run_seed(std::uint64_t base_seed, int run_index);

// Uniform in the finite bounds (see StartPointOptions for infinite ones),
// drawn from std::mt19937_64 seeded with `seed`.
Eigen::VectorXd draw_start_point(const Problem& problem, std::uint64_t seed,
                                 const StartPointOptions& options = {});

// Run 0 starts from the problem's own start; run k >= 1 from
// draw_start_point(problem, derive_run_seed(base_seed, k)). options.run.seed,
// run_index and start are set per run; options.run.stop is shared by all runs.
MultiStartResult run_multistart(const ProblemFactory& factory, const std::string& solver,
                                const SolverOptions& options, const MultiStartOptions& multistart);

}  // namespace landergait::optim
