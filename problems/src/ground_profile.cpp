#include "landergait/problems/ground_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "landergait/input_error.hpp"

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
}  // namespace

double GroundProfile::height(double x) const {
  double best = 0.0;
  for (const auto& o : obstacles_) {
    double h, d;
    evaluate(o, x, h, d);
    best = std::max(best, h);
  }
  return best;
}

double GroundProfile::slope(double x) const {
  double best = 0.0, slope = 0.0;
  for (const auto& o : obstacles_) {
    double h, d;
    evaluate(o, x, h, d);
    if (h > best) {
      best = h;
      slope = d;
    }
  }
  return slope;
}

}  // namespace landergait::problems
