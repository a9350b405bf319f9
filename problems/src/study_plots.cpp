// Plots of a study with gnuplot (docs/studies.md, "Results folder"): per
// sweep point, the best feasible energy against objective evaluations per
// solver, the optimised foot paths against the reference's over the obstacle
// profile, and the actuator forces along them; across sweep points, each
// solver's best. One function a plot; each writes its script and data into
// plots/ (so it can be re-run or edited) and returns the script's path.
// Trajectory CSV columns are addressed by their header names
// (swing_trajectory_columns), never by position.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gnuplot_script.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "study_detail.hpp"

namespace landergait::problems::detail {

namespace fs = std::filesystem;

namespace {

// Energy plot's y range: random starts can begin far above the optimum, so the
// top is the reference's energy with headroom, at most twice the larger of
// the reference's and the lowest energy reached.
constexpr double kReferenceHeadroom = 1.15;  // top >= 1.15 x the reference's energy
constexpr double kLowestHeadroom = 1.1;      // top >= 1.1 x the lowest energy reached
constexpr double kTopCap = 2.0;              // top <= 2 x max(lowest, reference)
constexpr double kRangePad = 0.05;           // of the y span, above and below
constexpr double kEvaluationHeadroom = 1.2;  // x axis to 1.2 x the most evaluations
// Path plot: the ground around the step (fractions of the step length), its
// sampling, and the half-width of an obstacle's vertical side (drawn as a jump).
constexpr double kGroundMargin = 0.05;
constexpr int kGroundSamples = 1000;
constexpr double kVerticalSide = 1e-9;       // m
constexpr double kMillimetres = 1e3;         // per metre: paths are drawn in mm
constexpr int kPathMarkers = 12;             // markers along each solver's curve
// Forces plot: its legend sits in a band of its own under the page title.
constexpr int kForcesKeyColumns = 3;
constexpr double kForcesKeyRow = 0.024;      // screen height of one legend row
constexpr double kPanelTitle = 0.065;        // screen height between the legend's box and the top panel
// Sweep plot: the legend's columns, a legend row's height and the tic labels
// plus the axis label under the plot, in character heights.
constexpr int kSweepKeyColumns = 2;
constexpr double kSweepKeyRowHeight = 1.15;
constexpr int kSweepAxisLines = 4;

/// Solver i's line width: later solvers thinner, so a curve drawn on top of
/// an equal one leaves the wider one visible at its edges.
std::string solver_width(int i) { return format_number(std::max(1.2, 3.0 - 0.6 * i), 3); }

/// Marker spacing along solver i's curve of n samples: a little different
/// per solver, so coinciding curves do not put their markers on each other.
int marker_interval(int samples, int i) { return std::max(1, samples / kPathMarkers + 3 * i); }

/// gnuplot's value of a trajectory CSV column (times `scale`), found by its
/// header name: a name write_solution does not write is a programming error.
std::string trajectory_column(const std::string& name, double scale = 1.0) {
  const std::vector<std::string>& columns = swing_trajectory_columns();
  if (std::find(columns.begin(), columns.end(), name) == columns.end())
    throw std::logic_error("study plots: the trajectory CSV has no column '" + name + "'");
  return "(column(" + gp_quote(name) + ")" + (scale == 1.0 ? "" : "*" + format_number(scale)) + ")";
}

void write_file(const fs::path& file, const std::string& text) { write_file_atomically(file.string(), text); }

/// A solver with a usable best run at a point.
struct SolverLine {
  int solver;
  const optim::RunRecord* best;
  std::string trajectory;  ///< its best run's CSV, relative to the folder; empty: none
  double exact = 0.0;      ///< exact (unsmoothed) objective at the reported point: what labels show
};

/// What every plot of one sweep point uses.
struct PointPlot {
  StudyState& s;
  const std::string& terminal;
  const ReferenceRun& reference;
  std::string reference_file;       ///< the reference's trajectory CSV
  std::string tag;             ///< "p1"
  std::string title_suffix;    ///< " - point 2: gravity=mars", empty without sweeps
  std::vector<SolverLine> lines;

