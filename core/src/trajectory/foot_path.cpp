// The paper's swing step and the double instantiation of FootPath.
#include "landergait/trajectory/foot_path.hpp"

#include <cmath>
#include <stdexcept>

namespace landergait {

template class FootPath<double>;

FootPath<double> paper_swing_step() { return fast_paper_swing_step(kPaperStepDuration); }

FootPath<double> fast_paper_swing_step(double duration) {
  if (!std::isfinite(duration) || !(duration > 0.0)) {
    throw InputError(
        "fast_paper_swing_step: duration = " + format_number(duration) +
        " s must be finite and positive");
  }
  return FootPath<double>(duration, Vec3(kPaperStepLength, 0.0, 0.0),
                          paper_swing_via_points(duration));
}

}  // namespace landergait
