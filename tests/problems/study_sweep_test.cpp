// Key-path sweeps (into the study, its lander file or the embedded lander,
// and files a problem type names), their errors before anything runs, a
// problem type other than the swing problem through the whole runner, and
// the sweep plot and table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "study_test_files.hpp"

namespace lp = landergait::problems;
namespace fs = std::filesystem;
using landergait::InputError;

namespace {

const std::string kSmall =
    "name: keys\n"
    "problem:\n"
    "  type: swing_via_points\n"
    "  samples: 60\n"
    "  limit_samples: 20\n"
    "energy: {metric: positive_work}\n"
    "solvers:\n"
    "  - name: nlopt:slsqp\n"
    "    max_evaluations: 5\n"
    "plots: false\n";

fs::path temp_dir(const std::string& name) {
  const fs::path d = study_test::temp_path("sweep_" + name);
  fs::create_directories(d);
  return d;
}
using study_test::read;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The error of parsing and validating `text`; empty when there is none.
std::string error_of(const std::string& text, const std::string& base_dir = ".") {
  try {
    lp::validate_study(lp::parse_study(text, "study.yaml", base_dir));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::vector<std::string>& parts, const std::string& base_dir = ".") {
  const std::string what = error_of(text, base_dir);
  ASSERT_FALSE(what.empty()) << "no error for:\n" << text;
  for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
}

/// The reference objective of the problem at a point.
double reference_objective(const lp::StudyProblem& p) { return p.make_problem()->objective(p.reference_point()); }

}  // namespace

TEST(KeyPathSweeps, IntoTheEmbeddedLanderEqualsTheEditedLander) {
  // The main struts' sliding parts heavier: the same as editing the lander text.
  const lp::Study s = lp::parse_study(kSmall + "sweeps:\n  lander.body.mass_properties.mass: [300, 400]\n"
                                      "  \"lander.legs.leg.main.sliding_part.mass\": [3, 4.5]\n", "study.yaml");
  const std::vector<lp::SweepPoint> points = lp::expand_sweeps(s);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[1].label, "lander.body.mass_properties.mass=300, lander.legs.leg.main.sliding_part.mass=4.5");
  EXPECT_EQ(lp::lander_at(s, points[0]).body.inertia.mass, 300.0);
  EXPECT_EQ(lp::lander_at(s, points[3]).body.inertia.mass, 400.0);
  EXPECT_EQ(lp::lander_at(s, points[3]).source, "<embedded reference_lander.yaml>");

  const std::string edited = replaced(landergait::default_lander_text(), "      sliding_part:           # link 2: inner tube and foot pad; frame origin at the foot\n        mass: 3.0",
                                      "      sliding_part:\n        mass: 4.5");
  const landergait::LanderModel heavy = landergait::parse_lander(edited, "edited");
  const std::shared_ptr<const lp::StudyProblem> at = lp::problem_at(s, points[1]);
  // The point's options: its default smoothing widths are scaled to its own (heavier) lander's start path.
  const lp::SwingSetup direct(heavy, lp::swing_options(*at));
  EXPECT_EQ(reference_objective(*at), lp::make_swing_problem(std::make_shared<const lp::SwingSetup>(direct))->objective(direct.start()));
  // Heavier legs cost more positive work on the same path.
  EXPECT_GT(reference_objective(*at), reference_objective(*lp::problem_at(s, points[0])));
  EXPECT_NO_THROW(lp::validate_study(s));
}

TEST(KeyPathSweeps, IntoALanderFileAndTheProblemSection) {
  const fs::path dir = temp_dir("lander_file");
  write(dir / "lander.yaml", landergait::default_lander_text());
  const std::string text = replaced(kSmall, "problem:\n", "lander: lander.yaml\nproblem:\n") +
                           "sweeps:\n  lander.body.mass_properties.mass: [310]\n  problem.samples: [60, 80]\n  problem.clearance: [0.002]\n";
  const lp::Study s = lp::parse_study(text, "study.yaml", dir.string());
  const std::vector<lp::SweepPoint> points = lp::expand_sweeps(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(lp::lander_at(s, points[1]).body.inertia.mass, 310.0);
  EXPECT_EQ(lp::lander_at(s, points[1]).source, (dir / "lander.yaml").lexically_normal().string());
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, points[0])).samples, 60);
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, points[1])).samples, 80);
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, points[1])).clearance, 0.002);  // a key the file leaves to its default
  EXPECT_EQ(s.lander.body.inertia.mass, 320.0);  // the study as written is unchanged
  // An out-of-range value names the lander file, its key and the sweep point.
  expect_error(replaced(text, "[310]", "[310, -5]"),
               {"study.yaml: sweep point 3 (lander.body.mass_properties.mass=-5, problem.samples=60, problem.clearance=0.002)",
                (dir / "lander.yaml").lexically_normal().string() + ":15: 'body.mass_properties.mass'"},
               dir.string());
  fs::remove_all(dir);
}

