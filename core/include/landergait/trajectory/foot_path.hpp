#pragma once
// The swing foot's path in the step frame: three quintic splines (x forward
// along the ground, y lateral, z up; origin at the foot's start point; metres
// and seconds) sharing knot times, plus the paper's step (section 4).
// Definitions and the choice of forward positions: docs/trajectories.md.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "landergait/common/math_types.hpp"
#include "landergait/common/with_field.hpp"
#include "landergait/trajectory/quintic_spline.hpp"

namespace landergait {

/// One interior via point of a step, in the step frame. Not an aggregate:
/// `{t, x, z, y}` does not compile, so no axis order can be guessed wrong.
/// Build one by name, `FootViaPoint<double>::at(t).with_forward(x).with_height(z)`
/// (lateral 0 unless `.with_lateral(y)`), or set the fields by name.
template <class Scalar>
struct FootViaPoint {
  FootViaPoint() {}  // user-provided: keeps the type from being an aggregate

  static FootViaPoint at(const Scalar& t) { return detail::with_field(FootViaPoint(), &FootViaPoint::time, t); }
  FootViaPoint with_forward(const Scalar& x) const { return detail::with_field(*this, &FootViaPoint::forward, x); }
  FootViaPoint with_height(const Scalar& z) const { return detail::with_field(*this, &FootViaPoint::height, z); }
  FootViaPoint with_lateral(const Scalar& y) const { return detail::with_field(*this, &FootViaPoint::lateral, y); }