  const std::string& label(const SolverLine& l) const { return s.study->solvers[static_cast<std::size_t>(l.solver)].label; }
  const StudyProblem& problem() const { return *s.problems[static_cast<std::size_t>(reference.point)]; }
};

PointPlot point_plot(StudyState& s, const std::string& terminal, const ReferenceRun& reference) {
  const int point = reference.point;
  PointPlot p{s, terminal, reference, s.reference_files[static_cast<std::size_t>(&reference - s.references.data())], "p" + std::to_string(point + 1),
              s.points.size() > 1 ? " - point " + std::to_string(point + 1) + ": " + s.points[static_cast<std::size_t>(point)].label : "",
              {}};
  for (std::size_t si = 0; si < s.study->solvers.size(); ++si) {
    const Batch* b = s.find_batch(point, static_cast<int>(si));
    if (b && b->best >= 0) p.lines.push_back({static_cast<int>(si), &s.runs[static_cast<std::size_t>(b->best)].record, b->trajectory, b->best_exact});
  }
  return p;
}

SwingCandidate decode(const SwingSetup& setup, const std::vector<double>& x) {
  return setup.decode(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())));
}

/// The y range of the energy plot: from the lowest energy reached to the
/// reference's level with headroom (kReferenceHeadroom .. kTopCap); empty
/// when there is nothing finite to show.
std::string energy_yrange(double lowest, double highest_final, const ReferenceRun& reference) {
  double top = std::max(highest_final, reference.feasible ? kReferenceHeadroom * reference.objective : highest_final);
  if (std::isfinite(lowest) && lowest > 0.0)
    top = std::min(std::max(top, kLowestHeadroom * lowest), kTopCap * std::max(lowest, reference.feasible ? reference.objective : lowest));
  if (!(std::isfinite(lowest) && std::isfinite(top) && top > lowest)) return "";
  const double pad = kRangePad * (top - lowest);
  return "set yrange [" + format_number(lowest - pad) + ":" + format_number(top + pad) + "]\n";
}

/// Best feasible energy so far against objective evaluations: each solver's
/// best run thick, its other starts dotted, the reference's level dashed.
std::string energy_plot(const PointPlot& p) {
  const StudyState& s = p.s;
  const std::string unit = p.problem().objective_unit(), ref = p.problem().reference_name();
  std::ostringstream plot;
  double lowest = p.reference.feasible ? p.reference.objective : INFINITY, highest_final = -INFINITY;
  long max_evaluations = 1;
  int plotted = 0;
  for (const SolverLine& l : p.lines) {
    const std::string base = "plots/data/" + p.tag + "_" + s.solver_files[static_cast<std::size_t>(l.solver)];
    std::ostringstream all, best;
    int blocks = 0;
    for (const StudyRun& r : s.runs) {
      if (r.point != p.reference.point || r.solver != l.solver || r.record.history.empty()) continue;
      std::ostringstream block;
      for (const optim::HistoryPoint& h : r.record.history) {
        block << h.evaluation << "," << format_number(h.best_feasible_objective) << "\n";
        lowest = std::min(lowest, h.best_feasible_objective);
      }
      // The run's last level held to its last evaluation.
      block << std::max(r.record.objective_evaluations, r.record.history.back().evaluation) << ","
            << format_number(r.record.history.back().best_feasible_objective) << "\n";
      max_evaluations = std::max(max_evaluations, r.record.objective_evaluations);
      highest_final = std::max(highest_final, r.record.history.back().best_feasible_objective);
      if (&r.record == l.best) best << block.str();
      all << (blocks ? "\n\n" : "") << block.str();
      ++blocks;
    }
    if (blocks == 0) continue;
    write_file(s.out / (base + "_history.csv"), all.str());
    const long runs = std::count_if(s.runs.begin(), s.runs.end(), [&](const StudyRun& r) { return r.point == p.reference.point && r.solver == l.solver; });
    plot << (plotted ? ", \\\n     " : "") << "for [i=0:" << blocks - 1 << "] " << gp_quote(base + "_history.csv")
         << " index i using 1:2 with steps lw 1 dt 3 lc rgb '" << plot_colour(l.solver) << "' notitle";
    if (!best.str().empty()) {
      write_file(s.out / (base + "_best.csv"), best.str());
      plot << ", \\\n     " << gp_quote(base + "_best.csv") << " using 1:2 with steps lw " << solver_width(l.solver) << " "
           << plot_line(l.solver) << " title " << gp_quote(p.label(l) + " (best of " + std::to_string(runs) + (runs == 1 ? " run)" : " runs)"));
    }
    ++plotted;
  }
  if (plotted == 0) return "";
  std::ostringstream g;
  const std::string png = "plots/" + p.tag + "_energy.png";
  g << gnuplot_preamble(p.terminal, 1200, 650, png);
  g << "set key outside right top vertical box opaque\n";
  g << "set title " << gp_quote("Best feasible optimised (smoothed) objective so far" + p.title_suffix) << ".\"\\n\"."
    << gp_quote("thick: each solver's best run; dotted: its other starts") << "\n";
  g << "set xlabel 'objective evaluations [-]'\nset ylabel " << gp_quote("energy, " + metric_name(s.study->energy.metric) + " [" + unit + "]") << "\n";
  g << "set logscale x\nset xrange [1:" << std::max<long>(10, static_cast<long>(max_evaluations * kEvaluationHeadroom)) << "]\n";
  g << energy_yrange(lowest, highest_final, p.reference);
  g << "plot " << plot.str();
  if (p.reference.feasible)
    g << ", \\\n     " << format_number(p.reference.objective) << " with lines dt 2 lw 1.5 lc rgb 'black' title "
      << gp_quote(ref + " " + format_number(p.reference.objective, 5) + " " + unit);
  g << "\n";
  write_file(s.out / ("plots/" + p.tag + "_energy.gp"), g.str());
  return "plots/" + p.tag + "_energy.gp";
}

