#pragma once
// Smoothing continuation: a solver optimises the smoothed objective, but
// results are reported on the exact one. After a solve, tighten the
// smoothing widths and re-solve from the last point until the smoothed and
// exact objectives at the point agree to a relative tolerance, so the point
// reported is an optimum of the exact objective's near neighbour, not of a
// blurred one (docs/studies.md, "Smoothing continuation").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/energy/energy_model.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::problems {

struct ContinuationOptions {
  /// Stop when |smoothed - exact| <= tolerance * |exact| (0.1 %).
  double tolerance = 1e-3;
  /// Each round multiplies the velocity, power, force and brake widths by this.
  double factor = 0.1;
  /// Re-solves at most this many times; then the gap is reported as a warning.
  int max_rounds = 6;
};

/// One solve of the continuation (round 0: the solve it starts from).
struct ContinuationRound {
  Smoothing smoothing;
  double smoothed = 0.0;   ///< the optimised (smoothed) objective at the round's point
  double exact = 0.0;      ///< exact_objective() there
  double gap = 0.0;        ///< |smoothed - exact| / |exact|
  long evaluations = 0;    ///< objective evaluations of the round's solve (0 for round 0)
  std::string status;      ///< the round's optim status ("-" for round 0)
  bool feasible = true;
};

struct ContinuationSummary {
  std::vector<ContinuationRound> rounds;  ///< round 0 first; the last accepted one is the result
  Eigen::VectorXd x;                      ///< the final point (the last feasible round's)
  Smoothing smoothing;                    ///< the widths x was optimised with
  double smoothed = 0.0, exact = 0.0, gap = 0.0;  ///< at x
  bool converged = false;                 ///< gap <= tolerance
  long evaluations = 0;                   ///< summed over the re-solves
  /// Empty when converged, else one line with both numbers (for summaries and the terminal).
  std::string warning;
};

/// Start from x (a point of `problem`, its smoothed objective `smoothed`)
/// and tighten until the gap closes. A round whose solve ends infeasible is
/// recorded and the continuation stops at the previous point. A problem
/// without smoothing (or whose type has no with_smoothing) only measures
/// the gap at x.
ContinuationSummary continue_smoothing(const StudyProblem& problem, const std::string& solver, const optim::SolverOptions& options,
                                       const Eigen::VectorXd& x, double smoothed, const ContinuationOptions& continuation = {});

}  // namespace landergait::problems
