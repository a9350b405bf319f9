// Running a benchmark campaign (docs/benchmarks.md, "Campaigns"): the plan,
// the checks before anything runs, runs in worker processes, one record file
// per finished run, resume, and the split across processes (MPI ranks).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "landergait/build_info.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/optim/parallel_runs.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/benchmark.hpp"
#include "landergait/problems/study.hpp"

namespace landergait::problems {

namespace {

namespace fs = std::filesystem;

constexpr const char* kManifest = "campaign.json";

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

std::string two_digits(int k) { return (k < 10 ? "0" : "") + std::to_string(k); }

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

nlohmann::json manifest_of(const BenchmarkSuite& s) {
  nlohmann::json problems = nlohmann::json::object();
  for (const BenchmarkProblem& p : s.problems) problems[p.name] = p.version;
  return {{"suite", s.name}, {"suite_version", s.version}, {"problems", problems}};
}

/// Refuses a folder that holds another suite's (or version's) campaign, and
/// without resume any earlier campaign.
void check_folder(const BenchmarkSuite& s, const CampaignOptions& o) {
  const fs::path dir(o.output_dir);
  std::error_code ec;
  const fs::path manifest = dir / kManifest;
  if (!fs::exists(manifest, ec)) {
    if (o.resume && fs::exists(dir / "runs", ec))
      throw InputError(o.output_dir + ": --resume: has run records but no " + kManifest + ": not a lander-gait bench folder");
    return;
  }
  nlohmann::json m;
  try {
    std::ifstream in(manifest);
    m = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(manifest.string() + ": unreadable campaign manifest: " + e.what());
  }
  const std::string suite = m.value("suite", std::string());
  const int version = m.value("suite_version", 0);
  if (!o.resume)
    throw InputError(o.output_dir + ": holds a campaign of suite '" + suite + "' version " + std::to_string(version) +
                     ": pass --resume to continue it, or choose another -o");
  if (suite != s.name || version != s.version)
    throw InputError(o.output_dir + ": --resume: the folder holds suite '" + suite + "' version " + std::to_string(version) +
                     ", not '" + s.name + "' version " + std::to_string(s.version) + " (" + s.source +
                     "): records of another suite version do not count; choose another -o");
}

/// Finished records of earlier runs by id (unreadable or stopped ones are run again).
std::map<std::string, BenchmarkRecord> earlier_records(const std::string& folder, std::vector<std::string>& warnings) {
  std::map<std::string, BenchmarkRecord> out;
  std::error_code ec;
  const fs::path runs = fs::path(folder) / "runs";
  if (!fs::is_directory(runs, ec)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(runs)) {
    if (e.path().extension() != ".json") continue;
    try {
      std::ifstream in(e.path());
      BenchmarkRecord r = benchmark_record_from_json(nlohmann::json::parse(in));
      if (r.run.status == optim::Status::Stopped) continue;
      out[r.id] = std::move(r);
    } catch (const std::exception& x) {
      warnings.push_back(e.path().string() + ": unreadable record, run again (" + x.what() + ")");
    }
  }
  return out;
}

std::string describe(const BenchmarkRecord& r) {
  std::ostringstream s;
  s << r.problem << " " << r.solver << " b" << format_number(r.budget) << " s" << two_digits(r.seed_index) << ": "
    << optim::to_string(r.run.status);
  if (r.run.feasible) s << ", " << format_number(r.run.best_objective);
  s << ", " << r.run.objective_evaluations << " evaluations, " << std::fixed;
  s.precision(2);
  s << r.run.wall_time_s << " s";
  return s.str();
}

}  // namespace

// ---- records -----------------------------------------------------------------

nlohmann::json to_json(const BenchmarkRecord& r) {
  return {{"id", r.id},
          {"suite", r.suite},
          {"suite_version", r.suite_version},
          {"program_version", r.program_version},
          {"commit", r.commit},
          {"kernel", r.kernel},
          {"problem", r.problem},
          {"problem_version", r.problem_version},
          {"problem_sha256", r.problem_sha256},
          {"dimension", r.dimension},
          {"constraints", r.constraints},
          {"solver", r.solver},
          {"solver_options", r.solver_options},
          {"seed_index", r.seed_index},
          {"budget", r.budget},
          {"max_evaluations", r.max_evaluations},
          {"max_wall_time", r.max_wall_time},
          {"feasibility_tolerance", r.feasibility_tolerance},
          {"run", optim::to_json(r.run)}};
}

BenchmarkRecord benchmark_record_from_json(const nlohmann::json& j) {
  BenchmarkRecord r;
  r.id = j.at("id").get<std::string>();
  r.suite = j.at("suite").get<std::string>();
  r.suite_version = j.at("suite_version").get<int>();
  r.program_version = j.at("program_version").get<std::string>();
  r.commit = j.at("commit").get<std::string>();
  r.kernel = j.at("kernel").get<std::string>();
  r.problem = j.at("problem").get<std::string>();
  r.problem_version = j.at("problem_version").get<int>();
  r.problem_sha256 = j.at("problem_sha256").get<std::string>();
  r.dimension = j.at("dimension").get<int>();
  r.constraints = j.at("constraints").get<int>();
  r.solver = j.at("solver").get<std::string>();
  r.solver_options = j.at("solver_options");
  r.seed_index = j.at("seed_index").get<int>();
  r.budget = j.at("budget").get<double>();
  r.max_evaluations = j.at("max_evaluations").get<long>();
  r.max_wall_time = j.at("max_wall_time").get<double>();
  r.feasibility_tolerance = j.at("feasibility_tolerance").get<double>();
  r.run = j.at("run").get<optim::RunRecord>();
  return r;
}

std::string benchmark_csv_header() {
  return "id,suite,suite_version,program_version,commit,kernel,problem,problem_version,problem_sha256,dimension,constraints,bench_solver,solver_options,seed_index,budget,"
         "max_evaluations,max_wall_time,feasibility_tolerance," +
         optim::csv_header();
}

std::string benchmark_csv_row(const BenchmarkRecord& r) {
  std::ostringstream s;
  s << csv_quote(r.id) << ',' << csv_quote(r.suite) << ',' << r.suite_version << ',' << csv_quote(r.program_version) << ','
    << csv_quote(r.commit) << ',' << csv_quote(r.kernel) << ',' << csv_quote(r.problem) << ',' << r.problem_version << ','
    << r.problem_sha256 << ',' << r.dimension << ',' << r.constraints << ',' << csv_quote(r.solver) << ','
    << csv_quote(r.solver_options.dump()) << ',' << r.seed_index << ',' << format_number(r.budget) << ','
    << r.max_evaluations << ',' << format_number(r.max_wall_time) << ',' << format_number(r.feasibility_tolerance) << ','
    << optim::csv_row(r.run);
  return s.str();
}

// ---- plan --------------------------------------------------------------------

std::vector<PlannedRun> plan_campaign(BenchmarkSuite& s, const CampaignOptions& o) {
  if (!o.problems.empty()) {
    std::vector<BenchmarkProblem> chosen;
    for (const std::string& name : o.problems) {
      const auto it = std::find_if(s.problems.begin(), s.problems.end(), [&](const BenchmarkProblem& p) { return p.name == name; });
      if (it == s.problems.end()) {
        std::vector<std::string> known;
        for (const auto& p : s.problems) known.push_back(p.name);
        throw InputError("--problems: unknown problem '" + name + "' (suite '" + s.name + "' has: " + join(known) + ")");
      }
      if (std::none_of(chosen.begin(), chosen.end(), [&](const BenchmarkProblem& p) { return p.name == name; })) chosen.push_back(*it);
    }
    s.problems = std::move(chosen);
  }
  if (!o.solvers.empty()) {
    std::vector<BenchmarkSolver> chosen;
    for (const std::string& name : o.solvers) {
      const auto it = std::find_if(s.solvers.begin(), s.solvers.end(), [&](const BenchmarkSolver& b) { return b.name == name; });
      BenchmarkSolver b = it != s.solvers.end() ? *it : BenchmarkSolver{name, nlohmann::json::object()};
      if (std::none_of(chosen.begin(), chosen.end(), [&](const BenchmarkSolver& c) { return c.name == b.name; })) chosen.push_back(b);
    }
    s.solvers = std::move(chosen);
  }
  for (const BenchmarkSolver& b : s.solvers) {
    try {
      optim::SolverOptions scratch;
      optim::make_solver(b.name)->apply_options(b.options, scratch);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("solver '") + b.name + "': " + e.what());
    }
  }
  if (o.runs < 0) throw InputError("--runs: must be at least 1, got " + std::to_string(o.runs));
  if (o.runs > 0) s.runs = o.runs;
  if (!o.budgets.empty()) s.budgets = o.budgets;
  for (double b : s.budgets)
    if (!(b > 0.0) || !std::isfinite(b))
      throw InputError("--budget: each budget is a positive multiple of n + 1 evaluations, got " + format_number(b));
  if (o.max_wall_time >= 0.0) s.max_wall_time = o.max_wall_time;
  if (o.jobs < 1) throw InputError("--jobs: must be at least 1, got " + std::to_string(o.jobs));
  if (o.ranks < 1 || o.rank < 0 || o.rank >= o.ranks) throw InputError("campaign: rank " + std::to_string(o.rank) + " of " + std::to_string(o.ranks));
  if (!o.output_dir.empty()) check_folder(s, o);