/// The ground profile in mm, sampled densely with each obstacle corner's
/// vertical side as a jump: x, h, and h + clearance over obstacles.
std::string ground_csv(const SwingProblemOptions& o) {
  std::vector<double> xs;
  const double L = o.step_length;
  for (int i = 0; i <= kGroundSamples; ++i) xs.push_back(-kGroundMargin * L + (1.0 + 2.0 * kGroundMargin) * L * i / kGroundSamples);
  for (const Obstacle& ob : o.ground.obstacles())
    for (double x : ob.x)
      for (double dx : {-kVerticalSide, 0.0, kVerticalSide}) xs.push_back(x + dx);
  std::sort(xs.begin(), xs.end());
  std::ostringstream ground;
  for (double x : xs) {
    const double h = o.ground.height(x);
    ground << format_number(kMillimetres * x) << "," << format_number(kMillimetres * h) << ","
           << format_number(kMillimetres * (h > 0.0 ? h + o.clearance : 0.0)) << "\n";
  }
  return ground.str();
}

/// The swing foot's path (forward x, height z) of the reference and each
/// solver's best run, with their via points, over the obstacle.
std::string path_plot(const PointPlot& p, const SwingSetup& setup) {
  const StudyState& s = p.s;
  const SwingProblemOptions& o = setup.options();
  const std::string ground = "plots/data/" + p.tag + "_ground.csv", via = "plots/data/" + p.tag + "_via.csv";
  write_file(s.out / ground, ground_csv(o));
  // Via points in mm: block 0 the reference, then one block per solver line.
  std::ostringstream vias;
  const auto add_via = [&](const std::vector<double>& x, bool first) {
    const SwingCandidate c = decode(setup, x);
    if (!first) vias << "\n\n";
    for (std::size_t k = 0; k < c.times.size(); ++k)
      vias << format_number(kMillimetres * c.forward[k]) << "," << format_number(kMillimetres * c.heights[k]) << "\n";
  };
  add_via(p.reference.x, true);
  for (const SolverLine& l : p.lines) add_via(l.best->best_x, false);
  write_file(s.out / via, vias.str());

  const std::string x = trajectory_column("foot_x@step[m]", kMillimetres), z = trajectory_column("foot_z@step[m]", kMillimetres);
  const std::string ref = p.problem().reference_name();
  std::ostringstream g;
  const std::string png = "plots/" + p.tag + "_path.png";
  g << gnuplot_preamble(p.terminal, 1200, 600, png);
  g << "set key outside right top vertical box opaque\n";
  g << "set title " << gp_quote("Swing foot path in the step frame, leg " + to_string(o.leg) + p.title_suffix) << "\n";
  g << "set xlabel 'forward x [mm]'\nset ylabel 'height z [mm]'\n";
  g << "set xrange [" << format_number(-kGroundMargin * kMillimetres * o.step_length) << ":"
    << format_number((1.0 + kGroundMargin) * kMillimetres * o.step_length) << "]\nset yrange [0:*]\n";
  g << "plot " << gp_quote(ground) << " using 1:2 with filledcurves y1=0 fc rgb '#c8c8c8' fs solid 1.0 title 'obstacle'";
  if (!o.ground.empty() && o.clearance > 0.0)
    g << ", \\\n     '' using 1:3 with lines dt 3 lw 1.2 lc rgb '#707070' title "
      << gp_quote("obstacle + clearance " + format_number(kMillimetres * o.clearance, 3) + " mm");
  g << ", \\\n     " << gp_quote(p.reference_file) << " using " << x << ":" << z << " with lines dt 2 lw 2 lc rgb 'black' title "
    << gp_quote(ref + " via points (" + format_number(p.reference.exact_energy, 5) + " J exact)");
  g << ", \\\n     " << gp_quote(via) << " index 0 using 1:2 with points pt 6 ps 1.6 lc rgb 'black' notitle";
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const SolverLine& l = p.lines[i];
    if (l.trajectory.empty()) continue;
    g << ", \\\n     " << gp_quote(l.trajectory) << " using " << x << ":" << z << " with linespoints lw " << solver_width(l.solver)
      << " " << plot_style(l.solver) << " pi " << marker_interval(o.samples, l.solver) << " ps 1.2 title "
      << gp_quote(p.label(l) + (l.best->feasible ? " (" + format_number(l.exact, 5) + " J exact)" : " (infeasible)"));
    g << ", \\\n     " << gp_quote(via) << " index " << i + 1 << " using 1:2 with points pt 7 ps 1.3 lc rgb '" << plot_colour(l.solver)
      << "' notitle";
  }
  g << "\n";
  write_file(s.out / ("plots/" + p.tag + "_path.gp"), g.str());
  return "plots/" + p.tag + "_path.gp";
}

