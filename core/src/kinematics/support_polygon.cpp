#include "landergait/kinematics/support_polygon.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace landergait {

namespace {

using Vec2 = Eigen::Vector2d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double u = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + u * d)).norm();
}

/// Convex hull, counter-clockwise (Andrew's monotone chain), as indices into pts.
std::vector<int> convex_hull(const std::vector<Vec2>& pts) {
  std::vector<int> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto at = [&](int i) -> const Vec2& { return pts[static_cast<std::size_t>(i)]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return at(a).x() < at(b).x() || (at(a).x() == at(b).x() && at(a).y() < at(b).y()); });
  if (order.size() < 3) return order;
  std::vector<int> hull(2 * order.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    while (k >= 2 && cross2(at(hull[k - 1]) - at(hull[k - 2]), at(order[i]) - at(hull[k - 2])) <= 0.0) --k;
    hull[k++] = order[i];
  }
  for (std::size_t i = order.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(at(hull[k - 1]) - at(hull[k - 2]), at(order[i - 1]) - at(hull[k - 2])) <= 0.0) --k;
    hull[k++] = order[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<Vec2> flat_points(const SupportPlane& plane, const std::vector<Vec3>& feet) {
  std::vector<Vec2> pts;
  for (const Vec3& f : feet) pts.push_back(Vec2(f.dot(plane.e1), f.dot(plane.e2)));
  return pts;
}

}  // namespace

SupportPlane::SupportPlane(const Vec3& gravity) {
  const Vec3 down = gravity.normalized();
  e1 = down.unitOrthogonal();
  e2 = down.cross(e1);
}

std::vector<std::array<int, 2>> support_polygon_edges(const std::vector<Vec3>& feet, const Vec3& gravity) {
  const std::vector<int> hull = convex_hull(flat_points(SupportPlane(gravity), feet));
  std::vector<std::array<int, 2>> edges;
  if (hull.size() < 3) return edges;
  for (std::size_t i = 0; i < hull.size(); ++i) edges.push_back({hull[i], hull[(i + 1) % hull.size()]});
  return edges;
}

double static_stability_margin(const std::vector<Vec3>& feet, const Vec3& com, const Vec3& gravity) {
  // Coordinates in the plane normal to gravity: projection along gravity.
  const SupportPlane plane(gravity);
  const std::vector<Vec2> pts = flat_points(plane, feet);
  std::vector<Vec2> hull;
  for (int i : convex_hull(pts)) hull.push_back(pts[static_cast<std::size_t>(i)]);
  const Vec2 c(com.dot(plane.e1), com.dot(plane.e2));
  if (hull.empty()) return -std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return -(c - hull[0]).norm();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    nearest = std::min(nearest, segment_distance(c, a, b));
    if (cross2(b - a, c - a) < 0.0) inside = false;
  }
  return inside ? nearest : -nearest;
}

}  // namespace landergait
