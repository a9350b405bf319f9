#pragma once
// Studies: a YAML file naming a lander, a problem type (study_problem.hpp)
// and its options, the energy model, a list of solvers with their settings
// and optional sweeps (named axes or key paths into the study, its lander or
// the files its problem names);
// run_study() runs every (sweep point, solver, start) and writes a results
// folder (runs.csv/json, trajectories, summary.md, plots). The file format,
// the folder and the interruption semantics: docs/studies.md.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "landergait/model/lander_model.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::problems {

/// One solver entry of a study: a name known to optim::solve and its settings.
struct StudySolver {
  std::string name;             ///< e.g. "ipopt", "nlopt:slsqp"
  std::string label;            ///< unique within the study (default: the name); names output files
  int starts = 1;               ///< multi-start runs: run 0 from the problem's start point, then random starts
  std::uint64_t seed = 0;       ///< base seed of the multi-start
  optim::SolverOptions options; ///< budgets, feasibility tolerance, Ipopt and NLopt settings
  std::string location;         ///< "file:line: 'solvers[i]'" for messages
};

/// A gravity value of a sweep: a preset name or a vector (m/s^2, world frame).
struct GravityValue {
  std::string label;  ///< "moon", or the magnitude, e.g. "2.5"
  Vec3 vector = Vec3(0.0, 0.0, -1.62);
};

/// One sweep axis (docs/studies.md, "sweeps").
struct SweepAxis {
  enum class Kind { Gravity, ProblemAxis, KeyPath };
  Kind kind = Kind::KeyPath;
  std::string name;                   ///< "gravity", a problem type's axis ("duration"), or a key path
  std::string unit;                   ///< "m/s^2", "s", "m"; empty for key paths
  std::vector<GravityValue> gravity;  ///< Kind::Gravity
  std::vector<double> values;         ///< the other kinds, in file order
  std::vector<std::string> labels;    ///< a problem axis of choices: the text of value k is labels[k - 1]
  std::string location;               ///< "file:line: 'sweeps.<name>'"
  std::size_t size() const { return kind == Kind::Gravity ? gravity.size() : values.size(); }
};

/// Sweeps: each axis has a non-empty list; a sweep point is one combination.
/// Axes nest as gravity (slowest), the problem type's axes in the type's
/// order, then key paths in file order (fastest).
struct StudySweeps {
  std::vector<SweepAxis> axes;
  bool empty() const { return axes.empty(); }
  const SweepAxis* find(const std::string& name) const {
    for (const SweepAxis& a : axes)
      if (a.name == name) return &a;
    return nullptr;
  }
};

struct Study {
  std::string source;           ///< the study file (or the name given to parse_study)
  std::string base_dir = ".";   ///< resolves the files the study names
  std::string text;             ///< the file's text: re-read at every sweep point with its values applied
  std::string name;             ///< default: the file's stem
  std::string description;
  std::string lander_source;    ///< "embedded", the resolved lander file path, or "inline"
  LanderModel lander;           ///< as the file says (no sweep values)
  std::string problem_type;     ///< 'problem.type'
  std::shared_ptr<const StudyProblem> problem;  ///< as the file says (no sweep values)
  EnergyOptions energy;
  std::vector<StudySolver> solvers;
  int jobs = 1;
  StudySweeps sweeps;
  double agreement_tolerance = 1e-4;  ///< relative, between the solvers' best objectives
  bool plots = true;
  std::string smoothing_location;     ///< "file:line" of 'energy.smoothing' when the file sets it, for messages
  std::vector<std::string> input_files;  ///< the files it reads besides itself (lander, problem files), resolved, sorted
};

/// At most this many sweep points: each runs every solver's starts.
constexpr std::size_t kMaxSweepPoints = 1000;

/// Read a study file; a lander path in it is relative to the file's folder.
/// Throws InputError ("file:line: 'key.path': what") for every bad input.
Study load_study(const std::string& path);
/// Parse study text; `source` names it in messages, `base_dir` resolves a lander path.
Study parse_study(const std::string& text, const std::string& source, const std::string& base_dir = ".");

/// An axis's value at a sweep point.
struct SweepValue {
  SweepAxis::Kind kind = SweepAxis::Kind::KeyPath;
  std::string axis;   ///< SweepAxis::name
  std::string unit;
  double value = 0.0; ///< the number (gravity: the magnitude, m/s^2)
  std::string text;   ///< as labelled: "mars", "50 s", "300"
};