/// The longest step duration among the reference and the best runs (s).
double longest_duration(const PointPlot& p, const SwingSetup& setup) {
  double T = setup.options().duration;
  for (const SolverLine& l : p.lines) T = std::max(T, decode(setup, l.best->best_x).duration);
  return T;
}

/// What the forces are: the Newton-Euler drive force plus the lander file's
/// joint friction (docs/energy.md, F1).
std::string force_model(const SwingSetup& setup) {
  return "drive + friction (Stribeck-Coulomb, viscous and load friction of lander '" + setup.lander().name + "')";
}

/// The three actuator forces against time, one panel each, the reference
/// dashed and each solver's best; the legend in a band above the panels.
std::string forces_plot(const PointPlot& p, const SwingSetup& setup) {
  const SwingProblemOptions& o = setup.options();
  const int entries = 1 + static_cast<int>(std::count_if(p.lines.begin(), p.lines.end(), [](const SolverLine& l) { return !l.trajectory.empty(); }));
  const int key_rows = (entries + kForcesKeyColumns - 1) / kForcesKeyColumns;
  // The top panel's title needs kPanelTitle of screen height above the panel.
  const double key_top = 0.915, panels_top = key_top - kForcesKeyRow * key_rows - kPanelTitle;
  const std::string t = trajectory_column("t[s]");
  std::ostringstream g;
  const std::string png = "plots/" + p.tag + "_forces.png";
  g << gnuplot_preamble(p.terminal, 1000, 1050, png);
  g << "set multiplot layout 3,1 title " << gp_quote("Actuator forces along the foot path, leg " + to_string(o.leg) + p.title_suffix)
    << ".\"\\n\"." << gp_quote(force_model(setup)) << " font ',13' margins 0.09,0.97,0.06," << format_number(panels_top, 3)
    << " spacing 0,0.07\n";
  g << "set xrange [0:" << format_number(longest_duration(p, setup)) << "]\n";
  const char* names[3] = {"main strut, f1", "auxiliary strut (left), f2", "auxiliary strut (right), f3"};
  const char* columns[3] = {"f1[N]", "f2[N]", "f3[N]"};
  for (int a = 0; a < 3; ++a) {
    if (a == 0)
      g << "set key at screen 0.5, screen " << format_number(key_top, 3) << " center top horizontal maxcols " << kForcesKeyColumns
        << " box opaque\n";
    else
      g << "unset key\n";
    g << "set title " << gp_quote(names[a]) << "\nset ylabel 'actuator force [N]'\n";
    g << (a == 2 ? "set xlabel 'time t [s]'\n" : "unset xlabel\n");
    const std::string f = trajectory_column(columns[a]);
    g << "plot " << gp_quote(p.reference_file) << " using " << t << ":" << f << " with lines dt 2 lw 2 lc rgb 'black' title "
      << gp_quote(p.problem().reference_name() + " via points");
    for (const SolverLine& l : p.lines) {
      if (l.trajectory.empty()) continue;
      g << ", \\\n     " << gp_quote(l.trajectory) << " using " << t << ":" << f << " with linespoints lw " << solver_width(l.solver)
        << " " << plot_style(l.solver) << " pi " << marker_interval(o.samples, l.solver) << " ps 1.1 title " << gp_quote(p.label(l));
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  write_file(p.s.out / ("plots/" + p.tag + "_forces.gp"), g.str());
  return "plots/" + p.tag + "_forces.gp";
}

/// The sweep plot: each solver's best feasible objective and the reference
/// point's against the first axis's value, one line per combination of the
/// other axes (docs/studies.md, "The sweep plot"). Solvers differ in colour,
/// marker and width, combinations in dash pattern.
std::string sweep_plot(StudyState& s, const std::string& terminal) {
  const Study& study = *s.study;
  const std::vector<SweepAxis>& axes = study.sweeps.axes;
  if (axes.empty() || s.points.size() < 2 || s.references.empty()) return "";
  const SweepAxis& first = axes.front();
  const std::size_t lines = s.points.size() / first.size();  // combinations of the other axes
  const std::string unit = study.problem->objective_unit(), ref = study.problem->reference_name();
  // Block c: the points of combination c, in the first axis's order (the
  // first axis nests slowest: point = i * lines + c); columns x, reference,
  // then one per solver ("NaN": no feasible result).
  std::ostringstream data;
  // Whether solver si has a feasible result on line c: a curve without one is
  // left out (gnuplot would warn that it has no valid points).
  std::vector<std::vector<bool>> feasible(lines, std::vector<bool>(study.solvers.size(), false));
  for (std::size_t c = 0; c < lines; ++c) {
    if (c) data << "\n\n";
    for (std::size_t i = 0; i < first.size(); ++i) {
      const int point = static_cast<int>(i * lines + c);
      const SweepPoint& p = s.points[static_cast<std::size_t>(point)];
      data << format_number(p.values.front().value, 10);
      const ReferenceRun* reference = reference_of(s, point);
      // Exact (unsmoothed) energies, as in the summary's sweep table.
      data << "," << (reference && reference->feasible ? format_number(reference->exact_energy, 10) : std::string("NaN"));
      for (std::size_t si = 0; si < study.solvers.size(); ++si) {
        const optim::RunRecord* best = best_record(s, point, static_cast<int>(si));
        const Batch* b = s.find_batch(point, static_cast<int>(si));
        data << "," << (best && best->feasible ? format_number(b->best_exact, 10) : std::string("NaN"));
        if (best && best->feasible) feasible[c][si] = true;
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
  g << gnuplot_preamble(terminal, 1200, 700 + 20 * static_cast<int>(lines * (study.solvers.size() + 1) / 2), png);
  // The legend below (its labels name the other axes' values and can be
  // long), in a bottom margin of its own: gnuplot's automatic one lets a
  // legend of several rows run over the x axis's label.
  std::size_t entries = 0;
  for (const std::vector<bool>& line : feasible) entries += 1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), true));
  const std::size_t key_rows = (entries + kSweepKeyColumns - 1) / kSweepKeyColumns;
  g << "set key below box opaque maxcols " << kSweepKeyColumns << "\n";
  g << "set bmargin " << static_cast<int>(std::ceil(kSweepKeyRowHeight * static_cast<double>(key_rows))) + kSweepAxisLines << "\n";
  g << "set datafile missing 'NaN'\n";
  g << "set title " << gp_quote("Best feasible exact objective across the sweep (" + std::to_string(s.points.size()) + " points)") << "\n";
  g << "set xlabel " << gp_quote(first.name + (first.unit.empty() ? "" : " [" + first.unit + "]")) << "\n";
  g << "set ylabel " << gp_quote("energy, " + metric_name(study.energy.metric) + " [" + unit + "]") << "\n";
  g << "plot ";
  for (std::size_t c = 0; c < lines; ++c) {
    const std::string suffix = lines > 1 ? " (" + rest(c) + ")" : "";
    const std::string dash = plot_dash(static_cast<int>(c));
    g << (c ? ", \\\n     " : "") << gp_quote("plots/data/sweep.csv") << " index " << c << " using 1:2 with linespoints dt " << dash
      << " lw 1.5 pt 6 ps 1.8 lc rgb 'black' title " << gp_quote(ref + suffix);
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      if (!feasible[c][si]) continue;
      const int i = static_cast<int>(si);
      // Earlier solvers' markers larger: a later solver's on the same point sits inside.
      g << ", \\\n     " << gp_quote("plots/data/sweep.csv") << " index " << c << " using 1:" << 3 + si << " with linespoints lc rgb '" << plot_colour(i) << "' dt " << dash
        << " lw " << solver_width(i) << " pt " << plot_point(i) << " ps " << format_number(std::max(0.8, 2.0 - 0.35 * i), 2)
        << " title " << gp_quote(study.solvers[si].label + suffix);
    }
  }
  g << "\n";
  write_file(s.out / "plots/sweep.gp", g.str());
  return "plots/sweep.gp";
}

}  // namespace

