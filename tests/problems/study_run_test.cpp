// Running small studies: the results folder, results independent of jobs,
// interruption (finished runs kept, summary marked), and optim's
// multi-start progress hook that the study runner relies on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/multistart.hpp"
#include "landergait/problems/study.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "study_test_files.hpp"

namespace lp = landergait::problems;
namespace lo = landergait::optim;
namespace fs = std::filesystem;

namespace {

// A small, quick study: 100 samples, a trapezoid obstacle, two solvers with
// two starts each and a small evaluation budget.
std::string tiny_study(int max_evaluations = 25, const std::string& extra = "") {
  return "name: tiny\n"
         "problem:\n"
         "  type: swing_via_points\n"
         "  samples: 100\n"
         "  limit_samples: 20\n"
         "  obstacles:\n"
         "    - profile: {x: [0.02, 0.04, 0.06, 0.08], h: [0, 0.025, 0.025, 0]}\n"
         "  clearance: 0.005\n"
         "energy: {metric: positive_work}\n"
         "solvers:\n"
         "  - name: ipopt\n"
         "    starts: 2\n"
         "    max_evaluations: " + std::to_string(max_evaluations) + "\n"
         "  - name: nlopt:slsqp\n"
         "    starts: 2\n"
         "    max_evaluations: " + std::to_string(max_evaluations) + "\n"
         "seed: 1\n"
         "jobs: 1\n" + extra;
}

fs::path temp_dir(const std::string& name) { return study_test::temp_path("study_run_" + name); }
using study_test::read;

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

/// The runs of runs.json without their wall times.
nlohmann::json runs_without_wall_time(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(read(dir / "runs.json"))["runs"];
  for (auto& r : j) {
    r["record"].erase("wall_time_s");
    r["record"].erase("cpu_time_s");
    // history entries are [evaluation, best feasible objective, wall time]
    for (auto& h : r["record"]["history"])
      if (h.is_array() && h.size() == 3) h.erase(2);
  }
  return j;
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

}  // namespace

TEST(StudyRun, ResultsFolder) {
  const lp::Study study = lp::parse_study(tiny_study(), "tiny.yaml");
  const fs::path out = temp_dir("folder");
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.plots = have_gnuplot() ? 1 : 0;
  std::vector<lp::StudyProgress> events;
  o.progress = [&events](const lp::StudyProgress& p) { events.push_back(p); };
  const lp::StudyResult r = lp::run_study(study, o);

  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.runs_total, 4);
  ASSERT_EQ(r.runs.size(), 4u);
  ASSERT_EQ(r.references.size(), 1u);
  EXPECT_TRUE(r.references[0].feasible);
  EXPECT_NEAR(r.references[0].objective, 2.73, 0.05);  // the paper's via points
  for (const char* f : {"runs.csv", "runs.json", "summary.md", "trajectories/p1_paper.csv", "trajectories/p1_ipopt.csv",
                        "trajectories/p1_nlopt-slsqp.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  if (o.plots == 1) {
    for (const char* f : {"plots/p1_energy.png", "plots/p1_path.png", "plots/p1_forces.png", "plots/p1_path.gp"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
  }

  // runs.csv: the header, one row per run, in (point, solver, run) order
  const std::vector<std::string> csv = lines(out / "runs.csv");
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(csv[0], lp::study_csv_header(study));
  EXPECT_EQ(csv[1].rfind("1,base,1.62", 0), 0u) << csv[1];
  EXPECT_NE(csv[1].find(",ipopt,ipopt,"), std::string::npos) << csv[1];
  EXPECT_NE(csv[3].find(",nlopt:slsqp,nlopt:slsqp,"), std::string::npos) << csv[3];

  // runs.json parses; every record round-trips
  const nlohmann::json j = nlohmann::json::parse(read(out / "runs.json"));
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["runs_total"], 4);
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][0]["sweep_point"], 1);
  EXPECT_EQ(j["runs"][0]["label"], "ipopt");
  const lo::RunRecord rec = j["runs"][1]["record"].get<lo::RunRecord>();
  EXPECT_EQ(rec.run_index, 1);
  EXPECT_EQ(rec.solver, "ipopt");
  EXPECT_EQ(j["reference_runs"][0]["feasible"], true);
  // the best point in the user's terms next to the raw vector, and its active set
  const nlohmann::json& bp = j["runs"][1]["best_point"];
  ASSERT_EQ(bp["best_x_names"].size(), rec.best_x.size());
  EXPECT_EQ(bp["best_x_names"][0], "via_time_gaps.dt0");
  EXPECT_EQ(bp["via_points"][0]["name"], "t1");
  EXPECT_DOUBLE_EQ(bp["via_points"][0]["value"].get<double>(), rec.best_x[0]);  // t1 is the first gap
  EXPECT_TRUE(bp["active_bounds"].is_array());
  EXPECT_TRUE(bp["active_constraints"].is_array());
  // every run's exact objective, recomputed independently at its point
  const lp::StudyProblem& problem = *study.problem;
  const Eigen::VectorXd bx = Eigen::Map<const Eigen::VectorXd>(rec.best_x.data(), static_cast<Eigen::Index>(rec.best_x.size()));
  EXPECT_DOUBLE_EQ(bp["exact_objective"].get<double>(), problem.exact_objective(bx));
  EXPECT_NE(csv[1].find(",t1[s]="), std::string::npos) << csv[1];

