// Study files: parsing (full example, defaults, the shipped studies), every
// bad input with its message, sweep expansion, and the progress line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"

namespace lp = landergait::problems;
namespace fs = std::filesystem;
using landergait::InputError;

namespace {

const char* const kFull = R"(name: full
description: every key
lander: embedded
problem:
  type: swing_via_points
  leg: 2
  via_points: 3
  duration: 80
  optimise_duration: true
  duration_bounds: [60, 120]
  optimise_forward: true
  step_length: 0.12
  samples: 150
  min_time_gap: 0.04
  max_height: 0.1
  obstacles:
    - box: [0.03, 0.05, 0.02]
    - profile: {x: [0.06, 0.08, 0.095], h: [0, 0.01, 0]}  # inside the shorter swept step (0.1 m) too
  clearance: 0.004
  stroke_margin: 0.02
  angle_margin: 0.03
  force_limits: false
  power_limits: true
  limit_samples: 30
  start:
    - {time: 16, forward: 0.01, height: 0.03}
    - {time: 40, forward: 0.06, height: 0.04}
    - {time: 64, forward: 0.11, height: 0.02}
energy:
  metric: electrical
  smoothing: {enabled: true, power: 0.002, velocity: 0.0002, force: 0.00001, brake: 0.000003}
solvers:
  - name: ipopt
    label: ip
    starts: 2
    seed: 7
    max_evaluations: 500
    max_wall_time: 30
    feasibility_tolerance: 1e-5
    ipopt:
      tol: 1e-7
      acceptable_tol: 1e-5
      acceptable_iter: 10
      constr_viol_tol: 1e-6
      max_iter: 200
      print_level: 0
      linear_solver: mumps
      hessian_approximation: limited-memory
      limited_memory_max_history: 8
      string_options: {mu_strategy: adaptive}
      numeric_options: {bound_push: 0.001}
      integer_options: {max_soc: 2}
  - name: nlopt:cobyla
    starts: 1
    max_evaluations: 200
    nlopt:
      ftol_rel: 1e-9
      ftol_abs: 0
      xtol_rel: 1e-7
      xtol_abs: 0
      constraint_tolerance: 1e-7
      population: 0
      initial_step: 0.01
      subsidiary_ftol_rel: 1e-9
      subsidiary_xtol_rel: 1e-7
      subsidiary_max_evaluations: 50
  - nlopt:slsqp
seed: 3
jobs: 2
agreement_tolerance: 1e-3
plots: false
sweeps:
  gravity: [moon, 3.71, [0, 0, -9.81]]
  step_length: [0.1, 0.12]
  obstacle_height: [0.02, 0.03]
  duration: [70, 80]
)";

lp::Study parse(const std::string& text) { return lp::parse_study(text, "study.yaml"); }