TEST(KeyPathSweeps, NestAfterTheNamedAxes) {
  const lp::Study s = lp::parse_study(kSmall + "sweeps:\n  problem.samples: [60, 70]\n  duration: [90, 110]\n  gravity: [moon, mars]\n", "study.yaml");
  const std::vector<lp::SweepPoint> p = lp::expand_sweeps(s);
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[0].label, "gravity=moon, duration=90 s, problem.samples=60");
  EXPECT_EQ(p[1].label, "gravity=moon, duration=90 s, problem.samples=70");
  EXPECT_EQ(p[2].label, "gravity=moon, duration=110 s, problem.samples=60");
  EXPECT_EQ(p[7].label, "gravity=mars, duration=110 s, problem.samples=70");
  const lp::SwingProblemOptions o = lp::swing_options(*lp::problem_at(s, p[7]));
  EXPECT_EQ(o.duration, 110.0);
  EXPECT_EQ(o.samples, 70);
  EXPECT_EQ(lp::lander_at(s, p[7]).gravity_world.z(), -3.71);
  EXPECT_EQ(lp::study_csv_header(s).rfind("sweep_point,point,gravity[m/s^2],duration[s],problem.samples,label,solver,", 0), 0u)
      << lp::study_csv_header(s);
}

TEST(KeyPathSweeps, IntoAProblemGivenByNameOrLeftOut) {
  for (const std::string& problem : {std::string("problem: swing_via_points\n"), std::string()}) {
    const lp::Study s = lp::parse_study(problem + "solvers: [nlopt:slsqp]\nsweeps:\n  problem.samples: [50]\n  energy.smoothing.velocity: [2e-5]\n", "study.yaml");
    const std::shared_ptr<const lp::StudyProblem> p = lp::problem_at(s, lp::expand_sweeps(s).front());
    EXPECT_EQ(lp::swing_options(*p).samples, 50) << problem;
    EXPECT_EQ(lp::swing_options(*p).energy.smoothing.velocity, 2e-5) << problem;
    EXPECT_EQ(lp::swing_options(*s.problem).samples, lp::SwingProblemOptions{}.samples);
  }
}

TEST(KeyPathSweeps, BadKeyPathsAreErrorsBeforeAnythingRuns) {
  const auto sweep = [](const std::string& key, const std::string& values) { return kSmall + "sweeps:\n  \"" + key + "\": " + values + "\n"; };
  // Checked when the file is read:
  expect_error(sweep("problem.type", "[1]"), {"study.yaml:12: 'sweeps.problem.type'", "not a number: 'problem.type' holds 'swing_via_points'"});
  expect_error(sweep("solvers[0].starts", "[2]"), {"'sweeps.solvers[0].starts'", "under lander, problem, energy only"});
  expect_error(sweep("lander.legs.leg.main.stroke", "[1]"), {"not a number: 'lander.legs.leg.main.stroke' holds a list"});
  expect_error(sweep("lander.legs.leg.main.stroke[5]", "[1]"), {"'lander.legs.leg.main.stroke' has 2 elements, no [5]"});
  expect_error(sweep("lander.name.first", "[1]"), {"'lander.name' is 'reference-lunar-lander', neither a map nor a file"});
  expect_error(sweep("problem..samples", "[1]"), {"key path 'problem..samples': an empty key"});
  expect_error(sweep("problem.samples", "[60, many]"), {"'sweeps.problem.samples[1]': expected a number, got 'many'"});
  expect_error(sweep("problem.samples", "[]"), {"'sweeps.problem.samples': empty list"});
  expect_error(kSmall + "sweeps:\n  mass: [1]\n", {"'sweeps.mass': unknown key", "nor a key path"});
  const std::string eleven = "[60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70]";
  expect_error(kSmall + "sweeps:\n  problem.samples: " + eleven + "\n  problem.limit_samples: [10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]\n"
               "  duration: " + eleven + "\n", {"'sweeps': 1331 sweep points: at most 1000"});
  // Checked at each sweep point by the strict reader, naming the point:
  expect_error(sweep("problem.sampels", "[60]"), {"study.yaml: sweep point 1 (problem.sampels=60)", "'problem.sampels': unknown key"});
  expect_error(sweep("problem.samples", "[60, 2]"), {"study.yaml: sweep point 2 (problem.samples=2)", "'problem.samples': must be at least 3, got 2"});
  expect_error(sweep("problem.leg", "[1, 2.5]"), {"sweep point 2 (problem.leg=2.5)", "'problem.leg'"});
  expect_error(sweep("energy.smoothing.velocity", "[1e-5, 1e300]"), {"sweep point 2", "'energy.smoothing.velocity'", "out of range"});
  // Every one of these before a results folder exists.
  const fs::path out = fs::temp_directory_path() / ("landergait_sweep_none_" + std::to_string(::getpid()));
  fs::remove_all(out);
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  EXPECT_THROW(lp::run_study(lp::parse_study(sweep("problem.samples", "[60, 2]"), "study.yaml"), o), InputError);
  EXPECT_FALSE(fs::exists(out));
}

