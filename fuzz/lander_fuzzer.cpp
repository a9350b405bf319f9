// libFuzzer target: the lander file reader (parse + validate).
#include "fuzz_support.hpp"
#include "landergait/model/lander_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return landergait::fuzz::run_reader(data, size, [](const std::string& text) {
    const landergait::LanderModel model = landergait::parse_lander(text, "fuzz.yaml");
    landergait::validate_lander(model);
  });
}
