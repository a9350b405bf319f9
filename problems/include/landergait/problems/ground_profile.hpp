#pragma once
// The ground under a swing step in the step frame: height h(x) above the
// start level as a function of the forward coordinate, zero outside the
// obstacles. Obstacles are boxes or piecewise-linear point lists.
#include <string>
#include <vector>

namespace landergait::problems {

struct Obstacle {
  /// (x, h) points, x strictly increasing, linear in between, 0 outside.
  /// A box [x0, x1] x [0, H] is stored as its four corners with vertical
  /// sides of zero width (a step: the larger height wins at x0 and x1).
  std::vector<double> x, h;
  static Obstacle box(double x_start, double x_end, double height);
  static Obstacle profile(std::vector<double> x, std::vector<double> h);
};

class GroundProfile {
 public:
  GroundProfile() = default;
  explicit GroundProfile(std::vector<Obstacle> obstacles);
  /// Height (m) at forward position x (m), and its slope dh/dx.
  double height(double x) const;
  double slope(double x) const;
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  bool empty() const { return obstacles_.empty(); }

 private:
  std::vector<Obstacle> obstacles_;
};

}  // namespace landergait::problems
