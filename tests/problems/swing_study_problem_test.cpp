// The "swing_via_points" study problem type, used only through the registry
// and the StudyProblem interface: its section read strictly, the problem it
// builds against a SwingSetup made directly, the exact objective against the
// unsmoothed problem, and the solution file against the exact energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/study_problem.hpp"
#include "landergait/problems/swing_problem.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/common/yaml_reader.hpp"

using namespace landergait;
using namespace landergait::problems;
namespace fs = std::filesystem;

namespace {

const char* const kSection = R"(problem:
  type: swing_via_points
  leg: 2
  via_points: 2
  duration: 80
  step_length: 0.12
  samples: 120
  obstacles:
    - profile: {x: [0.02, 0.06, 0.1], h: [0, 0.02, 0]}
  clearance: 0.004
  limit_samples: 30
)";

StudyProblemInputs inputs(EnergyMetric metric = EnergyMetric::PositiveWork, bool smoothing = true) {
  StudyProblemInputs in;
  in.lander = default_lander();
  in.energy.metric = metric;
  in.energy.smoothing.enabled = smoothing;
  in.source = "study.yaml";
  in.context = "study.yaml: sweep point 1 (base)";
  return in;
}

std::shared_ptr<const StudyProblem> build(const std::string& text, const StudyProblemInputs& in = inputs()) {
  YamlReader r = YamlReader::from_string(text, "study.yaml");
  YamlReader p = r.child("problem");
  const std::string type = p.is_map() ? p.text("type") : p.as_text();
  return study_problem_type(type).build(p, in);
}

