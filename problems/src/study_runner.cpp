// Running a study: validate everything first, then for every sweep point
// evaluate the problem's reference point and run each solver's multi-start, writing
// runs.csv/runs.json as runs finish; at the end (or on interruption) the
// trajectories, summary and plots.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/problems/provenance.hpp"
#include "results_folder.hpp"
#include "study_detail.hpp"
#include "study_documents.hpp"

namespace landergait::problems {

namespace fs = std::filesystem;
using detail::StudyState;

namespace {

std::string point_context(const Study& study, const SweepPoint& p) {
  return study.source + ": sweep point " + std::to_string(p.index + 1) + " (" + p.label + ")";
}

std::shared_ptr<const StudyProblem> make_problem_at(const Study& study, const SweepPoint& p) {
  return detail::model_at(study, p).problem;
}

bool not_started(const optim::RunRecord& r) { return r.status == optim::Status::Stopped && r.objective_evaluations == 0; }

ReferenceRun evaluate_reference(const StudyProblem& problem, int point) {
  ReferenceRun s;
  s.point = point;
  const Eigen::VectorXd x = problem.reference_point();
  s.x.assign(x.data(), x.data() + x.size());
  const std::unique_ptr<optim::Problem> p = problem.make_problem();
  s.objective = p->objective(x);
  s.max_violation = p->max_violation(x, p->constraints(x));
  s.feasible = s.max_violation <= optim::RunOptions{}.feasibility_tolerance;
  s.exact_energy = problem.exact_objective(x);
  return s;
}

/// Remaining time from the mean wall time of each solver's finished runs:
/// elapsed * (work left) / (work done), so parallel jobs are accounted for.
class Estimator {
 public:
  void add(int solver, double wall) {
    sum_[solver] += wall;
    count_[solver] += 1;
    total_ += wall;
    n_ += 1;
  }
  double remaining(const std::map<int, int>& runs_left, double elapsed) const {
    if (n_ == 0 || total_ <= 0.0) return -1.0;
    double left = 0.0;
    for (const auto& [solver, count] : runs_left) {
      const auto it = count_.find(solver);
      const double mean = it != count_.end() ? sum_.at(solver) / it->second : total_ / n_;
      left += mean * count;
    }
    return elapsed * left / total_;
  }

 private:
  std::map<int, double> sum_;
  std::map<int, int> count_;
  double total_ = 0.0;
  int n_ = 0;
};

/// The study file (as read) and every file it reads, in that order.
std::vector<InputToRecord> study_inputs(const Study& study) {
  std::vector<InputToRecord> inputs{{"study", study.source, &study.text}};
  for (const std::string& f : study.input_files) inputs.push_back({f == study.lander_source ? "lander" : "problem file", f, nullptr});
  return inputs;
}

/// Every solver's options as the runs get them (budgets and tolerances included).
nlohmann::json solver_options_json(const Study& study) {
  nlohmann::json solvers = nlohmann::json::array();
  for (const StudySolver& v : study.solvers) {
    nlohmann::json run = optim::to_json(v.options.run);
    for (const char* per_run : {"seed", "run_index", "has_stop_flag", "custom_start"}) run.erase(per_run);  // set per run from the seed below
    solvers.push_back({{"label", v.label},
                       {"name", v.name},
                       {"starts", v.starts},
                       {"seed", v.seed},
                       {"run", run},
                       {"solver", optim::make_solver(v.name)->option_values(v.options)}});
  }
  return solvers;
}

/// The finished runs recorded in the folder's runs.json (a resume keeps
/// them); runs that were stopped, or that this study does not have, run again.
std::vector<StudyRun> finished_runs(const StudyState& s) {
  std::vector<StudyRun> kept;
  const fs::path file = s.out / "runs.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return kept;
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": --resume: unreadable run records: " + e.what() + " (run without --resume to start again)");
  }
  std::set<std::tuple<int, int, int>> seen;
  for (const nlohmann::json& r : j.value("runs", nlohmann::json::array())) {
    try {
      StudyRun run;
      run.point = r.at("sweep_point").get<int>() - 1;
      const std::string label = r.at("label").get<std::string>();
      run.solver = -1;
      for (std::size_t i = 0; i < s.study->solvers.size(); ++i)
        if (s.study->solvers[i].label == label) run.solver = static_cast<int>(i);
      run.record = r.at("record").get<optim::RunRecord>();
      const bool known = run.point >= 0 && run.point < static_cast<int>(s.points.size()) && run.solver >= 0 &&
                         run.record.run_index >= 0 && run.record.run_index < s.study->solvers[static_cast<std::size_t>(run.solver)].starts;
      if (!known || run.record.status == optim::Status::Stopped) continue;
      if (seen.insert({run.point, run.solver, run.record.run_index}).second) kept.push_back(std::move(run));
    } catch (const std::exception& e) {
      throw InputError(file.string() + ": --resume: unreadable run record: " + e.what() + " (run without --resume to start again)");
    }
  }
  return kept;
}

}  // namespace

