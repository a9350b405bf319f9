// Benchmark campaigns: profile computations on hand-made numbers, the
// suite reader, the runner's records, resume, determinism across jobs and
// process splits, and the errors raised before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../optim/test_problems.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/build_info.hpp"
#include "landergait/problems/benchmark.hpp"
#include "landergait/problems/provenance.hpp"
#include "landergait/problems/benchmark_profiles.hpp"
#include "landergait/common/yaml_reader.hpp"

namespace lp = landergait::problems;
namespace lo = landergait::optim;
namespace fs = std::filesystem;
using landergait::InputError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landergait_bench_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

lp::BenchmarkProblem cpp_problem(const std::string& name, std::function<std::unique_ptr<lo::Problem>()> make, double f_best) {
  lp::BenchmarkProblem p;
  p.name = name;
  p.type = "c++";
  p.description = name + " (C++)";
  const auto built = make();
  p.dimension = built->num_variables();
  p.constraints = built->num_constraints();
  p.reference_objective = built->objective(built->start());
  p.reference_name = "start";
  p.best.objective = f_best;
  p.best.solver = "literature";
  p.factory = make;
  return p;
}

// Rosenbrock and Bracken-McCormick in finite bounds; three solvers of three kinds.
lp::BenchmarkSuite tiny_suite() {
  lp::BenchmarkSuite s;
  s.name = "tiny";
  s.version = 3;
  s.problems.push_back(cpp_problem("rosenbrock", [] { return lo::testing::make_rosenbrock({-2.0, 2.0}); }, 0.0));
  s.problems.push_back(cpp_problem("bracken", [] { return lo::testing::make_bracken({-2.0, 2.0}); }, lo::testing::kBrackenOptimum));
  s.solvers = {{"ipopt", {{"max_iter", 200}}}, {"nlopt:slsqp", nlohmann::json::object()}, {"nlopt:cobyla", nlohmann::json::object()}};
  s.runs = 3;
  s.budgets = {50.0};
  s.max_wall_time = 0.0;  // no cap: the records must not depend on timing
  return s;
}

// A record without what depends on timing.
nlohmann::json timeless(const lp::BenchmarkRecord& r) {
  nlohmann::json j = lp::to_json(r);
  j["run"].erase("wall_time_s");
  j["run"].erase("cpu_time_s");
  for (auto& h : j["run"]["history"]) h.erase(2);
  return j;
}

}  // namespace

// ---- profiles: hand-made costs with known answers ---------------------------

TEST(BenchmarkProfiles, TargetsAndHits) {
  EXPECT_DOUBLE_EQ(lp::benchmark_target(11.0, 1.0, 0.1), 2.0);
  lo::RunRecord r;
  r.feasible = true;
  r.max_violation = 0.0;
  r.history = {{3, 5.0, 0.1}, {7, 2.0, 0.2}, {12, 1.05, 0.3}};
  const lp::TargetHit a = lp::hit_target(r, 2.0, 1e-6);
  EXPECT_EQ(a.evaluations, 7);
  EXPECT_DOUBLE_EQ(a.wall_time_s, 0.2);
  EXPECT_EQ(lp::hit_target(r, 1.05, 1e-6).evaluations, 12);
  EXPECT_FALSE(lp::hit_target(r, 1.01, 1e-6).reached());
  r.max_violation = 1e-3;  // the reported point breaks the stated tolerance
  EXPECT_FALSE(lp::hit_target(r, 2.0, 1e-6).reached());
  EXPECT_EQ(lp::benchmark_target_tolerances(), (std::vector<double>{1e-1, 1e-3, 1e-5, 1e-7}));
}