/// One combination of the sweep values (the base study when nothing is swept).
struct SweepPoint {
  int index = 0;                   ///< 0-based, in expansion order
  std::string label;               ///< "base", or e.g. "gravity=mars, duration=50 s"
  GravityValue gravity;            ///< the lander's gravity here (swept or as the lander says)
  std::vector<SweepValue> values;  ///< one per axis, in nesting order (gravity included when swept)
  /// The value of `axis` here; nullptr when it is not swept.
  const SweepValue* find(const std::string& axis) const {
    for (const SweepValue& v : values)
      if (v.axis == axis) return &v;
    return nullptr;
  }
};

/// The cartesian product of the sweep axes in nesting order (the first
/// varies slowest), values in file order. No sweeps: one point, "base".
std::vector<SweepPoint> expand_sweeps(const Study& study);

/// The lander and the problem at a sweep point: the study file re-read with
/// the point's key-path values applied to it (and to the lander or problem
/// files it names) before the strict read, then gravity and the problem
/// type's own axes. Throws InputError naming the sweep point and key.
LanderModel lander_at(const Study& study, const SweepPoint& point);
std::shared_ptr<const StudyProblem> problem_at(const Study& study, const SweepPoint& point);

/// The problem's reference point at a sweep point (StudyProblem::reference_point(): the paper's via points, a baseline gait).
struct ReferenceRun {
  int point = 0;
  double objective = 0.0;       ///< the problem's objective (as the solvers see it), in the problem's unit
  double exact_energy = 0.0;    ///< the same without smoothing (StudyProblem::exact_objective)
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
  double best_energy = 0.0;         ///< best feasible objective at the current point; NaN: none yet
  std::string unit = "J";           ///< the objective's unit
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
  /// Continue the study in output_dir: its finished runs (runs.json) are
  /// kept, only the others run. Refused for a folder of another study, and
  /// (unless `force`) when an input's SHA-256 differs from provenance.json's.
  bool resume = false;
  std::string command_line;                 ///< for provenance.json
};

/// The best run of one (sweep point, solver) pair that ran.
struct StudyBatch {
  int point = 0, solver = 0;
  int best = -1;             ///< index into StudyResult::runs; -1: no run with a point
  double best_exact = 0.0;   ///< exact objective at the best point (after the smoothing continuation)
  double best_smoothed = 0.0;  ///< the optimised (smoothed) objective there, at the continuation's last widths
  double smoothing_gap = 0.0;  ///< |best_smoothed - best_exact| / |best_exact|
  int continuation_rounds = 0; ///< re-solves with tighter smoothing
  std::vector<double> best_x;  ///< the reported point (the continuation's)
};

struct StudyResult {
  std::vector<SweepPoint> points;
  std::vector<StudyBatch> batches;
  std::vector<ReferenceRun> references;  ///< one per evaluated sweep point
  std::vector<StudyRun> runs;        ///< finished runs, ordered by (point, solver, run index)
  int runs_total = 0;
  int resumed = 0;                   ///< finished runs kept from the folder (resume)
  bool interrupted = false;
  double wall_time_s = 0.0;
  std::vector<std::string> files;    ///< written, relative to the output folder
  std::vector<std::string> warnings; ///< e.g. gnuplot missing
};

/// What a study would run, for `study --check`: one paragraph naming the
/// sweep points, the runs and every solver with its options.
std::string describe_study(const Study& study);

/// Whether `folder` can be resumed with this study's inputs: empty when it
/// holds no runs or its provenance.json records the same input hashes; else,
/// with `force`, what differs, and without it throws InputError saying so.
std::string check_resume(const Study& study, const std::string& folder, bool force);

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

/// runs.csv: "sweep_point,point,gravity[m/s^2]," + one column per other sweep
/// axis ("duration[s]", "lander.body.mass_properties.mass") + "label," +
/// optim::csv_header() + ",variables,active_bounds,active_constraints,exact_objective".
std::string study_csv_header(const Study& study);
/// A file-name-safe form of a solver label: "nlopt:mlsl(slsqp)" -> "nlopt-mlsl-slsqp".
std::string file_safe(const std::string& label);

}  // namespace landergait::problems
