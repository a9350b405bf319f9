// libFuzzer target: the foot trajectory CSV reader.
#include <sstream>

#include "fuzz_support.hpp"
#include "landergait/trajectory/foot_trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return landergait::fuzz::run_reader(data, size, [](const std::string& text) {
    std::istringstream in(text);
    landergait::FootTrajectory t = landergait::read_foot_trajectory_csv(in, "fuzz.csv");
    landergait::differentiate_numerically(t);
  });
}
