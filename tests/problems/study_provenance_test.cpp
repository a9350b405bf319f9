// A study's results folder says how it was made (provenance.json, inputs/
// with hashes), summary.json agrees with runs.json, and a study stopped
// after N runs and resumed ends with the summary of an uninterrupted run.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "landergait/common/input_error.hpp"
#include "landergait/optim/run_record.hpp"
#include "landergait/problems/provenance.hpp"
#include "landergait/problems/study.hpp"
#include "study_test_files.hpp"

namespace lp = landergait::problems;
namespace lo = landergait::optim;
namespace fs = std::filesystem;
using study_test::read;

namespace {

// Two solvers x two starts, a small budget: four quick runs.
const std::string kStudy =
    "name: resumable\n"
    "problem: {type: swing_via_points, samples: 60, limit_samples: 20}\n"
    "energy: {metric: positive_work}\n"
    "solvers:\n"
    "  - {name: ipopt, starts: 2, max_evaluations: 20}\n"
    "  - {name: nlopt:slsqp, starts: 2, max_evaluations: 20}\n"
    "seed: 3\n"
    "jobs: 1\n"
    "plots: false\n";

/// The study file in its own folder, so its hash and copy are checked against a file.
fs::path write_study(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path f = dir / "resumable.yaml";
  std::ofstream(f) << text;
  return f;
}

/// Runs the study; with stop_after > 0, raises the stop flag once that many runs finished.
lp::StudyResult run(const lp::Study& study, const fs::path& out, int stop_after, bool resume = false, bool force = false) {
  std::atomic<bool> stop{false};
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  o.stop = &stop;  // also when never raised: records then say the same about it
  o.resume = resume;
  o.force = force;
  o.command_line = "lander-gait study resumable.yaml";
  o.progress = [&stop, stop_after](const lp::StudyProgress& p) {
    if (stop_after > 0 && p.event == lp::StudyProgress::Event::RunFinished && p.runs_done >= stop_after) stop = true;
  };
  return lp::run_study(study, o);
}

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(read(file)); }

/// runs.json's runs without what depends on the clock.
nlohmann::json runs_without_wall_time(const fs::path& dir) {
  nlohmann::json j = json_of(dir / "runs.json")["runs"];
  for (auto& r : j) {
    r["record"].erase("wall_time_s");
    r["record"].erase("cpu_time_s");
    for (auto& h : r["record"]["history"])
      if (h.is_array() && h.size() == 3) h.erase(2);
      else if (h.is_object()) h.erase("wall_time_s");
  }
  return j;
}

}  // namespace

