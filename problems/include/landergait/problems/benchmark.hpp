#pragma once
// Benchmark suites and campaigns (docs/benchmarks.md). A suite is a set of
// named, versioned problems (data files read through the study problem
// types) and solvers; a campaign runs problems x solvers x budgets x seeds,
// writes every run's record as it ends (runs/<id>.json, atomic; runs.csv and
// runs.json, rewritten atomically), resumes without rerunning finished runs,
// and reports success rates, performance and data profiles and ECDFs
// (benchmark_profiles.hpp). Records do not depend on jobs or MPI ranks.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::problems {

/// How the best-known objective was found (kept with the problem so a
/// record can be checked and redone).
struct BestKnown {
  double objective = std::numeric_limits<double>::quiet_NaN();
  std::string solver, budget, date, how;
  std::uint64_t seed = 0;
};

struct BenchmarkProblem {
  std::string name;                  ///< unique in the suite; names files
  int version = 1;                   ///< raise when the definition changes: old records no longer count
  std::string description;
  std::string type;                  ///< 'problem.type' (study problem type), or "c++"
  std::string source;                ///< file it was read from
  std::string sha256;                ///< of the definition file's bytes (every record names it)
  /// The files the definition refers to (role "lander" or "problem file", path
  /// as read): copied with their SHA-256 into a campaign's inputs/.
  std::vector<std::pair<std::string, std::string>> input_files;
  int dimension = 0;                 ///< variables, checked against the built problem
  int constraints = 0;               ///< constraint rows, checked likewise
  BestKnown best;                    ///< f_best
  double reference_objective = 0.0;  ///< f_0: the objective at the reference point
  std::string reference_name;        ///< "paper", "baseline", "start"
  optim::ProblemFactory factory;     ///< a fresh problem per run
  std::shared_ptr<const StudyProblem> study_problem;  ///< null for problems built in C++
};

/// A solver of a suite: a registered name and its own settings (checked by the solver).
struct BenchmarkSolver {
  std::string name;
  nlohmann::json options = nlohmann::json::object();
};

struct BenchmarkSuite {
  std::string name;
  int version = 1;
  std::string description, source;
  std::vector<BenchmarkProblem> problems;
  std::vector<BenchmarkSolver> solvers;
  int runs = 15;                              ///< seeds per (problem, solver, budget)
  std::vector<double> budgets{100.0};         ///< objective evaluations, in multiples of (n + 1)
  double max_wall_time = 60.0;                ///< s per run (a cap; budgets are evaluations)
  double feasibility_tolerance = 1e-6;        ///< the stated tolerance of "feasible"
  std::uint64_t seed = 1;                     ///< base of every run's seed
};

/// Reads a suite file (or a folder holding suite.yaml); problem files are
/// relative to it. Builds every problem and checks its dimension,
/// constraint count, reference and best-known objective (f_0 > f_best).
/// Throws InputError ("file:line: 'key': what").
BenchmarkSuite load_benchmark_suite(const std::string& path);
/// Reads one benchmark problem file.
BenchmarkProblem load_benchmark_problem(const std::string& path);

/// One run of a campaign: everything it depends on.
struct PlannedRun {
  std::string id;               ///< "problem.solver.b100.s03", file-name safe, unique
  int problem = 0, solver = 0;  ///< indices into the suite
  int seed_index = 0;           ///< instance k: the same start point for every solver
  double budget = 0.0;          ///< multiple of (n + 1)
  long max_evaluations = 0;
  std::uint64_t seed = 0;       ///< optim::derive_run_seed(suite.seed, seed_index)
};

/// A finished run with what it ran on: the program (version, commit, sample
/// kernel), the problem (name, version, hash of its definition file) and
/// the solver's options as given (`run.options` holds them in full).
struct BenchmarkRecord {
  std::string id, suite;
  int suite_version = 0;
  std::string program_version, commit, kernel;
  std::string problem;
  int problem_version = 0, dimension = 0, constraints = 0;
  std::string problem_sha256;
  std::string solver;
  nlohmann::json solver_options = nlohmann::json::object();
  int seed_index = 0;
  double budget = 0.0;
  long max_evaluations = 0;
  double max_wall_time = 0.0, feasibility_tolerance = 0.0;
  optim::RunRecord run;
};
nlohmann::json to_json(const BenchmarkRecord& record);
BenchmarkRecord benchmark_record_from_json(const nlohmann::json& j);
std::string benchmark_csv_header();
std::string benchmark_csv_row(const BenchmarkRecord& record);

struct CampaignProgress {
  int done = 0, total = 0;   ///< runs of this process, resumed ones included
  int resumed = 0;
  double elapsed_s = 0.0;
  std::string last;          ///< "swing_k3_moon ipopt b100 s03: converged, 1.79 J, 412 evaluations, 0.8 s"
};

struct CampaignOptions {
  std::vector<std::string> problems, solvers;  ///< subsets by name (solvers not in the suite: default options)
  int runs = 0;                                ///< > 0 overrides the suite's
  std::vector<double> budgets;                 ///< non-empty overrides the suite's
  double max_wall_time = -1.0;                 ///< >= 0 overrides the suite's (0: none)
  int jobs = 1;                                ///< parallel runs (worker processes)
  std::string output_dir;
  bool resume = false;
  bool plots = true;
  const std::atomic<bool>* stop = nullptr;
  std::function<void(const CampaignProgress&)> progress;
  /// MPI (or any split): this process runs the planned runs with
  /// index % ranks == rank; `gather` sends its records' JSON to the first
  /// process and returns every process's there (elsewhere: anything). Only
  /// rank 0 writes the summary files.
  int rank = 0, ranks = 1;
  std::function<std::vector<std::string>(const std::string&)> gather;
  /// Called by every process after its checks and before it writes
  /// anything: no rank may write into a folder another rank is still checking.
  std::function<void()> barrier;
};

struct CampaignResult {
  std::vector<PlannedRun> plan;
  std::vector<BenchmarkRecord> records;  ///< rank 0: every finished run, ordered as the plan
  int resumed = 0, ran = 0;
  bool interrupted = false;
  double wall_time_s = 0.0;
  std::vector<std::string> files, warnings;
};

/// Every check before anything runs: problem and solver names (unknown ones
/// listed), budgets > 0, runs > 0, each solver's options, and with resume a
/// folder of the same suite and version. Throws InputError.
std::vector<PlannedRun> plan_campaign(BenchmarkSuite& suite, const CampaignOptions& options);
CampaignResult run_campaign(BenchmarkSuite suite, const CampaignOptions& options);

/// The reports of a set of records: summary.md and, with plots, the
/// profiles, ECDF and convergence plots (PNG via gnuplot, scripts kept).
/// Returns the files written (relative to the folder).
std::vector<std::string> write_benchmark_report(const BenchmarkSuite& suite, const std::vector<BenchmarkRecord>& records,
                                                const std::string& folder, bool plots, std::vector<std::string>& warnings);

}  // namespace landergait::problems
