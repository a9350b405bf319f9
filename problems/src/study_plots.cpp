// Plots of a study with gnuplot: per sweep point, the best feasible energy
// against objective evaluations per solver, the optimised foot paths against
// the seed's over the obstacle profile, and the actuator forces along them.
// Scripts and their data stay in plots/ so they can be re-run or edited.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "study_detail.hpp"
#include "landergait/common/format.hpp"

namespace landergait::problems::detail {

namespace fs = std::filesystem;

namespace {

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
constexpr int kColourCount = 8;
const char* colour(int i) { return kColours[i % kColourCount]; }

/// A single-quoted gnuplot string ('' stands for ').
std::string gp_text(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}


void write_file(const fs::path& file, const std::string& text) { write_file_atomically(file.string(), text); }

/// "pngcairo" when this gnuplot has it, else "png"; empty: no usable gnuplot.
std::string png_terminal() {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return "";
  if (std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0) return "pngcairo";
  if (std::system("gnuplot -e 'set terminal png' > /dev/null 2>&1") == 0) return "png";
  return "";
}

std::string preamble(const std::string& terminal, int width, int height, const std::string& png) {
  std::ostringstream g;
  g << "# gnuplot script written by lander-gait study; run from the results folder: gnuplot " << "plots/" << fs::path(png).stem().string() << ".gp\n";
  if (terminal == "pngcairo")
    g << "set terminal pngcairo size " << width << "," << height << " noenhanced font 'DejaVu Sans,12' linewidth 1.3\n";
  else
    g << "set terminal png size " << width << "," << height << " noenhanced\n";
  g << "set output " << gp_text(png) << "\n";
  g << "set datafile separator ','\n";
  g << "set grid lc rgb '#dddddd'\n";
  g << "set key inside right center vertical box opaque\n";
  g << "set title font ',13'\n";
  return g.str();
}

std::vector<double> seed_x(const SeedReference& r) { return r.x; }

SwingCandidate decode(const SwingSetup& setup, const std::vector<double>& x) {
  return setup.decode(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())));
}

/// The longest step duration among the seed and the best runs at a point (s).
double c_duration_max(const StudyState& s, int point, const SwingSetup& setup) {
  double T = setup.options().duration;
  for (const auto& [key, b] : s.batches)
    if (key.first == point && b.best >= 0) T = std::max(T, decode(setup, s.runs[static_cast<std::size_t>(b.best)].record.best_x).duration);
  return T;
}

/// The sweep plot: each solver's best feasible objective and the reference
/// point's against the first axis's value, one line per combination of the
/// other axes (docs/studies.md, "The sweep plot").
void sweep_plot(StudyState& s, const std::string& terminal, std::vector<std::string>& scripts) {
  const Study& study = *s.study;
  const std::vector<SweepAxis>& axes = study.sweeps.axes;
  if (axes.empty() || s.points.size() < 2 || s.seeds.empty()) return;
  const SweepAxis& first = axes.front();
  const std::size_t lines = s.points.size() / first.size();  // combinations of the other axes
  const std::string unit = study.problem->objective_unit(), ref = study.problem->reference_name();
  // Block c: the points of combination c, in the first axis's order;
  // columns x, reference, then one per solver ("NaN": no feasible result).
  std::ostringstream data;
  for (std::size_t c = 0; c < lines; ++c) {
    if (c) data << "\n\n";
    for (std::size_t i = 0; i < first.size(); ++i) {
      const int point = static_cast<int>(i * lines + c);
      const SweepPoint& p = s.points[static_cast<std::size_t>(point)];
      data << format_number(p.values.front().value, 10);
      const SeedReference* seed = reference_of(s, point);
      data << "," << (seed && seed->feasible ? format_number(seed->objective, 10) : std::string("NaN"));
      for (std::size_t si = 0; si < study.solvers.size(); ++si) {
        const optim::RunRecord* best = best_record(s, point, static_cast<int>(si));
        data << "," << (best && best->feasible ? format_number(best->best_objective, 10) : std::string("NaN"));
      }
      data << "\n";
    }
  }
  write_file(s.out / "plots/data/sweep.csv", data.str());

  const auto rest = [&](std::size_t c) {  // "duration=50 s, lander.x=3" for combination c
    const SweepPoint& p = s.points[c];
    std::string t;
    for (std::size_t k = 1; k < p.values.size(); ++k) t += (k > 1 ? ", " : "") + p.values[k].axis + "=" + p.values[k].text;
    return t;
  };
  std::ostringstream g;
  const std::string png = "plots/sweep.png";
  g << preamble(terminal, 1200, 700 + 20 * static_cast<int>(lines * (study.solvers.size() + 1) / 2), png);
  g << "set key below box opaque maxcols 2\n";  // below: the labels name the other axes' values and can be long
  g << "set datafile missing 'NaN'\n";
  g << "set title " << gp_text("Best feasible objective across the sweep (" + std::to_string(s.points.size()) + " points)") << "\n";
  g << "set xlabel " << gp_text(first.name + (first.unit.empty() ? "" : " [" + first.unit + "]")) << "\n";
  g << "set ylabel " << gp_text("energy, " + metric_name(study.energy.metric) + " [" + unit + "]") << "\n";
  g << "plot ";
  for (std::size_t c = 0; c < lines; ++c) {
    const std::string suffix = lines > 1 ? " (" + rest(c) + ")" : "";
    const int dash = static_cast<int>(c % 5) + 1;  // one dash pattern per combination of the other axes
    g << (c ? ", \\\n     " : "") << gp_text("plots/data/sweep.csv") << " index " << c << " using 1:2 with linespoints dt " << dash << " lw 1.5 pt 6 lc rgb 'black' title "
      << gp_text(ref + suffix);
    for (std::size_t si = 0; si < study.solvers.size(); ++si)
      g << ", \\\n     '' index " << c << " using 1:" << 3 + si << " with linespoints dt " << dash << " lw 2 pt 7 lc rgb '"
        << colour(static_cast<int>(si)) << "' title " << gp_text(study.solvers[si].label + suffix);
  }
  g << "\n";
  write_file(s.out / "plots/sweep.gp", g.str());
  scripts.push_back("plots/sweep.gp");
}

}  // namespace

