#pragma once
// Static stability margin: the signed distance from the centre of mass's
// projection along gravity onto the support polygon (the convex hull of the
// stance feet) to its nearest edge; positive inside, negative outside
// (docs/dynamics.md, section 8).
#include <vector>

#include "landergait/math_types.hpp"

namespace landergait {

/// Margin (m) for stance feet `feet` (W), centre of mass `com` (W) and
/// gravity `gravity` (W, nonzero). Fewer than three feet (or feet on a
/// line) span no area: the margin is then minus the distance to their hull.
double static_stability_margin(const std::vector<Vec3>& feet, const Vec3& com, const Vec3& gravity);

}  // namespace landergait