void write_plots(StudyState& s, bool run_gnuplot) {
  std::error_code ec;
  fs::create_directories(s.out / "plots" / "data", ec);
  if (ec) {
    s.warnings.push_back("plots: cannot create " + (s.out / "plots").string() + ": " + ec.message());
    return;
  }
  const std::string terminal = run_gnuplot ? gnuplot_png_terminal() : "pngcairo";
  if (run_gnuplot && terminal.empty())
    s.warnings.push_back("plots: gnuplot with a png or pngcairo terminal was not found; the scripts are in plots/ (run them with gnuplot from the results folder)");
  fs::remove(s.out / "plots" / "gnuplot.log", ec);  // a previous run's

  std::vector<std::string> scripts;
  const auto add = [&scripts](const std::string& script) {
    if (!script.empty()) scripts.push_back(script);
  };
  for (const ReferenceRun& reference : s.references) {
    const PointPlot p = point_plot(s, terminal, reference);
    add(energy_plot(p));
    // The swing problem's own plots: its foot path and actuator forces.
    const auto* swing = dynamic_cast<const SwingStudyProblem*>(&p.problem());
    if (!swing) continue;
    add(path_plot(p, *swing->setup()));
    add(forces_plot(p, *swing->setup()));
  }
  add(sweep_plot(s, terminal));
  s.files.insert(s.files.end(), scripts.begin(), scripts.end());
  if (run_gnuplot && !terminal.empty()) run_gnuplot_scripts(s.out, scripts, s.files, s.warnings);
}

}  // namespace landergait::problems::detail
