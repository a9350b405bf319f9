#pragma once
// Options common to every solver backend: budgets, seed, stop flag, feasibility.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace landergait::optim {

struct WarmStart;  // warm_start.hpp

struct RunOptions {
  // Seeds every stochastic part of the run (NLopt's RNG via nlopt::srand). Never the clock.
  std::uint64_t seed = 0;
  // Position in a multi-start batch; copied to the record.
  int run_index = 0;
  // Budget on objective evaluations; 0 means unlimited.
  long max_evaluations = 0;
  // Wall-clock budget in seconds; 0 means unlimited.
  double max_wall_time = 0.0;
  // A point is feasible when max(bound violation, constraint-row violation) <= this.
  double feasibility_tolerance = 1e-6;
  // Polled before every evaluation; when it reads true the run stops with
  // Status::Stopped and keeps its best point. Not owned.
  const std::atomic<bool>* stop = nullptr;
  // Overrides the problem's starting point (multi-start).
  std::optional<Eigen::VectorXd> start;
  // Read at the start of the solve and rewritten at its end by solvers that
  // can continue from their last state (the screening rounds share one).
  // Not serialised; null: start cold.
  std::shared_ptr<WarmStart> warm_start;
};

nlohmann::json to_json(const RunOptions& options);

}  // namespace landergait::optim
