#pragma once
// A swing candidate in the user's terms: via times in s, forward positions
// and heights in m (not the solver's internal time gaps), and the bounds and
// constraint rows active there, each named by what it limits and where
// (docs/studies.md, "Active set").
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/problems/swing_problem.hpp"

namespace landergait::problems {

struct NamedQuantity {
  std::string name;  ///< "t1", "x1", "z1", "T"
  std::string unit;  ///< "s", "m"
  double value = 0.0;
};

struct SwingPointReport {
  std::vector<NamedQuantity> via;            ///< t1..tK, x1..xK, z1..zK, T
  std::vector<std::string> raw_names;        ///< the solver's variables, in best_x order ("via_time_gaps.dt0", ...)
  std::vector<std::string> active_bounds;    ///< e.g. "t2 - t1 = 5 s: at its lower bound (min_time_gap)"
  std::vector<std::string> active_constraints;  ///< e.g. "ground clearance at t = 52.5 s (sample 35): 0 m"
  /// The exact (unsmoothed) objective there; filled by studies for every run (runs.csv/json), NaN otherwise.
  double exact_objective = std::numeric_limits<double>::quiet_NaN();
};

/// A row or a bound counts as active within this fraction of its nominal
/// scale (the bound range for variables, the row scale for constraints).
constexpr double kActiveTolerance = 1e-4;

/// Decode x and list what is active, checking every sample (not only the
/// screened or limit_samples rows). Throws InputError on a wrong-sized x.
SwingPointReport describe_swing_point(const SwingSetup& setup, const Eigen::VectorXd& x,
                                      double tolerance = kActiveTolerance);

}  // namespace landergait::problems
