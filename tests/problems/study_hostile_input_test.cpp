// Hostile but fair study files (issue 16): physical ranges per key, memory
// limits stated up front, options that would do nothing, names that are not
// one folder, smoothing widths against the problem's own speeds and powers,
// and every error before the results folder exists.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "landergait/common/input_error.hpp"
#include "landergait/problems/study.hpp"

namespace lp = landergait::problems;
namespace fs = std::filesystem;
using landergait::InputError;

namespace {

// A small valid study; each test changes one line.
const char* const kBase = R"(name: hostile
problem:
  type: swing_via_points
  samples: 60
  limit_samples: 20
energy:
  metric: positive_work
solvers:
  - name: nlopt:slsqp
    max_evaluations: 5
plots: false
)";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text, bool validate = false) {
  try {
    const lp::Study s = lp::parse_study(text, "study.yaml");
    if (validate) lp::validate_study(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::vector<std::string>& parts, bool validate = false) {
  const std::string what = error_of(text, validate);
  ASSERT_FALSE(what.empty()) << "no error for:\n" << text;
  EXPECT_EQ(what.rfind("study.yaml:", 0), 0u) << "names the file and line first: " << what;
  for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
}

}  // namespace

TEST(StudyRanges, TheBaseStudyIsValid) { EXPECT_EQ(error_of(kBase, true), ""); }

TEST(StudyRanges, HugeValuesAreRefusedWithTheirRange) {
  expect_error(with("  samples: 60\n", "  samples: 60\n  optimise_duration: true\n  duration_bounds: [60, 1e300]\n"),
               {"'problem.duration_bounds': 1e+300 s (max) is out of range: must lie in (0, 3600]"});
  expect_error(with("  samples: 60\n", "  samples: 60\n  max_height: 1e300\n"), {"'problem.max_height'", "out of range: must lie in (0, 10]"});
  expect_error(with("  samples: 60\n", "  samples: 60\n  duration: 1e300\n"), {"'problem.duration': 1e+300 s is out of range"});
  expect_error(with("  samples: 60\n", "  samples: 60\n  step_length: 1e300\n"), {"'problem.step_length'", "out of range"});
  expect_error(with("  samples: 60\n", "  samples: 60\n  obstacles:\n    - profile: {x: [0.01, 0.05], h: [0, 1e300]}\n"),
               {"'problem.obstacles[0].profile.h'", "out of range"});
  expect_error(with("  metric: positive_work\n", "  metric: positive_work\n  smoothing: {velocity: 1e300}\n"),
               {"'energy.smoothing.velocity'", "out of range"});
  expect_error(std::string(kBase) + "sweeps:\n  gravity: [1e300]\n", {"'sweeps.gravity[0]'", "out of range"});
  expect_error(std::string(kBase) + "sweeps:\n  step_length: [0.1, 1e300]\n", {"'sweeps.step_length[1]'", "out of range"});
}

TEST(StudyRanges, SmoothingWiderThanTheProblemsOwnSpeedsAndPowersIsRefused) {
  // In range for any problem, but far above this step's actuator speeds
  // (about 2 mm/s) and powers (about 30 mW): it would smooth them away.
  expect_error(with("  metric: positive_work\n", "  metric: positive_work\n  smoothing: {velocity: 0.5}\n"),
               {"study.yaml:8: 'energy.smoothing.velocity': 0.5 m/s is not small against the start path's peak actuator speed",
                "friction away"},
               true);
  expect_error(with("  metric: positive_work\n", "  metric: positive_work\n  smoothing: {power: 100}\n"),
               {"'energy.smoothing.power': 100 W is not small", "power rectifier away"}, true);
}

TEST(StudyRanges, BrakeWidthWiderThanTheProblemsOwnSpeedsIsRefusedWhenADriveHasABrake) {
  const std::string braked = "name: hostile\nlander: " + std::string(LANDERGAIT_TEST_DATA_DIR) + "/braked_lander.yaml\n";
  const std::string wide = with("  metric: positive_work\n", "  metric: electrical\n  smoothing: {brake: 0.5}\n");
  EXPECT_EQ(error_of(with("name: hostile\n", braked), true), "") << "the braked lander file is valid";
  std::string text = wide;
  text.replace(0, std::string("name: hostile\n").size(), braked);
  expect_error(text, {"'energy.smoothing.brake': 0.5 m/s is not small against the start path's peak actuator speed", "holding brake away"},
               true);
  // Without a brake the width does nothing, and is not refused.
  EXPECT_EQ(error_of(wide, true), "");
}

TEST(StudyMemory, CountsThatCannotFitStateTheMemoryTheyNeed) {
  expect_error(with("    max_evaluations: 5\n", "    max_evaluations: 5\n    starts: 1e12\n"),
               {"'solvers[0].starts'"});  // beyond a whole number: refused before any allocation
  expect_error(with("    max_evaluations: 5\n", "    max_evaluations: 5\n    starts: 100000000\n"),
               {"'solvers[0].starts': 100000000 starts would need about", "of memory"});
  expect_error(with("  samples: 60\n", "  samples: 2000000000\n"), {"'problem.samples': 2000000000 samples would need about", "of memory"});
}

TEST(StudyOptions, LateralStartValueIsRejectedNotIgnored) {
  expect_error(with("  samples: 60\n", "  samples: 60\n  via_points: 1\n  start:\n    - {time: 50, forward: 0.05, height: 0.03, lateral: 5}\n"),
               {"'problem.start[0].lateral': not supported"});
}

TEST(StudyNames, ANameIsOneSafeFolderName) {
  expect_error(with("name: hostile", "name: .."), {"'name'", "must be one folder name"});
  expect_error(with("name: hostile", "name: ."), {"'name'", "must be one folder name"});
  expect_error(with("name: hostile", "name: a/b"), {"'name'", "no '/'"});
  expect_error(with("name: hostile", "name: \"-rf\""), {"'name'", "starting with '-'"});
  EXPECT_EQ(error_of(with("name: hostile", "name: my study 2")), "");
}

TEST(StudyFolder, EveryErrorComesBeforeTheFolderExists) {
  const fs::path out = fs::temp_directory_path() / ("landergait_hostile_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const lp::Study s = lp::parse_study(with("  metric: positive_work\n", "  metric: positive_work\n  smoothing: {velocity: 0.5}\n"), "study.yaml");
  lp::StudyRunOptions o;
  o.output_dir = out.string();
  EXPECT_THROW(lp::run_study(s, o), InputError);
  EXPECT_FALSE(fs::exists(out));
}
