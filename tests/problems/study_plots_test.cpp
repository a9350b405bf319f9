// The study's gnuplot scripts: every trajectory column a script names is in
// the header of the CSV it reads (so a change of write_solution's layout
// cannot silently break a plot), the scripts are written without gnuplot
// too, solvers are told apart by dash pattern and marker, the forces plot
// says what its forces are, and gnuplot runs every script without a word.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "study_test_files.hpp"

namespace lp = landergait::problems;
namespace fs = std::filesystem;
using study_test::read;

namespace {

// Four solvers with two starts each on a small swing problem over a ridge.
const char* const kStudy =
    "name: plots\n"
    "problem: {type: swing_via_points, samples: 100, limit_samples: 20, clearance: 0.005,\n"
    "          obstacles: [{profile: {x: [0.02, 0.04, 0.06, 0.08], h: [0, 0.025, 0.025, 0]}}]}\n"
    "energy: {metric: positive_work}\n"
    "solvers:\n"
    "  - {name: ipopt, starts: 2, max_evaluations: 25}\n"
    "  - {name: 'nlopt:slsqp', starts: 2, max_evaluations: 25}\n"
    "  - {name: 'nlopt:cobyla', starts: 1, max_evaluations: 25}\n"
    "  - {name: 'nlopt:slsqp', label: slsqp_again, starts: 1, max_evaluations: 25}\n"
    "seed: 1\n"
    "jobs: 1\n";

lp::StudyResult run(const fs::path& out, int plots) {
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.plots = plots;
  return lp::run_study(lp::parse_study(kStudy, "plots.yaml"), o);
}

std::vector<std::string> header_of(const fs::path& csv) {
  std::istringstream in(read(csv));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream cells(line);
  while (std::getline(cells, cell, ',')) names.push_back(cell);
  return names;
}

/// (file, column name) for every column('NAME') in a script's plot
/// elements (one a line: "plot A, \\" then "     B, \\" ...); '' (the
/// previous element's file) resolved.
std::vector<std::pair<std::string, std::string>> named_columns(const std::string& script) {
  std::vector<std::pair<std::string, std::string>> refs;
  std::string file;
  const std::regex element(R"(^\s*(?:for \[[^\]]*\] )?'([^']*)'(.*)$)");
  const std::regex column(R"(column\('([^']*)'\))");
  std::istringstream in(script);
  bool continued = false;
  for (std::string line; std::getline(in, line);) {
    if (!continued && line.rfind("plot ", 0) != 0) continue;
    std::string body = continued ? line : line.substr(5);
    continued = body.size() >= 3 && body.compare(body.size() - 3, 3, ", \\") == 0;
    std::smatch m;
    if (!std::regex_match(body, m, element)) continue;  // a constant (the reference's level)
    if (!m[1].str().empty()) file = m[1].str();
    const std::string rest = m[2].str();
    for (auto c = std::sregex_iterator(rest.begin(), rest.end(), column); c != std::sregex_iterator(); ++c)
      refs.push_back({file, (*c)[1].str()});
  }
  return refs;
}

std::vector<fs::path> scripts_in(const fs::path& out) {
  std::vector<fs::path> gp;
  for (const auto& f : fs::directory_iterator(out / "plots"))
    if (f.path().extension() == ".gp") gp.push_back(f.path());
  std::sort(gp.begin(), gp.end());
  return gp;
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

}  // namespace

TEST(StudyPlots, ScriptsAreWrittenWithoutGnuplotAndNameOnlyColumnsTheirCsvHas) {
  const fs::path out = study_test::temp_path("study_plots_scripts");
  const lp::StudyResult r = run(out, 0);
  for (const char* f : {"plots/p1_energy.gp", "plots/p1_path.gp", "plots/p1_forces.gp"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_NE(std::find(r.files.begin(), r.files.end(), f), r.files.end()) << f << " is listed";
  }
  for (const char* f : {"plots/p1_energy.png", "plots/p1_path.png", "plots/p1_forces.png"}) EXPECT_FALSE(fs::exists(out / f)) << f;

  std::set<std::string> checked;
  for (const fs::path& gp : scripts_in(out)) {
    for (const auto& [file, name] : named_columns(read(gp))) {
      ASSERT_TRUE(fs::exists(out / file)) << gp.filename() << " reads " << file;
      const std::vector<std::string> header = header_of(out / file);
      EXPECT_NE(std::find(header.begin(), header.end(), name), header.end())
          << gp.filename() << ": column '" << name << "' is not in the header of " << file;
      checked.insert(gp.filename().string() + ":" + name);
    }
  }
  // The path plot reads x and z, the forces plot t and f1..f3, each from every trajectory.
  for (const char* c : {"p1_path.gp:foot_x@step[m]", "p1_path.gp:foot_z@step[m]", "p1_forces.gp:t[s]", "p1_forces.gp:f1[N]",
                        "p1_forces.gp:f2[N]", "p1_forces.gp:f3[N]"})
    EXPECT_TRUE(checked.count(c)) << c;
  // No position-based columns of a trajectory are left ($2, using 1:6).
  for (const fs::path& gp : scripts_in(out)) {
    const std::string text = read(gp);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("trajectories/") != std::string::npos) {
        EXPECT_EQ(line.find("using 1:"), std::string::npos) << gp.filename() << ": " << line;
      }
    }
  }
  // The trajectory's header is the shared column list.
  const std::vector<std::string> header = header_of(out / "trajectories/p1_ipopt.csv");
  EXPECT_EQ(header, lp::swing_trajectory_columns());
}

TEST(StudyPlots, SolversDifferInDashAndMarkerAndTheForcesSayWhatTheyAre) {
  const fs::path out = study_test::temp_path("study_plots_styles");
  run(out, 0);
  const std::string path = read(out / "plots/p1_path.gp");
  std::set<std::string> styles;
  const std::regex solver_line(R"('trajectories/p1_[^']*' using [^\n]* with linespoints lw \S+ (lc rgb '[^']*' dt \S+ pt \d+))");
  for (auto m = std::sregex_iterator(path.begin(), path.end(), solver_line); m != std::sregex_iterator(); ++m) styles.insert((*m)[1].str());
  EXPECT_EQ(styles.size(), 4u) << path;  // four solvers, four distinct colour/dash/marker sets
  std::set<std::string> dashes, points;
  for (const std::string& s : styles) {
    dashes.insert(s.substr(s.find(" dt "), s.find(" pt ") - s.find(" dt ")));
    points.insert(s.substr(s.find(" pt ")));
  }
  EXPECT_EQ(dashes.size(), 4u);
  EXPECT_EQ(points.size(), 4u);
  const std::string forces = read(out / "plots/p1_forces.gp");
  EXPECT_NE(forces.find("drive + friction"), std::string::npos) << forces;
  EXPECT_NE(forces.find("reference-lunar-lander"), std::string::npos) << forces;
  // The legend has its own band above the panels: four solvers and the reference in two rows of three.
  EXPECT_NE(forces.find("maxcols 3"), std::string::npos);
}

TEST(StudyPlots, GnuplotRunsEveryScriptWithoutAWord) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path out = study_test::temp_path("study_plots_png");
  const lp::StudyResult r = run(out, 1);
  for (const std::string& w : r.warnings) EXPECT_EQ(w.rfind("plots:", 0), std::string::npos) << w;
  EXPECT_FALSE(fs::exists(out / "plots/gnuplot.log")) << read(out / "plots/gnuplot.log");
  for (const fs::path& gp : scripts_in(out)) {
    fs::path png = gp;
    png.replace_extension(".png");
    EXPECT_TRUE(fs::exists(png)) << png;
  }
}