void write_plots(StudyState& s) {
  const Study& study = *s.study;
  const std::string terminal = png_terminal();
  std::error_code ec;
  fs::create_directories(s.out / "plots" / "data", ec);
  if (ec) {
    s.warnings.push_back("plots: cannot create " + (s.out / "plots").string() + ": " + ec.message());
    return;
  }
  if (terminal.empty())
    s.warnings.push_back("plots: gnuplot with a png or pngcairo terminal was not found; the scripts are in plots/ (run them with gnuplot from the results folder)");

  fs::remove(s.out / "plots" / "gnuplot.log", ec);  // a previous run's
  std::vector<std::string> scripts;
  for (const SeedReference& seed : s.seeds) {
    const int point = seed.point;
    const SweepPoint& sp = s.points[static_cast<std::size_t>(point)];
    const StudyProblem& problem = *s.problems[static_cast<std::size_t>(point)];
    const std::string unit = problem.objective_unit(), ref = problem.reference_name();
    const std::string tag = "p" + std::to_string(point + 1);
    const std::string title_point = s.points.size() > 1 ? " - point " + std::to_string(point + 1) + ": " + sp.label : "";

    // Solvers with a usable best run at this point.
    struct Line {
      int solver;
      const optim::RunRecord* best;
      std::string trajectory;
    };
    std::vector<Line> lines;
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const Batch* b = s.find_batch(point, static_cast<int>(si));
      if (!b || b->best < 0) continue;
      lines.push_back({static_cast<int>(si), &s.runs[static_cast<std::size_t>(b->best)].record, b->trajectory});
    }

    // ---- energy against evaluations -------------------------------------------
    {
      std::ostringstream plot;
      double lo = seed.feasible ? seed.objective : INFINITY, hi_best = -INFINITY;
      long max_eval = 1;
      int plotted = 0;
      for (const Line& l : lines) {
        const std::string base = "plots/data/" + tag + "_" + s.solver_files[static_cast<std::size_t>(l.solver)];
        std::ostringstream all, best;
        int blocks = 0;
        for (const StudyRun& r : s.runs) {
          if (r.point != point || r.solver != l.solver || r.record.history.empty()) continue;
          std::ostringstream block;
          for (const optim::HistoryPoint& h : r.record.history) {
            block << h.evaluation << "," << format_number(h.best_feasible_objective) << "\n";
            lo = std::min(lo, h.best_feasible_objective);
          }
          block << std::max(r.record.objective_evaluations, r.record.history.back().evaluation) << ","
                << format_number(r.record.history.back().best_feasible_objective) << "\n";
          max_eval = std::max(max_eval, r.record.objective_evaluations);
          hi_best = std::max(hi_best, r.record.history.back().best_feasible_objective);
          if (&r.record == l.best) best << block.str();
          all << (blocks ? "\n\n" : "") << block.str();
          ++blocks;
        }
        if (blocks == 0) continue;
        write_file(s.out / (base + "_history.csv"), all.str());
        const std::string label = study.solvers[static_cast<std::size_t>(l.solver)].label;
        const int n_runs = static_cast<int>(std::count_if(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) {
          return r.point == point && r.solver == l.solver;
        }));
        if (plotted) plot << ", \\\n     ";
        plot << "for [i=0:" << blocks - 1 << "] " << gp_text(base + "_history.csv") << " index i using 1:2 with steps lw 1 dt 3 lc rgb '"
             << colour(l.solver) << "' notitle";
        if (!best.str().empty()) {
          write_file(s.out / (base + "_best.csv"), best.str());
          plot << ", \\\n     " << gp_text(base + "_best.csv") << " using 1:2 with steps lw 2.5 lc rgb '" << colour(l.solver)
               << "' title " << gp_text(label + " (best of " + std::to_string(n_runs) + (n_runs == 1 ? " run)" : " runs)"));
        }
        ++plotted;
      }
      if (plotted > 0) {
        std::ostringstream g;
        const std::string png = "plots/" + tag + "_energy.png";
        g << preamble(terminal, 1200, 650, png);
        g << "set key outside right top vertical box opaque\n";
        g << "set title " << gp_text("Best feasible energy so far" + title_point) << ".\"\\n\"."
          << gp_text("thick: each solver's best run; dotted: its other starts") << "\n";
        g << "set xlabel 'objective evaluations [-]'\nset ylabel 'energy, " << metric_name(study.energy.metric) << " [" << unit << "]'\n";
        g << "set logscale x\nset xrange [1:" << std::max<long>(10, static_cast<long>(max_eval * 1.2)) << "]\n";
        // Random starts can begin far above the optimum: show up to about twice the seed's energy.
        double top = std::max(hi_best, seed.feasible ? 1.15 * seed.objective : hi_best);
        if (std::isfinite(lo) && lo > 0.0) top = std::min(std::max(top, 1.1 * lo), 2.0 * std::max(lo, seed.feasible ? seed.objective : lo));
        if (std::isfinite(lo) && std::isfinite(top) && top > lo) {
          const double pad = 0.05 * (top - lo);
          g << "set yrange [" << format_number(lo - pad) << ":" << format_number(top + pad) << "]\n";
        }
        g << "plot " << plot.str();
        if (seed.feasible)
          g << ", \\\n     " << format_number(seed.objective) << " with lines dt 2 lw 1.5 lc rgb 'black' title "
            << gp_text(ref + (ref == "seed" ? " via points " : " ") + format_number(seed.objective, 5) + " " + unit);
        g << "\n";
        write_file(s.out / ("plots/" + tag + "_energy.gp"), g.str());
        scripts.push_back("plots/" + tag + "_energy.gp");
      }
    }

    // The swing problem's own plots: its foot path and actuator forces.
    const auto* swing = dynamic_cast<const SwingStudyProblem*>(&problem);
    if (!swing) continue;
    const SwingSetup& setup = *swing->setup();
    const SwingProblemOptions& o = setup.options();

    // ---- foot path over the obstacle ------------------------------------------
    {
      // The ground profile, sampled densely (vertical box sides included).
      std::ostringstream ground;
      std::vector<double> xs;
      const double L = o.step_length;
      for (int i = 0; i <= 1000; ++i) xs.push_back(-0.05 * L + 1.1 * L * i / 1000.0);
      for (const Obstacle& ob : o.ground.obstacles())
        for (double x : ob.x) {
          xs.push_back(x - 1e-9);
          xs.push_back(x);
          xs.push_back(x + 1e-9);
        }
      std::sort(xs.begin(), xs.end());
      for (double x : xs) {
        const double h = o.ground.height(x);
        ground << format_number(1e3 * x) << "," << format_number(1e3 * h) << "," << format_number(1e3 * (h > 0.0 ? h + o.clearance : 0.0)) << "\n";
      }
      write_file(s.out / ("plots/data/" + tag + "_ground.csv"), ground.str());
      // Via points: block 0 the seed, then one block per solver line.
      std::ostringstream via;
      const auto add_via = [&](const std::vector<double>& x, bool first) {
        const SwingCandidate c = decode(setup, x);
        if (!first) via << "\n\n";
        for (std::size_t k = 0; k < c.times.size(); ++k) via << format_number(1e3 * c.forward[k]) << "," << format_number(1e3 * c.heights[k]) << "\n";
      };
      add_via(seed_x(seed), true);
      for (const Line& l : lines) add_via(l.best->best_x, false);
      write_file(s.out / ("plots/data/" + tag + "_via.csv"), via.str());

      std::ostringstream g;
      const std::string png = "plots/" + tag + "_path.png";
      g << preamble(terminal, 1200, 600, png);
      g << "set key outside right top vertical box opaque\n";
      g << "set title " << gp_text("Swing foot path in the step frame, leg " + std::to_string(o.leg + 1) + title_point) << "\n";
      g << "set xlabel 'forward x [mm]'\nset ylabel 'height z [mm]'\n";
      g << "set xrange [" << format_number(-0.05e3 * L) << ":" << format_number(1.05e3 * L) << "]\nset yrange [0:*]\n";
      g << "plot " << gp_text("plots/data/" + tag + "_ground.csv") << " using 1:2 with filledcurves y1=0 fc rgb '#c8c8c8' fs solid 1.0 title 'obstacle'";
      if (!o.ground.empty() && o.clearance > 0.0)
        g << ", \\\n     '' using 1:3 with lines dt 3 lw 1.2 lc rgb '#707070' title " << gp_text("obstacle + clearance " + format_number(1e3 * o.clearance, 3) + " mm");
      const std::string seed_file = s.seed_files[static_cast<std::size_t>(&seed - s.seeds.data())];
      g << ", \\\n     " << gp_text(seed_file) << " skip 1 using ($2*1000):($4*1000) with lines dt 2 lw 2 lc rgb 'black' title "
        << gp_text("seed via points (" + format_number(seed.objective, 5) + " J)");
      g << ", \\\n     " << gp_text("plots/data/" + tag + "_via.csv") << " index 0 using 1:2 with points pt 6 ps 1.6 lc rgb 'black' notitle";
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const Line& l = lines[i];
        if (l.trajectory.empty()) continue;
        const std::string label = study.solvers[static_cast<std::size_t>(l.solver)].label;
        g << ", \\\n     " << gp_text(l.trajectory) << " skip 1 using ($2*1000):($4*1000) with lines lw 2 lc rgb '" << colour(l.solver)
          << "' title " << gp_text(label + (l.best->feasible ? " (" + format_number(l.best->best_objective, 5) + " J)" : " (infeasible)"));
        g << ", \\\n     " << gp_text("plots/data/" + tag + "_via.csv") << " index " << i + 1 << " using 1:2 with points pt 7 ps 1.3 lc rgb '"
          << colour(l.solver) << "' notitle";
      }
      g << "\n";
      write_file(s.out / ("plots/" + tag + "_path.gp"), g.str());
      scripts.push_back("plots/" + tag + "_path.gp");
    }

    // ---- actuator forces ----------------------------------------------------------
    {
      std::ostringstream g;
      const std::string png = "plots/" + tag + "_forces.png";
      g << preamble(terminal, 1000, 1050, png);
      g << "set multiplot layout 3,1 title " << gp_text("Actuator forces along the foot path, leg " + std::to_string(o.leg + 1) + title_point)
        << " font ',14' margins 0.09,0.97,0.06,0.87 spacing 0,0.07\n";
      g << "set xrange [0:" << format_number(c_duration_max(s, point, setup)) << "]\n";
      const char* names[3] = {"main strut f1", "auxiliary strut (left) f2", "auxiliary strut (right) f3"};
      const std::string seed_file = s.seed_files[static_cast<std::size_t>(&seed - s.seeds.data())];
      for (int a = 0; a < 3; ++a) {
        if (a == 0)
          g << "set key at screen 0.5, 0.925 center center horizontal box opaque\n";
        else
          g << "unset key\n";
        g << "set title " << gp_text(names[a]) << "\n";
        g << "set ylabel 'actuator force [N]'\n";
        g << (a == 2 ? "set xlabel 'time t [s]'\n" : "unset xlabel\n");
        g << "plot " << gp_text(seed_file) << " skip 1 using 1:" << 6 + a << " with lines dt 2 lw 2 lc rgb 'black' title 'seed via points'";
        for (const Line& l : lines) {
          if (l.trajectory.empty()) continue;
          g << ", \\\n     " << gp_text(l.trajectory) << " skip 1 using 1:" << 6 + a << " with lines lw 2 lc rgb '" << colour(l.solver)
            << "' title " << gp_text(study.solvers[static_cast<std::size_t>(l.solver)].label);
        }
        g << "\n";
      }
      g << "unset multiplot\n";
      write_file(s.out / ("plots/" + tag + "_forces.gp"), g.str());
      scripts.push_back("plots/" + tag + "_forces.gp");
    }
  }

  sweep_plot(s, terminal, scripts);
  for (const std::string& script : scripts) s.files.push_back(script);
  if (terminal.empty()) return;
  for (const std::string& script : scripts) {
    const std::string png = script.substr(0, script.size() - 3) + ".png";
    const std::string cmd = "cd " + shell_quote(s.out.string()) + " && gnuplot " + shell_quote(script) + " >> plots/gnuplot.log 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0 || !fs::exists(s.out / png))
      s.warnings.push_back("plots: gnuplot failed on " + script + " (see plots/gnuplot.log)");
    else
      s.files.push_back(png);
  }
  // An empty log means every script ran clean.
  if (fs::exists(s.out / "plots" / "gnuplot.log") && fs::file_size(s.out / "plots" / "gnuplot.log", ec) == 0) fs::remove(s.out / "plots" / "gnuplot.log", ec);
}

}  // namespace landergait::problems::detail