void validate_study(const Study& study) {
  if (study.solvers.empty()) throw InputError(study.source + ": 'solvers': empty list: give at least one solver");
  const std::vector<SweepPoint> points = expand_sweeps(study);
  std::vector<std::shared_ptr<const StudyProblem>> problems;
  for (const SweepPoint& p : points) {
    problems.push_back(make_problem_at(study, p));
    problems.back()->check(point_context(study, p));
  }
  // Each solver once, with the stop flag already raised: configuration
  // errors (a bad Ipopt option, a global algorithm without a budget) come
  // back as InvalidInput before any evaluation; anything else stops at once.
  const std::atomic<bool> raised{true};
  for (const StudySolver& s : study.solvers) {
    try {
      optim::validate_solver_name(s.name);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.location + ": " + e.what());
    }
    optim::SolverOptions o = s.options;
    o.run.stop = &raised;
    const std::unique_ptr<optim::Problem> problem = problems.front()->make_problem();
    const optim::RunRecord r = optim::solve(s.name, *problem, o);
    if (r.status == optim::Status::InvalidInput) {
      std::string what = r.message;  // in study-file terms
      for (const std::string key : {"max_evaluations", "max_wall_time"})
        for (std::size_t at; (at = what.find("RunOptions::" + key)) != std::string::npos;) what.replace(at, 12 + key.size(), key);
      if (what.rfind(s.name, 0) != 0) what = s.name + ": " + what;
      throw InputError(s.location + ": " + what);
    }
  }
}

std::string check_resume(const Study& study, const std::string& folder, bool force) {
  std::error_code ec;
  if (!fs::exists(fs::path(folder) / "runs.json", ec)) return "";
  const std::string changed = compare_inputs(recorded_inputs(folder), study_inputs(study));
  if (!changed.empty() && !force)
    throw InputError(folder + ": --resume: the inputs differ from those of the runs there (provenance.json): " + changed +
                     "; use --force to resume anyway, or run without --resume to start again");
  return changed;
}

std::string describe_study(const Study& study) {
  const std::vector<SweepPoint> points = expand_sweeps(study);
  int starts = 0;
  for (const StudySolver& v : study.solvers) starts += v.starts;
  std::ostringstream out;
  out << "study " << study.name << " (" << study.source << ") is valid: " << study.problem->summary() << " on " << study.lander.name
      << " (" << study.lander_source << "); " << points.size() << " sweep point" << (points.size() == 1 ? "" : "s");
  if (!study.sweeps.empty()) {
    out << " (";
    for (std::size_t i = 0; i < study.sweeps.axes.size(); ++i)
      out << (i ? " x " : "") << study.sweeps.axes[i].name << ": " << study.sweeps.axes[i].size() << " values";
    out << ")";
  }
  out << " x " << starts << " start" << (starts == 1 ? "" : "s") << " = " << points.size() * static_cast<std::size_t>(starts)
      << " runs, jobs " << study.jobs << "; solvers:";
  for (std::size_t i = 0; i < study.solvers.size(); ++i) {
    const StudySolver& v = study.solvers[i];
    const optim::RunOptions& r = v.options.run;
    out << (i ? ";" : "") << " " << v.label << (v.label != v.name ? " (" + v.name + ")" : "") << " x " << v.starts << ", seed " << v.seed
        << ", max_evaluations " << (r.max_evaluations > 0 ? std::to_string(r.max_evaluations) : std::string("unlimited"))
        << ", max_wall_time " << (r.max_wall_time > 0.0 ? detail::format_number(r.max_wall_time) + " s" : std::string("unlimited"))
        << ", feasibility_tolerance " << detail::format_number(r.feasibility_tolerance);
  }
  out << ". Every sweep point gives a valid problem and every solver accepts its options; no solver ran and nothing was written.";
  return out.str();
}

