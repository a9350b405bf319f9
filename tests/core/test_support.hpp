#pragma once
// Shared fixtures for the core tests: the reference lander and a smooth,
// analytic foot trajectory (so tests do not depend on the spline code).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "landergait/model/lander_io.hpp"
#include "landergait/model/leg.hpp"

namespace landergait::test {

inline const LanderModel& reference_lander() {
  static const LanderModel m = default_lander();
  return m;
}

/// Forward direction of the body (+x) and world up, in leg i's O0.
inline Vec3 forward_in_leg(const LanderModel& m, int i) {
  return m.legs[static_cast<std::size_t>(i)].mount_rotation.transpose() * Vec3::UnitX();
}
inline Vec3 up_in_leg(const LanderModel& m, int i) {
  return m.legs[static_cast<std::size_t>(i)].mount_rotation.transpose() * Vec3::UnitZ();
}

/// A rest-to-rest step: forward by `length` along a minimum-jerk profile,
/// lifted by `height` along sin^2, with a lateral wiggle so all three foot
/// coordinates move. Exact derivatives.
struct AnalyticStep {
  Vec3 start, forward, up, lateral;
  double length = 0.1, height = 0.05, wiggle = 0.01, duration = 1.0;

  AnalyticStep(const LanderModel& m, int leg, double length_, double height_, double duration_)
      : start(m.legs[static_cast<std::size_t>(leg)].home_foot), forward(forward_in_leg(m, leg)),
        up(up_in_leg(m, leg)), lateral(up.cross(forward)), length(length_), height(height_), duration(duration_) {}

  FootSample<double> at(double t) const {
    const double T = duration, u = t / T;
    const double s = u * u * u * (10 - 15 * u + 6 * u * u);
    const double ds = 30 * u * u * (1 - u) * (1 - u) / T;
    const double dds = 60 * u * (1 - u) * (1 - 2 * u) / (T * T);
    const double w = M_PI / T;
    const double h = std::pow(std::sin(w * t), 2), dh = w * std::sin(2 * w * t), ddh = 2 * w * w * std::cos(2 * w * t);
    const double q = std::sin(2 * w * t), dq = 2 * w * std::cos(2 * w * t), ddq = -4 * w * w * q;
    FootSample<double> f;
    f.time = t;
    f.position = start + length * s * forward + height * h * up + wiggle * q * lateral;
    f.velocity = length * ds * forward + height * dh * up + wiggle * dq * lateral;
    f.acceleration = length * dds * forward + height * ddh * up + wiggle * ddq * lateral;
    return f;
  }
};

/// The text of the reference lander's default gait (data/gaits/crawl.yaml).
inline std::string default_gait_text() {
  std::ifstream in(std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace landergait::test