// ---- a problem type other than the swing problem -------------------------------

namespace {

/// The swing problem under another name, reference and unit, with one
/// number read from a file its section names ('gait: FILE' -> {scale: x}),
/// through StudyProblemInputs::open_yaml or, when `direct`, around it.
class Wrapped final : public lp::StudyProblem {
 public:
  Wrapped(std::shared_ptr<const lp::StudyProblem> inner, double scale) : inner_(std::move(inner)), scale_(scale) {}
  std::string type() const override { return "wrapped_test"; }
  std::unique_ptr<landergait::optim::Problem> make_problem() const override { return inner_->make_problem(); }
  void check(const std::string& c) const override { inner_->check(c); }
  Eigen::VectorXd reference_point() const override { return inner_->reference_point(); }
  std::string reference_name() const override { return "baseline"; }
  std::string objective_unit() const override { return "J/m"; }
  double exact_objective(const Eigen::VectorXd& x) const override { return inner_->exact_objective(x); }
  lp::PointReport describe(const Eigen::VectorXd& x) const override { return inner_->describe(x); }
  double write_solution(const fs::path& f, const Eigen::VectorXd& x) const override { return inner_->write_solution(f, x); }
  double scale() const { return scale_; }

 private:
  std::shared_ptr<const lp::StudyProblem> inner_;
  double scale_;
};

class WrappedType final : public lp::StudyProblemType {
 public:
  WrappedType(std::string name, bool direct) : name_(std::move(name)), direct_(direct) {}
  std::string name() const override { return name_; }
  std::string description() const override { return "test: the swing problem under another name"; }
  std::shared_ptr<const lp::StudyProblem> build(landergait::YamlReader& p, const lp::StudyProblemInputs& in) const override {
    (void)p.text("type");
    const std::string gait = p.text("gait");
    landergait::YamlReader file = direct_ ? landergait::YamlReader::from_file((fs::path(in.base_dir) / gait).string()) : lp::open_problem_file(in, gait);
    const double scale = file.number_in("scale", 0.0, 10.0, "", true);
    file.reject_unknown_keys();
    p.reject_unknown_keys();
    landergait::YamlReader swing(YAML::Node(std::string("swing_via_points")), p.file(), "problem");
    lp::StudyProblemInputs inner = in;
    inner.axis_values.clear();
    auto base = lp::study_problem_type("swing_via_points").build(swing, inner);
    return std::make_shared<const Wrapped>(base, scale);
  }

 private:
  std::string name_;
  bool direct_;
};

void register_test_types() {
  static const bool once = [] {
    lp::register_study_problem_type(std::make_shared<const WrappedType>("wrapped_test", false));
    lp::register_study_problem_type(std::make_shared<const WrappedType>("wrapped_direct_test", true));
    return true;
  }();
  (void)once;
}

std::string wrapped_study(const std::string& type) {
  return "name: wrapped\nproblem:\n  type: " + type + "\n  gait: gait.yaml\n"
         "energy: {metric: positive_work, smoothing: {velocity: 1e-5}}\n"
         "solvers:\n  - name: nlopt:slsqp\n    max_evaluations: 4\n"
         "sweeps:\n  problem.gait.scale: [1.5, 2.5]\n";
}

}  // namespace

TEST(StudyProblemTypes, AnotherTypeReadsItsFilesWithTheSweptValues) {
  register_test_types();
  const fs::path dir = temp_dir("wrapped");
  write(dir / "gait.yaml", "scale: 1\n");
  const lp::Study s = lp::parse_study(wrapped_study("wrapped_test"), "study.yaml", dir.string());
  EXPECT_EQ(s.problem_type, "wrapped_test");
  EXPECT_EQ(dynamic_cast<const Wrapped&>(*s.problem).scale(), 1.0);
  const std::vector<lp::SweepPoint> points = lp::expand_sweeps(s);
  EXPECT_EQ(dynamic_cast<const Wrapped&>(*lp::problem_at(s, points[1])).scale(), 2.5);
  EXPECT_EQ(read(dir / "gait.yaml"), "scale: 1\n");  // applied to the parsed document, not the file
  // The type's own range check holds for the swept value.
  expect_error(replaced(wrapped_study("wrapped_test"), "[1.5, 2.5]", "[1.5, 20]"),
               {"sweep point 2 (problem.gait.scale=20)", (dir / "gait.yaml").lexically_normal().string() + ":1: 'scale'", "out of range"},
               dir.string());
  // A type that opens the file itself would lose the value: refused.
  expect_error(wrapped_study("wrapped_direct_test"), {"sweep point 1", "leads into", "gait.yaml", "open_yaml"}, dir.string());
  // An unknown type lists the known ones.
  expect_error(replaced(wrapped_study("wrapped_test"), "type: wrapped_test", "type: walking"),
               {"study.yaml:3: 'problem.type': unknown problem type 'walking' (known: ", "swing_via_points", "wrapped_test"}, dir.string());
  fs::remove_all(dir);
}

