// A campaign's reports (docs/benchmarks.md, "Reports"): summary.md with a
// table per problem, performance and data profiles per target, the ECDF over
// every problem and target, and convergence plots per problem (gnuplot).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "gnuplot_script.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/format.hpp"
#include "landergait/problems/benchmark.hpp"
#include "landergait/problems/benchmark_profiles.hpp"
#include "landergait/problems/study.hpp"

namespace landergait::problems {

namespace {

namespace fs = std::filesystem;
using detail::gp_quote;

constexpr double kInf = std::numeric_limits<double>::infinity();

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string tau_tag(double tau) {
  const int e = static_cast<int>(std::lround(std::log10(tau)));
  return "tau1e" + std::to_string(e);
}

std::string cell(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

/// The records indexed by (problem, budget, seed index) then solver.
struct Table {
  std::vector<std::string> solvers;
  std::vector<const BenchmarkProblem*> problems;
  std::vector<double> budgets;
  std::map<std::tuple<int, double, int>, std::vector<const BenchmarkRecord*>> rows;
};

Table tabulate(const BenchmarkSuite& suite, const std::vector<BenchmarkRecord>& records) {
  Table t;
  for (const BenchmarkRecord& r : records) {
    if (std::find(t.solvers.begin(), t.solvers.end(), r.solver) == t.solvers.end()) t.solvers.push_back(r.solver);
    if (std::find(t.budgets.begin(), t.budgets.end(), r.budget) == t.budgets.end()) t.budgets.push_back(r.budget);
  }
  std::sort(t.budgets.begin(), t.budgets.end());
  for (const BenchmarkProblem& p : suite.problems)
    if (std::any_of(records.begin(), records.end(), [&](const BenchmarkRecord& r) { return r.problem == p.name; })) t.problems.push_back(&p);
  for (const BenchmarkRecord& r : records) {
    const auto pi = std::find_if(t.problems.begin(), t.problems.end(), [&](const BenchmarkProblem* p) { return p->name == r.problem; });
    if (pi == t.problems.end()) continue;
    auto& row = t.rows[{static_cast<int>(pi - t.problems.begin()), r.budget, r.seed_index}];
    row.resize(t.solvers.size(), nullptr);
    row[static_cast<std::size_t>(std::find(t.solvers.begin(), t.solvers.end(), r.solver) - t.solvers.begin())] = &r;
  }
  return t;
}

double target_of(const BenchmarkProblem& p, double tau) { return benchmark_target(p.reference_objective, p.best.objective, tau); }

/// cost[instance][solver] in evaluations (simplex gradients when `per_simplex`) to the target at tau.
std::vector<std::vector<double>> costs(const Table& t, double tau, bool per_simplex) {
  std::vector<std::vector<double>> cost;
  for (const auto& [key, row] : t.rows) {
    const BenchmarkProblem& p = *t.problems[static_cast<std::size_t>(std::get<0>(key))];
    std::vector<double> c(t.solvers.size(), kInf);
    for (std::size_t s = 0; s < row.size(); ++s) {
      if (!row[s]) continue;
      const TargetHit h = hit_target(row[s]->run, target_of(p, tau), row[s]->feasibility_tolerance);
      if (h.reached()) c[s] = static_cast<double>(h.evaluations) / (per_simplex ? p.dimension + 1.0 : 1.0);
    }
    cost.push_back(c);
  }
  return cost;
}

void write(const fs::path& f, const std::string& text) { write_file_atomically(f.string(), text); }

/// Solver s's steps: its own colour and dash pattern, later solvers thinner,
/// so a profile equal to another's stays visible beside it.
std::string solver_line(int s) { return "lw " + format_number(std::max(1.2, 2.6 - 0.5 * s), 3) + " " + detail::plot_line(s); }

/// A profile as CSV (x, one column per solver) and a step plot of it.
std::string profile_plot(const fs::path& out, const std::string& name, const Profile& p, const Table& t,
                         const std::string& terminal, const std::string& title, const std::string& xlabel, int log_base,
                         double failure_x) {
  std::ostringstream csv;
  csv << "x";
  for (const auto& s : t.solvers) csv << "," << s;
  csv << "\n";
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    csv << format_number(p.x[k]);
    for (const auto& y : p.y) csv << "," << format_number(y[k]);
    csv << "\n";
  }
  write(out / ("plots/data/" + name + ".csv"), csv.str());
  std::ostringstream g;
  g << detail::gnuplot_preamble(terminal, 1000, 650, "plots/" + name + ".png");
  g << "set key bottom right box opaque\nset title " << gp_quote(title) << "\nset xlabel " << gp_quote(xlabel)
    << "\nset ylabel 'fraction of instances'\nset yrange [0:1.05]\nset logscale x " << log_base << "\n";
  if (!p.x.empty()) g << "set xrange [" << format_number(std::max(1e-3, p.x.front())) << ":" << format_number(p.x.back() * 1.1) << "]\n";
  if (failure_x > 0.0)
    g << "set arrow from " << format_number(failure_x) << ",0 to " << format_number(failure_x)
      << ",1.05 nohead dt 2 lc rgb '#888888'\nset label 'failures beyond' at " << format_number(failure_x) << ",0.03 right\n";
  g << "plot ";
  for (std::size_t s = 0; s < t.solvers.size(); ++s)
    g << (s ? ", \\\n     " : "") << gp_quote("plots/data/" + name + ".csv") << " skip 1 using 1:" << s + 2
      << " with steps " << solver_line(static_cast<int>(s)) << " title " << gp_quote(t.solvers[s]);
  g << "\n";
  write(out / ("plots/" + name + ".gp"), g.str());
  return "plots/" + name + ".gp";
}

std::string convergence_plot(const fs::path& out, const BenchmarkProblem& p, const Table& t,
                             const std::vector<BenchmarkRecord>& records, const std::string& terminal) {
  std::ostringstream g;
  const std::string name = "convergence_" + p.name;
  g << detail::gnuplot_preamble(terminal, 1100, 650, "plots/" + name + ".png");
  const double scale = p.reference_objective - p.best.objective;
  g << "set key outside right top box opaque\nset title " << gp_quote(p.name + ": best feasible objective minus f_best, every run")
    << "\nset xlabel 'objective evaluations'\nset ylabel 'f - f_best'\nset logscale xy\nset format y '%.0e'\n";
  for (double tau : benchmark_target_tolerances())
    g << "set arrow from graph 0, first " << format_number(tau * scale) << " to graph 1, first " << format_number(tau * scale)
      << " nohead dt 3 lc rgb '#999999'\n";
  std::ostringstream plot;
  int lines = 0;
  for (std::size_t s = 0; s < t.solvers.size(); ++s) {
    std::ostringstream data;
    int blocks = 0;
    for (const BenchmarkRecord& r : records) {
      if (r.problem != p.name || r.solver != t.solvers[s] || r.run.history.empty()) continue;
      double best = kInf;
      for (const optim::HistoryPoint& h : r.run.history) {
        best = std::min(best, h.best_feasible_objective);
        data << (blocks && &h == &r.run.history.front() ? "\n\n" : "") << h.evaluation << ","
             << format_number(std::max(best - p.best.objective, 1e-12 * std::max(1.0, std::abs(scale)))) << "\n";
      }
      data << std::max(r.run.objective_evaluations, r.run.history.back().evaluation) << ","
           << format_number(std::max(best - p.best.objective, 1e-12 * std::max(1.0, std::abs(scale)))) << "\n";
      ++blocks;
    }
    if (!blocks) continue;
    const std::string file = "plots/data/" + name + "_" + file_safe(t.solvers[s]) + ".csv";
    write(out / file, data.str());
    plot << (lines++ ? ", \\\n     " : "") << "for [i=0:" << blocks - 1 << "] " << gp_quote(file)
         << " index i using 1:2 with steps " << solver_line(static_cast<int>(s)) << " title (i == 0 ? "
         << gp_quote(t.solvers[s]) << " : '')";
  }
  if (!lines) return "";
  g << "plot " << plot.str() << "\n";
  write(out / ("plots/" + name + ".gp"), g.str());
  return "plots/" + name + ".gp";
}

}  // namespace

std::vector<std::string> write_benchmark_report(const BenchmarkSuite& suite, const std::vector<BenchmarkRecord>& records,
                                                const std::string& folder, bool plots, std::vector<std::string>& warnings) {
  const fs::path out(folder);
  std::vector<std::string> files;
  const Table t = tabulate(suite, records);
  const std::vector<double>& taus = benchmark_target_tolerances();

  std::ostringstream md;
  md << "# Benchmark campaign: suite " << suite.name << " version " << suite.version << "\n\n";
  if (!suite.description.empty()) md << suite.description << "\n\n";
  md << records.size() << " runs. A run succeeds at tolerance tau when its best point is feasible (violation <= its "
     << "feasibility tolerance) and f <= f_best + tau (f_0 - f_best), f_0 the objective at the problem's reference point. "
     << "Cells: successes/runs, median objective evaluations and median wall time to the target (successful runs). "
     << "Budgets are multiples of n + 1 objective evaluations.\n\n";
  for (std::size_t pi = 0; pi < t.problems.size(); ++pi) {
    const BenchmarkProblem& p = *t.problems[pi];
    md << "## " << p.name << " (version " << p.version << ")\n\n" << p.description << "\n\n";
    md << "n = " << p.dimension << " variables, " << p.constraints << " constraint rows; f_0 = " << format_number(p.reference_objective)
       << " (" << p.reference_name << "), f_best = " << format_number(p.best.objective) << " (" << p.best.solver << ", seed "
       << p.best.seed << ", budget " << p.best.budget << ", " << p.best.date << ": " << p.best.how << ").\n\n";
    md << "| solver | budget | runs | feasible |";
    for (double tau : taus) md << " tau = " << format_number(tau) << " |";
    md << " best f | median f | evaluations/s |\n|---|---|---|---|";
    for (std::size_t k = 0; k < taus.size(); ++k) md << "---|";
    md << "---|---|---|\n";
    for (const std::string& solver : t.solvers)
      for (double b : t.budgets) {
        std::vector<const BenchmarkRecord*> runs;
        for (const BenchmarkRecord& r : records)
          if (r.problem == p.name && r.solver == solver && r.budget == b) runs.push_back(&r);
        if (runs.empty()) continue;
        std::vector<double> finals;
        long evals = 0;
        double time = 0.0;
        for (const auto* r : runs) {
          if (r->run.feasible) finals.push_back(r->run.best_objective);
          evals += r->run.objective_evaluations;
          time += r->run.wall_time_s;
        }
        md << "| " << solver << " | " << format_number(b) << " | " << runs.size() << " | " << finals.size() << " |";
        for (double tau : taus) {
          std::vector<double> e, s;
          for (const auto* r : runs) {
            const TargetHit h = hit_target(r->run, target_of(p, tau), r->feasibility_tolerance);
            if (!h.reached()) continue;
            e.push_back(static_cast<double>(h.evaluations));
            s.push_back(h.wall_time_s);
          }
          md << " " << e.size() << "/" << runs.size();
          if (!e.empty()) md << ", " << cell(median(e), 6) << " ev, " << cell(median(s), 3) << " s";
          md << " |";
        }
        md << " " << (finals.empty() ? "-" : cell(*std::min_element(finals.begin(), finals.end()), 7)) << " | "
           << cell(median(finals), 7) << " | " << (time > 0 ? cell(evals / time, 4) : "-") << " |\n";
      }
    md << "\n";
  }

  std::vector<std::string> scripts;
  std::error_code ec;
  fs::remove_all(out / "plots", ec);
  if (!t.rows.empty()) {
    fs::create_directories(out / "plots" / "data", ec);
    const std::string terminal = plots ? detail::gnuplot_png_terminal() : "png";
    md << "## Profiles\n\nInstances are (problem, budget, seed): every solver starts instance k from the same seeded point. "
       << "Performance profiles (Dolan-More): fraction of instances solved within a factor alpha of the fewest evaluations "
       << "any solver needed (failures beyond the dashed line). Data profiles (More-Wild): fraction solved within kappa "
       << "simplex gradients, kappa = evaluations / (n + 1). Data and scripts in plots/.\n\n";
    std::vector<std::vector<double>> pooled;
    for (double tau : taus) {
      const Profile perf = performance_profile(costs(t, tau, false));
      scripts.push_back(profile_plot(out, "performance_" + tau_tag(tau), perf, t, terminal,
                                     "Performance profile, target tau = " + format_number(tau), "alpha (evaluations / best solver's), log2", 2,
                                     perf.failure_x));
      const std::vector<std::vector<double>> c = costs(t, tau, true);
      pooled.insert(pooled.end(), c.begin(), c.end());
      scripts.push_back(profile_plot(out, "data_" + tau_tag(tau), data_profile(c), t, terminal,
                                     "Data profile, target tau = " + format_number(tau), "kappa = evaluations / (n + 1)", 10, 0.0));
      md << "- tau = " << format_number(tau) << ": `plots/performance_" << tau_tag(tau) << ".png`, `plots/data_" << tau_tag(tau) << ".png`\n";
    }
    scripts.push_back(profile_plot(out, "ecdf", data_profile(pooled), t, terminal,
                                   "ECDF of evaluations to target, all problems and targets tau = 1e-1..1e-7",
                                   "evaluations / (n + 1)", 10, 0.0));
    md << "- ECDF over every problem and target: `plots/ecdf.png`\n";
    for (const BenchmarkProblem* p : t.problems) {
      const std::string s = convergence_plot(out, *p, t, records, terminal);
      if (!s.empty()) {
        scripts.push_back(s);
        md << "- convergence on " << p->name << ": `plots/convergence_" << p->name << ".png`\n";
      }
    }
    md << "\n";
    files.insert(files.end(), scripts.begin(), scripts.end());
    if (plots) {
      if (terminal.empty())
        warnings.push_back("plots: gnuplot not found; the scripts are in plots/ (apt-get install gnuplot-nox)");
      else
        detail::run_gnuplot_scripts(out, scripts, files, warnings);
    }
  }
  write(out / "summary.md", md.str());
  files.insert(files.begin(), "summary.md");
  return files;
}

}  // namespace landergait::problems
