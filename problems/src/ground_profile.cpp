#include "landergait/problems/ground_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "landergait/common/input_error.hpp"

namespace landergait::problems {

Obstacle Obstacle::box(double x0, double x1, double height) {
  if (!(x1 > x0) || !(height > 0.0) || !std::isfinite(x0 + x1 + height))
    throw InputError("obstacle box: need finite x_start < x_end and a positive height, got [" + std::to_string(x0) + ", " +
                     std::to_string(x1) + "] x " + std::to_string(height) + " m");
  Obstacle o;
  o.x = {x0, x0, x1, x1};
  o.h = {0.0, height, height, 0.0};
  return o;
}

Obstacle Obstacle::profile(std::vector<double> x, std::vector<double> h) {
  if (x.size() != h.size() || x.size() < 2) throw InputError("obstacle profile: need at least 2 points (x, h) of equal count");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(h[i])) throw InputError("obstacle profile: point " + std::to_string(i) + " is not finite");
    if (i > 0 && !(x[i] > x[i - 1])) throw InputError("obstacle profile: x must increase strictly at point " + std::to_string(i));
  }
  Obstacle o;
  o.x = std::move(x);
  o.h = std::move(h);
  return o;
}

GroundProfile::GroundProfile(std::vector<Obstacle> obstacles) : obstacles_(std::move(obstacles)) {}

namespace {
// Height and slope of one obstacle at x (linear between points, 0 outside;
// at a vertical side the larger height).
void evaluate(const Obstacle& o, double x, double& h, double& dh) {
  h = 0.0;
  dh = 0.0;
  if (x < o.x.front() || x > o.x.back()) return;
  for (std::size_t i = 0; i + 1 < o.x.size(); ++i) {
    const double a = o.x[i], b = o.x[i + 1];
    if (x < a || x > b) continue;
    double hi, di;
    if (b == a) {
      hi = std::max(o.h[i], o.h[i + 1]);
      di = 0.0;
    } else {
      di = (o.h[i + 1] - o.h[i]) / (b - a);
      hi = o.h[i] + di * (x - a);
    }
    if (hi > h) {
      h = hi;
      dh = di;
    }
  }
}

// The highest of several pieces at x (0 if none is above the ground), and its slope.
template <class Pieces, class Evaluate>
std::pair<double, double> highest(const Pieces& pieces, double x, Evaluate evaluate_piece) {
  double best = 0.0, slope = 0.0;
  for (const auto& p : pieces) {
    double h, d;
    evaluate_piece(p, x, h, d);
    if (h > best) {
      best = h;
      slope = d;
    }
  }
  return {best, slope};
}
}  // namespace

double GroundProfile::height(double x) const { return highest(obstacles_, x, evaluate).first; }

double GroundProfile::slope(double x) const { return highest(obstacles_, x, evaluate).second; }

ClearanceEnvelope::ClearanceEnvelope(const GroundProfile& ground, double clearance)
    : edge_(clearance > 0.0 ? clearance : 1e-3) {
  const double extra = 0.1 * edge_;  // what convex-corner rounding may eat into
  const double lift = clearance + extra;
  for (const Obstacle& o : ground.obstacles()) {
    Piece p;
    p.x.push_back(o.x.front() - edge_);
    p.h.push_back(0.0);
    for (std::size_t i = 0; i < o.x.size(); ++i) {
      const double h = o.h[i] + lift;
      if (o.x[i] == p.x.back()) {  // a vertical side: the higher point
        p.h.back() = std::max(p.h.back(), h);
        continue;
      }
      p.x.push_back(o.x[i]);
      p.h.push_back(h);
    }
    p.x.push_back(o.x.back() + edge_);
    p.h.push_back(0.0);
    // Round each corner over +-w, w capped so that a convex corner (whose
    // parabola lies below it by |slope change| * w / 4) loses at most half
    // of `extra`, and so that neighbouring roundings never overlap.
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      const double s_in = i == 0 ? 0.0 : (p.h[i] - p.h[i - 1]) / (p.x[i] - p.x[i - 1]);
      const double s_out = i + 1 == p.x.size() ? 0.0 : (p.h[i + 1] - p.h[i]) / (p.x[i + 1] - p.x[i]);
      const double change = s_out - s_in;
      if (change == 0.0) continue;
      double w = 0.5 * edge_;
      if (i > 0) w = std::min(w, 0.5 * (p.x[i] - p.x[i - 1]));
      if (i + 1 < p.x.size()) w = std::min(w, 0.5 * (p.x[i + 1] - p.x[i]));
      w = std::min(w, 2.0 * extra / std::abs(change));
      p.corners.push_back({p.x[i], w, change});
    }
    pieces_.push_back(std::move(p));
  }
}

void ClearanceEnvelope::evaluate(const Piece& p, double x, double& h, double& dh) const {
  h = 0.0;
  dh = 0.0;
  const double reach = p.corners.empty() ? 0.0 : std::max(p.corners.front().half_width, p.corners.back().half_width);
  const double lo = p.x.front() - reach, hi = p.x.back() + reach;
  if (x <= lo || x >= hi) return;
  // Polyline (extended by 0 outside), then each corner's parabola correction:
  // for |x - c| < w add change * (x - c + w)^2 / (4 w) - change * max(x - c, 0),
  // which blends the two slopes with a continuous derivative.
  for (std::size_t i = 0; i + 1 < p.x.size(); ++i)
    if (x >= p.x[i] && x <= p.x[i + 1]) {
      const double s = (p.h[i + 1] - p.h[i]) / (p.x[i + 1] - p.x[i]);
      h = p.h[i] + s * (x - p.x[i]);
      dh = s;
      break;
    }
  for (const Corner& c : p.corners) {
    const double u = x - c.x;
    if (std::abs(u) >= c.half_width) continue;
    const double w = c.half_width, v = u + w;
    h += c.slope_change * (v * v / (4.0 * w) - std::max(u, 0.0));
    dh += c.slope_change * (v / (2.0 * w) - (u > 0.0 ? 1.0 : 0.0));
  }
}

double ClearanceEnvelope::height(double x) const {
  return highest(pieces_, x, [this](const Piece& p, double at, double& h, double& d) { evaluate(p, at, h, d); }).first;
}

double ClearanceEnvelope::slope(double x) const {
  return highest(pieces_, x, [this](const Piece& p, double at, double& h, double& d) { evaluate(p, at, h, d); }).second;
}

}  // namespace landergait::problems