TEST(StudyProblemTypes, TheRunnerUsesTheTypesReferenceAndUnitAndWritesTheSweepPlot) {
  register_test_types();
  const fs::path dir = temp_dir("wrapped_run");
  write(dir / "gait.yaml", "scale: 1\n");
  const lp::Study s = lp::parse_study(wrapped_study("wrapped_test") + "  gravity: [moon, mars]\n", "study.yaml", dir.string());
  lp::StudyRunOptions o;
  o.output_dir = (dir / "out").string();
  o.plots = 1;
  const lp::StudyResult r = lp::run_study(s, o);
  ASSERT_EQ(r.points.size(), 4u);
  ASSERT_EQ(r.runs.size(), 4u);
  const fs::path out = dir / "out";
  for (const char* f : {"trajectories/p1_baseline.csv", "trajectories/p4_baseline.csv", "plots/sweep.gp", "plots/data/sweep.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string md = read(out / "summary.md");
  EXPECT_NE(md.find("- problem: wrapped_test"), std::string::npos) << md;
  EXPECT_NE(md.find("| smoothed [J/m] | exact [J/m] | baseline exact [J/m] |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Sweep"), std::string::npos) << md;
  EXPECT_NE(md.find("| point | gravity [m/s^2] | problem.gait.scale | baseline | nlopt:slsqp |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Reference: the baseline"), std::string::npos) << md;
  const nlohmann::json j = nlohmann::json::parse(read(out / "runs.json"));
  EXPECT_EQ(j["problem_type"], "wrapped_test");
  EXPECT_EQ(j["objective_unit"], "J/m");
  EXPECT_EQ(j["reference_name"], "baseline");
  EXPECT_EQ(j["sweep_points"][3]["values"][1]["axis"], "problem.gait.scale");
  EXPECT_EQ(j["sweep_points"][3]["values"][1]["value"], 2.5);

  // The sweep data: per line (the second axis' values), x = gravity, the
  // baseline and the solver's best feasible objective, as in the records.
  std::vector<std::vector<std::string>> blocks(1);
  std::istringstream data(read(out / "plots/data/sweep.csv"));
  for (std::string line; std::getline(data, line);) {
    if (line.empty()) {
      if (!blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blocks.back().push_back(line);
  }
  ASSERT_EQ(blocks.size(), 2u);  // one line per value of problem.gait.scale
  for (std::size_t c = 0; c < 2; ++c) {
    ASSERT_EQ(blocks[c].size(), 2u);  // moon, mars
    for (std::size_t i = 0; i < 2; ++i) {
      const int point = static_cast<int>(i * 2 + c);
      std::vector<double> cells;
      std::stringstream row(blocks[c][i]);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell == "NaN" ? NAN : std::stod(cell));
      ASSERT_EQ(cells.size(), 3u);
      EXPECT_NEAR(cells[0], r.points[static_cast<std::size_t>(point)].gravity.vector.norm(), 1e-12);
      // Exact (unsmoothed) energies, as the summary's sweep table.
      EXPECT_NEAR(cells[1], r.references[static_cast<std::size_t>(point)].exact_energy, 1e-9 * std::abs(cells[1]));
      const landergait::optim::RunRecord& rec = r.runs[static_cast<std::size_t>(point)].record;
      if (rec.feasible) {
        const landergait::problems::StudyBatch* batch = nullptr;
        for (const auto& b : r.batches)
          if (b.point == point && b.solver == 0) batch = &b;
        ASSERT_NE(batch, nullptr);
        EXPECT_NEAR(cells[2], batch->best_exact, 1e-9 * std::abs(batch->best_exact));
      } else {
        EXPECT_TRUE(std::isnan(cells[2]));
      }
    }
  }
  const std::string gp = read(out / "plots/sweep.gp");
  EXPECT_NE(gp.find("set xlabel 'gravity [m/s^2]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("baseline (problem.gait.scale=2.5)"), std::string::npos) << gp;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "plots/sweep.png"));
  }
  fs::remove_all(dir);
}
