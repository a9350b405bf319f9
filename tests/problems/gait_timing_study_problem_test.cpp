// The "gait_timing" study problem type through the registry and the
// StudyProblem interface: its section read strictly (unknown key, bad
// ranges, the gait file relative to the study), a solve from the baseline
// that beats it within every requirement, describe() naming variables, the
// energy split and the active rows by phase, leg and time, the solution CSV
// in `lander-gait gait`'s form; and infeasible requirements (a cycle too
// short for the power limits) reported with the most violated row.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/gait_report.hpp"
#include "landergait/problems/gait_timing_problem.hpp"
#include "landergait/problems/study_problem.hpp"
#include "landergait/common/yaml_reader.hpp"
#include "study_inputs.hpp"

using namespace landergait;
using namespace landergait::problems;
namespace fs = std::filesystem;

namespace {

StudyProblemInputs inputs() { return landergait::test::electrical_study_inputs(); }

std::string section(const std::string& extra) {
  return "problem:\n  type: gait_timing\n  gait: ../gaits/crawl.yaml\n  samples_per_phase: 4\n" + extra;
}

std::shared_ptr<const StudyProblem> build(const std::string& text) {
  YamlReader r = YamlReader::from_string(text, "study.yaml");
  YamlReader p = r.child("problem");
  return study_problem_type("gait_timing").build(p, inputs());
}

std::string error_of(const std::string& text) {
  try {
    build(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// The described quantity `name` (a failure when there is none).
NamedQuantity quantity(const PointReport& d, const std::string& name) {
  for (const NamedQuantity& q : d.via)
    if (q.name == name) return q;
  ADD_FAILURE() << "no " << name;
  return NamedQuantity{};
}

void has(const std::string& text, const std::vector<std::string>& parts) {
  for (const auto& p : parts) EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' not in: " << text;
}

}  // namespace

TEST(GaitTimingStudyProblem, IsRegistered) {
  const auto names = study_problem_types();
  EXPECT_NE(std::find(names.begin(), names.end(), "gait_timing"), names.end());
}

TEST(GaitTimingStudyProblem, BadSectionsNameFileLineAndKey) {
  has(error_of(section("  max_cycle_tme: 40\n")), {"study.yaml:", "'problem.max_cycle_tme': unknown key"});
  has(error_of(section("  objective: per_step\n")), {"'problem.objective'", "per_metre or per_cycle"});
  has(error_of(section("  swing_duration_bounds: [5, 2]\n")), {"'problem.swing_duration_bounds': need 0 < min < max"});
  has(error_of(section("  min_stability_margin: -0.1\n")), {"'problem.min_stability_margin'"});
  has(error_of(section("  samples_per_phase: 1\n").replace(section("").find("  samples_per_phase: 4\n"), 23, "")), {"'problem.samples_per_phase'"});
  has(error_of(section("  max_cycle_time: 40\n  min_speed: 0.01\n")), {"not both"});
  has(error_of(section("  leg_order: sometimes\n")), {"'problem.leg_order'", "'fixed', 'all' or a list of four leg names"});
  has(error_of(section("  leg_order: [rear_right, front_right, rear_left, front_leg]\n")), {"unknown leg 'front_leg'"});
  has(error_of("problem:\n  type: gait_timing\n  gait: missing.yaml\n"), {"missing.yaml"});
  has(error_of(section("  max_cycle_time: 3\n")), {"study.yaml:", "below the shortest cycle"});
  // The step length as a variable: its bounds, positive and ordered, hold the gait's 0.1 m.
  has(error_of(section("  step_length_bounds: [0.08, 0.14]\n")),
      {"study.yaml:", "'problem.step_length_bounds': the step length is not a variable: add 'optimise_step_length: true'"});
  has(error_of(section("  optimise_step_length: true\n")), {"'problem.optimise_step_length': needs 'step_length_bounds: [min, max]' (m)"});
  has(error_of(section("  optimise_step_length: yes please\n")), {"'problem.optimise_step_length'"});
  for (const char* bad : {"[0, 0.14]", "[-0.1, 0.14]", "[0.14, 0.08]", "[0.1, 0.1]"})
    has(error_of(section("  optimise_step_length: true\n  step_length_bounds: " + std::string(bad) + "\n")),
        {"study.yaml:", "'problem.step_length_bounds': need 0 < min < max, got [", "] m"});
  has(error_of(section("  optimise_step_length: true\n  step_length_bounds: [0.08]\n")), {"'problem.step_length_bounds': expected [min, max] (m)"});
  has(error_of(section("  optimise_step_length: true\n  step_length_bounds: [0.08, 20]\n")), {"'problem.step_length_bounds'", "out of range"});
  has(error_of(section("  optimise_step_length: true\n  step_length_bounds: [0.11, 0.14]\n")),
      {"study.yaml:", "[0.11, 0.14] m must hold the gait's step_length 0.1 m"});
}

TEST(GaitTimingStudyProblem, SolvesBelowTheBaselineAndDescribesThePoint) {
  const auto p = build(section("  max_cycle_time: 60\n  leg_order: [rear_right, front_right, rear_left, front_left]\n"));
  EXPECT_EQ(p->reference_name(), "baseline");
  EXPECT_EQ(p->objective_unit(), "J/m");
  EXPECT_NO_THROW(p->check("study.yaml: sweep point 1"));
  const auto problem = p->make_problem();
  const Eigen::VectorXd x0 = p->reference_point();
  const double f0 = p->exact_objective(x0);
  optim::SolverOptions so;
  so.ipopt.max_iter = 40;
  const optim::RunRecord r = optim::solve("ipopt", *problem, so);
  ASSERT_TRUE(r.feasible) << r.message << " " << r.solver_status;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
  const double f = p->exact_objective(x);
  EXPECT_LT(f, 0.99 * f0) << "the optimum beats the baseline";
  const PointReport d = p->describe(x);
  const auto find = [&](const std::string& n) { return quantity(d, n); };
  EXPECT_EQ(find("swing_duration3").unit, "s");
  EXPECT_EQ(find("shift_sideways2").unit, "m");
  EXPECT_NEAR(find("energy_per_metre").value, f, 1e-9 * f);
  EXPECT_NEAR(find("energy_holding").value + find("energy_friction").value + find("energy_motion").value, find("energy").value, 1e-9 * f);
  EXPECT_GT(find("energy_holding").value, 0.0);
  EXPECT_GT(find("energy_friction").value, 0.0);
  EXPECT_FALSE(d.active_constraints.empty() && d.active_bounds.empty()) << "an optimum below the baseline is held by something";
  for (const std::string& a : d.active_constraints)
    if (a.rfind("cycle time", 0) != 0) has(a, {"in phase '", "' at t = ", " s: "});
  // The solution file is the gait command's series CSV.
  const fs::path file = fs::temp_directory_path() / "gait_timing_solution_test.csv";
  EXPECT_NEAR(p->write_solution(file, x), f, 1e-12 * f);
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  std::ostringstream want;
  for (const std::string& c : gait_csv_columns()) want << (want.tellp() > 0 ? "," : "") << c;
  EXPECT_EQ(header, want.str());
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 8 * 5);
  fs::remove(file);
}

TEST(GaitTimingStudyProblem, TheStepLengthAsAVariableSolvesAndIsReportedByName) {
  const auto p = build(section("  max_cycle_time: 60\n  shift_forward_range: 0.005\n  shift_duration_bounds: [0.1, 12]\n"
                               "  optimise_step_length: true\n  step_length_bounds: [0.07, 0.13]\n"));
  has(p->summary(), {"17 variables (with the step length in [0.07, 0.13] m)"});
  const auto problem = p->make_problem();
  const Eigen::VectorXd x0 = p->reference_point();
  EXPECT_EQ(x0(16), 0.1);
  const double f0 = p->exact_objective(x0);
  optim::SolverOptions so;
  so.screening.near = 0.3;  // as the gait studies (docs/gait-timing.md)
  so.run.max_evaluations = 400;
  const optim::RunRecord r = optim::solve("nlopt:slsqp", *problem, so);
  ASSERT_TRUE(r.feasible) << r.message << " " << r.solver_status;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
  const double f = p->exact_objective(x);
  EXPECT_LT(f, 0.9 * f0) << "the optimum beats the baseline";
  const PointReport d = p->describe(x);
  const auto find = [&](const std::string& n) { return quantity(d, n); };
  const NamedQuantity L = find("step_length");
  EXPECT_EQ(L.unit, "m");
  EXPECT_EQ(L.value, x(16));
  EXPECT_GE(L.value, 0.07);
  EXPECT_LE(L.value, 0.13);
  EXPECT_EQ(d.raw_names[16], "step_length.step_length");
  // Per metre of this candidate's own step: the cycle's distance is its step length on level ground.
  EXPECT_NEAR(find("energy_per_metre").value, f, 1e-9 * f);
  EXPECT_NEAR(find("energy").value / L.value, f, 1e-9 * f);
  // On its bound it is listed by name and unit.
  Eigen::VectorXd on = x;
  on(16) = 0.13;
  const PointReport at = p->describe(on);
  EXPECT_NE(std::find(at.active_bounds.begin(), at.active_bounds.end(), "step_length = 0.13 m: at its upper bound 0.13"), at.active_bounds.end());
  std::cout << "step length at the optimum: " << L.value << " m, " << f << " J/m (baseline " << f0 << " J/m), " << r.objective_evaluations
            << " evaluations\n";
}

TEST(GaitTimingStudyProblem, InfeasibleRequirementsNameTheMostViolatedRow) {
  // A 4.2 s cycle (every phase about half a second): the body's accelerations need more
  // friction than the regolith gives (mu = 0.8). No gait meets that: the solver must say
  // infeasible, never report an "optimum".
  const auto p = build(section("  max_cycle_time: 4.2\n  shift_duration_bounds: [0.5, 12]\n  swing_duration_bounds: [0.5, 24]\n  baseline_phase_duration: 0.5\n"));
  const auto problem = p->make_problem();
  optim::SolverOptions so;
  so.ipopt.max_iter = 60;
  const optim::RunRecord r = optim::solve("ipopt", *problem, so);
  EXPECT_FALSE(r.feasible) << to_string(r.status) << " " << r.best_objective;
  EXPECT_NE(r.status, optim::Status::Converged);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
  // The same requirements built directly: the most violated row by name, phase, leg and time.
  GaitTimingOptions o;
  o.samples_per_phase = 4;
  o.max_cycle_time = 4.2;
  o.swing_duration_min = 0.5;
  o.baseline_phase_duration = 0.5;
  const LanderModel lander = default_lander();
  GaitSpec gait = load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml", lander);
  gait.has_gravity = false;
  const GaitTimingSetup setup(lander, gait, o);
  const GaitViolation v = most_violated(setup, x);
  ASSERT_TRUE(v.any);
  // The cycle time itself, or a sampled row named by phase, leg and time.
  if (v.what.rfind("cycle time", 0) == 0) has(v.what, {"above its limit 4.2 s"});
  else has(v.what, {"in phase '", "at t = ", "below its bound"});
  std::cout << "most violated: " << v.what << " (" << to_string(r.status) << ")\n";
  const PointReport d = p->describe(x);
  bool named = false;
  for (const std::string& a : d.active_constraints) named = named || a.find("violates its") != std::string::npos;
  EXPECT_TRUE(named) << "describe() lists the violated rows";
}

TEST(GaitTimingStudyProblem, NoFootForcesMidSolveStopTheRunWithTheBestFeasiblePointAndWhere) {
  // Up 10 degrees with the level ground's shortest phases: SLSQP's early steps
  // reach phases so fast that no foot forces inside the friction cones exist
  // (docs/gait-timing.md, "Infeasible requirements"). The run stops, keeps its
  // best feasible point and says which phase, stance legs and time; never a crash
  // and never a converged "optimum".
  const auto p = build("problem:\n  type: gait_timing\n  gait: ../gaits/slope10.yaml\n  samples_per_phase: 4\n  shift_forward_range: 0.005\n"
                       "  shift_duration_bounds: [0.1, 12]\n  swing_duration_bounds: [1, 24]\n  max_cycle_time: 60\n");
  const auto problem = p->make_problem();
  optim::SolverOptions so;
  so.run.max_evaluations = 300;
  const optim::RunRecord r = optim::solve("nlopt:slsqp", *problem, so);
  std::cout << to_string(r.status) << ": " << r.message << "\n";
  ASSERT_NE(r.status, optim::Status::Converged) << "this start meets an infeasible distribution";
  has(r.message, {"gait 'reference crawl on a 10 degree slope', phase '", "', t = ", "friction cones (stance legs '"});
  EXPECT_TRUE(r.feasible);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
  EXPECT_LE(p->exact_objective(x), p->exact_objective(p->reference_point()));
}

TEST(GaitTimingStudyProblem, DefaultSmoothingScalesWithTheBaselinesPeaks) {
  // Without 'energy.smoothing' the widths are 1 % of the baseline cycle's own
  // peak strut speed and peak actuator power, recomputed here from the cycle.
  const auto p = build(section(""));
  GaitTimingOptions o;
  o.samples_per_phase = 4;
  const LanderModel lander = default_lander();
  YamlReader file = YamlReader::from_file(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml");
  GaitSpec crawl = read_gait(file, lander);
  crawl.has_gravity = false;  // as the study reads it
  const GaitTimingSetup setup(lander, crawl, o);
  const GaitCycleResult r = GaitCycleEvaluator(setup.lander(), setup.baseline_gait()).evaluate();
  double speed = 0.0, power = 0.0;
  for (const CycleSample& s : r.samples)
    for (std::size_t i = 0; i < kLegCount; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        speed = std::max(speed, std::abs(s.lander.legs[i].kinematics.struts[j].extension_rate));
        power = std::max(power, std::abs(s.terms[i].actuators[j].power));
      }
  ASSERT_GT(speed, 0.0);
  ASSERT_GT(power, 0.0);
  EXPECT_NEAR(p->smoothing().velocity, 0.01 * speed, 1e-15);
  EXPECT_NEAR(p->smoothing().power, 0.01 * power, 1e-12 * power);
  EXPECT_TRUE(p->smoothing().enabled);
  EXPECT_NO_THROW(p->check("study.yaml: sweep point 1"));
  // Longer phases, slower struts, smaller widths.
  const auto slow = build(section("  baseline_phase_duration: 10\n"));
  EXPECT_LT(slow->smoothing().velocity, 0.6 * p->smoothing().velocity);
  // Widths the study gives are kept as given.
  StudyProblemInputs in = inputs();
  in.smoothing_location = "study.yaml:12";
  in.energy.smoothing.velocity = 2e-5;
  in.energy.smoothing.power = 3e-4;
  YamlReader y = YamlReader::from_string(section(""), "study.yaml");
  YamlReader section_reader = y.child("problem");
  const auto given = study_problem_type("gait_timing").build(section_reader, in);
  EXPECT_EQ(given->smoothing().velocity, 2e-5);
  EXPECT_EQ(given->smoothing().power, 3e-4);
}