std::string format_progress(const StudyProgress& p) {
  std::ostringstream out;
  const int width = 20;
  const int filled = p.runs_total > 0 ? width * p.runs_done / p.runs_total : 0;
  out << '[' << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(width - filled), '.')
      << "] " << p.runs_done << '/' << p.runs_total << " runs";
  if (p.points > 1) out << " | point " << p.point + 1 << '/' << p.points << ' ' << p.point_label;
  if (!p.solver.empty() && p.event != StudyProgress::Event::Finished) out << " | " << p.solver;
  out << " | best " << (std::isnan(p.best_energy) ? std::string("-") : detail::format_number(p.best_energy) + " " + p.unit);
  out << " | elapsed " << detail::format_duration(p.elapsed_s);
  if (p.event == StudyProgress::Event::Finished)
    out << (p.interrupted ? " | interrupted" : " | done");
  else
    out << " | left " << (p.remaining_s < 0.0 ? std::string("?") : "~" + detail::format_duration(p.remaining_s));
  return out.str();
}

StudyResult run_study(const Study& study, const StudyRunOptions& options) {
  validate_study(study);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const std::atomic<bool>* stop = options.stop;
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };

  StudyState s;
  s.study = &study;
  s.out = options.output_dir.empty() ? fs::path("results") / study.name : fs::path(options.output_dir);
  s.points = expand_sweeps(study);
  for (const SweepPoint& p : s.points) s.problems.push_back(make_problem_at(study, p));
  s.jobs = options.jobs > 0 ? options.jobs : study.jobs;
  {
    std::set<std::string> used;
    for (const StudySolver& v : study.solvers) {
      std::string f = file_safe(v.label);
      for (int k = 2; !used.insert(f).second; ++k) f = file_safe(v.label) + "-" + std::to_string(k);
      s.solver_files.push_back(f);
    }
  }
  int starts = 0;
  for (const StudySolver& v : study.solvers) starts += v.starts;
  s.runs_total = static_cast<int>(s.points.size()) * starts;

  // Locked for this run; an earlier run's files are cleared (they would be
  // mistaken for this one's), another study's are refused unless forced.
  // A resume clears nothing and keeps the finished runs of the same inputs.
  std::error_code ec;
  const std::string identity = study.name + " (" + fs::absolute(study.source, ec).lexically_normal().string() + ")";
  const std::vector<InputToRecord> inputs = study_inputs(study);
  std::unique_ptr<detail::ResultsFolder> folder;
  if (options.resume) {
    folder = std::make_unique<detail::ResultsFolder>(s.out, identity, detail::ResultsFolder::Resume{});
    const std::string changed = check_resume(study, s.out.string(), options.force);
    if (!changed.empty()) s.warnings.push_back("resumed although the inputs differ (--force): " + changed);
    s.runs = finished_runs(s);
  } else {
    folder = std::make_unique<detail::ResultsFolder>(s.out, identity, options.force);
  }
  fs::create_directories(s.out / "trajectories", ec);
  if (ec) throw OutputError(s.out.string() + ": cannot create the results folder: " + ec.message());
  const int resumed = static_cast<int>(s.runs.size());
  s.provenance = current_provenance(options.command_line,
                                    {{"solvers", solver_options_json(study)}, {"jobs", s.jobs}, {"resumed_runs", resumed}});
  copy_inputs(s.out, inputs, s.provenance);
  write_provenance(s.out, s.provenance);

  StudyProgress progress;
  progress.runs_total = s.runs_total;
  progress.points = static_cast<int>(s.points.size());
  progress.best_energy = std::numeric_limits<double>::quiet_NaN();
  progress.unit = study.problem->objective_unit();
  Estimator estimator;
  std::map<int, int> runs_left;
  for (std::size_t i = 0; i < study.solvers.size(); ++i)
    runs_left[static_cast<int>(i)] = study.solvers[i].starts * static_cast<int>(s.points.size());
  for (const StudyRun& r : s.runs) runs_left[r.solver] -= 1;
  progress.runs_done = resumed;
  const auto report = [&](StudyProgress::Event event) {
    progress.event = event;
    progress.elapsed_s = elapsed();
    progress.remaining_s = estimator.remaining(runs_left, progress.elapsed_s);
    progress.interrupted = stopped();
    if (options.progress) options.progress(progress);
  };
  report(StudyProgress::Event::Started);
  detail::write_runs(s);

  for (std::size_t pi = 0; pi < s.points.size() && !stopped(); ++pi) {
    const int point = static_cast<int>(pi);
    progress.point = point;
    progress.point_label = s.points[pi].label;
    progress.best_energy = std::numeric_limits<double>::quiet_NaN();
    const StudyProblem& problem = *s.problems[pi];
    s.references.push_back(evaluate_reference(problem, point));
    {
      const std::string file = "trajectories/p" + std::to_string(point + 1) + "_" + file_safe(problem.reference_name()) + ".csv";
      const ReferenceRun& reference = s.references.back();
      problem.write_solution(s.out / file, Eigen::Map<const Eigen::VectorXd>(reference.x.data(), static_cast<Eigen::Index>(reference.x.size())));
      s.reference_files.push_back(file);
    }
    for (std::size_t si = 0; si < study.solvers.size() && !stopped(); ++si) {
      const int solver = static_cast<int>(si);
      const StudySolver& v = study.solvers[si];
      s.batch(point, solver).started = true;
      progress.solver = v.label;
      report(StudyProgress::Event::BatchStarted);

      optim::MultiStartOptions ms;
      ms.runs = v.starts;
      ms.jobs = s.jobs;
      ms.base_seed = v.seed;
      for (const StudyRun& r : s.runs)
        if (r.point == point && r.solver == solver) ms.skip_runs.push_back(r.record.run_index);
      ms.on_run_finished = [&](const optim::RunRecord& r) {
        if (not_started(r)) return;  // stopped before it began: nothing to keep
        s.runs.push_back({point, solver, r});
        estimator.add(solver, r.wall_time_s);
        runs_left[solver] -= 1;
        progress.runs_done += 1;
        if (r.feasible && (std::isnan(progress.best_energy) || r.best_objective < progress.best_energy))
          progress.best_energy = r.best_objective;
        detail::write_runs(s);  // a run that finished is on disk, whatever happens next
        progress.last_run = v.label + " run " + std::to_string(r.run_index) + ": " + std::string(optim::to_string(r.status)) + ", " +
                            (r.feasible ? detail::format_number(r.best_objective) + " " + progress.unit : std::string("infeasible")) + ", " +
                            std::to_string(r.objective_evaluations) + " evaluations, " + detail::format_number(r.wall_time_s, 3) + " s (CPU " +
                            detail::format_number(r.cpu_time_s, 3) + " s)";
        report(StudyProgress::Event::RunFinished);
      };
      optim::SolverOptions so = v.options;
      so.run.stop = stop;
      const std::shared_ptr<const StudyProblem> shared = s.problems[pi];
      const optim::ProblemFactory factory = [shared] { return shared->make_problem(); };
      optim::run_multistart(factory, v.name, so, ms);

      detail::Batch& b = s.batch(point, solver);
      b.best = detail::best_run(s.runs, point, solver);
      if (b.best >= 0) {
        const optim::RunRecord& best = s.runs[static_cast<std::size_t>(b.best)].record;
        Eigen::VectorXd bx = Eigen::Map<const Eigen::VectorXd>(best.best_x.data(), static_cast<Eigen::Index>(best.best_x.size()));
        if (best.feasible && !stopped()) {
          // Results are reported on the exact objective: tighten the smoothing until the optimised one agrees.
          b.continuation = continue_smoothing(problem, v.name, so, bx, best.best_objective);
          bx = b.continuation->x;
          b.continued_report = problem.describe(bx);
          if (!b.continuation->warning.empty())
            s.warnings.push_back("point " + std::to_string(point + 1) + ", " + v.label + ": " + b.continuation->warning);
        }
        b.trajectory = "trajectories/p" + std::to_string(point + 1) + "_" + s.solver_files[si] + ".csv";
        try {
          b.best_exact = problem.write_solution(s.out / b.trajectory, bx);
        } catch (const std::exception& e) {
          s.warnings.push_back("point " + std::to_string(point + 1) + ", " + v.label + ": no trajectory: " + e.what());
          b.trajectory.clear();
        }
      }
    }
  }

  s.interrupted = stopped();
  s.complete = !s.interrupted && progress.runs_done == s.runs_total;
  s.wall_time_s = elapsed();
  detail::sort_runs(s.runs);
  // best indices refer to the sorted order from here on
  for (auto& [key, b] : s.batches) b.best = detail::best_run(s.runs, key.first, key.second);
  detail::write_runs(s);
  s.files.push_back("summary.json");
  s.files.push_back("provenance.json");
  for (const ProvenanceInput& i : s.provenance.inputs) s.files.push_back(i.copy);
  s.files.push_back("runs.csv");
  s.files.push_back("runs.json");
  for (const std::string& f : s.reference_files) s.files.push_back(f);
  for (const auto& [key, b] : s.batches)
    if (!b.trajectory.empty()) s.files.push_back(b.trajectory);
  const bool plots = options.plots < 0 ? study.plots : options.plots > 0;
  detail::write_plots(s, plots);  // the scripts always, gnuplot when plots are on
  s.files.insert(s.files.begin(), "summary.md");
  s.wall_time_s = elapsed();
  detail::write_summary(s);
  detail::write_summary_json(s);
  folder->record(s.files);
  report(StudyProgress::Event::Finished);

  StudyResult result;
  result.points = s.points;
  for (const auto& [key, b] : s.batches)
    if (b.started) {
      StudyBatch out{key.first, key.second, b.best, b.best_exact, 0.0, 0.0, 0, {}};
      if (b.continuation) {
        out.best_smoothed = b.continuation->smoothed;
        out.smoothing_gap = b.continuation->gap;
        out.continuation_rounds = static_cast<int>(b.continuation->rounds.size()) - 1;
        out.best_x.assign(b.continuation->x.data(), b.continuation->x.data() + b.continuation->x.size());
      } else if (b.best >= 0) {
        const optim::RunRecord& r = s.runs[static_cast<std::size_t>(b.best)].record;
        out.best_smoothed = r.best_objective;
        out.smoothing_gap = std::abs(r.best_objective - b.best_exact) / std::max(std::abs(b.best_exact), 1e-300);
        out.best_x = r.best_x;
      }
      result.batches.push_back(std::move(out));
    }
  result.references = s.references;
  result.runs = s.runs;
  result.runs_total = s.runs_total;
  result.resumed = resumed;
  result.interrupted = s.interrupted;
  result.wall_time_s = s.wall_time_s;
  result.files = s.files;
  result.warnings = s.warnings;
  return result;
}

}  // namespace landergait::problems