TEST(BenchmarkProfiles, PerformanceProfile) {
  // Instance 0: ratios 1, 2; instance 1: 2, 1; instance 2: solver 0 fails;
  // instance 3: both fail (counts in the denominator only).
  const lp::Profile p = lp::performance_profile({{10, 20}, {30, 15}, {kInf, 40}, {kInf, -1}});
  EXPECT_DOUBLE_EQ(p.failure_x, 4.0);
  ASSERT_EQ(p.x, (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_EQ(p.y[0], (std::vector<double>{0.25, 0.5, 0.5}));
  EXPECT_EQ(p.y[1], (std::vector<double>{0.5, 0.75, 0.75}));
  // One solver alone: every solved instance has ratio 1; failures beyond 2.
  const lp::Profile q = lp::performance_profile({{5}, {kInf}});
  EXPECT_EQ(q.x, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(q.y[0], (std::vector<double>{0.5, 0.5}));
  EXPECT_THROW(lp::performance_profile({{1, 2}, {1}}), std::invalid_argument);
}

TEST(BenchmarkProfiles, DataProfile) {
  const lp::Profile p = lp::data_profile({{10, 20}, {30, 15}, {kInf, 40}, {kInf, kInf}});
  ASSERT_EQ(p.x, (std::vector<double>{10, 15, 20, 30, 40}));
  EXPECT_EQ(p.y[0], (std::vector<double>{0.25, 0.25, 0.25, 0.5, 0.5}));
  EXPECT_EQ(p.y[1], (std::vector<double>{0.0, 0.25, 0.5, 0.5, 0.75}));
}

// ---- the campaign runner ------------------------------------------------------

TEST(BenchmarkCampaign, RecordsReportsAndDeterminismAcrossJobs) {
  const fs::path one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  lp::CampaignOptions o;
  o.plots = false;
  o.output_dir = one.string();
  o.jobs = 1;
  const lp::CampaignResult a = lp::run_campaign(tiny_suite(), o);
  o.output_dir = two.string();
  o.jobs = 2;
  const lp::CampaignResult b = lp::run_campaign(tiny_suite(), o);
  ASSERT_EQ(a.records.size(), 2u * 3u * 3u);
  ASSERT_EQ(b.records.size(), a.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) EXPECT_EQ(timeless(a.records[i]), timeless(b.records[i])) << a.records[i].id;

  // Every run has its own record file, and the aggregates hold them all.
  for (const lp::BenchmarkRecord& r : a.records) {
    EXPECT_TRUE(fs::exists(one / "runs" / (r.id + ".json"))) << r.id;
    EXPECT_EQ(r.max_evaluations, std::lround(50.0 * (r.dimension + 1)));
    EXPECT_LE(r.run.objective_evaluations, r.max_evaluations);
    // What produced it: this build, on the kernel that runs here.
    EXPECT_EQ(r.program_version, landergait::build_info().version);
    EXPECT_EQ(r.commit, landergait::build_info().git_commit);
    EXPECT_EQ(r.kernel, landergait::build_info().kernel);
    EXPECT_EQ(lp::benchmark_record_from_json(lp::to_json(r)).kernel, r.kernel);
  }
  std::ifstream csv(one / "runs.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 18);
  EXPECT_TRUE(fs::exists(one / "summary.md"));
  EXPECT_TRUE(fs::exists(one / "plots" / "performance_tau1e-3.gp"));
  EXPECT_TRUE(fs::exists(one / "plots" / "convergence_bracken.gp"));
  // Instance k starts every solver at the same point; seeds follow the instance.
  EXPECT_EQ(a.records[0].run.seed, a.records[3].run.seed);
  EXPECT_NE(a.records[0].run.seed, a.records[1].run.seed);
  // Ipopt and SLSQP reach Bracken's optimum to 1e-5 from every start.
  std::ifstream md(one / "summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("## bracken"), std::string::npos);
  EXPECT_NE(summary.find("| ipopt | 50 | 3 | 3 | 3/3"), std::string::npos) << summary;
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(BenchmarkCampaign, ResumeSkipsFinishedRunsAndSplitsMatchOneProcess) {
  const fs::path dir = fresh_dir("resume");
  lp::CampaignOptions o;
  o.plots = false;
  o.output_dir = dir.string();
  o.solvers = {"nlopt:slsqp", "nlopt:cobyla"};
  // Two "ranks" one after the other, as lost ranks would leave a folder.
  o.ranks = 2;
  o.rank = 1;
  const lp::CampaignResult r1 = lp::run_campaign(tiny_suite(), o);
  EXPECT_EQ(r1.ran, 6);
  o.rank = 0;
  o.resume = true;
  const lp::CampaignResult r0 = lp::run_campaign(tiny_suite(), o);
  EXPECT_EQ(r0.ran, 6);
  EXPECT_EQ(r0.resumed, 0);  // rank 0 never takes rank 1's runs
  // One process resumes: nothing left to run, every record kept.
  o.ranks = 1;
  const lp::CampaignResult all = lp::run_campaign(tiny_suite(), o);
  EXPECT_EQ(all.ran, 0);
  EXPECT_EQ(all.resumed, 12);
  ASSERT_EQ(all.records.size(), 12u);
  // A lost run is run again, with the same record as before.
  const std::string lost = all.records[4].id;
  fs::remove(dir / "runs" / (lost + ".json"));
  const lp::CampaignResult again = lp::run_campaign(tiny_suite(), o);
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.resumed, 11);
  EXPECT_EQ(timeless(again.records[4]), timeless(all.records[4]));
  // The same campaign from scratch in one process: identical records.
  const fs::path fresh = fresh_dir("resume_fresh");
  o.output_dir = fresh.string();
  o.resume = false;
  const lp::CampaignResult scratch = lp::run_campaign(tiny_suite(), o);
  for (std::size_t i = 0; i < scratch.records.size(); ++i) EXPECT_EQ(timeless(scratch.records[i]), timeless(all.records[i]));
  fs::remove_all(dir);
  fs::remove_all(fresh);
}

TEST(BenchmarkCampaign, BadInputFailsBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("bad");
  lp::CampaignOptions o;
  o.plots = false;
  o.output_dir = dir.string();
  const auto plan_with = [&](lp::CampaignOptions c) {
    lp::BenchmarkSuite s = tiny_suite();
    lp::plan_campaign(s, c);
  };
  lp::CampaignOptions c = o;
  c.solvers = {"nlopt:slsqp", "snopt"};
  EXPECT_NE(error_of([&] { plan_with(c); }).find("unknown solver 'snopt' (known: "), std::string::npos);
  c = o;
  c.problems = {"rosenbrock", "himmelblau"};
  EXPECT_NE(error_of([&] { plan_with(c); }).find("unknown problem 'himmelblau' (suite 'tiny' has: rosenbrock, bracken)"), std::string::npos);
  c = o;
  c.budgets = {10, 0};
  EXPECT_NE(error_of([&] { plan_with(c); }).find("--budget: each budget is a positive multiple of n + 1 evaluations, got 0"), std::string::npos);
  c = o;
  c.runs = -1;
  EXPECT_NE(error_of([&] { plan_with(c); }).find("--runs"), std::string::npos);
  {
    lp::BenchmarkSuite s = tiny_suite();
    s.solvers[1].options = {{"population", 10}};
    EXPECT_NE(error_of([&] { lp::plan_campaign(s, o); }).find("solver 'nlopt:slsqp' does not accept the option 'population'"), std::string::npos);
    s = tiny_suite();
    s.solvers[0].options = {{"string_options", {{"no_such_ipopt_option", "yes"}}}};
    EXPECT_NE(error_of([&] { lp::plan_campaign(s, o); }).find("Ipopt rejects the option no_such_ipopt_option=yes"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir));  // nothing was written

  // A folder of another suite version: refused with --resume, and without it any earlier campaign.
  c = o;
  c.solvers = {"nlopt:slsqp"};
  c.runs = 1;
  lp::run_campaign(tiny_suite(), c);
  lp::BenchmarkSuite newer = tiny_suite();
  newer.version = 4;
  c.resume = true;
  EXPECT_NE(error_of([&] { lp::plan_campaign(newer, c); }).find("the folder holds suite 'tiny' version 3, not 'tiny' version 4"),
            std::string::npos);
  c.resume = false;
  EXPECT_NE(error_of([&] { plan_with(c); }).find("holds a campaign of suite 'tiny' version 3: pass --resume"), std::string::npos);
  fs::remove_all(dir);
}

// ---- the suite reader, with a problem type registered here -----------------

namespace {

class RosenbrockStudyProblem : public lp::StudyProblem {
 public:
  explicit RosenbrockStudyProblem(int n) : n_(n) {}
  std::string type() const override { return "test_rosenbrock"; }
  std::unique_ptr<lo::Problem> make_problem() const override { return lo::testing::make_rosenbrock({-2.0, 2.0}, n_); }
  void check(const std::string&) const override {}
  Eigen::VectorXd reference_point() const override { return make_problem()->start(); }
  std::string reference_name() const override { return "start"; }
  std::string objective_unit() const override { return "-"; }
  double exact_objective(const Eigen::VectorXd& x) const override { return make_problem()->objective(x); }
  lp::PointReport describe(const Eigen::VectorXd&) const override { return {}; }
  double write_solution(const std::filesystem::path&, const Eigen::VectorXd& x) const override { return exact_objective(x); }

 private:
  int n_;
};

class RosenbrockType : public lp::StudyProblemType {
 public:
  std::string name() const override { return "test_rosenbrock"; }
  std::string description() const override { return "Rosenbrock in [-2, 2]^n (tests)"; }
  std::shared_ptr<const lp::StudyProblem> build(landergait::YamlReader& section, const lp::StudyProblemInputs&) const override {
    section.text("type");
    const int n = section.integer_or("n", 2);
    section.reject_unknown_keys();
    return std::make_shared<RosenbrockStudyProblem>(n);
  }
};

void write_text(const fs::path& f, const std::string& text) {
  std::ofstream out(f);
  out << text;
}

const char* kProblem =
    "name: rosen4\nversion: 2\ndescription: Rosenbrock, n = 4\nenergy: {metric: positive_work}\n"
    "problem:\n  type: test_rosenbrock\n  n: 4\ndimension: 4\nconstraints: 0\n"
    "best_known: {objective: 0, solver: analytic, seed: 0, budget: none, date: 2026-12-16, how: the minimum is at x = 1}\n";

}  // namespace

TEST(BenchmarkSuite, ReadsFilesThroughTheProblemTypeRegistry) {
  static const bool registered = [] {
    lp::register_study_problem_type(std::make_shared<RosenbrockType>());
    return true;
  }();
  (void)registered;
  const fs::path dir = fresh_dir("suite");
  fs::create_directories(dir);
  write_text(dir / "rosen4.yaml", kProblem);
  write_text(dir / "suite.yaml",
             "name: mini\nversion: 1\nproblems: [rosen4.yaml]\nsolvers:\n  - nlopt:slsqp\n  - name: nlopt:cobyla\n"
             "    options: {initial_step: 0.1, ftol_rel: 1e-12}\nruns: 2\nbudgets: [20, 200]\nmax_wall_time: 5\n");
  const lp::BenchmarkSuite s = lp::load_benchmark_suite(dir.string());
  ASSERT_EQ(s.problems.size(), 1u);
  EXPECT_EQ(s.problems[0].name, "rosen4");
  EXPECT_EQ(s.problems[0].version, 2);
  EXPECT_EQ(s.problems[0].dimension, 4);
  EXPECT_EQ(s.problems[0].sha256, lp::sha256_hex(kProblem));  // of the definition's bytes
  EXPECT_TRUE(s.problems[0].input_files.empty());             // names no lander or problem file
  EXPECT_DOUBLE_EQ(s.problems[0].reference_objective, lo::testing::make_rosenbrock({-2.0, 2.0}, 4)->objective(s.problems[0].factory()->start()));
  EXPECT_EQ(s.solvers[1].options.at("initial_step").get<double>(), 0.1);
  EXPECT_EQ(s.budgets, (std::vector<double>{20, 200}));

  // Bad files: each error names the file, line and key.
  const auto problem_error = [&](const std::string& from, const std::string& to) {
    std::string text = kProblem;
    text.replace(text.find(from), from.size(), to);
    write_text(dir / "bad.yaml", text);
    return error_of([&] { lp::load_benchmark_problem((dir / "bad.yaml").string()); });
  };
  EXPECT_NE(problem_error("dimension: 4", "dimension: 5").find("bad.yaml:8: 'dimension': says 5, but the problem has 4 variables"), std::string::npos);
  EXPECT_NE(problem_error("constraints: 0", "constraints: 2").find("'constraints': says 2, but the problem has 0 constraint rows"), std::string::npos);
  EXPECT_NE(problem_error("objective: 0,", "objective: 1e9,").find("must be below f_0"), std::string::npos);
  EXPECT_NE(problem_error("type: test_rosenbrock", "type: no_such_type").find("unknown problem type 'no_such_type'"), std::string::npos);
  EXPECT_NE(problem_error("n: 4", "n: 4\n  m: 1").find("'problem.m'"), std::string::npos);
  const auto suite_error = [&](const std::string& text) {
    write_text(dir / "suite.yaml", text);
    return error_of([&] { lp::load_benchmark_suite((dir / "suite.yaml").string()); });
  };
  EXPECT_NE(suite_error("name: mini\nproblems: [rosen4.yaml]\nsolvers: [nlopt:slsqp, snopt]\n").find("unknown solver 'snopt'"), std::string::npos);
  EXPECT_NE(suite_error("name: mini\nproblems: [rosen4.yaml]\nsolvers:\n  - {name: nlopt:slsqp, options: {population: 3}}\n")
                .find("suite.yaml:4"),
            std::string::npos);
  EXPECT_NE(suite_error("name: mini\nproblems: [rosen4.yaml]\nsolvers: [ipopt]\nbudgets: [0]\n").find("'budgets': each must lie in (0, 1e7]"),
            std::string::npos);
  fs::remove_all(dir);
}
