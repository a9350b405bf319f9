#pragma once
// Per-sample leg results as a CSV table whose header names the frame and
// unit of every column, and a short summary of peaks.
#include <iosfwd>
#include <string>
#include <vector>

#include "landergait/model/leg.hpp"

namespace landergait {

/// Write one row per sample: time, foot, every joint coordinate, rate and
/// acceleration, drive forces, prismatic forces and moments in link
/// frames, ball forces, Hooke reactions (link frames) and base reactions (O0).
void write_leg_csv(std::ostream& out, const std::vector<LegSample<double>>& samples);
/// The same in pieces, for streaming one sample at a time.
void write_leg_csv_header(std::ostream& out);
void write_leg_csv_row(std::ostream& out, const LegSample<double>& sample);

/// The name of the first CSV column whose value is not finite, or "".
std::string first_non_finite_column(const LegSample<double>& sample);

/// The CSV header (column names with frame and unit).
std::vector<std::string> leg_csv_columns();

struct LegPeaks {
  std::array<double, 3> drive_force{{0, 0, 0}};     ///< N, max |f_i|
  std::array<double, 3> drive_power{{0, 0, 0}};     ///< W, max |f_i db_i/dt|
  std::array<double, 3> hooke_force{{0, 0, 0}};     ///< N, max |F_Jj|
  std::array<double, 3> base_moment{{0, 0, 0}};     ///< N m, max |M| on the body at U_j
  std::array<double, 2> ball_force{{0, 0}};         ///< N, max |F_14|, |F_16|
  std::array<double, 3> positive_work{{0, 0, 0}};   ///< J, trapezoidal integral of max(P_i, 0)
};
LegPeaks leg_peaks(const std::vector<LegSample<double>>& samples);

/// The peaks accumulated one sample at a time (samples in time order).
class LegPeakTracker {
 public:
  void add(const LegSample<double>& sample);
  const LegPeaks& peaks() const { return peaks_; }
  std::size_t count() const { return count_; }
  double first_time() const { return first_time_; }
  double last_time() const { return last_time_; }

 private:
  LegPeaks peaks_;
  std::array<double, 3> last_power_{{0, 0, 0}};
  double first_time_ = 0.0, last_time_ = 0.0;
  std::size_t count_ = 0;
};

/// A human-readable summary of the peaks.
void print_leg_summary(std::ostream& out, const std::string& title, const std::vector<LegSample<double>>& samples);
void print_leg_summary(std::ostream& out, const std::string& title, const LegPeakTracker& peaks);

}  // namespace landergait