/// parse() must throw an InputError whose message contains every part.
void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landergait_study_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(StudyFile, FullExample) {
  const lp::Study s = parse(kFull);
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "every key");
  EXPECT_EQ(s.lander_source, "embedded");
  EXPECT_EQ(s.problem_type, "swing_via_points");
  const lp::SwingProblemOptions& o = lp::swing_options(*s.problem);
  EXPECT_EQ(o.leg, landergait::LegNumber(2));
  EXPECT_EQ(o.via_points, 3);
  EXPECT_EQ(o.duration, 80.0);
  EXPECT_TRUE(o.optimise_duration);
  EXPECT_EQ(o.duration_min, 60.0);
  EXPECT_EQ(o.duration_max, 120.0);
  EXPECT_TRUE(o.optimise_forward);
  EXPECT_EQ(o.step_length, 0.12);
  EXPECT_EQ(o.samples, 150);
  EXPECT_EQ(o.min_time_gap, 0.04);
  EXPECT_EQ(o.max_height, 0.1);
  ASSERT_EQ(o.ground.obstacles().size(), 2u);
  EXPECT_EQ(o.ground.height(0.04), 0.02);
  EXPECT_NEAR(o.ground.height(0.08), 0.01, 1e-15);
  EXPECT_EQ(o.clearance, 0.004);
  EXPECT_EQ(o.stroke_margin, 0.02);
  EXPECT_EQ(o.angle_margin, 0.03);
  EXPECT_FALSE(o.force_limits);
  EXPECT_TRUE(o.power_limits);
  EXPECT_EQ(o.limit_samples, 30);
  ASSERT_EQ(o.start.size(), 3u);
  EXPECT_EQ(o.start[1].time, 40.0);
  EXPECT_EQ(o.start[1].forward, 0.06);
  EXPECT_EQ(o.start[1].height, 0.04);
  EXPECT_EQ(o.energy.metric, landergait::EnergyMetric::Electrical);
  EXPECT_EQ(o.energy.smoothing.power, 0.002);
  EXPECT_EQ(o.energy.smoothing.velocity, 0.0002);
  EXPECT_EQ(o.energy.smoothing.force, 0.00001);
  EXPECT_EQ(o.energy.smoothing.brake, 0.000003);

  ASSERT_EQ(s.solvers.size(), 3u);
  const lp::StudySolver& ip = s.solvers[0];
  EXPECT_EQ(ip.name, "ipopt");
  EXPECT_EQ(ip.label, "ip");
  EXPECT_EQ(ip.starts, 2);
  EXPECT_EQ(ip.seed, 7u);
  EXPECT_EQ(ip.options.run.max_evaluations, 500);
  EXPECT_EQ(ip.options.run.max_wall_time, 30.0);
  EXPECT_EQ(ip.options.run.feasibility_tolerance, 1e-5);
  EXPECT_EQ(ip.options.ipopt.tol, 1e-7);
  EXPECT_EQ(ip.options.ipopt.acceptable_tol, 1e-5);
  EXPECT_EQ(ip.options.ipopt.acceptable_iter, 10);
  EXPECT_EQ(ip.options.ipopt.constr_viol_tol, 1e-6);
  EXPECT_EQ(ip.options.ipopt.max_iter, 200);
  EXPECT_EQ(ip.options.ipopt.limited_memory_max_history, 8);
  EXPECT_EQ(ip.options.ipopt.string_options.at("mu_strategy"), "adaptive");
  EXPECT_EQ(ip.options.ipopt.numeric_options.at("bound_push"), 0.001);
  EXPECT_EQ(ip.options.ipopt.integer_options.at("max_soc"), 2);
  EXPECT_NE(ip.location.find("study.yaml:"), std::string::npos);
  const lp::StudySolver& co = s.solvers[1];
  EXPECT_EQ(co.label, "nlopt:cobyla");
  EXPECT_EQ(co.seed, 3u);  // the study's seed
  EXPECT_EQ(co.options.nlopt.ftol_rel, 1e-9);
  EXPECT_EQ(co.options.nlopt.xtol_rel, 1e-7);
  EXPECT_EQ(co.options.nlopt.constraint_tolerance, 1e-7);
  EXPECT_EQ(co.options.nlopt.initial_step, 0.01);
  EXPECT_EQ(co.options.nlopt.subsidiary_max_evaluations, 50);
  EXPECT_EQ(s.solvers[2].name, "nlopt:slsqp");
  EXPECT_EQ(s.solvers[2].starts, 1);

  EXPECT_EQ(s.jobs, 2);
  EXPECT_EQ(s.agreement_tolerance, 1e-3);
  EXPECT_FALSE(s.plots);
  ASSERT_EQ(s.sweeps.axes.size(), 4u);
  const std::vector<lp::GravityValue>& gravity = s.sweeps.find("gravity")->gravity;
  ASSERT_EQ(gravity.size(), 3u);
  EXPECT_EQ(gravity[0].label, "moon");
  EXPECT_EQ(gravity[1].vector.z(), -3.71);
  EXPECT_EQ(gravity[2].vector.z(), -9.81);
  EXPECT_EQ(s.sweeps.find("step_length")->values, (std::vector<double>{0.1, 0.12}));
  EXPECT_EQ(s.sweeps.find("obstacle_height")->values, (std::vector<double>{0.02, 0.03}));
  EXPECT_EQ(s.sweeps.find("duration")->values, (std::vector<double>{70, 80}));
}

