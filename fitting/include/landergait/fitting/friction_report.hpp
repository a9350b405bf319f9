#pragma once
// What a friction fit hands back to the user: a Markdown report in the
// manner of Ceres' FullReport, gnuplot plots of force against stroke
// velocity, and the fitted parameters written into a copy of the lander file.
#include <iosfwd>
#include <string>
#include <vector>

#include "landergait/fitting/friction_data.hpp"
#include "landergait/fitting/friction_fit.hpp"

namespace landergait::fitting {

/// The Markdown report (termination, iterations, costs, residuals on fit and
/// held-out data, parameters with 1-sigma and 95 % intervals, flags,
/// correlations, and Ceres' FullReport per actuator).
void write_friction_report(std::ostream& out, const FrictionFitSummary& summary);

/// Per actuator, dir/friction_actuator_J.png (when gnuplot is installed):
/// measured minus model force against stroke velocity, the fitted curve, and
/// the true curve when `truth` has it; the .gp script and .dat files stay in
/// dir. Returns the PNG files written, or a note that gnuplot was missing.
std::vector<std::string> write_friction_plots(const std::string& dir, const FrictionData& data, const FrictionFitSummary& summary,
                                              const FrictionTruth& truth);

/// Copies the lander file `lander_path` to `out_path` with the fitted
/// friction values replacing the old ones (every other byte unchanged), then
/// reads the copy back to check it. Legs are pooled: with placement
/// 'individual' every leg's strut gets its actuator's fit.
void write_fitted_lander(const std::string& lander_path, const std::string& out_path, const FrictionFitSummary& summary);

}  // namespace landergait::fitting