std::string error_of(const std::string& text) {
  try {
    build(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The same options as kSection, set directly.
SwingProblemOptions section_options(const StudyProblemInputs& in) {
  SwingProblemOptions o;
  o.leg = LegNumber(2);
  o.via_points = 2;
  o.duration = 80;
  o.step_length = 0.12;
  o.samples = 120;
  o.ground = GroundProfile({Obstacle::profile({0.02, 0.06, 0.1}, {0.0, 0.02, 0.0})});
  o.clearance = 0.004;
  o.limit_samples = 30;
  o.energy = in.energy;
  return o;
}

}  // namespace

TEST(SwingStudyProblemType, IsRegisteredBuiltIn) {
  const std::vector<std::string> names = study_problem_types();
  EXPECT_NE(std::find(names.begin(), names.end(), "swing_via_points"), names.end());
  const StudyProblemType& t = study_problem_type("swing_via_points");
  EXPECT_EQ(t.name(), "swing_via_points");
  EXPECT_FALSE(t.description().empty());
  try {
    study_problem_type("walking");
    ADD_FAILURE() << "no error for an unknown type";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown problem type 'walking'"), std::string::npos) << what;
    EXPECT_NE(what.find("swing_via_points"), std::string::npos) << what;
  }
}

TEST(SwingStudyProblemType, BuildsTheProblemItsSectionDescribes) {
  const StudyProblemInputs in = inputs();
  const std::shared_ptr<const StudyProblem> p = build(kSection, in);
  EXPECT_EQ(p->type(), "swing_via_points");
  EXPECT_EQ(p->reference_name(), "paper");
  EXPECT_EQ(p->objective_unit(), "J");

  // Without an 'energy.smoothing' section the widths are scaled to the start path's own peaks.
  SwingProblemOptions direct_options = section_options(in);
  const SwingPeaks peaks = start_path_peaks(SwingSetup(in.lander, direct_options));
  direct_options.energy.smoothing.velocity = kDefaultVelocitySmoothing * peaks.speed;
  direct_options.energy.smoothing.power = kDefaultPowerSmoothing * peaks.power;
  EXPECT_EQ(p->smoothing().velocity, direct_options.energy.smoothing.velocity);
  EXPECT_EQ(p->smoothing().power, direct_options.energy.smoothing.power);
  EXPECT_GT(peaks.speed, 0.0);
  EXPECT_GT(peaks.power, 0.0);
  const auto direct = std::make_shared<const SwingSetup>(in.lander, direct_options);
  const std::unique_ptr<optim::Problem> ours = p->make_problem(), theirs = make_swing_problem(direct);
  ASSERT_EQ(ours->num_variables(), theirs->num_variables());
  EXPECT_EQ(ours->num_variables(), 2 * 2 + 1);  // K + 1 gaps, K heights
  ASSERT_EQ(ours->num_constraints(), theirs->num_constraints());
  const Eigen::VectorXd x0 = p->reference_point();
  EXPECT_EQ(x0, direct->start());
  EXPECT_EQ(ours->objective(x0), theirs->objective(x0));
  EXPECT_EQ(ours->constraints(x0), theirs->constraints(x0));
  EXPECT_EQ(ours->lower_bounds(), theirs->lower_bounds());
  EXPECT_EQ(ours->upper_bounds(), theirs->upper_bounds());
  // Each call is an independent instance (parallel runs).
  EXPECT_NE(p->make_problem().get(), p->make_problem().get());
  EXPECT_NO_THROW(p->check("study.yaml: sweep point 1 (base)"));

  const PointReport d = p->describe(x0);
  std::vector<std::string> names;
  for (const NamedQuantity& q : d.via) names.push_back(q.name);
  EXPECT_EQ(names, (std::vector<std::string>{"t1", "t2", "x1", "x2", "z1", "z2", "T"}));
  EXPECT_EQ(d.raw_names.size(), static_cast<std::size_t>(ours->num_variables()));
}

TEST(SwingStudyProblemType, ScalarFormGivesTheDefaults) {
  const std::shared_ptr<const StudyProblem> p = build("problem: swing_via_points\n");
  const StudyProblemInputs in = inputs();
  SwingProblemOptions o;
  o.energy = in.energy;
  const SwingSetup direct(in.lander, o);
  EXPECT_EQ(p->reference_point(), direct.start());
  EXPECT_EQ(p->make_problem()->num_variables(), direct.variable_count());
}

TEST(SwingStudyProblemType, ExactObjectiveIsTheUnsmoothedObjective) {
  // Independent: with smoothing off the problem's own objective is exact.
  const std::shared_ptr<const StudyProblem> smooth = build(kSection, inputs(EnergyMetric::Electrical, true));
  const std::shared_ptr<const StudyProblem> plain = build(kSection, inputs(EnergyMetric::Electrical, false));
  const Eigen::VectorXd x = smooth->reference_point();
  const double exact = smooth->exact_objective(x);
  EXPECT_TRUE(std::isfinite(exact));
  EXPECT_NEAR(exact, plain->make_problem()->objective(x), 1e-12 * std::abs(exact));
  EXPECT_NE(exact, smooth->make_problem()->objective(x));  // the smoothing is real
}

TEST(SwingStudyProblemType, SolutionFileIntegratesToTheExactEnergy) {
  const std::shared_ptr<const StudyProblem> p = build(kSection);
  const fs::path file = fs::temp_directory_path() / ("landergait_swing_solution_" + std::to_string(::getpid()) + ".csv");
  const Eigen::VectorXd x = p->reference_point();
  const double written = p->write_solution(file, x);
  EXPECT_EQ(written, p->exact_objective(x));
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t[s],foot_x@step[m],foot_y@step[m],foot_z@step[m],ground_h@step[m],f1[N]", 0), 0u) << line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    ASSERT_EQ(row.size(), 23u);  // 14 step-frame and energy columns, 9 of the foot in O0
    rows.push_back(row);
  }
  // The file reads back as a trajectory (the O0 columns, 17 digits): the same energy.
  const auto* swing = dynamic_cast<const SwingStudyProblem*>(p.get());
  ASSERT_NE(swing, nullptr);
  const FootTrajectory back = read_foot_trajectory_csv(file.string());
  const SwingSetup& setup = *swing->setup();
  EnergyOptions options = setup.evaluator().options();
  options.gradient = options.margin_jacobian = false;  // values only, as `energy --trajectory`
  const double reread = LegEnergyEvaluator(setup.lander(), setup.options().leg, options).evaluate(back).total_exact;
  EXPECT_NEAR(reread, written, 1e-9 * std::abs(written));
  fs::remove(file);
  ASSERT_EQ(rows.size(), 120u);
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_NEAR(rows.back()[0], 80.0, 1e-9);
  EXPECT_NEAR(rows.back()[1], 0.12, 1e-9);  // the step's end
  // Positive work by the trapezoidal rule over the written powers (columns
  // P1..P3, 10 significant digits) against the exact positive work.
  double work = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    for (int a = 0; a < 3; ++a)
      work += 0.5 * (rows[i][0] - rows[i - 1][0]) * (std::max(rows[i][8 + a], 0.0) + std::max(rows[i - 1][8 + a], 0.0));
  EXPECT_NEAR(work, written, 1e-8 * written);
}

TEST(SwingStudyProblemType, BadSectionsAreLocatedErrors) {
  const auto expect = [](const std::string& text, const std::string& part) {
    const std::string what = error_of(text);
    EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
  };
  expect("problem:\n  type: swing_via_points\n  lag: 2\n", "study.yaml:3: 'problem.lag': unknown key");
  expect("problem:\n  type: swing_via_points\n  leg: 5\n", "'problem.leg': must be 1..4, got 5");
  expect("problem:\n  type: swing_via_points\n  duration: fast\n", "'problem.duration': expected a number, got 'fast'");
  expect("problem:\n  type: swing_via_points\n  via_points: 2\n  start:\n    - {time: 50, forward: 0.05, height: 0.03}\n",
         "'problem.start': has 1 via points, but via_points is 2");
  // What needs the lander is reported under 'problem'.
  expect("problem:\n  type: swing_via_points\n  via_points: 2\n  start:\n    - {time: 60, forward: 0.05, height: 0.03}\n"
         "    - {time: 40, forward: 0.06, height: 0.03}\n",
         "study.yaml:2: 'problem'");
}

TEST(SwingStudyProblemType, CheckRefusesSmoothingWiderThanTheStartPath) {
  StudyProblemInputs in = inputs();
  in.energy.smoothing.velocity = 0.5;
  in.smoothing_location = "study.yaml:9";
  const std::shared_ptr<const StudyProblem> p = build(kSection, in);
  try {
    p->check("study.yaml: sweep point 3 (gravity=mars)");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("study.yaml:9: 'energy.smoothing.velocity': 0.5 m/s is not small against the start path's peak actuator speed", 0), 0u) << what;
    EXPECT_NE(what.find("at sweep point 3 (gravity=mars): it would smooth the friction away"), std::string::npos) << what;
  }
}
