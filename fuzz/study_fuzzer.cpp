// libFuzzer target: the study file reader and its sweep expansion (no
// solver runs: validate_study would start Ipopt).
#include "fuzz_support.hpp"
#include "landergait/problems/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return landergait::fuzz::run_reader(data, size, [](const std::string& text) {
    namespace lp = landergait::problems;
    const lp::Study study = lp::parse_study(text, "fuzz.yaml", LANDERGAIT_FUZZ_DATA_DIR "/studies");
    for (const lp::SweepPoint& p : lp::expand_sweeps(study)) {
      (void)lp::problem_at(study, p);
      (void)lp::lander_at(study, p);
    }
  });
}