  Scalar time{0.0};     ///< s, strictly inside (0, duration)
  Scalar forward{0.0};  ///< m, x
  Scalar height{0.0};   ///< m, z
  Scalar lateral{0.0};  ///< m, y (fixed: not an optimisation parameter)
};

template <class Scalar>
struct FootState {
  Vec3T<Scalar> position = Vec3T<Scalar>::Zero();
  Vec3T<Scalar> velocity = Vec3T<Scalar>::Zero();
  Vec3T<Scalar> acceleration = Vec3T<Scalar>::Zero();
};

/// The path on `count` uniformly spaced times; column i is sample i.
template <class Scalar>
struct FootSamples {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> t;
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> position;
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> velocity;
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> acceleration;
};

/// Derivatives of the samples: row 3 i + axis (axis 0 = x, 1 = y, 2 = z),
/// column j = parameter j of FootPath::parameter_names().
template <class Scalar>
struct FootSampleJacobian {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> position;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> velocity;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> acceleration;
};

// ---- the paper's step (section 4) ------------------------------------------

inline constexpr double kPaperStepDuration = 100.0;  ///< s
inline constexpr double kPaperStepLength = 0.100;    ///< m, forward
inline constexpr int kPaperSampleCount = 400;        ///< samples the paper took along the path
inline constexpr std::array<double, 3> kPaperViaTimes{{20.0, 40.0, 80.0}};       ///< s
inline constexpr std::array<double, 3> kPaperViaHeights{{0.020, 0.050, 0.020}};  ///< m

/// Minimum-jerk progress s(u) = 10u^3 - 15u^4 + 6u^5 on u in [0, 1]: s(0) = 0,
/// s(1) = 1, zero velocity and acceleration at both ends.
template <class Scalar>
Scalar minimum_jerk_progress(const Scalar& u) {
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/// Piecewise-quintic foot path from 0 at t = 0 to end_position at t = duration,
/// through K interior via points, at rest (zero velocity and acceleration) at
/// both ends. K = 0 gives one quintic segment.
///
/// Optimisation parameters: theta = [t_1..t_K, x_1..x_K, z_1..z_K], names
/// "t1".."tK", "x1".."xK", "z1".."zK". Fixed: the start (origin, t = 0), the
/// end (end_position, t = duration), the lateral via values and the rest
/// conditions at both ends.
template <class Scalar>
class FootPath {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using ViaPoint = FootViaPoint<Scalar>;
  using Spline = QuinticSpline<Scalar>;

  /// Throws InputError naming the via point and value for a
  /// duration that is not finite and positive, a via time outside (0, duration)
  /// or not strictly increasing, or a non-finite coordinate.
  FootPath(const Scalar& duration, const Vec3T<Scalar>& end_position,
           const std::vector<ViaPoint>& interior_via_points)
      : duration_(duration),
        end_position_(end_position),
        via_points_(interior_via_points),
        axes_{{make_spline(duration, end_position, interior_via_points, 0),
               make_spline(duration, end_position, interior_via_points, 1),
               make_spline(duration, end_position, interior_via_points, 2)}} {}

  const Scalar& duration() const { return duration_; }
  const Vec3T<Scalar>& end_position() const { return end_position_; }
  const std::vector<ViaPoint>& via_points() const { return via_points_; }
  int via_point_count() const { return static_cast<int>(via_points_.size()); }
  /// Knot times 0, t_1, ..., t_K, duration.
  const std::vector<Scalar>& knot_times() const { return axes_[0].times(); }

  /// The spline of one axis: 0 = x forward, 1 = y lateral, 2 = z up.
  const Spline& axis(int index) const {
    if (index < 0 || index > 2) {
      throw InputError("FootPath: axis " + std::to_string(index) + " outside [0, 2]");
    }
    return axes_[static_cast<std::size_t>(index)];
  }
  const Spline& forward() const { return axes_[0]; }
  const Spline& lateral() const { return axes_[1]; }
  const Spline& height() const { return axes_[2]; }

  /// Replace the interior via points (their count may change).
  void set_via_points(const std::vector<ViaPoint>& interior_via_points) {
    std::array<Spline, 3> axes{{make_spline(duration_, end_position_, interior_via_points, 0),
                                make_spline(duration_, end_position_, interior_via_points, 1),
                                make_spline(duration_, end_position_, interior_via_points, 2)}};
    axes_ = std::move(axes);
    via_points_ = interior_via_points;
  }

  // ---- evaluation (no heap allocation) -----------------------------------------

  /// Throws InputError for t outside [0, duration].
  FootState<Scalar> evaluate(const Scalar& t) const {
    FootState<Scalar> state;
    for (int a = 0; a < 3; ++a) {
      const QuinticState<Scalar> s = axes_[static_cast<std::size_t>(a)].evaluate(t);
      state.position(a) = s.position;
      state.velocity(a) = s.velocity;
      state.acceleration(a) = s.acceleration;
    }
    return state;
  }

  Vec3T<Scalar> position(const Scalar& t) const { return evaluate(t).position; }

  /// `count` uniformly spaced samples on [0, duration], both ends included.
  FootSamples<Scalar> sample(int count = kPaperSampleCount) const {
    FootSamples<Scalar> samples;
    for (int a = 0; a < 3; ++a) {
      const SplineSamples<Scalar> s = axes_[static_cast<std::size_t>(a)].sample(count);
      if (a == 0) {
        samples.t = s.t;
        samples.position.resize(3, count);
        samples.velocity.resize(3, count);
        samples.acceleration.resize(3, count);
      }
      samples.position.row(a) = s.y.transpose();
      samples.velocity.row(a) = s.ydot.transpose();
      samples.acceleration.row(a) = s.yddot.transpose();
    }
    return samples;
  }

  // ---- optimisation parameters ---------------------------------------------------

  int parameter_count() const { return 3 * via_point_count(); }

  std::vector<std::string> parameter_names() const {
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(parameter_count()));
    for (const char* prefix : {"t", "x", "z"}) {
      for (int k = 1; k <= via_point_count(); ++k) names.push_back(prefix + std::to_string(k));
    }
    return names;
  }

  Vector parameters() const {
    const int K = via_point_count();
    Vector theta(parameter_count());
    for (int k = 0; k < K; ++k) {
      const ViaPoint& p = via_points_[static_cast<std::size_t>(k)];
      theta(k) = p.time;
      theta(K + k) = p.forward;
      theta(2 * K + k) = p.height;
    }
    return theta;
  }

  /// Same checks as the constructor; the lateral via values are kept.
  void set_parameters(const Vector& theta) {
    if (theta.size() != parameter_count()) {
      throw InputError("FootPath: parameter vector has " + std::to_string(theta.size()) +
                                  " entries, expected " + std::to_string(parameter_count()));
    }
    const int K = via_point_count();
    std::vector<ViaPoint> points = via_points_;
    for (int k = 0; k < K; ++k) {
      ViaPoint& p = points[static_cast<std::size_t>(k)];
      p.time = theta(k);
      p.forward = theta(K + k);
      p.height = theta(2 * K + k);
    }
    set_via_points(points);
  }

  /// Exact derivatives of sample(count) with respect to parameters().
  FootSampleJacobian<Scalar> sample_jacobian(int count = kPaperSampleCount) const {
    if (count < 2) {
      throw InputError("FootPath: sample count " + std::to_string(count) +
                                  " must be at least 2 (both ends are sampled)");
    }
    const int K = via_point_count();
    FootSampleJacobian<Scalar> jacobian;
    jacobian.position = Matrix::Zero(3 * count, parameter_count());
    jacobian.velocity = Matrix::Zero(3 * count, parameter_count());
    jacobian.acceleration = Matrix::Zero(3 * count, parameter_count());
    if (K == 0) return jacobian;
    for (int a = 0; a < 3; ++a) {
      // Spline columns: [t_1..t_K, v_1..v_K]. Times are shared by all axes; the
      // lateral values are fixed, so their columns are dropped.
      const SplineSampleJacobian<Scalar> s =
          axes_[static_cast<std::size_t>(a)].sample_jacobian(count);
      const int value_column = (a == 0) ? K : (a == 2 ? 2 * K : -1);
      for (int i = 0; i < count; ++i) {
        const int row = 3 * i + a;
        jacobian.position.row(row).head(K) = s.dy.row(i).head(K);
        jacobian.velocity.row(row).head(K) = s.dydot.row(i).head(K);
        jacobian.acceleration.row(row).head(K) = s.dyddot.row(i).head(K);
        if (value_column >= 0) {
          jacobian.position.row(row).segment(value_column, K) = s.dy.row(i).tail(K);
          jacobian.velocity.row(row).segment(value_column, K) = s.dydot.row(i).tail(K);
          jacobian.acceleration.row(row).segment(value_column, K) = s.dyddot.row(i).tail(K);
        }
      }
    }
    return jacobian;
  }

 private:
  static Spline make_spline(const Scalar& duration, const Vec3T<Scalar>& end_position,
                            const std::vector<ViaPoint>& points, int axis) {
    if (axis == 0) check_inputs(duration, end_position, points);  // once per path
    std::vector<Scalar> times, values;
    times.reserve(points.size() + 2);
    values.reserve(points.size() + 2);
    times.push_back(Scalar(0.0));
    values.push_back(Scalar(0.0));
    for (const ViaPoint& p : points) {
      times.push_back(p.time);
      values.push_back(axis == 0 ? p.forward : (axis == 1 ? p.lateral : p.height));
    }
    times.push_back(duration);
    values.push_back(end_position(axis));
    return Spline(std::move(times), std::move(values));  // rest at both ends
  }

  static void check_inputs(const Scalar& duration, const Vec3T<Scalar>& end_position,
                           const std::vector<ViaPoint>& points) {
    using trajectory_detail::primal;
    const double T = primal(duration);
    if (!std::isfinite(T) || !(T > 0.0)) {
      throw InputError("FootPath: duration T = " + format_number(T) +
                                  " must be finite and positive");
    }
    const char* axis_names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const double value = primal(end_position(a));
      if (!std::isfinite(value)) {
        throw InputError(std::string("FootPath: end position ") + axis_names[a] + " = " +
                                    format_number(value) + " is not finite");
      }
    }
    double previous_time = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string name = "FootPath: via point " + std::to_string(k + 1);
      const ViaPoint& p = points[k];
      const double t = primal(p.time);
      if (!std::isfinite(t)) {
        throw InputError(name + " time = " + format_number(t) + " is not finite");
      }
      if (!(t > 0.0 && t < T)) {
        throw InputError(name + " time = " + format_number(t) + " lies outside (0, " +
                                    format_number(T) + ")");
      }
      if (k > 0 && !(t > previous_time)) {
        throw InputError(name + " time = " + format_number(t) +
                                    " is not greater than via point " + std::to_string(k) +
                                    " time = " + format_number(previous_time) +
                                    " (times must be strictly increasing)");
      }
      previous_time = t;
      const double coordinates[3] = {primal(p.forward), primal(p.lateral), primal(p.height)};
      const char* coordinate_names[3] = {"forward x", "lateral y", "height z"};
      for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(coordinates[c])) {
          throw InputError(name + " " + coordinate_names[c] + " = " +
                                      format_number(coordinates[c]) + " is not finite");
        }
      }
    }
  }

  Scalar duration_;
  Vec3T<Scalar> end_position_;
  std::vector<ViaPoint> via_points_;
  std::array<Spline, 3> axes_;
};