TEST(Provenance, Sha256KnownVectors) {
  // FIPS 180-2, appendix B.1, and the empty message.
  EXPECT_EQ(lp::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(lp::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(lp::sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Provenance, StudyFolderRecordsEverything) {
  const fs::path dir = study_test::temp_path("provenance_fields");
  const fs::path file = write_study(dir, kStudy);
  const lp::Study study = lp::load_study(file.string());
  run(study, dir / "out", 0);

  const nlohmann::json p = json_of(dir / "out/provenance.json");
  for (const char* key : {"program", "version", "commit", "build_type", "compiler", "sample_kernel", "date_utc", "host", "command_line"}) {
    ASSERT_TRUE(p.contains(key)) << key;
    EXPECT_FALSE(p[key].get<std::string>().empty()) << key;
  }
  EXPECT_TRUE(p["sample_kernel"] == "avx2" || p["sample_kernel"] == "baseline") << p["sample_kernel"];
  EXPECT_EQ(p["date_utc"].get<std::string>().size(), 20u);  // 2026-12-16T11:40:00Z
  for (const char* lib : {"Ipopt", "NLopt", "Ceres", "Eigen", "yaml-cpp"}) EXPECT_FALSE(p["libraries"][lib].get<std::string>().empty()) << lib;
  // Every solver's options as run, tolerances included.
  ASSERT_EQ(p["options"]["solvers"].size(), 2u);
  const nlohmann::json& ipopt = p["options"]["solvers"][0];
  EXPECT_EQ(ipopt["name"], "ipopt");
  EXPECT_EQ(ipopt["run"]["max_evaluations"], 20);
  EXPECT_DOUBLE_EQ(ipopt["run"]["feasibility_tolerance"].get<double>(), 1e-6);
  EXPECT_DOUBLE_EQ(ipopt["solver"]["tol"].get<double>(), lo::IpoptOptions{}.tol);
  EXPECT_DOUBLE_EQ(p["options"]["solvers"][1]["solver"]["ftol_rel"].get<double>(), lo::NloptOptions{}.ftol_rel);

  // The study file is copied and hashed: the copy, the original and the record agree.
  ASSERT_EQ(p["inputs"].size(), 1u);  // the embedded lander is no file
  const nlohmann::json& in = p["inputs"][0];
  EXPECT_EQ(in["role"], "study");
  EXPECT_EQ(in["copy"], "inputs/resumable.yaml");
  EXPECT_EQ(read(dir / "out" / in["copy"].get<std::string>()), kStudy);
  EXPECT_EQ(in["sha256"], lp::sha256_of_file(file));
  EXPECT_EQ(in["sha256"], lp::sha256_of_file(dir / "out/inputs/resumable.yaml"));
  EXPECT_EQ(in["bytes"], kStudy.size());
  // and summary.md says so
  const std::string md = read(dir / "out/summary.md");
  EXPECT_NE(md.find("## Provenance"), std::string::npos);
  EXPECT_NE(md.find(in["sha256"].get<std::string>()), std::string::npos);
}

TEST(Provenance, SummaryJsonAgreesWithRunsJson) {
  const fs::path dir = study_test::temp_path("summary_json");
  const lp::Study study = lp::load_study(write_study(dir, kStudy).string());
  run(study, dir / "out", 0);
  const nlohmann::json s = json_of(dir / "out/summary.json"), runs = json_of(dir / "out/runs.json");
  EXPECT_EQ(s["objective"]["unit"], "J");
  EXPECT_EQ(s["runs_finished"], 4);
  ASSERT_EQ(s["sweep_points"].size(), 1u);
  const nlohmann::json& point = s["sweep_points"][0];
  ASSERT_EQ(point["solvers"].size(), 2u);
  std::vector<double> bests;
  for (const nlohmann::json& entry : point["solvers"]) {
    // The best run by runs.json: feasible first, then the lowest objective, then the lower index.
    const lo::RunRecord* best = nullptr;
    std::vector<lo::RunRecord> records;
    for (const nlohmann::json& r : runs["runs"])
      if (r["label"] == entry["label"]) records.push_back(r["record"].get<lo::RunRecord>());
    long all = 0;
    for (const lo::RunRecord& r : records) {
      all += r.objective_evaluations;
      if (!best || lo::better_run(r, *best)) best = &r;
    }
    ASSERT_NE(best, nullptr);
    const nlohmann::json& b = entry["best"];
    EXPECT_EQ(b["run_index"], best->run_index);
    EXPECT_EQ(b["status"], std::string(lo::to_string(best->status)));
    EXPECT_EQ(b["feasible"], best->feasible);
    EXPECT_EQ(b["objective"]["value"].get<double>(), best->best_objective);
    EXPECT_EQ(b["objective"]["unit"], "J");
    EXPECT_EQ(b["objective_evaluations"], best->objective_evaluations);
    EXPECT_EQ(entry["objective_evaluations_all_runs"], all);
    EXPECT_EQ(entry["runs"], 2);
    if (best->feasible) {
      // The agreement is on exact energies: the continuation's final point's,
      // as runs.json's batch records it.
      const double exact = b["objective_exact"]["value"].get<double>();
      for (const nlohmann::json& batch : runs["batches"])
        if (batch["label"] == entry["label"] && batch.contains("continuation")) {
          EXPECT_EQ(batch["continuation"]["exact"].get<double>(), exact);
        }
      bests.push_back(exact);
    }
  }
  // The agreement verdict and its gap from the same bests.
  const nlohmann::json& a = point["agreement"];
  ASSERT_EQ(bests.size(), 2u);
  const double gap = std::abs(bests[0] - bests[1]) / std::max(std::abs(bests[0]), std::abs(bests[1]));
  EXPECT_DOUBLE_EQ(a["relative_gap"].get<double>(), gap);
  EXPECT_EQ(a["verdict"], gap <= study.agreement_tolerance ? "yes" : "no");
  EXPECT_EQ(point["reference"]["name"], "paper");
  EXPECT_EQ(point["reference"]["objective"]["value"].get<double>(), runs["reference_runs"][0]["objective"].get<double>());
}

TEST(Provenance, ResumeAfterStopEqualsUninterruptedRun) {
  const fs::path dir = study_test::temp_path("resume");
  const lp::Study study = lp::load_study(write_study(dir, kStudy).string());
  const lp::StudyResult whole = run(study, dir / "whole", 0);
  ASSERT_FALSE(whole.interrupted);

  // Stopped after one run: ipopt run 0 finished, the rest did not start.
  const lp::StudyResult part = run(study, dir / "part", 1);
  ASSERT_TRUE(part.interrupted);
  ASSERT_EQ(part.runs.size(), 1u);
  EXPECT_EQ(json_of(dir / "part/summary.json")["interrupted"], true);

  const lp::StudyResult resumed = run(study, dir / "part", 0, true);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.resumed, 1);
  EXPECT_EQ(resumed.runs.size(), 4u);
  EXPECT_EQ(json_of(dir / "part/summary.json"), json_of(dir / "whole/summary.json"));
  EXPECT_EQ(runs_without_wall_time(dir / "part"), runs_without_wall_time(dir / "whole"));
  EXPECT_EQ(json_of(dir / "part/provenance.json")["options"]["resumed_runs"], 1);

  // A finished folder resumes to itself: nothing runs again.
  const lp::StudyResult again = run(study, dir / "part", 0, true);
  EXPECT_EQ(again.resumed, 4);
  EXPECT_EQ(json_of(dir / "part/summary.json"), json_of(dir / "whole/summary.json"));
}

TEST(Provenance, ResumeRefusesChangedInputsUnlessForced) {
  const fs::path dir = study_test::temp_path("resume_changed");
  const fs::path file = write_study(dir, kStudy);
  run(lp::load_study(file.string()), dir / "out", 1);
  write_study(dir, kStudy + "# edited after the run\n");
  const lp::Study edited = lp::load_study(file.string());
  try {
    run(edited, dir / "out", 0, true);
    FAIL() << "a resume with a changed study file ran";
  } catch (const landergait::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--resume: the inputs differ"), std::string::npos) << what;
    EXPECT_NE(what.find("resumable.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("--force"), std::string::npos) << what;
  }
  const lp::StudyResult forced = run(edited, dir / "out", 0, true, true);
  EXPECT_EQ(forced.resumed, 1);
  ASSERT_FALSE(forced.warnings.empty());
  EXPECT_NE(forced.warnings.front().find("inputs differ"), std::string::npos);
  // The folder now records the edited file.
  EXPECT_EQ(json_of(dir / "out/provenance.json")["inputs"][0]["sha256"], lp::sha256_of_file(file));
}

TEST(Provenance, ResumeRefusesAnotherStudysFolder) {
  const fs::path dir = study_test::temp_path("resume_other");
  run(lp::load_study(write_study(dir / "a", kStudy).string()), dir / "out", 1);
  const lp::Study other = lp::load_study(write_study(dir / "b", kStudy).string());  // same name, another file
  EXPECT_THROW(run(other, dir / "out", 0, true), landergait::OutputError);
}
