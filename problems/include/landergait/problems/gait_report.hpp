#pragma once
// The files of one evaluated gait cycle (docs/gait.md, "Results"): the
// series as CSV (headers with frame and unit), a Markdown summary, and
// gnuplot scripts with their PNGs (strokes, actuator forces and power with
// the swing phases shaded, foot forces, stability margin, a top view of the
// feet, support polygons and centre-of-mass path).
#include <string>
#include <vector>

#include "landergait/gait/gait_cycle.hpp"

namespace landergait::problems {

/// Column names of the series CSV, in order.
std::vector<std::string> gait_csv_columns();

/// The series CSV (series.csv) of a cycle as text.
std::string gait_series_csv(const GaitCycleResult& result);

struct GaitReportFiles {
  std::vector<std::string> written;   ///< paths, relative to the output folder
  std::vector<std::string> warnings;  ///< e.g. no gnuplot: scripts only
};

/// Write everything into `folder` (created if missing). Throws InputError
/// when a file cannot be written.
GaitReportFiles write_gait_report(const GaitCycleResult& result, const LanderModel& lander, const std::string& folder);

/// The Markdown summary alone.
std::string gait_summary_markdown(const GaitCycleResult& result, const LanderModel& lander);

}  // namespace landergait::problems
