// The gait_timing type through the whole study runner: 'leg_order: all'
// sweeps every distinct crawl order and the summary tabulates them with the
// best; a fixed cycle time is an equality the solution meets; the errors of
// both options before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "landergait/common/input_error.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/gait_timing_problem.hpp"
#include "landergait/problems/study.hpp"
#include "study_inputs.hpp"
#include "study_test_files.hpp"

namespace lp = landergait::problems;
namespace fs = std::filesystem;
using landergait::InputError;

namespace {

/// A cheap gait_timing study on the reference crawl: 4 samples per phase, one SLSQP start of 12 evaluations.
std::string study(const std::string& problem_extra, const std::string& rest = "") {
  return "name: orders\n"
         "problem:\n"
         "  type: gait_timing\n"
         "  gait: " + std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml\n"
         "  samples_per_phase: 4\n" + problem_extra +
         "energy: {metric: electrical}\n"
         "solvers:\n"
         "  - name: nlopt:slsqp\n"
         "    max_evaluations: 12\n"
         "plots: false\n" + rest;
}

std::string error_of(const std::string& text) {
  try {
    lp::validate_study(lp::parse_study(text, "study.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void has(const std::string& text, const std::vector<std::string>& parts) {
  for (const auto& p : parts) EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' not in: " << text;
}

}  // namespace

TEST(GaitTimingStudy, EveryLegOrderIsASweepOverTheSixDistinctOrders) {
  const lp::Study s = lp::parse_study(study("  max_cycle_time: 60\n  leg_order: all\n"), "study.yaml");
  ASSERT_EQ(s.sweeps.axes.size(), 1u);
  EXPECT_EQ(s.sweeps.axes[0].name, "leg_order");
  const std::vector<lp::SweepPoint> points = lp::expand_sweeps(s);
  ASSERT_EQ(points.size(), 6u);
  const auto orders = lp::distinct_crawl_orders(landergait::LegNumber(1));
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string label = std::to_string(orders[k][0].number()) + "-" + std::to_string(orders[k][1].number()) + "-" +
                              std::to_string(orders[k][2].number()) + "-" + std::to_string(orders[k][3].number());
    EXPECT_EQ(points[k].label, "leg_order=" + label);
    // Each point's baseline swings its legs in that order.
    const auto p = lp::problem_at(s, points[k]);
    has(p->summary(), {"order " + label.substr(0, 1) + label.substr(2, 1) + label.substr(4, 1) + label.substr(6, 1)});
  }
  // Gravity stays the slowest axis, the orders next.
  const lp::Study g = lp::parse_study(study("  max_cycle_time: 60\n  leg_order: all\n", "sweeps:\n  gravity: [moon, mars]\n"), "study.yaml");
  ASSERT_EQ(g.sweeps.axes.size(), 2u);
  EXPECT_EQ(g.sweeps.axes[0].name, "gravity");
  EXPECT_EQ(lp::expand_sweeps(g).size(), 12u);
  // The axis can be swept by choice numbers, too.
  const lp::Study two = lp::parse_study(study("  max_cycle_time: 60\n", "sweeps:\n  leg_order: [2, 5]\n"), "study.yaml");
  EXPECT_EQ(lp::expand_sweeps(two).size(), 2u);
}

TEST(GaitTimingStudy, LegOrderAndCycleTimeErrorsNameTheKey) {
  has(error_of(study("  leg_order: all\n", "sweeps:\n  leg_order: [1, 2]\n")), {"'sweeps.leg_order'", "already sweep"});
  has(error_of(study("", "sweeps:\n  leg_order: [1.5]\n")), {"'sweeps.leg_order[0]'", "choice number 1..6"});
  has(error_of(study("", "sweeps:\n  leg_order: [7]\n")), {"'sweeps.leg_order[0]'", "out of range"});
  has(error_of(study("  leg_order: [rear_right, front_right, rear_left, front_left]\n", "sweeps:\n  leg_order: [1]\n")),
      {"'problem.leg_order'", "drop one"});
  has(error_of(study("  leg_order: some\n")), {"'problem.leg_order'", "'fixed', 'all' or a list"});
  has(error_of(study("  cycle_time: 20\n  max_cycle_time: 30\n")), {"'problem.cycle_time'", "excludes 'max_cycle_time'"});
  has(error_of(study("  cycle_time: 20\n  min_speed: 0.01\n")), {"'problem.cycle_time'", "excludes 'min_speed'"});
  has(error_of(study("  cycle_time: 5\n")), {"study.yaml:3: 'problem'", "'cycle_time': the cycle time 5 s is below the shortest cycle"});
  has(error_of(study("  cycle_time: 200\n")), {"study.yaml:3: 'problem'", "'cycle_time': the cycle time 200 s is above the longest cycle"});
  has(error_of(study("  cycle_time: -1\n")), {"'problem.cycle_time'"});
}

TEST(GaitTimingStudy, AFixedCycleTimeIsMetExactly) {
  landergait::problems::StudyProblemInputs in = landergait::test::electrical_study_inputs();
  landergait::YamlReader r = landergait::YamlReader::from_string(
      "problem:\n  type: gait_timing\n  gait: ../gaits/crawl.yaml\n  samples_per_phase: 4\n  cycle_time: 24\n", "study.yaml");
  landergait::YamlReader p = r.child("problem");
  const auto problem = lp::study_problem_type("gait_timing").build(p, in);
  has(problem->summary(), {"cycle of 24 s"});
  const auto nlp = problem->make_problem();
  landergait::optim::SolverOptions so;
  so.run.max_evaluations = 60;
  const landergait::optim::RunRecord run = landergait::optim::solve("nlopt:slsqp", *nlp, so);
  ASSERT_TRUE(run.feasible) << run.message;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(run.best_x.data(), static_cast<Eigen::Index>(run.best_x.size()));
  const lp::PointReport d = problem->describe(x);
  double T = std::numeric_limits<double>::quiet_NaN();
  for (const auto& q : d.via)
    if (q.name == "cycle_time") T = q.value;
  EXPECT_NEAR(T, 24.0, 1e-6 * 24.0) << "the equality holds to the feasibility tolerance";
  bool named = false;
  for (const std::string& a : d.active_constraints) named = named || a.find("at its fixed value 24 s") != std::string::npos;
  EXPECT_TRUE(named) << "describe() names the fixed cycle time";
  // The baseline (every phase 5 s: 40 s) violates it, and the most violated requirement says so.
  landergait::problems::GaitTimingOptions o;
  o.samples_per_phase = 4;
  o.cycle_time = 24;
  landergait::GaitSpec gait = landergait::load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", in.lander);
  gait.has_gravity = false;
  const lp::GaitTimingSetup setup(in.lander, gait, o);
  const lp::GaitViolation v = lp::most_violated(setup, setup.baseline());
  ASSERT_TRUE(v.any);
  has(v.what, {"cycle time 40 s above its fixed value 24 s"});
}

TEST(GaitTimingStudy, TheSummaryTabulatesEveryLegOrderWithTheBest) {
  const fs::path out = study_test::temp_path("gait_orders");
  const lp::Study s = lp::parse_study(study("  max_cycle_time: 60\n  leg_order: all\n"), "study.yaml");
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.plots = 0;
  const lp::StudyResult r = lp::run_study(s, o);
  ASSERT_EQ(r.points.size(), 6u);
  const std::string md = study_test::read(out / "summary.md");
  has(md, {"## Best over the sweep", "| point | label | best solver | exact [J/m] | status | cycle_time | energy_holding |",
           "| 1 | leg_order=1-2-3-4 | nlopt:slsqp |", "| 6 | leg_order=1-4-3-2 | nlopt:slsqp |", "**best**", "\nBest: point "});
  const nlohmann::json j = nlohmann::json::parse(study_test::read(out / "summary.json"));
  // The best is the lowest feasible exact objective over the six orders, and every row names its cycle time.
  double lowest = std::numeric_limits<double>::infinity();
  int at = -1;
  for (std::size_t k = 0; k < 6; ++k) {
    const nlohmann::json& b = j["sweep_points"][k]["best_over_solvers"];
    ASSERT_FALSE(b.is_null()) << k;
    EXPECT_GT(b["headline"]["cycle_time"]["value"].get<double>(), 0.0);
    EXPECT_EQ(b["headline"]["cycle_time"]["unit"], "s");
    if (b["feasible"].get<bool>() && b["objective_exact"]["value"].get<double>() < lowest) {
      lowest = b["objective_exact"]["value"].get<double>();
      at = static_cast<int>(k) + 1;
    }
  }
  ASSERT_GT(at, 0) << "some order has a feasible result";
  EXPECT_EQ(j["best_over_sweep"]["sweep_point"], at);
  EXPECT_EQ(j["best_over_sweep"]["objective_exact"]["value"].get<double>(), lowest);
  has(md, {"| " + std::to_string(at) + " | leg_order="});
  fs::remove_all(out);
}
