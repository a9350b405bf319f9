#include "landergait/support_polygon.hpp"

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

/// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

double static_stability_margin(const std::vector<Vec3>& feet, const Vec3& com, const Vec3& gravity) {
  // Coordinates in the plane normal to gravity: projection along gravity.
  const Vec3 down = gravity.normalized();
  const Vec3 e1 = down.unitOrthogonal(), e2 = down.cross(e1);
  auto flat = [&](const Vec3& p) { return Vec2(p.dot(e1), p.dot(e2)); };
  std::vector<Vec2> pts;
  for (const Vec3& f : feet) pts.push_back(flat(f));
  const std::vector<Vec2> hull = convex_hull(pts);
  const Vec2 c = flat(com);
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
