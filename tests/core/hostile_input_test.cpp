// Hostile but fair input to the trajectory CSV reader and the result
// writers (issue 16): numbers beyond a double, a byte-order mark, tiny time
// steps, and files that are written whole or not at all; the error
// hierarchy. The lander file's cases are in lander_file_test.cpp.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/trajectory/foot_path.hpp"

using namespace landergait;
namespace fs = std::filesystem;

namespace {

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
  EXPECT_THROW(fast_paper_swing_step(-1.0), InputError);
}
