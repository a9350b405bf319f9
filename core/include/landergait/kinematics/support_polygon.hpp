#pragma once
// Static stability margin: the signed distance from the centre of mass's
// projection along gravity onto the support polygon (the convex hull of the
// stance feet) to its nearest edge; positive inside, negative outside
// (docs/dynamics.md, section 8).
#include <array>
#include <vector>

#include "landergait/common/math_types.hpp"

namespace landergait {

/// Margin (m) for stance feet `feet` (W), centre of mass `com` (W) and
/// gravity `gravity` (W, nonzero). Fewer than three feet (or feet on a
/// line) span no area: the margin is then minus the distance to their hull.
double static_stability_margin(const std::vector<Vec3>& feet, const Vec3& com, const Vec3& gravity);

/// The plane normal to gravity in which the margin is measured: p -> (p . e1, p . e2).
struct SupportPlane {
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  explicit SupportPlane(const Vec3& gravity);
};

/// The support polygon's edges, counter-clockwise in SupportPlane(gravity)
/// coordinates, as index pairs into `feet` (the hull's vertices only).
std::vector<std::array<int, 2>> support_polygon_edges(const std::vector<Vec3>& feet, const Vec3& gravity);

/// Signed distance (m) of the centre of mass's projection from the line
/// through the hull edge a -> b (counter-clockwise): positive on the
/// polygon's side. Inside a convex polygon the margin is the least of these
/// over its edges; each is smooth in com, a and b, so a constraint "margin
/// >= s" is the smooth rows "every edge distance >= s" (docs/gait-timing.md).
template <class S>
S support_edge_distance(const SupportPlane& plane, const Vec3T<S>& a, const Vec3T<S>& b, const Vec3T<S>& com) {
  using std::sqrt;
  const Vec3T<S> e = b - a, c = com - a;
  const S ex = e.dot(plane.e1.template cast<S>()), ey = e.dot(plane.e2.template cast<S>());
  const S cx = c.dot(plane.e1.template cast<S>()), cy = c.dot(plane.e2.template cast<S>());
  return (ex * cy - ey * cx) / sqrt(ex * ex + ey * ey);
}

}  // namespace landergait