  // trajectories: header and one row per sample
  const std::vector<std::string> traj = lines(out / "trajectories/p1_ipopt.csv");
  ASSERT_EQ(traj.size(), 101u);
  EXPECT_EQ(traj[0], "t[s],foot_x@step[m],foot_y@step[m],foot_z@step[m],ground_h@step[m],f1[N],f2[N],f3[N],P1[W],P2[W],P3[W],I1[A],I2[A],I3[A],"
            "foot_x@O0[m],foot_y@O0[m],foot_z@O0[m],foot_vx@O0[m/s],foot_vy@O0[m/s],foot_vz@O0[m/s],foot_ax@O0[m/s^2],foot_ay@O0[m/s^2],foot_az@O0[m/s^2]");
  // t in 17 digits (the trajectory's own times: the last is 100 s up to round-off), then x = 0.1 m.
  EXPECT_NEAR(std::stod(traj[100]), 100.0, 1e-12) << traj[100];
  EXPECT_EQ(traj[100].find(",0.1,"), traj[100].find(',')) << traj[100];

  // summary: the table and the agreement line
  const std::string md = read(out / "summary.md");
  EXPECT_NE(md.find("# Study `tiny`"), std::string::npos);
  EXPECT_NE(md.find("- friction included: b1: Coulomb + Stribeck + viscous + load-dependent (Fc = 15 N"), std::string::npos) << md;
  EXPECT_NE(md.find("| point | solver | smoothed [J] | exact [J] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 base | ipopt | "), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 base | nlopt:slsqp | "), std::string::npos) << md;
  EXPECT_NE(md.find("paper exact [J] | saving [%]"), std::string::npos);
  EXPECT_NE(md.find("## Smoothing continuation"), std::string::npos) << md;
  EXPECT_NE(md.find("## Multi-start basins"), std::string::npos) << md;
  EXPECT_NE(md.find("- point 1, `ipopt`: "), std::string::npos) << md;
  // runs.json: each batch's basins count its feasible runs; a batch with a
  // feasible best run has its continuation (25 evaluations leave some infeasible)
  ASSERT_EQ(j["batches"].size(), 2u);
  for (const nlohmann::json& b : j["batches"]) {
    int counted = 0, feasible = 0;
    for (const nlohmann::json& basin : b["basins"]) counted += basin["runs"].get<int>();
    for (const nlohmann::json& r : j["runs"])
      if (r["label"] == b["label"] && r["record"]["feasible"].get<bool>()) ++feasible;
    EXPECT_EQ(counted, feasible) << b;
    EXPECT_EQ(b.contains("continuation"), feasible > 0) << b;
    if (feasible > 0) {
      EXPECT_GE(b["continuation"]["rounds"].size(), 1u);
    }
  }
  EXPECT_NE(md.find("- point 1 (base): solvers agree: "), std::string::npos) << md;
  EXPECT_NE(md.find("relative tolerance 0.0001"), std::string::npos);
  EXPECT_NE(md.find("## Active set at the best points"), std::string::npos) << md;
  EXPECT_NE(md.find("`ipopt`:\n  - active bounds: "), std::string::npos) << md;
  EXPECT_EQ(md.find("nterrupted"), std::string::npos);

  // progress: started, one event per run, finished, counts in order
  ASSERT_GE(events.size(), 4u + 2u);
  EXPECT_EQ(events.front().event, lp::StudyProgress::Event::Started);
  EXPECT_EQ(events.back().event, lp::StudyProgress::Event::Finished);
  int finished = 0;
  for (const auto& e : events)
    if (e.event == lp::StudyProgress::Event::RunFinished) {
      EXPECT_EQ(e.runs_done, ++finished);
    }
  EXPECT_EQ(finished, 4);
  EXPECT_EQ(events.back().runs_done, 4);
  fs::remove_all(out);
}

TEST(StudyRun, SameRecordsForOneAndTwoJobs) {
  const lp::Study study = lp::parse_study(tiny_study(30), "tiny.yaml");
  const fs::path a = temp_dir("jobs1"), b = temp_dir("jobs2");
  lp::StudyRunOptions o;
  o.plots = 0;
  o.output_dir = a.string();
  o.jobs = 1;
  lp::run_study(study, o);
  o.output_dir = b.string();
  o.jobs = 2;  // Ipopt in worker processes, SLSQP in threads
  lp::run_study(study, o);
  const nlohmann::json ra = runs_without_wall_time(a), rb = runs_without_wall_time(b);
  ASSERT_EQ(ra.size(), 4u);
  EXPECT_EQ(ra, rb);
  // runs.csv differs only in the wall-time column
  const std::vector<std::string> ca = lines(a / "runs.csv"), cb = lines(b / "runs.csv");
  ASSERT_EQ(ca.size(), cb.size());
  EXPECT_EQ(ca[0], cb[0]);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(StudyRun, InterruptedAfterTheFirstRunKeepsIt) {
  const lp::Study study = lp::parse_study(tiny_study(), "tiny.yaml");
  const fs::path out = temp_dir("stop_early");
  std::atomic<bool> stop{false};
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.plots = 0;
  o.stop = &stop;
  o.progress = [&stop](const lp::StudyProgress& p) {
    if (p.event == lp::StudyProgress::Event::RunFinished) stop = true;  // as if Ctrl-C came now
  };
  const lp::StudyResult r = lp::run_study(study, o);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.runs.size(), 1u);  // the other runs never started
  EXPECT_EQ(r.runs[0].record.run_index, 0);
  const std::vector<std::string> csv = lines(out / "runs.csv");
  EXPECT_EQ(csv.size(), 2u);
  const nlohmann::json j = nlohmann::json::parse(read(out / "runs.json"));
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["runs"].size(), 1u);
  const std::string md = read(out / "summary.md");
  EXPECT_NE(md.find("(interrupted)"), std::string::npos) << md;
  EXPECT_NE(md.find("**Interrupted**"), std::string::npos);
  EXPECT_NE(md.find("1 of 4 runs finished"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 base | ipopt | "), std::string::npos);
  EXPECT_EQ(md.find("| 1 base | nlopt:slsqp | "), std::string::npos) << "SLSQP never started";
  EXPECT_TRUE(fs::exists(out / "trajectories/p1_ipopt.csv"));
  fs::remove_all(out);
}

TEST(StudyRun, StopWhileRunningReturnsBestPointsAsStopped) {
  // No evaluation budget: the runs would take long; stop 1.5 s after the
  // batch starts (time for the workers to evaluate at least once even on a
  // loaded machine). With two jobs the two Ipopt runs run in worker processes.
  // 2000 samples and the limited-memory Hessian: an evaluation takes about
  // 15 ms and each Ipopt run 500-1500 of them (9-19 s at load 2 on the 2-core
  // VM, 2026-12-17), far longer than the wait. 400 samples were not enough
  // once Ipopt got cheaper: a run converged in 1.8 s, within the wait.
  std::string text = tiny_study(0);
  text.replace(text.find("samples: 100"), 12, "samples: 2000");
  text.replace(text.find("  - name: ipopt\n"), 16, "  - name: ipopt\n    ipopt: {hessian_approximation: limited-memory}\n");
  const lp::Study study = lp::parse_study(text, "tiny.yaml");
  const fs::path out = temp_dir("stop_running");
  std::atomic<bool> stop{false};
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.plots = 0;
  o.jobs = 2;
  o.stop = &stop;
  std::atomic<bool> running{false};
  o.progress = [&running](const lp::StudyProgress& p) {
    if (p.event == lp::StudyProgress::Event::BatchStarted) running = true;
  };
  std::thread stopper([&stop, &running] {
    while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    stop = true;
  });
  const lp::StudyResult r = lp::run_study(study, o);
  stopper.join();
  EXPECT_TRUE(r.interrupted);
  ASSERT_GE(r.runs.size(), 1u);
  ASSERT_LE(r.runs.size(), 2u);
  for (const lp::StudyRun& run : r.runs) {
    EXPECT_EQ(run.solver, 0);
    EXPECT_EQ(run.record.status, lo::Status::Stopped) << run.record.message;
    EXPECT_GT(run.record.objective_evaluations, 0);
    EXPECT_FALSE(run.record.best_x.empty());
  }
  const nlohmann::json j = nlohmann::json::parse(read(out / "runs.json"));
  EXPECT_EQ(j["runs"].size(), r.runs.size());
  EXPECT_NE(read(out / "summary.md").find("**Interrupted**"), std::string::npos);
  fs::remove_all(out);
}

TEST(StudyRun, InvalidStudyFailsBeforeWritingAnything) {
  const lp::Study study = lp::parse_study("solvers: [nlopt:direct_l]\nproblem: {type: swing_via_points, samples: 50}\n", "bad.yaml");
  const fs::path out = temp_dir("invalid");
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  EXPECT_THROW(lp::run_study(study, o), landergait::InputError);
  EXPECT_FALSE(fs::exists(out));
}

// ---- optim::MultiStartOptions::on_run_finished ----------------------------------

class MultiStartHook : public ::testing::TestWithParam<std::pair<std::string, int>> {};

TEST_P(MultiStartHook, CalledOncePerRunWithTheFinalRecord) {
  const auto [solver, jobs] = GetParam();
  const lp::Study study = lp::parse_study(tiny_study(), "tiny.yaml");
  auto setup = std::make_shared<const lp::SwingSetup>(study.lander, lp::swing_options(*study.problem));
  const lo::ProblemFactory factory = [setup] { return lp::make_swing_problem(setup); };
  lo::SolverOptions so;
  so.run.max_evaluations = 15;
  lo::MultiStartOptions ms;
  ms.runs = 3;
  ms.jobs = jobs;
  ms.base_seed = 5;
  std::vector<lo::RunRecord> seen;
  std::atomic<int> inside{0};
  bool overlapped = false;
  ms.on_run_finished = [&](const lo::RunRecord& r) {
    if (inside++ > 0) overlapped = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    seen.push_back(r);
    --inside;
  };
  const lo::MultiStartResult result = lo::run_multistart(factory, solver, so, ms);
  EXPECT_FALSE(overlapped);
  ASSERT_EQ(seen.size(), 3u);
  std::set<int> indices;
  for (const lo::RunRecord& r : seen) {
    indices.insert(r.run_index);
    const lo::RunRecord& final = result.runs[static_cast<std::size_t>(r.run_index)];
    EXPECT_EQ(nlohmann::json(r), nlohmann::json(final));
  }
  EXPECT_EQ(indices, (std::set<int>{0, 1, 2}));
  // The same records as without the hook.
  ms.on_run_finished = nullptr;
  const lo::MultiStartResult plain = lo::run_multistart(factory, solver, so, ms);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(plain.runs[k].best_x, result.runs[k].best_x);
    EXPECT_EQ(plain.runs[k].objective_evaluations, result.runs[k].objective_evaluations);
    EXPECT_EQ(plain.runs[k].status, result.runs[k].status);
  }
  EXPECT_EQ(plain.best_run, result.best_run);
}

INSTANTIATE_TEST_SUITE_P(Paths, MultiStartHook,
                         ::testing::Values(std::make_pair(std::string("ipopt"), 1), std::make_pair(std::string("ipopt"), 2),
                                           std::make_pair(std::string("nlopt:slsqp"), 2)),
                         [](const auto& info) {
                           std::string n = info.param.first + "_jobs" + std::to_string(info.param.second);
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

TEST(MultiStartHookErrors, ExceptionIsRethrownAfterAllRuns) {
  const lp::Study study = lp::parse_study(tiny_study(), "tiny.yaml");
  auto setup = std::make_shared<const lp::SwingSetup>(study.lander, lp::swing_options(*study.problem));
  const lo::ProblemFactory factory = [setup] { return lp::make_swing_problem(setup); };
  lo::SolverOptions so;
  so.run.max_evaluations = 5;
  lo::MultiStartOptions ms;
  ms.runs = 3;
  ms.jobs = 2;
  int calls = 0;
  ms.on_run_finished = [&calls](const lo::RunRecord&) {
    ++calls;
    throw std::runtime_error("disk full");
  };
  EXPECT_THROW(lo::run_multistart(factory, "nlopt:slsqp", so, ms), std::runtime_error);
  EXPECT_EQ(calls, 1);
}
