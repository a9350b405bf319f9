#pragma once
// Writing and running gnuplot scripts for result folders (benchmark
// reports; the study plots have the same conventions): PNG through
// pngcairo when present, scripts and their CSV data kept beside the PNGs
// so they can be re-run or edited.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace landergait::problems::detail {

inline const char* plot_colour(int i) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return colours[i % 8];
}

/// Line i's dash pattern and marker (gnuplot `dt`, `pt`): when two solvers
/// reach the same optimum their curves coincide, and only distinct dashes
/// and markers keep the lower one visible under the upper. Solid first, then
/// dashed, dotted, dash-dot, long dash, dash-dot-dot.
inline const char* plot_dash(int i) {
  static const char* const dashes[] = {"1", "(10,6)", "(2,4)", "(12,5,2,5)", "(22,8)", "(10,4,2,4,2,4)"};
  return dashes[i % 6];
}
inline int plot_point(int i) {
  static const int points[] = {7, 5, 9, 13, 11, 6, 4, 8};  // filled circle, square, triangle, diamond, ...
  return points[i % 8];
}
/// Colour and dash pattern of line i (for `with lines` and `with steps`, which take no marker).
inline std::string plot_line(int i) { return std::string("lc rgb '") + plot_colour(i) + "' dt " + plot_dash(i); }
/// Colour, dash pattern and marker of line i (for `with linespoints`).
inline std::string plot_style(int i) { return plot_line(i) + " pt " + std::to_string(plot_point(i)); }

/// A single-quoted gnuplot string ('' stands for ').
inline std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

inline std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// "pngcairo" when this gnuplot has it, else "png"; empty: no usable gnuplot.
inline std::string gnuplot_png_terminal() {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return "";
  if (std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0) return "pngcairo";
  if (std::system("gnuplot -e 'set terminal png' > /dev/null 2>&1") == 0) return "png";
  return "";
}

inline std::string gnuplot_preamble(const std::string& terminal, int width, int height, const std::string& png) {
  std::ostringstream g;
  g << "# gnuplot script written by lander-gait; run from the results folder: gnuplot plots/"
    << std::filesystem::path(png).stem().string() << ".gp\n";
  if (terminal == "pngcairo")
    g << "set terminal pngcairo size " << width << "," << height << " noenhanced font 'DejaVu Sans,12' linewidth 1.3\n";
  else
    g << "set terminal " << (terminal.empty() ? "png" : terminal) << " size " << width << "," << height << " noenhanced\n";
  g << "set output " << gp_quote(png) << "\nset datafile separator ','\nset grid lc rgb '#dddddd'\nset title font ',13'\n";
  return g.str();
}

/// Runs each script (relative to `folder`) in `folder`; adds the PNGs made
/// to `files` and a warning per failure (log: plots/gnuplot.log).
inline void run_gnuplot_scripts(const std::filesystem::path& folder, const std::vector<std::string>& scripts,
                                std::vector<std::string>& files, std::vector<std::string>& warnings) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path log = folder / "plots" / "gnuplot.log";
  const auto log_size = [&] { return fs::exists(log, ec) ? fs::file_size(log, ec) : std::uintmax_t{0}; };
  for (const std::string& script : scripts) {
    const std::string png = script.substr(0, script.size() - 3) + ".png";
    const std::string cmd = "cd " + sh_quote(folder.string()) + " && gnuplot " + sh_quote(script) + " >> plots/gnuplot.log 2>&1";
    const std::uintmax_t before = log_size();
    if (std::system(cmd.c_str()) != 0 || !fs::exists(folder / png)) {
      warnings.push_back("plots: gnuplot failed on " + script + " (see plots/gnuplot.log)");
      continue;
    }
    files.push_back(png);
    // gnuplot only warns (exit code 0) about e.g. a column name missing from
    // a CSV header, which leaves a curve out: a clean script prints nothing.
    if (log_size() != before) warnings.push_back("plots: gnuplot warned on " + script + " (see plots/gnuplot.log)");
  }
  if (fs::exists(log, ec) && fs::file_size(log, ec) == 0) fs::remove(log, ec);
}

}  // namespace landergait::problems::detail
