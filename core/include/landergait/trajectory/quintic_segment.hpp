#pragma once
// One quintic polynomial on [0, T], fixed by position, velocity and
// acceleration at both ends. The building block of QuinticSpline; templated
// on the scalar so it runs with double and with ceres::Jet.
// Equations: docs/trajectories.md.
#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait {

namespace trajectory_detail {

/// The plain value of a scalar: itself for arithmetic types, the value part
/// `.a` for ceres::Jet (found structurally, so no Ceres header is needed).
template <class S, std::enable_if_t<std::is_arithmetic<S>::value, int> = 0>
double primal(const S& x) {
  return static_cast<double>(x);
}
template <class S>
auto primal(const S& x) -> decltype(static_cast<double>(x.a)) {
  return static_cast<double>(x.a);
}

/// Falling factorial j (j-1) ... (j-d+1): the factor d^d/du^d u^j brings down.
constexpr double falling_factorial(int j, int d) {
  double f = 1.0;
  for (int i = 0; i < d; ++i) f *= static_cast<double>(j - i);
  return f;
}

/// d-th derivative of sum_j c_j x^j at x, by Horner's rule (no allocation).
template <class Scalar, class Coefficients>
Scalar polynomial_derivative(const Coefficients& c, const Scalar& x, int d) {
  Scalar value(0.0);
  for (int j = 5; j >= d; --j) value = value * x + c(j) * falling_factorial(j, d);
  return value;
}

/// The d-th physical derivative of a segment of duration h at its normalised
/// time u from its normalised coefficients c: q^(d)(u) / h^d, divided by h d times.
template <class Scalar, class Coefficients>
Scalar physical_derivative(const Coefficients& c, const Scalar& u, const Scalar& h, int d) {
  Scalar value = polynomial_derivative(c, u, d);
  for (int j = 0; j < d; ++j) value /= h;
  return value;
}

/// Round-off slack allowed when checking that a time lies in [begin, end].
inline double time_slack(double begin, double end) {
  const double scale = std::fmax(std::fmax(std::fabs(begin), std::fabs(end)), end - begin);
  return 8.0 * std::numeric_limits<double>::epsilon() * scale;
}

}  // namespace trajectory_detail

/// Position, velocity, acceleration and jerk of a 1-D trajectory at one time.
template <class Scalar>
struct QuinticState {
  Scalar position{0.0};
  Scalar velocity{0.0};
  Scalar acceleration{0.0};
  Scalar jerk{0.0};
};

/// Position, velocity and acceleration at one end of a segment.
template <class Scalar>
struct QuinticEndState {
  Scalar position{0.0};
  Scalar velocity{0.0};
  Scalar acceleration{0.0};
};

/// p(t) = sum_{j=0..5} c_j t^j on t in [0, T].
template <class Scalar>
class QuinticSegment {
 public:
  using Coefficients = Eigen::Matrix<Scalar, 6, 1>;

  /// The unique quintic with the given end states; throws InputError
  /// for a duration that is not finite and positive or a non-finite state.
  QuinticSegment(const Scalar& duration, const QuinticEndState<Scalar>& start,
                 const QuinticEndState<Scalar>& end)
      : duration_(duration) {
    check_duration(duration);
    check_finite(start, "start");
    check_finite(end, "end");
    const Scalar& T = duration;
    const Scalar T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const Scalar rise = end.position - start.position;
    const Scalar &v0 = start.velocity, &v1 = end.velocity;
    const Scalar &a0 = start.acceleration, &a1 = end.acceleration;
    coefficients_(0) = start.position;
    coefficients_(1) = v0;
    coefficients_(2) = a0 * 0.5;
    coefficients_(3) =
        (20.0 * rise - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
    coefficients_(4) =
        (-30.0 * rise + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T4);
    coefficients_(5) = (12.0 * rise - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T5);
  }

  /// A segment from its monomial coefficients c_0..c_5 (t in seconds from the segment start).
  static QuinticSegment from_coefficients(const Scalar& duration,
                                          const Coefficients& coefficients) {
    check_duration(duration);
    QuinticSegment segment;
    segment.duration_ = duration;
    segment.coefficients_ = coefficients;
    return segment;
  }

  const Scalar& duration() const { return duration_; }
  const Coefficients& coefficients() const { return coefficients_; }

  /// d^order p / dt^order at t in [0, T]; order 0..5 (higher orders are zero).
  /// Throws InputError for t outside [0, T] (beyond round-off).
  Scalar derivative(const Scalar& t, int order) const {
    check_time(t);
    if (order < 0) {
      throw InputError("QuinticSegment: derivative order " + std::to_string(order) +
                                  " is negative");
    }
    if (order > 5) return Scalar(0.0);
    return trajectory_detail::polynomial_derivative(coefficients_, t, order);
  }

  Scalar position(const Scalar& t) const { return derivative(t, 0); }
  Scalar velocity(const Scalar& t) const { return derivative(t, 1); }
  Scalar acceleration(const Scalar& t) const { return derivative(t, 2); }
  Scalar jerk(const Scalar& t) const { return derivative(t, 3); }

  QuinticState<Scalar> evaluate(const Scalar& t) const {
    check_time(t);
    QuinticState<Scalar> state;
    state.position = trajectory_detail::polynomial_derivative(coefficients_, t, 0);
    state.velocity = trajectory_detail::polynomial_derivative(coefficients_, t, 1);
    state.acceleration = trajectory_detail::polynomial_derivative(coefficients_, t, 2);
    state.jerk = trajectory_detail::polynomial_derivative(coefficients_, t, 3);
    return state;
  }

 private:
  QuinticSegment() = default;

  static void check_duration(const Scalar& duration) {
    const double T = trajectory_detail::primal(duration);
    if (!std::isfinite(T) || !(T > 0.0)) {
      throw InputError(
          "QuinticSegment: duration T = " + format_number(T) +
          " must be finite and positive");
    }
  }

  static void check_finite(const QuinticEndState<Scalar>& state, const char* which) {
    const double values[3] = {trajectory_detail::primal(state.position),
                              trajectory_detail::primal(state.velocity),
                              trajectory_detail::primal(state.acceleration)};
    const char* names[3] = {"position", "velocity", "acceleration"};
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(values[i])) {
        throw InputError(std::string("QuinticSegment: ") + which + " " + names[i] +
                                    " = " + format_number(values[i]) +
                                    " is not finite");
      }
    }
  }

  void check_time(const Scalar& t) const {
    const double time = trajectory_detail::primal(t);
    const double T = trajectory_detail::primal(duration_);
    const double slack = trajectory_detail::time_slack(0.0, T);
    if (!(time >= -slack && time <= T + slack)) {
      throw InputError("QuinticSegment: t = " + format_number(time) +
                              " lies outside [0, " + format_number(T) + "]");
    }
  }

  Scalar duration_{1.0};
  Coefficients coefficients_ = Coefficients::Zero();
};

extern template class QuinticSegment<double>;

}  // namespace landergait
