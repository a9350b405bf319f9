// Hostile but fair input to the core readers and writers (issue 16): YAML
// strictness, physical ranges per key, messages that name what is wrong,
// the trajectory CSV's numbers, and result files that are written whole
// or not at all.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/file_output.hpp"
#include "landergait/foot_trajectory.hpp"
#include "landergait/input_error.hpp"
#include "landergait/lander_io.hpp"

using namespace landergait;
namespace fs = std::filesystem;

namespace {

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The InputError message of parsing `text` as a lander ("" if it parsed).
std::string lander_error(const std::string& text) {
  try {
    parse_lander(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_lander_error(const std::string& text, const std::vector<std::string>& parts) {
  const std::string msg = lander_error(text);
  ASSERT_FALSE(msg.empty()) << "expected an error";
  EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << "names the file and line first: " << msg;
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing '" << p << "' in: " << msg;
}

const std::string& ref() { return default_lander_text(); }

std::string csv_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_foot_trajectory_csv(in, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kHeader = "t,px,py,pz,vx,vy,vz,ax,ay,az\n";

}  // namespace

TEST(YamlStrictness, DuplicateKeyIsAnError) {
  expect_lander_error(replace_once(ref(), "    mass: 320.0\n", "    mass: 320.0\n    mass: -5\n"),
                      {"bad.yaml:16:5: key 'mass' given twice in the same map"});
}

TEST(YamlStrictness, ExtraDocumentIsAnError) {
  const std::string lines = std::to_string(std::count(ref().begin(), ref().end(), '\n') + 1);
  expect_lander_error(ref() + "---\nname: second\n", {"bad.yaml:" + lines + ": a second YAML document ('---' or '...'): a file holds one"});
  expect_lander_error(ref() + "---\nname: [unclosed\n", {"a second YAML document"});  // a malformed second one
  expect_lander_error(ref() + "...\nname: after the end\n", {"a second YAML document"});
  EXPECT_EQ(lander_error("---\n" + ref() + "...\n# a comment after the end\n"), "");  // explicit markers of one document
}

TEST(YamlStrictness, InputsThatHangYamlCppLoadAllGiveAnError) {
  // yaml-cpp 0.7's LoadAll loops forever on these (found by lander_fuzzer).
  EXPECT_NE(lander_error(",a\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(lander_error(", [1]\n").find("bad.yaml"), std::string::npos);
  EXPECT_NE(lander_error(", [-0.262552537083917, 0,moon\n").find("bad.yaml"), std::string::npos);
}

TEST(YamlStrictness, ComplexKeyIsAFileLineError) {
  expect_lander_error(ref() + "? [1, 2]\n: 3\n", {"a key must be a plain name, not a list or map"});
}

TEST(YamlStrictness, EmptyFileAndAliasCycleAreErrors) {
  EXPECT_NE(lander_error("").find("bad.yaml: empty file"), std::string::npos) << lander_error("");
  EXPECT_NE(lander_error("# only a comment\n").find("empty file"), std::string::npos);
  // Nesting deeper than any real input (and alias expansion) is bounded.
  std::string deep = "name: " + std::string(200, '[') + std::string(200, ']') + "\n";
  EXPECT_NE(lander_error(deep).find("nested deeper than 64 levels"), std::string::npos) << lander_error(deep);
}

TEST(YamlStrictness, ByteOrderMarkIsAccepted) {
  EXPECT_EQ(lander_error("\xEF\xBB\xBF" + ref()), "");
}

TEST(LanderRanges, HugeValuesAreRefusedWithTheirRange) {
  expect_lander_error(replace_once(ref(), "    mass: 320.0", "    mass: 1e300"),
                      {"'body.mass_properties.mass': 1e+300 kg is out of range: must lie in [0, 100000]"});
  expect_lander_error(replace_once(ref(), "    com: [0.0, 0.0, 0.0]", "    com: [1e300, 0, 0]"),
                      {"'body.mass_properties.com'", "out of range"});
  expect_lander_error(replace_once(ref(), "      fixed_length: 1.0", "      fixed_length: 1e300"),
                      {"'legs.leg.main.fixed_length': 1e+300 m is out of range: must lie in (0, 100]"});
  expect_lander_error(replace_once(ref(), "lead: 0.004", "lead: 1e300"), {"'legs.leg.main.actuator.drive.lead'", "out of range"});
  expect_lander_error(replace_once(ref(), "gear_ratio: 5.0", "gear_ratio: 1e300"), {"'legs.leg.main.actuator.drive.gear_ratio'", "out of range"});
  expect_lander_error(replace_once(ref(), "      force_limit: 2000.0", "      force_limit: 1e300"), {"'legs.leg.main.force_limit'", "out of range"});
  expect_lander_error(replace_once(ref(), "gravity: moon", "gravity: [0, 0, -1e300]"), {"'gravity'", "out of range"});
}

TEST(LanderMessages, EmptyValueSaysSoOnItsOwnLine) {
  const std::string text = replace_once(ref(), "frame_tilt: 0.36651914291880922", "frame_tilt:");
  expect_lander_error(text, {"bad.yaml:6: 'frame_tilt': no value given"});
  EXPECT_EQ(lander_error(text).find("typo"), std::string::npos);
}

TEST(LanderMessages, UnderflowIsNotCalledNotANumber) {
  expect_lander_error(replace_once(ref(), "    mass: 320.0", "    mass: 1e-400"),
                      {"'body.mass_properties.mass': too small for a double (underflows to 0): '1e-400'"});
}

TEST(LanderMessages, UnreachableHomePoseNamesTheLegsLineAndItsCauses) {
  // The value changed is a ball point, not home_foot: the message names the
  // leg's map (with its line) and every input the home pose follows from.
  expect_lander_error(replace_once(ref(), "      ball: [0.0, -0.06, -0.04]", "      ball: [0.0, -0.9, -0.04]"),
                      {"'legs.leg': unreachable home pose of leg front_left", "ball points"});
}

TEST(LanderMessages, AFolderIsNamedAsOne) {
  try {
    load_lander(fs::temp_directory_path().string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": is a folder, expected a YAML file"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryCsv, NumbersOutOfDoubleRangeAreNamed) {
  const std::string row0 = "0,1,2,3,0,0,0,0,0,0\n";
  EXPECT_NE(csv_error(std::string(kHeader) + row0 + "1,1e-400,2,3,0,0,0,0,0,0\n").find("t.csv:3: column 'px' (t = 1 s): too small for a double"),
            std::string::npos);
  EXPECT_NE(csv_error(std::string(kHeader) + row0 + "1,1e400,2,3,0,0,0,0,0,0\n").find("too large for a double: '1e400'"), std::string::npos);
  EXPECT_NE(csv_error(std::string(kHeader) + row0 + "1,abc,2,3,0,0,0,0,0,0\n").find("expected a number, got 'abc'"), std::string::npos);
}

TEST(TrajectoryCsv, ByteOrderMarkIsAccepted) {
  EXPECT_EQ(csv_error("\xEF\xBB\xBF" + std::string(kHeader) + "0,1,2,3,0,0,0,0,0,0\n1,1,2,3,0,0,0,0,0,0\n"), "");
}

TEST(TrajectoryCsv, NumericalDerivativeOfTinyStepsFailsNamingTheSample) {
  FootTrajectory t(3);
  for (std::size_t i = 0; i < 3; ++i) {
    t[i].time = 1e-300 * static_cast<double>(i);
    t[i].position = Vec3(1.0, 0.0, 1e-4 * static_cast<double>(i));
  }
  try {
    differentiate_numerically(t);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1 (t = 0 s): the finite difference is not finite"), std::string::npos) << e.what();
  }
}

// A write that fails part way (the file-size limit stands in for a full
// disk) throws OutputError, leaves the target as it was and no temporary file.
TEST(FileOutput, AFailedWriteLeavesNoPartialFile) {
  const fs::path dir = fs::temp_directory_path() / ("landergait_file_output_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "result.csv").string();
  write_file_atomically(target, "old complete result\n");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_file_atomically(target, std::string(1 << 20, 'x'));
  } catch (const OutputError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find(target + ": write failed"), std::string::npos) << e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old complete result");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "result.csv") << "left behind: " << e.path();
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(FileOutput, AWriterThatThrowsLeavesNothing) {
  const fs::path dir = fs::temp_directory_path() / ("landergait_file_output_throw_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "forces.csv").string();
  EXPECT_THROW(write_file_atomically(target, [](std::ostream& out) {
                 out << "header\nrow 1\n";
                 throw ResultError("sample 2 is not finite");
               }),
               ResultError);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(FileOutput, ADeviceIsWrittenInPlaceAndChecked) {
  EXPECT_THROW(write_file_atomically("/dev/full", "x"), OutputError);
  EXPECT_NO_THROW(write_file_atomically("/dev/null", "x"));
}

TEST(ErrorHierarchy, EveryKindIsALanderGaitError) {
  // The command line's exit codes follow from these (docs/conventions.md).
  EXPECT_THROW(throw InputError("x"), Error);
  EXPECT_THROW(throw OutputError("x"), Error);
  EXPECT_THROW(throw ResultError("x"), Error);
  // The trajectory headers throw InputError too (they used std::invalid_argument).
  EXPECT_THROW(fast_seed_swing_step(-1.0), InputError);
}