extern template class FootPath<double>;

/// The paper's interior via points for a step of the given duration: the
/// paper's times scaled by duration / 100 s, heights 20, 50, 20 mm, forward
/// positions x_k = L s(t_k / T) with the minimum-jerk progress s (the paper does
/// not state them; see docs/trajectories.md).
template <class Scalar>
std::vector<FootViaPoint<Scalar>> paper_swing_via_points(const Scalar& duration) {
  std::vector<FootViaPoint<Scalar>> points;
  for (std::size_t k = 0; k < kPaperViaTimes.size(); ++k) {
    const double u = kPaperViaTimes[k] / kPaperStepDuration;
    points.push_back(FootViaPoint<Scalar>::at(kPaperViaTimes[k] * (duration / kPaperStepDuration))  // exact for the paper's 100 s
                         .with_forward(Scalar(kPaperStepLength * minimum_jerk_progress(u)))
                         .with_height(Scalar(kPaperViaHeights[k])));
  }
  return points;
}

/// The paper's step: 100 s, 0.100 m forward, heights 0, 20, 50, 20, 0 mm
/// at 0, 20, 40, 80, 100 s, at rest at both ends (sample it with 400 points).
FootPath<double> paper_swing_step();

/// The paper's step with its times scaled to `duration` (s), where inertia matters.
FootPath<double> fast_paper_swing_step(double duration = 2.0);

}  // namespace landergait
