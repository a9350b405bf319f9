// libFuzzer target: the gait file reader (parse + validate) against the
// reference lander, and the cycle evaluator's set-up of what it read (ground,
// feet, phases; no cycle is evaluated: samples_per_phase would set its cost).
#include "fuzz_support.hpp"
#include "landergait/gait/gait.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/model/lander_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const landergait::LanderModel lander = landergait::default_lander();
  return landergait::fuzz::run_reader(data, size, [](const std::string& text) {
    const landergait::GaitSpec gait = landergait::parse_gait(text, "fuzz.yaml", lander);
    const landergait::GaitCycleEvaluator evaluator(lander, gait);
    (void)evaluator;
  });
}
