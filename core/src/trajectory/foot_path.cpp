// The seed paper's swing step and the double instantiation of FootPath.
#include "landergait/trajectory/foot_path.hpp"

#include <cmath>
#include <stdexcept>

namespace landergait {

template class FootPath<double>;

FootPath<double> seed_swing_step() { return fast_seed_swing_step(kSeedStepDuration); }

FootPath<double> fast_seed_swing_step(double duration) {
  if (!std::isfinite(duration) || !(duration > 0.0)) {
    throw InputError(
        "fast_seed_swing_step: duration = " + format_number(duration) +
        " s must be finite and positive");
  }
  return FootPath<double>(duration, Vec3(kSeedStepLength, 0.0, 0.0),
                          seed_swing_via_points(duration));
}

}  // namespace landergait
