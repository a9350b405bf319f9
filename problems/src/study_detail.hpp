#pragma once
// Internal to the study implementation (study_*.cpp): the state of a run
// and the writers of the results folder.
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "landergait/common/format.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/problems/smoothing_continuation.hpp"
#include "landergait/problems/provenance.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::problems::detail {

/// One (sweep point, solver) pair.
struct Batch {
  bool started = false;
  int best = -1;                 ///< index into StudyState::runs, -1: no usable run
  double best_exact = 0.0;       ///< exact objective at the best point (the continuation's, when it ran)
  std::string trajectory;        ///< the best run's solution file, relative to the folder
  /// The smoothing continuation from the best run's point (feasible best runs only).
  std::optional<ContinuationSummary> continuation;
  PointReport continued_report;  ///< the continuation's final point described
  /// The optimised objective at the reported point (the continuation's last widths), NaN: no run.
  double reported_smoothed(const std::vector<StudyRun>& runs) const;
};

struct StudyState {
  const Study* study = nullptr;
  std::filesystem::path out;
  std::vector<SweepPoint> points;
  std::vector<std::shared_ptr<const StudyProblem>> problems;  ///< one per sweep point
  std::vector<std::string> solver_files;   ///< file-safe, unique per solver
  std::vector<ReferenceRun> references;        ///< the reference point's, in point order, as evaluated
  std::vector<std::string> reference_files;     ///< the reference's solution file per point
  std::vector<StudyRun> runs;              ///< finished runs, completion order until sorted
  std::map<std::pair<int, int>, Batch> batches;
  int jobs = 1;
  int runs_total = 0;
  bool interrupted = false;
  bool complete = false;
  double wall_time_s = 0.0;
  std::vector<std::string> files;
  std::vector<std::string> warnings;
  Provenance provenance;                   ///< provenance.json, written when the folder is opened
  /// Each finished run's point described once (runs.json is rewritten after
  /// every run), keyed by (point, solver, run_index); a cache of derived text.
  mutable std::map<std::tuple<int, int, int>, PointReport> point_reports;
  const PointReport& point_report(const StudyRun& run) const;
  /// The reported point of a batch described: the continuation's, else the best run's.
  const PointReport& batch_report(const Batch& b) const;

  Batch& batch(int point, int solver) { return batches[{point, solver}]; }
  const Batch* find_batch(int point, int solver) const {
    const auto it = batches.find({point, solver});
    return it == batches.end() ? nullptr : &it->second;
  }
};

/// Feasible first, then the lowest objective (or violation), ties to the lower run index
/// (optim's rule for MultiStartResult::best_run). -1 when no run has a point.
int best_run(const std::vector<StudyRun>& runs, int point, int solver);

/// The best run's record of a (point, solver) batch, or nullptr.
const optim::RunRecord* best_record(const StudyState& s, int point, int solver);
/// The reference point's evaluation at a point, or nullptr when the point was not reached.
const ReferenceRun* reference_of(const StudyState& s, int point);

/// Sort runs by (point, solver, run index).
void sort_runs(std::vector<StudyRun>& runs);

/// runs.csv and runs.json, each written to a temporary file and renamed.
void write_runs(const StudyState& s);

void write_summary(const StudyState& s);
/// summary.json: the per-point, per-solver bests and the agreement (study_summary_json.cpp).
void write_summary_json(const StudyState& s);

/// Counts over the finished runs of one (sweep point, solver) batch.
struct BatchCounts {
  int runs = 0, converged = 0, feasible = 0;
  long evaluations = 0;  ///< objective evaluations, summed
  double wall_time_s = 0.0;
};
BatchCounts batch_counts(const StudyState& s, int point, int solver);
/// The feasible runs of a batch clustered by their final objectives (the agreement tolerance).
std::vector<optim::Basin> batch_basins(const StudyState& s, int point, int solver);

/// The solvers' agreement at one sweep point (summary.md and summary.json).
struct Agreement {
  bool ran = false;                                    ///< some solver ran at the point
  std::vector<std::pair<std::string, double>> bests;   ///< label, best feasible objective
  std::vector<std::string> missing;                    ///< labels without a feasible result
  bool applicable = false;                             ///< at least two solvers ran
  double relative_gap = 0.0;                           ///< |hi - lo| / max(|hi|, |lo|) over the bests
  bool agree = false;                                  ///< applicable, none missing, gap <= the tolerance
};
Agreement agreement_at(const StudyState& s, int point);

/// A sweep point's best over its solvers (summary "Best over the sweep"):
/// the solver whose best run is feasible with the lowest exact objective,
/// else the best infeasible one; solver -1 when none ran.
struct PointBest {
  int solver = -1;
  bool feasible = false;
  double exact = 0.0;
  const optim::RunRecord* record = nullptr;
  std::vector<NamedQuantity> headline;  ///< the problem's headline_quantities() at the reported point
};
PointBest point_best(const StudyState& s, int point);
/// The point with the lowest feasible best (-1: none).
int best_point(const StudyState& s);

/// The gnuplot scripts with their data and, when `run_gnuplot`, the PNGs;
/// adds written files and warnings to s.
void write_plots(StudyState& s, bool run_gnuplot);

/// Tables and summaries print 6 significant digits (core's one formatter).
inline std::string format_number(double v, int significant = 6) { return landergait::format_number(v, significant); }
std::string format_duration(double seconds);

}  // namespace landergait::problems::detail