TEST(StudyFile, Defaults) {
  const lp::Study s = parse("solvers: [ipopt]\n");
  EXPECT_EQ(s.name, "study");  // the source's stem
  EXPECT_EQ(s.lander_source, "embedded");
  EXPECT_EQ(s.lander.name, landergait::default_lander().name);
  const lp::SwingProblemOptions d;
  EXPECT_EQ(s.problem_type, "swing_via_points");
  const lp::SwingProblemOptions& o = lp::swing_options(*s.problem);
  EXPECT_EQ(o.leg, d.leg);
  EXPECT_EQ(o.via_points, d.via_points);
  EXPECT_EQ(o.duration, d.duration);
  EXPECT_EQ(o.samples, d.samples);
  EXPECT_TRUE(o.ground.empty());
  EXPECT_EQ(o.energy.metric, d.energy.metric);
  EXPECT_EQ(s.energy.metric, d.energy.metric);
  ASSERT_EQ(s.solvers.size(), 1u);
  EXPECT_EQ(s.solvers[0].starts, 1);
  EXPECT_EQ(s.solvers[0].seed, 0u);
  EXPECT_EQ(s.solvers[0].options.run.max_evaluations, 0);
  EXPECT_EQ(s.jobs, 1);
  EXPECT_EQ(s.agreement_tolerance, 1e-4);
  EXPECT_TRUE(s.plots);
  EXPECT_TRUE(s.sweeps.empty());
  // The problem given by name only.
  EXPECT_NO_THROW(parse("problem: swing_via_points\nsolvers: [nlopt:slsqp]\n"));
}

TEST(StudyFile, ShippedStudiesLoadAndValidate) {
  for (const char* name : {"default", "sweep_gravity", "compare_solvers", "sweep_key_paths"}) {
    SCOPED_TRACE(name);
    const std::string path = std::string(LANDERGAIT_DATA_DIR) + "/studies/" + name + ".yaml";
    lp::Study s;
    ASSERT_NO_THROW(s = lp::load_study(path));
    EXPECT_EQ(s.name, name);
    EXPECT_NO_THROW(lp::validate_study(s));
  }
  const lp::Study d = lp::load_study(std::string(LANDERGAIT_DATA_DIR) + "/studies/default.yaml");
  const lp::SwingProblemOptions& o = lp::swing_options(*d.problem);
  EXPECT_EQ(o.via_points, 3);
  EXPECT_EQ(o.duration, 100.0);
  EXPECT_EQ(o.samples, 400);
  EXPECT_EQ(o.clearance, 0.005);
  EXPECT_NEAR(o.ground.height(0.05), 0.030, 1e-15);
  EXPECT_EQ(o.energy.metric, landergait::EnergyMetric::PositiveWork);
  ASSERT_EQ(d.solvers.size(), 2u);
  EXPECT_EQ(d.solvers[0].name, "ipopt");
  EXPECT_EQ(d.solvers[1].name, "nlopt:slsqp");
  EXPECT_EQ(d.solvers[0].starts, 3);
  EXPECT_EQ(d.solvers[1].seed, 1u);
  EXPECT_EQ(d.jobs, 2);
  EXPECT_EQ(lp::load_study(std::string(LANDERGAIT_DATA_DIR) + "/studies/sweep_gravity.yaml").sweeps.find("gravity")->gravity.size(), 3u);
}

