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

/// The height the foot must keep above the start level: each obstacle's
/// profile lifted by the clearance (plus a tenth of the edge width),
/// its sides ramped down to the ground over one edge width outside the
/// obstacle, and every corner rounded by a parabola, so the constraint
/// z - envelope(x) and its slope are continuous in x (C1; only where two
/// obstacles' envelopes cross is it merely continuous). The edge width is the
/// clearance (1 mm if the clearance is 0). Guarantee: wherever the ground
/// profile is above 0, envelope >= profile + clearance (rounding a convex
/// corner lowers it by at most half the extra tenth, because each corner's
/// rounding half-width is capped at 2 * extra / |slope change|). docs/swing-problem.md.
class ClearanceEnvelope {
 public:
  ClearanceEnvelope() = default;
  ClearanceEnvelope(const GroundProfile& ground, double clearance);
  /// Required height (m) at forward position x (m), and its slope.
  double height(double x) const;
  double slope(double x) const;
  double edge_width() const { return edge_; }

 private:
  struct Corner {
    double x, half_width, slope_change;
  };
  struct Piece {  ///< one obstacle's lifted polyline and its rounded corners
    std::vector<double> x, h;
    std::vector<Corner> corners;
  };
  void evaluate(const Piece& p, double x, double& h, double& dh) const;
  std::vector<Piece> pieces_;
  double edge_ = 0.0;
};

}  // namespace landergait::problems
