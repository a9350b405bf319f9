#pragma once
// What a benchmark campaign's records say, computed without plotting
// (docs/benchmarks.md, "Success and profiles"):
//  - a run succeeds at tolerance tau when its best point is feasible and
//    f <= f_best + tau (f_0 - f_best); its cost to target is the number of
//    objective evaluations (and the wall time) at the first feasible point
//    that meets it, read off the run's best-feasible history;
//  - Dolan-More performance profiles: rho_s(alpha), the fraction of
//    instances on which solver s needs at most alpha times the cost of the
//    best solver there (failures count as never, drawn beyond the largest ratio);
//  - More-Wild data profiles: d_s(kappa), the fraction of instances solved
//    within kappa simplex gradients, kappa = evaluations / (n + 1);
//  - the COCO-style ECDF: the same over every (instance, target) pair.
#include <limits>
#include <string>
#include <vector>

#include "landergait/optim/run_record.hpp"

namespace landergait::problems {

/// The tolerances tau of the targets.
const std::vector<double>& benchmark_target_tolerances();

/// f_best + tau (f_0 - f_best).
double benchmark_target(double f0, double f_best, double tau);

/// Cost of a run to a target: evaluations < 0 and time NaN when never reached.
struct TargetHit {
  long evaluations = -1;
  double wall_time_s = std::numeric_limits<double>::quiet_NaN();
  bool reached() const { return evaluations >= 0; }
};
/// First history point whose best feasible objective is <= target (the
/// history holds feasible points only); a run whose reported point is
/// infeasible (violation > feasibility_tolerance) never succeeds.
TargetHit hit_target(const optim::RunRecord& run, double target, double feasibility_tolerance);

/// A step function per solver, breakpoints ascending: y[s][k] is the
/// solver's fraction at x[k] (and stays there until x[k+1]).
struct Profile {
  std::vector<double> x;
  std::vector<std::vector<double>> y;  ///< [solver][k]
  double failure_x = 0.0;              ///< performance profiles: where failures are drawn (beyond every ratio)
};

/// cost[instance][solver], infinity (or any non-finite or negative) = not solved.
/// Ratios r = cost / min over solvers of the instance's cost; an instance no
/// solver solves counts in the denominator only. failure_x = 2 * the largest
/// finite ratio (at least 2); x includes it so every curve ends there.
Profile performance_profile(const std::vector<std::vector<double>>& cost);

/// cost[instance][solver] in simplex gradients (evaluations / (n + 1)), as above.
Profile data_profile(const std::vector<std::vector<double>>& cost);

}  // namespace landergait::problems