TEST(StudyFileErrors, SyntaxAndStructure) {
  expect_error("solvers: [ipopt\n", {"study.yaml:", "malformed YAML"});
  expect_error("- just\n- a list\n", {"study.yaml", "top level must be a map"});
  expect_error("name: x\n", {"'solvers': missing key"});
  expect_error("solvers: [ipopt]\nsolver_options: {}\n", {"study.yaml:2:", "'solver_options': unknown key"});
  expect_error("solvers: [ipopt]\njobs: 0\n", {"study.yaml:2:", "'jobs': must be at least 1"});
  expect_error("solvers: [ipopt]\njobs: two\n", {"'jobs': expected a number, got 'two'"});
  expect_error("solvers: [ipopt]\njobs: 1.5\n", {"'jobs': expected a whole number"});
  expect_error("solvers: [ipopt]\nplots: maybe\n", {"'plots': expected true or false"});
  expect_error("solvers: [ipopt]\nagreement_tolerance: 0\n", {"'agreement_tolerance': must be positive"});
  expect_error("solvers: [ipopt]\nname: a/b\n", {"'name'", "no '/'"});
}

TEST(StudyFileErrors, Lander) {
  expect_error("lander: nope.yaml\nsolvers: [ipopt]\n", {"study.yaml:1:", "'lander'", "lander file 'nope.yaml' not found"});
  expect_error("lander: [1, 2]\nsolvers: [ipopt]\n", {"'lander'", "expected 'embedded'"});
  // An inline lander: the lander file's own errors, located in the study file.
  std::string inline_lander = "lander:\n";
  std::istringstream text(landergait::default_lander_text());
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("frame_tilt:", 0) == 0) line = "frame_tilt: steep";
    inline_lander += "  " + line + "\n";
  }
  expect_error(inline_lander + "solvers: [ipopt]\n", {"study.yaml:", "'lander.frame_tilt': expected a number, got 'steep'"});
  // A lander file next to the study file, with an unknown key.
  const fs::path dir = temp_dir("lander");
  {
    std::ofstream(dir / "lander.yaml") << landergait::default_lander_text() << "colour: red\n";
    std::ofstream(dir / "study.yaml") << "lander: lander.yaml\nsolvers: [ipopt]\n";
  }
  try {
    lp::load_study((dir / "study.yaml").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lander.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'colour': unknown key"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir / "lander.yaml") << landergait::default_lander_text();
  }
  const lp::Study s = lp::load_study((dir / "study.yaml").string());
  EXPECT_EQ(s.lander_source, (dir / "lander.yaml").lexically_normal().string());
  EXPECT_THROW(lp::load_study((dir / "missing.yaml").string()), InputError);
  fs::remove_all(dir);
}

