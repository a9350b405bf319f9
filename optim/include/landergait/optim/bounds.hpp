#pragma once
// Lower/upper bound pair shared by variable components and constraint rows.

#include <limits>

namespace landergait::optim {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Bounds {
  double lower = -kInfinity;
  double upper = kInfinity;

  static Bounds free() { return {}; }
  static Bounds equal_to(double value) { return {value, value}; }
  static Bounds at_least(double value) { return {value, kInfinity}; }
  static Bounds at_most(double value) { return {-kInfinity, value}; }
  static Bounds between(double lower, double upper) { return {lower, upper}; }

  bool is_equality() const { return lower == upper; }
  bool is_finite() const { return lower > -kInfinity && upper < kInfinity; }
};

}  // namespace landergait::optim