  std::vector<PlannedRun> plan;
  std::set<std::string> ids;
  for (int p = 0; p < static_cast<int>(s.problems.size()); ++p)
    for (int v = 0; v < static_cast<int>(s.solvers.size()); ++v)
      for (double b : s.budgets)
        for (int k = 0; k < s.runs; ++k) {
          PlannedRun r;
          r.problem = p;
          r.solver = v;
          r.seed_index = k;
          r.budget = b;
          const double n1 = s.problems[static_cast<std::size_t>(p)].dimension + 1.0;
          r.max_evaluations = std::max(1L, std::lround(b * n1));
          r.seed = optim::derive_run_seed(s.seed, k);
          r.id = s.problems[static_cast<std::size_t>(p)].name + "." + file_safe(s.solvers[static_cast<std::size_t>(v)].name) + ".b" +
                 format_number(b) + ".s" + two_digits(k);
          if (!ids.insert(r.id).second) throw InputError("campaign: two runs share the id '" + r.id + "' (solver names too alike)");
          plan.push_back(r);
        }
  return plan;
}

// ---- run ---------------------------------------------------------------------

CampaignResult run_campaign(BenchmarkSuite s, const CampaignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  CampaignResult result;
  result.plan = plan_campaign(s, o);
  std::vector<std::unique_ptr<optim::Solver>> solvers;
  for (const BenchmarkSolver& b : s.solvers) solvers.push_back(optim::make_solver(b.name));

  if (o.ranks > 1 && o.barrier) o.barrier();
  const fs::path dir(o.output_dir);
  std::error_code ec;
  fs::create_directories(dir / "runs", ec);
  if (ec) throw OutputError(o.output_dir + ": cannot create the campaign folder: " + ec.message());
  // Every rank writes the same manifest (atomic renames of equal content), so
  // a folder left by any subset of ranks can be resumed.
  write_file_atomically((dir / kManifest).string(), manifest_of(s).dump(2) + "\n");

  const BuildInfo build = build_info();
  const auto record_of = [&](const PlannedRun& p, optim::RunRecord run) {
    const BenchmarkProblem& bp = s.problems[static_cast<std::size_t>(p.problem)];
    BenchmarkRecord r;
    r.id = p.id;
    r.suite = s.name;
    r.suite_version = s.version;
    r.program_version = build.version;
    r.commit = build.git_commit;
    r.kernel = build.kernel;
    r.problem = bp.name;
    r.problem_version = bp.version;
    r.problem_sha256 = bp.sha256;
    r.dimension = bp.dimension;
    r.constraints = bp.constraints;
    r.solver = s.solvers[static_cast<std::size_t>(p.solver)].name;
    r.solver_options = s.solvers[static_cast<std::size_t>(p.solver)].options;
    r.seed_index = p.seed_index;
    r.budget = p.budget;
    r.max_evaluations = p.max_evaluations;
    r.max_wall_time = s.max_wall_time;
    r.feasibility_tolerance = s.feasibility_tolerance;
    r.run = std::move(run);
    return r;
  };
  // An earlier record counts when it ran exactly what this plan runs.
  const auto same_run = [&](const BenchmarkRecord& a, const BenchmarkRecord& b) {
    return a.problem == b.problem && a.problem_version == b.problem_version && a.problem_sha256 == b.problem_sha256 && a.solver == b.solver &&
           a.solver_options == b.solver_options && a.seed_index == b.seed_index && a.max_evaluations == b.max_evaluations &&
           a.max_wall_time == b.max_wall_time && a.feasibility_tolerance == b.feasibility_tolerance && a.run.seed == b.run.seed;
  };

  // This process's share: plan index % ranks == rank (each rank alone writes its runs' files).
  std::map<std::string, BenchmarkRecord> earlier;
  if (o.resume) earlier = earlier_records(o.output_dir, result.warnings);
  std::vector<int> mine, pending;
  std::map<int, BenchmarkRecord> done;  // plan index -> record
  for (int i = 0; i < static_cast<int>(result.plan.size()); ++i) {
    if (i % o.ranks != o.rank) continue;
    mine.push_back(i);
    const PlannedRun& p = result.plan[static_cast<std::size_t>(i)];
    const auto it = earlier.find(p.id);
    if (it != earlier.end() && same_run(it->second, record_of(p, it->second.run))) {
      done.emplace(i, it->second);
      ++result.resumed;
    } else {
      pending.push_back(i);
    }
  }

  CampaignProgress progress;
  progress.total = static_cast<int>(mine.size());
  progress.resumed = result.resumed;
  progress.done = result.resumed;
  if (o.progress) o.progress(progress);

  const auto write_aggregates = [&](const std::vector<BenchmarkRecord>& records) {
    std::ostringstream csv;
    csv << benchmark_csv_header() << "\n";
    nlohmann::json all = nlohmann::json::array();
    for (const BenchmarkRecord& r : records) {
      csv << benchmark_csv_row(r) << "\n";
      all.push_back(to_json(r));
    }
    write_file_atomically((dir / "runs.csv").string(), csv.str());
    write_file_atomically((dir / "runs.json").string(), all.dump(1) + "\n");
  };
  const auto ordered = [&] {
    std::vector<BenchmarkRecord> v;
    for (const auto& [i, r] : done) v.push_back(r);
    return v;
  };
  double last_aggregate = -1e9;

  const optim::ParallelTask task = [&](int j, const std::atomic<bool>* stop) -> optim::RunRecord {
    const PlannedRun& p = result.plan[static_cast<std::size_t>(pending[static_cast<std::size_t>(j)])];
    optim::RunRecord r;
    r.solver = s.solvers[static_cast<std::size_t>(p.solver)].name;
    r.seed = p.seed;
    r.run_index = p.seed_index;
    if (stop && stop->load()) {
      r.status = optim::Status::Stopped;
      r.message = "not started: stop flag was set";
      return r;
    }
    try {
      const std::unique_ptr<optim::Problem> problem = s.problems[static_cast<std::size_t>(p.problem)].factory();
      if (!problem) throw InputError("problem factory returned null");
      optim::SolverOptions so;
      const optim::Solver& solver = *solvers[static_cast<std::size_t>(p.solver)];
      solver.apply_options(s.solvers[static_cast<std::size_t>(p.solver)].options, so);
      so.run.seed = p.seed;
      so.run.run_index = p.seed_index;
      so.run.max_evaluations = p.max_evaluations;
      so.run.max_wall_time = s.max_wall_time;
      so.run.feasibility_tolerance = s.feasibility_tolerance;
      so.run.stop = stop;
      // Instance k starts every solver from the same seeded point.
      so.run.start = optim::draw_start_point(*problem, p.seed);
      return optim::solve(solver, *problem, so);
    } catch (const std::exception& e) {
      r.status = optim::Status::Failed;
      r.message = e.what();
      return r;
    }
  };
  optim::ParallelRunOptions po;
  po.jobs = o.jobs;
  po.processes = true;  // Ipopt is not thread-safe; a crash costs one run
  po.stop = o.stop;
  po.on_finished = [&](int j, const optim::RunRecord& run) {
    const int i = pending[static_cast<std::size_t>(j)];
    BenchmarkRecord r = record_of(result.plan[static_cast<std::size_t>(i)], run);
    if (run.status == optim::Status::Stopped) {
      result.interrupted = true;
      if (run.message.rfind("not started", 0) == 0) return;
    }
    write_file_atomically((dir / "runs" / (r.id + ".json")).string(), to_json(r).dump(1) + "\n");
    progress.last = describe(r);
    done.emplace(i, std::move(r));
    ++result.ran;
    ++progress.done;
    progress.elapsed_s = elapsed();
    // The per-run files are the durable record; the aggregates follow every few seconds.
    if (o.ranks == 1 && elapsed() - last_aggregate > 2.0) {
      write_aggregates(ordered());
      last_aggregate = elapsed();
    }
    if (o.progress) o.progress(progress);
  };
  optim::run_parallel(static_cast<int>(pending.size()), task, po);
  if (o.stop && o.stop->load()) result.interrupted = true;

  // Gather every rank's records on rank 0.
  std::vector<BenchmarkRecord> all = ordered();
  if (o.ranks > 1 && o.gather) {
    nlohmann::json mine_json = nlohmann::json::array();
    for (const BenchmarkRecord& r : all) mine_json.push_back(to_json(r));
    const std::vector<std::string> payloads = o.gather(mine_json.dump());
    if (o.rank == 0) {
      std::map<std::string, BenchmarkRecord> by_id;
      for (const std::string& p : payloads)
        for (const auto& j : nlohmann::json::parse(p)) {
          BenchmarkRecord r = benchmark_record_from_json(j);
          by_id[r.id] = std::move(r);
        }
      all.clear();
      for (const PlannedRun& p : result.plan)
        if (by_id.count(p.id)) all.push_back(by_id[p.id]);
    }
  }
  result.records = all;
  if (o.rank == 0) {
    write_aggregates(all);
    result.files = {kManifest, "runs.csv", "runs.json"};
    const std::vector<std::string> report = write_benchmark_report(s, all, o.output_dir, o.plots, result.warnings);
    result.files.insert(result.files.end(), report.begin(), report.end());
  }
  result.wall_time_s = elapsed();
  return result;
}

}  // namespace landergait::problems