TEST(StudyFileErrors, Problem) {
  const std::string solvers = "solvers: [ipopt]\n";
  expect_error("problem: walking\n" + solvers, {"'problem'", "unknown problem type 'walking' (known: ", "swing_via_points"});
  expect_error("problem:\n  type: stance\n" + solvers, {"study.yaml:2:", "'problem.type': unknown problem type 'stance'"});
  expect_error("problem:\n  leg: 1\n" + solvers, {"'problem.type': missing key"});
  expect_error("problem:\n  type: swing_via_points\n  duraton: 50\n" + solvers, {"study.yaml:3:", "'problem.duraton': unknown key"});
  expect_error("problem:\n  type: swing_via_points\n  leg: 5\n" + solvers, {"study.yaml:3:", "'problem.leg': must be 1..4, got 5"});
  expect_error("problem:\n  type: swing_via_points\n  via_points: 0\n" + solvers, {"'problem.via_points': must be 1..20"});
  expect_error("problem:\n  type: swing_via_points\n  duration: fast\n" + solvers,
               {"study.yaml:3:", "'problem.duration': expected a number, got 'fast'"});
  expect_error("problem:\n  type: swing_via_points\n  duration: -1\n" + solvers, {"'problem.duration': must be positive, got -1 s"});
  expect_error("problem:\n  type: swing_via_points\n  duration_bounds: [100, 50]\n" + solvers, {"'problem.duration_bounds': need 0 < min < max"});
  expect_error("problem:\n  type: swing_via_points\n  samples: 2\n" + solvers, {"'problem.samples': must be at least 3"});
  expect_error("problem:\n  type: swing_via_points\n  min_time_gap: 0.3\n" + solvers, {"'problem.min_time_gap': must be below 1/(K+1)"});
  expect_error("problem:\n  type: swing_via_points\n  clearance: -0.01\n" + solvers, {"'problem.clearance': must not be negative"});
  expect_error("problem:\n  type: swing_via_points\n  limit_samples: 1\n" + solvers, {"'problem.limit_samples'"});
  expect_error("problem:\n  type: swing_via_points\n  optimise_forward: sometimes\n" + solvers,
               {"'problem.optimise_forward': expected true or false"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles: {box: [0, 1, 1]}\n" + solvers, {"'problem.obstacles': expected a list"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - box: [0.02, 0.04]\n" + solvers,
               {"study.yaml:4:", "'problem.obstacles[0].box': expected [x_start, x_end, height]"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - box: [0.04, 0.02, 0.01]\n" + solvers,
               {"'problem.obstacles[0].box': x_end 0.02 m must exceed x_start 0.04 m"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - wall: [0.04, 0.02]\n" + solvers,
               {"'problem.obstacles[0]'", "unknown obstacle kind 'wall' (box or profile)"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - {box: [0.02, 0.04, 0.01], profile: {x: [0, 1], h: [0, 0]}}\n" + solvers,
               {"'problem.obstacles[0]'", "expected one of"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - profile: {x: [0.02, 0.02, 0.06], h: [0, 0.01, 0]}\n" + solvers,
               {"'problem.obstacles[0].profile.x': must increase strictly"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - profile: {x: [0.02, 0.04, 0.06], h: [0, 0.01]}\n" + solvers,
               {"'problem.obstacles[0].profile.h': has 2 heights for 3 x values"});
  expect_error("problem:\n  type: swing_via_points\n  obstacles:\n    - profile: {x: [0.02, 0.04], h: [0, 0.01], y: [1, 2]}\n" + solvers,
               {"'problem.obstacles[0].profile.y': unknown key"});
  expect_error("problem:\n  type: swing_via_points\n  start:\n    - {time: 20, forward: 0.01, height: 0.02}\n" + solvers,
               {"'problem.start': has 1 via points, but via_points is 3"});
  expect_error("problem:\n  type: swing_via_points\n  via_points: 1\n  start:\n    - {time: 20, forward: 0.01, hight: 0.02}\n" + solvers,
               {"'problem.start[0].height': missing key (found 'hight': a typo?)"});
  // Left to SwingSetup: a start path whose times are not increasing.
  expect_error("problem:\n  type: swing_via_points\n  via_points: 2\n  start:\n    - {time: 60, forward: 0.05, height: 0.02}\n"
               "    - {time: 40, forward: 0.06, height: 0.02}\n" + solvers,
               {"study.yaml:2:", "'problem'", "'start'", "strictly increasing"});
}

TEST(StudyFileErrors, Energy) {
  expect_error("energy:\n  metric: kinetic\nsolvers: [ipopt]\n",
               {"study.yaml:2:", "'energy.metric'", "unknown energy metric 'kinetic' (positive_work, absolute_work, net_work, electrical)"});
  expect_error("energy:\n  metric: net_work\n  smoothing: {power: 0}\nsolvers: [ipopt]\n", {"'energy.smoothing.power': must be positive"});
  expect_error("energy:\n  smoothing: {velocity: 1e-4, width: 2}\nsolvers: [ipopt]\n", {"'energy.smoothing.width': unknown key"});
  expect_error("energy:\n  smoothing: {brake: 0}\nsolvers: [ipopt]\n", {"study.yaml:2:", "'energy.smoothing.brake': must be positive"});
  expect_error("energy:\n  smoothing: {brake: -1e-6}\nsolvers: [ipopt]\n", {"'energy.smoothing.brake': must be positive"});
  expect_error("energy:\n  smoothing: {brake: 1e300}\nsolvers: [ipopt]\n", {"'energy.smoothing.brake'", "out of range"});
  expect_error("energy:\n  smoothing: {brake: fast}\nsolvers: [ipopt]\n", {"'energy.smoothing.brake'"});
  expect_error("energy: positive_work\nsolvers: [ipopt]\n", {"'energy': expected a map"});
}

TEST(StudyFileErrors, Solvers) {
  expect_error("solvers: []\n", {"'solvers': empty list"});
  expect_error("solvers:\n", {"'solvers': empty"});
  expect_error("solvers: ipopt\n", {"'solvers': expected a list"});
  expect_error("solvers: [snopt]\n", {"study.yaml:1:", "'solvers[0]'", "unknown solver 'snopt'", "known solvers: ipopt, nlopt:slsqp"});
  expect_error("solvers:\n  - name: nlopt:fancy\n", {"study.yaml:2:", "'solvers[0].name'", "nlopt:fancy", "known solvers: ipopt,", "nlopt:cobyla"});
  expect_error("solvers:\n  - label: x\n", {"'solvers[0].name': missing key"});
  expect_error("solvers:\n  - name: ipopt\n    starts: 0\n", {"study.yaml:3:", "'solvers[0].starts': must be at least 1"});
  expect_error("solvers:\n  - name: ipopt\n    max_evaluations: -5\n", {"'solvers[0].max_evaluations': must be at least 0"});
  expect_error("solvers:\n  - name: ipopt\n    max_wall_time: soon\n", {"'solvers[0].max_wall_time': expected a number"});
  expect_error("solvers:\n  - name: ipopt\n    tolerance: 1e-6\n", {"study.yaml:3:", "'solvers[0].tolerance': unknown key"});
  expect_error("solvers:\n  - name: ipopt\n    ipopt: {tol: 1e-8, mu: 3}\n", {"'solvers[0].ipopt.mu': unknown key"});
  expect_error("solvers:\n  - name: ipopt\n    ipopt: {hessian_approximation: exact}\n", {"'solvers[0].ipopt.hessian_approximation'"});
  expect_error("solvers:\n  - name: nlopt:slsqp\n    ipopt: {tol: 1e-8}\n", {"'solvers[0].ipopt': Ipopt settings for the NLopt solver"});
  expect_error("solvers:\n  - name: ipopt\n    nlopt: {ftol_rel: 1e-8}\n", {"'solvers[0].nlopt': NLopt settings for the Ipopt solver"});
  expect_error("solvers:\n  - name: nlopt:slsqp\n    nlopt: {ftol: 1e-8}\n", {"'solvers[0].nlopt.ftol': unknown key"});
  expect_error("solvers: [ipopt, ipopt]\n", {"'solvers[1]'", "solver label 'ipopt' is used twice"});
  EXPECT_NO_THROW(parse("solvers: [ipopt, {name: ipopt, label: ipopt-tight, ipopt: {tol: 1e-10}}]\n"));
}

TEST(StudyFileErrors, Sweeps) {
  const std::string base = "problem:\n  type: swing_via_points\n  obstacles:\n    - box: [0.03, 0.06, 0.02]\nsolvers: [ipopt]\n";
  expect_error(base + "sweeps:\n  gravity: []\n", {"study.yaml:7:", "'sweeps.gravity': empty list"});
  expect_error(base + "sweeps:\n  duration:\n", {"'sweeps.duration': empty"});
  expect_error(base + "sweeps:\n  duration: 50\n", {"'sweeps.duration': expected a list"});
  expect_error(base + "sweeps: {}\n", {"'sweeps'", "no sweep axes"});
  expect_error(base + "sweeps:\n  mass: [1, 2]\n", {"study.yaml:7:", "'sweeps.mass': unknown key"});
  expect_error(base + "sweeps:\n  gravity: [moon, jupiter]\n", {"'sweeps.gravity[1]'", "unknown gravity 'jupiter'"});
  expect_error(base + "sweeps:\n  gravity: [-1.6]\n", {"'sweeps.gravity[0]'", "must be positive"});
  expect_error(base + "sweeps:\n  gravity: [[0, 0]]\n", {"'sweeps.gravity[0]'", "expected a list of 3 numbers"});
  expect_error(base + "sweeps:\n  step_length: [0.1, 0]\n", {"'sweeps.step_length[1]': must be positive, got 0 m"});
  expect_error(base + "sweeps:\n  duration: [50, abc]\n", {"'sweeps.duration[1]': expected a number, got 'abc'"});
  // Found when the sweep point is built (validate_study), before anything runs.
  try {
    lp::validate_study(parse("solvers: [ipopt]\nsweeps:\n  obstacle_height: [0.01]\n"));
    ADD_FAILURE() << "no error for an obstacle_height sweep without obstacles";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("study.yaml: sweep point 1 (obstacle_height=0.01 m)"), std::string::npos) << what;
    EXPECT_NE(what.find("'sweeps.obstacle_height'"), std::string::npos) << what;
    EXPECT_NE(what.find("no obstacle"), std::string::npos) << what;
  }
}

TEST(StudyValidation, SolverConfigurationAndSweepPoints) {
  const auto expect_invalid = [](const std::string& text, const std::vector<std::string>& parts) {
    const lp::Study s = parse(text);
    try {
      lp::validate_study(s);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << "'" << p << "' not in: " << e.what();
    }
  };
  const std::string small = "problem:\n  type: swing_via_points\n  samples: 50\n";
  expect_invalid(small + "solvers:\n  - name: nlopt:direct_l\n", {"study.yaml:5:", "'solvers[0]'", "is global", "max_evaluations"});
  expect_invalid(small + "solvers:\n  - name: ipopt\n    ipopt:\n      string_options: {mu_strategy: sideways}\n",
                 {"study.yaml:5:", "'solvers[0]'", "mu_strategy"});
  // The duration bounds must hold at every sweep point.
  expect_invalid(small + "  optimise_duration: true\n  duration_bounds: [50, 150]\nsolvers: [ipopt]\nsweeps:\n  duration: [100, 200]\n",
                 {"study.yaml: sweep point 2 (duration=200 s)", "'duration_bounds'"});
  EXPECT_NO_THROW(lp::validate_study(parse(small + "solvers:\n  - name: nlopt:direct_l\n    max_evaluations: 20\n")));
}

TEST(StudySweeps, CartesianProductInFixedAxisOrder) {
  const lp::Study s = parse(
      "problem:\n  type: swing_via_points\n  duration: 100\n  obstacles:\n    - box: [0.03, 0.06, 0.02]\n"
      "solvers: [ipopt]\nsweeps:\n  duration: [50, 100, 150]\n  gravity: [moon, mars]\n");
  const std::vector<lp::SweepPoint> p = lp::expand_sweeps(s);
  ASSERT_EQ(p.size(), 6u);
  // gravity varies slowest whatever the order in the file; values in file order
  const char* gravity[6] = {"moon", "moon", "moon", "mars", "mars", "mars"};
  const double duration[6] = {50, 100, 150, 50, 100, 150};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(p[static_cast<std::size_t>(i)].index, i);
    EXPECT_EQ(p[static_cast<std::size_t>(i)].gravity.label, gravity[i]);
    EXPECT_EQ(p[static_cast<std::size_t>(i)].find("duration")->value, duration[i]);
    EXPECT_EQ(p[static_cast<std::size_t>(i)].find("step_length"), nullptr);
  }
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, p[1])).step_length, 0.1);
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, p[1])).ground.height(0.04), 0.02);
  EXPECT_EQ(p[4].label, "gravity=mars, duration=100 s");
  EXPECT_EQ(lp::lander_at(s, p[4]).gravity_world.z(), -3.71);
  EXPECT_EQ(lp::swing_options(*lp::problem_at(s, p[0])).duration, 50.0);

  const lp::Study all = parse(kFull);
  const std::vector<lp::SweepPoint> q = lp::expand_sweeps(all);
  ASSERT_EQ(q.size(), 3u * 2u * 2u * 2u);
  EXPECT_EQ(q[0].label, "gravity=moon, step_length=0.1 m, obstacle_height=0.02 m, duration=70 s");
  EXPECT_EQ(q[1].find("duration")->value, 80.0);
  EXPECT_EQ(q[2].find("obstacle_height")->value, 0.03);
  EXPECT_EQ(q[4].find("step_length")->value, 0.12);
  EXPECT_EQ(q[8].gravity.label, "3.71");
  EXPECT_EQ(q[8].label.substr(0, 20), "gravity=3.71 m/s^2, ");
  // At a point: start times scale with the duration, forward positions with
  // the step length, obstacles so that the tallest has the point's height.
  const lp::SwingProblemOptions o = lp::swing_options(*lp::problem_at(all, q[7]));  // step 0.12, height 0.03, duration 80
  EXPECT_EQ(o.duration, 80.0);
  EXPECT_EQ(o.start[1].time, 40.0);
  EXPECT_NEAR(o.start[1].forward, 0.06, 1e-15);
  EXPECT_NEAR(o.ground.height(0.04), 0.03, 1e-15);
  EXPECT_NEAR(o.ground.height(0.08), 0.015, 1e-15);
  const lp::SwingProblemOptions o0 = lp::swing_options(*lp::problem_at(all, q[0]));  // step 0.1, duration 70
  EXPECT_NEAR(o0.start[1].time, 35.0, 1e-12);
  EXPECT_NEAR(o0.start[1].forward, 0.05, 1e-15);

  const std::vector<lp::SweepPoint> one = lp::expand_sweeps(parse("solvers: [ipopt]\n"));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].label, "base");
  EXPECT_TRUE(one[0].values.empty());
}

