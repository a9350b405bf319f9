// lander-gait bench [SUITE] [--problems ...] [--solvers ...] [--runs N]
// [--budget ...] [--jobs N] [-o DIR] [--resume]: a benchmark campaign
// (docs/benchmarks.md) with one progress line per finished run; under
// mpirun the runs are split across the ranks and rank 0 writes the reports.
// Ctrl-C or SIGTERM stops cleanly (finished runs are kept; --resume goes on).
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench_ranks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/optim/solver_registry.hpp"
#include "landergait/problems/benchmark.hpp"
#include "landergait/problems/provenance.hpp"
#include "landergait/problems/study_problem.hpp"

namespace landergait::app {

namespace {

namespace lp = landergait::problems;
namespace fs = std::filesystem;

std::atomic<bool> g_bench_stop{false};
std::atomic<int> g_bench_signal{0};
pid_t g_bench_pid = 0;

extern "C" void on_bench_signal(int signal) {
  if (::getpid() != g_bench_pid) return;  // forked workers stop through the shared flag
  int none = 0;
  g_bench_signal.compare_exchange_strong(none, signal);
  if (g_bench_stop.exchange(true)) ::_exit(signal == SIGTERM ? kExitTerminated : kExitInterrupted);
}

struct BenchOptions {
  std::string suite;
  std::vector<std::string> problems, solvers;
  int runs = 0;
  std::vector<double> budgets;
  double max_wall_time = -1.0;
  int jobs = 1;
  std::string output;
  bool resume = false, no_plots = false, list = false, quiet = false, check = false;
};

/// The suite's solvers with their full options as the runs get them, and the suite's run settings.
nlohmann::json bench_options(const lp::BenchmarkSuite& suite, const lp::CampaignOptions& co) {
  nlohmann::json solvers = nlohmann::json::array();
  for (const lp::BenchmarkSolver& b : suite.solvers) {
    const std::unique_ptr<optim::Solver> solver = optim::make_solver(b.name);
    optim::SolverOptions options;
    solver->apply_options(b.options, options);
    solvers.push_back({{"name", b.name}, {"settings", b.options}, {"options", solver->option_values(options)}});
  }
  return {{"solvers", solvers},
          {"runs", co.runs > 0 ? co.runs : suite.runs},
          {"budgets", co.budgets.empty() ? suite.budgets : co.budgets},
          {"max_wall_time", co.max_wall_time >= 0.0 ? co.max_wall_time : suite.max_wall_time},
          {"feasibility_tolerance", suite.feasibility_tolerance},
          {"seed", suite.seed},
          {"jobs", co.jobs},
          {"ranks", co.ranks}};
}

std::string default_suite() {
  for (const fs::path& p : {fs::path("data/benchmarks/default"), fs::path(LANDERGAIT_INSTALLED_DATA_DIR) / "benchmarks/default"}) {
    std::error_code ec;
    if (fs::exists(p / "suite.yaml", ec)) return p.string();
  }
  throw InputError("no SUITE given and no data/benchmarks/default/suite.yaml here or in " LANDERGAIT_INSTALLED_DATA_DIR
                   ": name a suite file or folder");
}

std::string clock(double s) {
  const long t = std::lround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

void run_bench_on(const BenchOptions& o, const BenchRanks& ranks) {
  const bool lead = ranks.rank() == 0;
  const lp::BenchmarkSuite suite = lp::load_benchmark_suite(o.suite.empty() ? default_suite() : o.suite);
  if (o.list) {
    if (!lead) return;
    std::cout << "suite " << suite.name << " version " << suite.version << " (" << suite.source << "), " << bench_mpi_description() << "\n";
    for (const lp::BenchmarkProblem& p : suite.problems)
      std::cout << "  problem " << p.name << " v" << p.version << ": n = " << p.dimension << ", " << p.constraints
                << " rows, f_0 = " << format_number(p.reference_objective) << ", f_best = " << format_number(p.best.objective) << "\n";
    for (const lp::BenchmarkSolver& s : suite.solvers) std::cout << "  solver " << s.name << " " << s.options.dump() << "\n";
    std::cout << "registered solvers:";
    for (const std::string& s : optim::registered_solver_examples()) std::cout << " " << s;
    std::cout << "\n";
    return;
  }
  lp::CampaignOptions co;
  co.problems = o.problems;
  co.solvers = o.solvers;
  co.runs = o.runs;
  co.budgets = o.budgets;
  co.max_wall_time = o.max_wall_time;
  co.jobs = o.jobs;
  co.output_dir = o.output.empty() ? "bench-results/" + suite.name : o.output;
  co.resume = o.resume;
  co.plots = !o.no_plots;
  co.stop = &g_bench_stop;
  co.rank = ranks.rank();
  co.ranks = ranks.size();
  co.gather = [&ranks](const std::string& payload) { return ranks.gather(payload); };
  co.barrier = [&ranks] { ranks.barrier(); };
  {
    lp::BenchmarkSuite check = suite;
    // --check, as study --check: the folder only with --resume (whether the campaign there continues).
    lp::CampaignOptions planned = co;
    if (o.check && !o.resume) planned.output_dir.clear();
    const std::vector<lp::PlannedRun> plan = lp::plan_campaign(check, planned);  // every error before anything runs
    if (o.check) {
      if (lead && !o.quiet)
        std::cout << "bench " << suite.name << " v" << suite.version << " (" << suite.source << ") is valid: " << check.problems.size()
                  << " problems x " << check.solvers.size() << " solvers x " << check.budgets.size() << " budgets x " << check.runs
                  << " runs = " << plan.size() << " runs" << (o.resume ? " (with --resume, the finished ones there would be kept)" : "")
                  << "; results would go to " << co.output_dir << "/. No solver ran and nothing was written.\n";
      return;
    }
    if (lead && !o.quiet)
      std::cout << "bench " << suite.name << " v" << suite.version << ": " << check.problems.size() << " problems x "
                << check.solvers.size() << " solvers x " << check.budgets.size() << " budgets x " << check.runs << " runs = "
                << plan.size() << " runs, jobs " << o.jobs << (ranks.size() > 1 ? " on each of " + std::to_string(ranks.size()) + " ranks" : "")
                << ", results in " << co.output_dir << "/ (Ctrl-C stops; --resume continues)" << std::endl;
  }
  const std::string tag = ranks.size() > 1 ? "rank " + std::to_string(ranks.rank()) + " " : "";
  if (!o.quiet) co.progress = [&tag](const lp::CampaignProgress& p) {
    std::ostringstream line;
    line << tag << "[" << p.done << "/" << p.total << "] ";
    if (p.last.empty()) {
      line << (p.resumed ? std::to_string(p.resumed) + " finished runs resumed" : "starting");
    } else {
      line << p.last << " | elapsed " << clock(p.elapsed_s);
      const int ran = p.done - p.resumed;
      if (ran > 0 && p.done < p.total) line << ", left ~" << clock(p.elapsed_s / ran * (p.total - p.done));
    }
    std::cout << line.str() << std::endl;
  };

  g_bench_stop = false;
  g_bench_pid = ::getpid();
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_bench_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  lp::CampaignResult result;
  try {
    result = lp::run_campaign(suite, co);
  } catch (...) {
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);
    throw;
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  for (const std::string& w : result.warnings) std::cerr << "warning: " << w << "\n";
  if (lead) {
    std::vector<lp::InputToRecord> inputs{{"suite", suite.source, nullptr}};
    const auto add = [&inputs](const std::string& role, const std::string& path) {
      bool listed = path.empty();
      for (const lp::InputToRecord& i : inputs) listed = listed || i.path == path;
      if (!listed) inputs.push_back({role, path, nullptr});
    };
    for (const lp::BenchmarkProblem& p : suite.problems) {
      add("problem", p.source);
      for (const auto& [role, path] : p.input_files) add(role, path);  // its lander and gait files
    }
    lp::record_provenance(co.output_dir, command_line(), bench_options(suite, co), inputs, "summary.md");
  }
  if (lead && !o.quiet) {
    std::cout << "ran " << result.ran << (ranks.size() > 1 ? " runs on rank 0" : " runs") << ", resumed " << result.resumed
              << "; " << result.records.size() << " records; wrote " << co.output_dir << "/summary.md, runs.csv, runs.json and "
              << result.files.size() - 4 << " more files (" << std::fixed << std::setprecision(1) << result.wall_time_s << " s)\n";
  }
  if (result.interrupted) {
    if (lead && !o.quiet) std::cout << "interrupted: finished runs are kept; rerun with --resume to continue\n";
    std::cout.flush();
    throw Interrupted{g_bench_signal == SIGTERM ? kExitTerminated : kExitInterrupted};
  }
}

void run_bench(const BenchOptions& o) {
  const BenchRanks ranks;
  if (ranks.size() == 1) return run_bench_on(o, ranks);
  // One rank's error must end the job, not leave the others waiting in a collective call.
  try {
    run_bench_on(o, ranks);
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "lander-gait: error (rank " << ranks.rank() << "): " << e.what() << std::endl;
    ranks.abort(dynamic_cast<const InputError*>(&e) ? kExitBadInput : dynamic_cast<const OutputError*>(&e) ? kExitOutput : kExitInternal);
  }
}

std::vector<std::string> split_list(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    // Commas split, except inside parentheses ("nlopt:auglag(mlsl(lbfgs))").
    std::string cur;
    int depth = 0;
    for (char c : item) {
      if (c == '(') ++depth;
      if (c == ')') --depth;
      if (c == ',' && depth == 0) {
        if (!cur.empty()) out.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) out.push_back(cur);
  }
  return out;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto problems = std::make_shared<std::vector<std::string>>();
  auto solvers = std::make_shared<std::vector<std::string>>();
  auto budgets = std::make_shared<std::vector<std::string>>();
  CLI::App* c = app.add_subcommand("bench", "Benchmark campaign: problems x solvers x budgets x seeds, profiles and reports (MPI-aware)");
  c->add_option("suite", o->suite, "Suite file or folder (default: data/benchmarks/default)");
  c->add_option("--problems", *problems, "Problems to run (names, comma-separated; default: all)");
  c->add_option("--solvers", *solvers, "Solvers to run (names, comma-separated; default: the suite's)");
  c->add_option("--runs", o->runs, "Seeds per (problem, solver, budget) (default: the suite's)");
  c->add_option("--budget", *budgets, "Budgets in multiples of n + 1 objective evaluations, comma-separated (default: the suite's)");
  c->add_option("--max-wall-time", o->max_wall_time, "Wall-time cap per run in s, 0: none (default: the suite's)");
  c->add_option("-j,--jobs", o->jobs, "Parallel runs per process (worker processes; records do not depend on it)")->capture_default_str();
  c->add_option("-o,--output", o->output, "Campaign folder (default: bench-results/<suite name>)");
  c->add_flag("--resume", o->resume, "Continue the campaign in the folder: finished runs are kept, the rest run");
  c->add_flag("--no-plots", o->no_plots, "Do not run gnuplot (the scripts are still written)");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->add_flag("--check", o->check, "Validate the suite, its problems and solvers' options (with --resume, the folder) and print the plan; run and write nothing");
  c->add_flag("--list", o->list, "List the suite's problems and solvers and the registered solvers, run nothing");
  c->callback([o, problems, solvers, budgets, c] {
    o->problems = split_list(*problems);
    o->solvers = split_list(*solvers);
    o->budgets.clear();
    for (const std::string& b : split_list(*budgets)) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(b, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != b.size() || !std::isfinite(v)) throw InputError("--budget: '" + b + "' is not a number");
      o->budgets.push_back(v);
    }
    if (c->count("--runs") && o->runs < 1) throw InputError("--runs: must be at least 1, got " + std::to_string(o->runs));
    if (c->count("--max-wall-time") && !(o->max_wall_time >= 0.0))
      throw InputError("--max-wall-time: must not be negative, got " + format_number(o->max_wall_time));
    run_bench(*o);
  });
}

}  // namespace landergait::app
