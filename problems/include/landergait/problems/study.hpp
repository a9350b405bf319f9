#pragma once
// Studies: a YAML file naming a lander, the swing via-point problem, the
// energy model, a list of solvers with their settings and optional sweeps;
// run_study() runs every (sweep point, solver, start) and writes a results
// folder (runs.csv/json, trajectories, summary.md, plots). The file format,
// the folder and the interruption semantics: docs/studies.md.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "landergait/lander_model.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/swing_problem.hpp"

namespace landergait::problems {

/// One solver entry of a study: a name known to optim::solve and its settings.
struct StudySolver {
  std::string name;             ///< e.g. "ipopt", "nlopt:slsqp"
  std::string label;            ///< unique within the study (default: the name); names output files
  int starts = 1;               ///< multi-start runs: run 0 from the seed's via points, then random starts
  std::uint64_t seed = 0;       ///< base seed of the multi-start
  optim::SolverOptions options; ///< budgets, feasibility tolerance, Ipopt and NLopt settings
  std::string location;         ///< "file:line: 'solvers[i]'" for messages
};

/// A gravity value of a sweep: a preset name or a vector (m/s^2, world frame).
struct GravityValue {
  std::string label;  ///< "moon", or the magnitude, e.g. "2.5"
  Vec3 vector = Vec3(0.0, 0.0, -1.62);
};

/// Sweeps: each non-empty list is an axis; a sweep point is one combination.
struct StudySweeps {
  std::vector<GravityValue> gravity;
  std::vector<double> step_length;      ///< m
  std::vector<double> obstacle_height;  ///< m, the tallest obstacle point (all obstacles scaled alike)
  std::vector<double> duration;         ///< s
  bool empty() const { return gravity.empty() && step_length.empty() && obstacle_height.empty() && duration.empty(); }
};

struct Study {
  std::string source;           ///< the study file (or the name given to parse_study)
  std::string name;             ///< default: the file's stem
  std::string description;
  std::string lander_source;    ///< "embedded", the resolved lander file path, or "inline"
  LanderModel lander;
  SwingProblemOptions problem;  ///< leg is 0-based here (the file says 1..4)
  std::vector<StudySolver> solvers;
  int jobs = 1;
  StudySweeps sweeps;
  double agreement_tolerance = 1e-4;  ///< relative, between the solvers' best objectives
  bool plots = true;
  std::string smoothing_location;     ///< "file:line" of 'energy.smoothing' when the file sets it, for messages
};

/// Read a study file; a lander path in it is relative to the file's folder.
/// Throws InputError ("file:line: 'key.path': what") for every bad input.
Study load_study(const std::string& path);
/// Parse study text; `source` names it in messages, `base_dir` resolves a lander path.
Study parse_study(const std::string& text, const std::string& source, const std::string& base_dir = ".");

/// One combination of the sweep values (the base study when nothing is swept).
struct SweepPoint {
  int index = 0;                ///< 0-based, in expansion order
  std::string label;            ///< "base", or e.g. "gravity=mars, duration=50 s"
  GravityValue gravity;
  double step_length = 0.0;     ///< m
  double obstacle_height = 0.0; ///< m, tallest obstacle point (0: no obstacles)
  double duration = 0.0;        ///< s
};

/// The cartesian product of the sweep axes in the fixed order gravity,
/// step_length, obstacle_height, duration; the first axis varies slowest
/// (nested loops), values in file order. No sweeps: one point, "base".
std::vector<SweepPoint> expand_sweeps(const Study& study);

/// The lander and problem options at a sweep point. Via-point start times
/// (and forward positions) given in the file scale with the duration (and
/// the step length); obstacle heights scale so the tallest is the point's value.
LanderModel lander_at(const Study& study, const SweepPoint& point);
SwingProblemOptions problem_at(const Study& study, const SweepPoint& point);

/// The seed's own via points at a sweep point (SwingSetup::start()).
struct SeedReference {
  int point = 0;
  double objective = 0.0;       ///< J, the problem's objective (as the solvers see it)
  double exact_energy = 0.0;    ///< J, the same without smoothing
  double max_violation = 0.0;   ///< of the problem's bounds and constraints
  bool feasible = false;        ///< max_violation <= the feasibility tolerance (1e-6)
  std::vector<double> x;
};

/// A finished run with the sweep point and solver it belongs to.
struct StudyRun {
  int point = 0;
  int solver = 0;  ///< index into Study::solvers
  optim::RunRecord record;
};

struct StudyProgress {
  enum class Event { Started, BatchStarted, RunFinished, Finished };
  Event event = Event::Started;
  int runs_done = 0, runs_total = 0;
  int point = 0, points = 1;        ///< current sweep point (0-based) and their count
  std::string point_label, solver;  ///< what runs now (solver label)
  double best_energy = 0.0;         ///< J, best feasible objective at the current point; NaN: none yet
  double elapsed_s = 0.0;
  double remaining_s = -1.0;        ///< estimate; < 0: unknown
  bool interrupted = false;
  std::string last_run;             ///< RunFinished: "ipopt run 2: converged, 1.84068 J, 47 evaluations, 5.1 s"
};

/// "runs 3/6 | point 1/1 base | nlopt:slsqp | best 1.84068 J | elapsed 0:12 | left ~0:09".
std::string format_progress(const StudyProgress& progress);

struct StudyRunOptions {
  std::string output_dir;                   ///< created if missing
  int jobs = 0;                             ///< > 0 overrides the study's jobs
  const std::atomic<bool>* stop = nullptr;  ///< raise to interrupt (e.g. from SIGINT)
  std::function<void(const StudyProgress&)> progress;  ///< serialised calls
  int plots = -1;                           ///< -1: as the study says, 0: no, 1: yes
  /// Write into a folder that holds another study's results or other files
  /// (the files an earlier study wrote there are cleared first).
  bool force = false;
};

/// The best run of one (sweep point, solver) pair that ran.
struct StudyBatch {
  int point = 0, solver = 0;
  int best = -1;             ///< index into StudyResult::runs; -1: no run with a point
  double best_exact = 0.0;   ///< J, exact energy at the best point
};

struct StudyResult {
  std::vector<SweepPoint> points;
  std::vector<StudyBatch> batches;
  std::vector<SeedReference> seeds;  ///< one per evaluated sweep point
  std::vector<StudyRun> runs;        ///< finished runs, ordered by (point, solver, run index)
  int runs_total = 0;
  bool interrupted = false;
  double wall_time_s = 0.0;
  std::vector<std::string> files;    ///< written, relative to the output folder
  std::vector<std::string> warnings; ///< e.g. gnuplot missing
};

/// Check everything that can be checked before running: every sweep point
/// gives a valid problem, every solver accepts its options (an unknown
/// solver, an Ipopt option Ipopt rejects, a global NLopt algorithm without a
/// budget). Throws InputError naming the file, key and sweep point.
void validate_study(const Study& study);

/// Run the study and write the results folder (docs/studies.md). Results do
/// not depend on jobs. When `stop` is raised, running solvers return their
/// best point (status Stopped), nothing new starts, and every finished run
/// and the summary (marked interrupted) are still written.
StudyResult run_study(const Study& study, const StudyRunOptions& options);

// ---- writers (used by run_study; public for tests and own tools) ----------

/// runs.csv: "sweep_point,point,gravity[m/s^2],step_length[m],obstacle_height[m],duration[s],label," + optim::csv_header().
std::string study_csv_header();
/// A file-name-safe form of a solver label: "nlopt:mlsl(slsqp)" -> "nlopt-mlsl-slsqp".
std::string file_safe(const std::string& label);

}  // namespace landergait::problems