TEST(StudyProgressLine, ShowsRunsBestElapsedAndLeft) {
  lp::StudyProgress p;
  p.event = lp::StudyProgress::Event::RunFinished;
  p.runs_done = 3;
  p.runs_total = 6;
  p.solver = "nlopt:slsqp";
  p.best_energy = 1.840684;
  p.elapsed_s = 12.2;
  p.remaining_s = 75;
  const std::string line = lp::format_progress(p);
  EXPECT_NE(line.find("3/6 runs"), std::string::npos) << line;
  EXPECT_NE(line.find("nlopt:slsqp"), std::string::npos) << line;
  EXPECT_NE(line.find("best 1.84068 J"), std::string::npos) << line;
  EXPECT_NE(line.find("elapsed 0:12"), std::string::npos) << line;
  EXPECT_NE(line.find("left ~1:15"), std::string::npos) << line;
  EXPECT_EQ(line.find("point"), std::string::npos) << "one sweep point: not shown";
  p.points = 3;
  p.point = 1;
  p.point_label = "gravity=mars";
  p.best_energy = NAN;
  p.remaining_s = -1;
  const std::string two = lp::format_progress(p);
  EXPECT_NE(two.find("point 2/3 gravity=mars"), std::string::npos) << two;
  EXPECT_NE(two.find("best -"), std::string::npos) << two;
  EXPECT_NE(two.find("left ?"), std::string::npos) << two;
  EXPECT_EQ(lp::file_safe("nlopt:mlsl(slsqp)"), "nlopt-mlsl-slsqp");
  EXPECT_EQ(lp::file_safe("ipopt"), "ipopt");
}
