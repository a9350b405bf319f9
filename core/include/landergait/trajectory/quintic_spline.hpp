#pragma once
// A C4 piecewise-quintic interpolating spline through via points (t_k, y_k),
// k = 0..n, with given velocity and acceleration at both ends, and the exact
// derivatives of its samples with respect to the via times and values (the
// optimisation parameters). Templated on the scalar (double, ceres::Jet).
// Equations, parameter order and derivative formulas: docs/trajectories.md.
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "landergait/common/lu_solve.hpp"
#include "landergait/trajectory/quintic_segment.hpp"

namespace landergait {

/// The spline's system A a = b (below): factorised once per change of times,
/// solved per change of values. A plain or Jet scalar runs Eigen's LU on it;
/// on a recorded pass (autodiff::Taped) the overloads below make the solve
/// one tape node instead of the recorded elimination, found by
/// argument-dependent lookup.
template <class Matrix> void factorise_spline_system(const Matrix& A, Eigen::PartialPivLU<Matrix>& lu) { lu.compute(A); }
template <class Matrix, class Rhs>
typename Rhs::PlainObject solve_spline_system(const Matrix& /*A*/, const Eigen::PartialPivLU<Matrix>& lu, const Rhs& b) {
  return lu_solve(lu, b);  // not lu.solve: see lu_solve.hpp
}

/// Position, velocity, acceleration and jerk at t of one quintic segment on
/// [t_begin, t_end] with normalised coefficients a (q(u) = sum_j a_j u^j,
/// u = (t - t_begin) / h, h = t_end - t_begin): the d-th physical derivative
/// is q^(d)(u) / h^d, divided by h d times (as segment_derivative does).
template <class S, class Column>
QuinticState<S> quintic_column_state(const Column& coefficients, const S& t_begin, const S& t_end, const S& t) {
  const S h = t_end - t_begin;
  const S u = (t - t_begin) / h;
  QuinticState<S> state;
  state.position = trajectory_detail::physical_derivative(coefficients, u, h, 0);
  state.velocity = trajectory_detail::physical_derivative(coefficients, u, h, 1);
  state.acceleration = trajectory_detail::physical_derivative(coefficients, u, h, 2);
  state.jerk = trajectory_detail::physical_derivative(coefficients, u, h, 3);
  return state;
}
/// The same for column k of a spline's coefficients. A plain or Jet scalar
/// evaluates it so; on a recorded pass (autodiff::Taped) the overload below
/// makes it one tape node, found by argument-dependent lookup.
template <class S>
QuinticState<S> quintic_segment_state(const Eigen::Matrix<S, 6, Eigen::Dynamic>& coefficients, int k, const S& t_begin,
                                      const S& t_end, const S& t) {
  return quintic_column_state(coefficients.col(k), t_begin, t_end, t);
}

namespace autodiff {
struct Taped;
/// One segment's state at t as a tape node (core/src/trajectory/spline_sample_node.cpp):
/// the template above on the values, its hand-written reverse. A swing
/// sample's foot is three of these instead of ~170 recorded statements.
QuinticState<Taped> quintic_segment_state(const Eigen::Matrix<Taped, 6, Eigen::Dynamic>& coefficients, int k,
                                          const Taped& t_begin, const Taped& t_end, const Taped& t);
using SplineMatrix = Eigen::Matrix<Taped, Eigen::Dynamic, Eigen::Dynamic>;
using SplineVector = Eigen::Matrix<Taped, Eigen::Dynamic, 1>;
/// Nothing: the solve's node factorises A's values (core/src/trajectory/spline_system_node.cpp).
void factorise_spline_system(const SplineMatrix& A, Eigen::PartialPivLU<SplineMatrix>& lu);
/// a = A^-1 b as one tape node (autodiff/dense_solve_node.hpp): the double
/// path's LU on the values, the implicit-function theorem in reverse.
SplineVector solve_spline_system(const SplineMatrix& A, const Eigen::PartialPivLU<SplineMatrix>& lu, const SplineVector& b);
/// The same for each column of B.
SplineMatrix solve_spline_system(const SplineMatrix& A, const Eigen::PartialPivLU<SplineMatrix>& lu, const SplineMatrix& B);
}  // namespace autodiff

/// Velocity and acceleration imposed at the two ends (zero: start and stop at rest).
template <class Scalar>
struct SplineEndConditions {
  Scalar start_velocity{0.0};
  Scalar start_acceleration{0.0};
  Scalar end_velocity{0.0};
  Scalar end_acceleration{0.0};
};

/// The spline on `count` uniformly spaced times that include both ends.
template <class Scalar>
struct SplineSamples {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> t;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> y;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> ydot;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> yddot;
};

/// Derivatives of the samples: row i = sample i, column j = parameter j.
template <class Scalar>
struct SplineSampleJacobian {
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> dy;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> dydot;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> dyddot;
};

/// Piecewise quintic through (t_k, y_k), k = 0..n, n >= 1 segments.
///
/// Segment k is stored in normalised time u = (t - t_k) / h_k in [0, 1],
/// h_k = t_{k+1} - t_k, as q_k(u) = sum_j a_{k,j} u^j: the 6n x 6n system is
/// then well scaled whatever the durations. The system matrix depends on the
/// durations only, so it is factorised once per change of times; a change of
/// values is one back-substitution.
///
/// Optimisation parameters (the flat vector): the interior via times, then
/// the interior via values,
///   theta = [t_1 .. t_{n-1}, y_1 .. y_{n-1}],  names "t1".."t{n-1}", "y1".."y{n-1}".
/// Fixed: the end times t_0, t_n, the end values y_0, y_n and the end
/// velocities and accelerations. sample_jacobian_wrt_knots() gives the
/// derivatives with respect to all of t_0..t_n, y_0..y_n for callers that
/// free the ends (e.g. the step duration).
template <class Scalar>
class QuinticSpline {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Samples = SplineSamples<Scalar>;
  using SampleJacobian = SplineSampleJacobian<Scalar>;
  using EndConditions = SplineEndConditions<Scalar>;

  /// Throws InputError (naming the index and value) for fewer than
  /// two points, mismatched sizes, non-finite entries or times that are not
  /// strictly increasing.
  QuinticSpline(std::vector<Scalar> times, std::vector<Scalar> values,
                const EndConditions& end_conditions = EndConditions())
      : times_(std::move(times)), values_(std::move(values)), end_conditions_(end_conditions) {
    check_times(times_);
    check_values(values_, times_.size());
    check_end_conditions(end_conditions_);
    factorise();
    solve();
  }

  // ---- the via points --------------------------------------------------------

  int segment_count() const { return static_cast<int>(times_.size()) - 1; }
  const std::vector<Scalar>& times() const { return times_; }
  const std::vector<Scalar>& values() const { return values_; }
  const EndConditions& end_conditions() const { return end_conditions_; }
  const Scalar& start_time() const { return times_.front(); }
  const Scalar& end_time() const { return times_.back(); }

  /// New via values, same times: one back-substitution with the kept factorisation.
  void set_values(const std::vector<Scalar>& values) {
    check_values(values, times_.size());
    values_ = values;
    solve();
  }

  /// New via times (same count): rebuilds and refactorises the system.
  void set_times(const std::vector<Scalar>& times) {
    check_times(times);
    if (times.size() != times_.size()) {
      throw InputError("QuinticSpline: set_times got " + std::to_string(times.size()) +
                                  " times for " + std::to_string(times_.size()) + " via points");
    }
    times_ = times;
    factorise();
    solve();
  }

  /// New times and values; the count may change.
  void set_via_points(const std::vector<Scalar>& times, const std::vector<Scalar>& values) {
    check_times(times);
    check_values(values, times.size());
    times_ = times;
    values_ = values;
    factorise();
    solve();
  }

  void set_end_conditions(const EndConditions& end_conditions) {
    check_end_conditions(end_conditions);
    end_conditions_ = end_conditions;
    solve();
  }

  // ---- evaluation (no heap allocation) -----------------------------------------

  /// Index k of the segment [t_k, t_{k+1}) holding t (the last segment holds t_n).
  /// Throws InputError for t outside [t_0, t_n] (beyond round-off).
  int segment_index(const Scalar& t) const {
    check_time(t);
    const double time = trajectory_detail::primal(t);
    // First interior knot strictly greater than t; knots equal to t start the next segment.
    const auto first_interior = times_.begin() + 1;
    const auto last_interior = times_.end() - 1;
    const auto it = std::upper_bound(
        first_interior, last_interior, time,
        [](double value, const Scalar& knot) { return value < trajectory_detail::primal(knot); });
    return static_cast<int>(it - first_interior);
  }

  /// d^order y / dt^order at t; order >= 0 (zero beyond 5).
  Scalar derivative(const Scalar& t, int order) const {
    if (order < 0) {
      throw InputError("QuinticSpline: derivative order " + std::to_string(order) +
                                  " is negative");
    }
    const int k = segment_index(t);
    if (order > 5) return Scalar(0.0);
    return segment_derivative(k, t, order);
  }

  Scalar position(const Scalar& t) const { return derivative(t, 0); }
  Scalar velocity(const Scalar& t) const { return derivative(t, 1); }
  Scalar acceleration(const Scalar& t) const { return derivative(t, 2); }
  Scalar jerk(const Scalar& t) const { return derivative(t, 3); }

  QuinticState<Scalar> evaluate(const Scalar& t) const {
    const int k = segment_index(t);
    const auto ku = static_cast<std::size_t>(k);
    return quintic_segment_state(coefficients_, k, times_[ku], times_[ku + 1], t);  // for Taped, ADL finds the node
  }

  /// Segment k as a QuinticSegment in local time t - t_k (monomial coefficients
  /// c_j = a_{k,j} / h_k^j); used to inspect one-sided limits at the knots.
  QuinticSegment<Scalar> segment(int k) const {
    check_segment(k);
    const Scalar h = duration(k);
    typename QuinticSegment<Scalar>::Coefficients c;
    Scalar inverse_power(1.0);
    for (int j = 0; j < 6; ++j) {
      c(j) = coefficients_(j, k) * inverse_power;
      inverse_power = inverse_power / h;
    }
    return QuinticSegment<Scalar>::from_coefficients(h, c);
  }

  /// Normalised coefficients: column k = a_{k,0..5} of q_k(u).
  const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& normalised_coefficients() const {
    return coefficients_;
  }

  // ---- sampling ---------------------------------------------------------------

  /// `count` uniformly spaced times on [t_0, t_n], both ends included exactly.
  Vector sample_times(int count) const {
    check_sample_count(count);
    Vector t(count);
    const Scalar span = end_time() - start_time();
    for (int i = 0; i < count; ++i) t(i) = start_time() + span * sample_fraction(i, count);
    t(count - 1) = end_time();  // exact, free of round-off
    return t;
  }

  Samples sample(int count) const {
    Samples samples;
    samples.t = sample_times(count);
    samples.y.resize(count);
    samples.ydot.resize(count);
    samples.yddot.resize(count);
    for (int i = 0; i < count; ++i) {
      const int k = segment_index(samples.t(i));
      samples.y(i) = segment_derivative(k, samples.t(i), 0);
      samples.ydot(i) = segment_derivative(k, samples.t(i), 1);
      samples.yddot(i) = segment_derivative(k, samples.t(i), 2);
    }
    return samples;
  }

  // ---- optimisation parameters ---------------------------------------------------

  /// 2 (n - 1): the interior times, then the interior values.
  int parameter_count() const { return 2 * (segment_count() - 1); }

  std::vector<std::string> parameter_names() const {
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(parameter_count()));
    for (int k = 1; k < segment_count(); ++k) names.push_back("t" + std::to_string(k));
    for (int k = 1; k < segment_count(); ++k) names.push_back("y" + std::to_string(k));
    return names;
  }

  Vector parameters() const {
    const int interior = segment_count() - 1;
    Vector theta(parameter_count());
    for (int k = 1; k <= interior; ++k) {
      theta(k - 1) = times_[static_cast<std::size_t>(k)];
      theta(interior + k - 1) = values_[static_cast<std::size_t>(k)];
    }
    return theta;
  }

  /// Throws InputError for a wrong size, a non-finite entry, an
  /// interior time outside (t_0, t_n) or interior times not strictly increasing.
  void set_parameters(const Vector& theta) {
    if (theta.size() != parameter_count()) {
      throw InputError("QuinticSpline: parameter vector has " +
                                  std::to_string(theta.size()) + " entries, expected " +
                                  std::to_string(parameter_count()));
    }
    const int interior = segment_count() - 1;
    std::vector<Scalar> times = times_;
    std::vector<Scalar> values = values_;
    for (int k = 1; k <= interior; ++k) {
      times[static_cast<std::size_t>(k)] = theta(k - 1);
      values[static_cast<std::size_t>(k)] = theta(interior + k - 1);
    }
    check_interior_times_in_range(times);
    set_via_points(times, values);
  }

  /// Exact derivatives of sample(count) with respect to parameters(); columns
  /// follow parameter_names(). The sample times do not move (t_0, t_n fixed).
  SampleJacobian sample_jacobian(int count) const {
    const SampleJacobian all = sample_jacobian_wrt_knots(count);
    const int n = segment_count();
    const int interior = n - 1;
    SampleJacobian selected;
    selected.dy.resize(count, parameter_count());
    selected.dydot.resize(count, parameter_count());
    selected.dyddot.resize(count, parameter_count());
    // Knot columns: t_0..t_n at 0..n, y_0..y_n at n+1..2n+1.
    if (interior > 0) {
      selected.dy << all.dy.middleCols(1, interior), all.dy.middleCols(n + 2, interior);
      selected.dydot << all.dydot.middleCols(1, interior), all.dydot.middleCols(n + 2, interior);
      selected.dyddot << all.dyddot.middleCols(1, interior), all.dyddot.middleCols(n + 2, interior);
    }
    return selected;
  }

  /// Exact derivatives of sample(count) with respect to every knot: columns
  /// [t_0 .. t_n, y_0 .. y_n]. Moving t_0 or t_n also moves the sample times
  /// t_i = t_0 + (t_n - t_0) i / (count - 1); that dependence is included.
  SampleJacobian sample_jacobian_wrt_knots(int count) const {
    check_sample_count(count);
    const int n = segment_count();
    const int knots = n + 1;
    const int columns = 2 * knots;
    const Matrix coefficient_derivatives = coefficient_jacobian_wrt_knots();

    SampleJacobian jacobian;
    jacobian.dy = Matrix::Zero(count, columns);
    jacobian.dydot = Matrix::Zero(count, columns);
    jacobian.dyddot = Matrix::Zero(count, columns);
    const Vector t = sample_times(count);
    for (int i = 0; i < count; ++i) {
      const int k = segment_index(t(i));
      const Scalar h = duration(k);
      const Scalar u = (t(i) - times_[static_cast<std::size_t>(k)]) / h;
      // Physical derivatives 0..3 at the sample (order 3 enters the explicit term of order 2).
      Scalar physical[4];
      for (int d = 0; d < 4; ++d) physical[d] = segment_derivative(k, t(i), d);
      const double fraction = sample_fraction(i, count);
      for (int column = 0; column < columns; ++column) {
        // How the sample time, the segment start and the segment duration move.
        double d_sample_time = 0.0, d_segment_start = 0.0, d_duration = 0.0;
        if (column < knots) {
          const int j = column;
          if (j == 0) d_sample_time += 1.0 - fraction;
          if (j == n) d_sample_time += fraction;
          if (j == k) d_segment_start = 1.0;
          if (j == k + 1) d_duration += 1.0;
          if (j == k) d_duration -= 1.0;
        }
        const Scalar d_u = (d_sample_time - d_segment_start - u * d_duration) / h;
        Scalar inverse_h_power(1.0);  // h^-d
        for (int d = 0; d < 3; ++d) {
          // Implicit part: the coefficients move, h^-d beta_d(u) . da_k.
          Scalar implicit(0.0);
          Scalar u_power(1.0);
          for (int j = d; j < 6; ++j) {
            implicit += trajectory_detail::falling_factorial(j, d) * u_power *
                        coefficient_derivatives(6 * k + j, column);
            u_power *= u;
          }
          implicit *= inverse_h_power;
          // Explicit part: the basis h^-d beta_d(u) moves with h and u.
          const Scalar explicit_part =
              -(static_cast<double>(d) * d_duration / h) * physical[d] + h * physical[d + 1] * d_u;
          const Scalar total = implicit + explicit_part;
          if (d == 0) jacobian.dy(i, column) = total;
          if (d == 1) jacobian.dydot(i, column) = total;
          if (d == 2) jacobian.dyddot(i, column) = total;
          inverse_h_power /= h;
        }
      }
    }
    return jacobian;
  }

  /// da/d(knot) for every knot, columns [t_0..t_n, y_0..y_n], rows 6k + j:
  /// implicit differentiation of A(h) a = b(y, h):
  ///   da/dt_j = A^{-1} (db/dt_j - dA/dt_j a),   da/dy_j = A^{-1} db/dy_j.
  Matrix coefficient_jacobian_wrt_knots() const {
    const int n = segment_count();
    const int size = 6 * n;
    const int knots = n + 1;
    Matrix rhs = Matrix::Zero(size, 2 * knots);
    const Vector a = flat_coefficients();
    for (int j = 0; j < knots; ++j) {
      // h_{j-1} = t_j - t_{j-1} grows with t_j, h_j = t_{j+1} - t_j shrinks.
      if (j >= 1) rhs.col(j) += duration_derivative_of_residual(j - 1, a);
      if (j <= n - 1) rhs.col(j) -= duration_derivative_of_residual(j, a);
    }
    for (int j = 0; j < knots; ++j) {
      if (j >= 1) rhs(end_value_row(j - 1), knots + j) = Scalar(1.0);
      if (j <= n - 1) rhs(start_value_row(j), knots + j) = Scalar(1.0);
    }
    return solve_spline_system(system_, lu_, rhs);
  }

 private:
  // Row layout of the 6n x 6n system (unknowns a_{k,j} at 6k + j):
  //   2k, 2k+1            : q_k(0) = y_k, q_k(1) = y_{k+1}                 (2n rows)
  //   2n + 4(m-1) + d - 1 : C^d continuity at interior knot m, d = 1..4    (4(n-1) rows)
  //   6n-4 .. 6n-1        : q_0'(0) = h_0 v_0, q_0''(0) = h_0^2 a_0,
  //                         q_{n-1}'(1) = h_{n-1} v_n, q_{n-1}''(1) = h_{n-1}^2 a_n
  int start_value_row(int k) const { return 2 * k; }
  int end_value_row(int k) const { return 2 * k + 1; }
  int continuity_row(int m, int d) const { return 2 * segment_count() + 4 * (m - 1) + d - 1; }
  int boundary_row(int which) const { return 6 * segment_count() - 4 + which; }

  Scalar duration(int k) const {
    return times_[static_cast<std::size_t>(k + 1)] - times_[static_cast<std::size_t>(k)];
  }

  // Continuity rows are the physical condition h_L^-d q_L^(d)(1) = h_R^-d q_R^(d)(0)
  // multiplied by w^d, w = 2 h_L h_R / (h_L + h_R): entries (w/h_L)^d, (w/h_R)^d lie in (0, 2^d).
  static Scalar left_ratio(const Scalar& h_left, const Scalar& h_right) {
    return 2.0 * h_right / (h_left + h_right);
  }
  static Scalar right_ratio(const Scalar& h_left, const Scalar& h_right) {
    return 2.0 * h_left / (h_left + h_right);
  }

  void factorise() {
    const int n = segment_count();
    const int size = 6 * n;
    Matrix A = Matrix::Zero(size, size);
    for (int k = 0; k < n; ++k) {
      A(start_value_row(k), 6 * k) = Scalar(1.0);
      for (int j = 0; j < 6; ++j) A(end_value_row(k), 6 * k + j) = Scalar(1.0);
    }
    for (int m = 1; m < n; ++m) {
      const Scalar h_left = duration(m - 1), h_right = duration(m);
      const Scalar rho_left = left_ratio(h_left, h_right);
      const Scalar rho_right = right_ratio(h_left, h_right);
      Scalar rho_left_power = rho_left, rho_right_power = rho_right;
      for (int d = 1; d <= 4; ++d) {
        const int row = continuity_row(m, d);
        for (int j = d; j < 6; ++j) {
          A(row, 6 * (m - 1) + j) = rho_left_power * trajectory_detail::falling_factorial(j, d);
        }
        A(row, 6 * m + d) = -rho_right_power * trajectory_detail::falling_factorial(d, d);
        rho_left_power *= rho_left;
        rho_right_power *= rho_right;
      }
    }
    A(boundary_row(0), 1) = Scalar(1.0);
    A(boundary_row(1), 2) = Scalar(2.0);
    for (int j = 1; j < 6; ++j) {
      A(boundary_row(2), 6 * (n - 1) + j) = Scalar(trajectory_detail::falling_factorial(j, 1));
      if (j >= 2) {
        A(boundary_row(3), 6 * (n - 1) + j) = Scalar(trajectory_detail::falling_factorial(j, 2));
      }
    }
    factorise_spline_system(A, lu_);
    system_ = std::move(A);
  }

  Vector right_hand_side() const {
    const int n = segment_count();
    Vector b = Vector::Zero(6 * n);
    for (int k = 0; k < n; ++k) {
      b(start_value_row(k)) = values_[static_cast<std::size_t>(k)];
      b(end_value_row(k)) = values_[static_cast<std::size_t>(k + 1)];
    }
    const Scalar h_first = duration(0), h_last = duration(n - 1);
    b(boundary_row(0)) = h_first * end_conditions_.start_velocity;
    b(boundary_row(1)) = h_first * h_first * end_conditions_.start_acceleration;
    b(boundary_row(2)) = h_last * end_conditions_.end_velocity;
    b(boundary_row(3)) = h_last * h_last * end_conditions_.end_acceleration;
    return b;
  }

  void solve() {
    const Vector a = solve_spline_system(system_, lu_, right_hand_side());
    const int n = segment_count();
    coefficients_.resize(6, n);
    for (int k = 0; k < n; ++k) coefficients_.col(k) = a.segment(6 * k, 6);
  }

  Vector flat_coefficients() const {
    const int n = segment_count();
    Vector a(6 * n);
    for (int k = 0; k < n; ++k) a.segment(6 * k, 6) = coefficients_.col(k);
    return a;
  }

  /// d/dh_k of the residual b(h) - A(h) a at the current solution a.
  Vector duration_derivative_of_residual(int k, const Vector& a) const {
    const int n = segment_count();
    Vector r = Vector::Zero(6 * n);
    // Boundary rows: b = h v, h^2 acc.
    if (k == 0) {
      r(boundary_row(0)) += end_conditions_.start_velocity;
      r(boundary_row(1)) += 2.0 * duration(0) * end_conditions_.start_acceleration;
    }
    if (k == n - 1) {
      r(boundary_row(2)) += end_conditions_.end_velocity;
      r(boundary_row(3)) += 2.0 * duration(n - 1) * end_conditions_.end_acceleration;
    }
    // Continuity rows at knot m = k (h_k on the right) and m = k + 1 (h_k on the left).
    for (int m = std::max(1, k); m <= std::min(n - 1, k + 1); ++m) {
      const Scalar h_left = duration(m - 1), h_right = duration(m);
      const Scalar sum = h_left + h_right;
      const Scalar rho_left = left_ratio(h_left, h_right);
      const Scalar rho_right = right_ratio(h_left, h_right);
      const bool is_left = (m - 1 == k);
      // d rho / d h for the varying duration.
      const Scalar d_rho_left =
          is_left ? Scalar(-2.0 * h_right / (sum * sum)) : Scalar(2.0 * h_left / (sum * sum));
      const Scalar d_rho_right =
          is_left ? Scalar(2.0 * h_right / (sum * sum)) : Scalar(-2.0 * h_left / (sum * sum));
      Scalar rho_left_power(1.0), rho_right_power(1.0);  // rho^(d-1)
      for (int d = 1; d <= 4; ++d) {
        Scalar left_derivative(0.0);  // q_{m-1}^(d)(1)
        for (int j = d; j < 6; ++j) {
          left_derivative += trajectory_detail::falling_factorial(j, d) * a(6 * (m - 1) + j);
        }
        const Scalar right_derivative = trajectory_detail::falling_factorial(d, d) * a(6 * m + d);
        const Scalar d_row_times_a =
            static_cast<double>(d) * rho_left_power * d_rho_left * left_derivative -
            static_cast<double>(d) * rho_right_power * d_rho_right * right_derivative;
        r(continuity_row(m, d)) -= d_row_times_a;
        rho_left_power *= rho_left;
        rho_right_power *= rho_right;
      }
    }
    return r;
  }

  /// Physical d-th derivative of segment k's polynomial at t (t may be either
  /// end of the segment: one-sided limits at the knots).
  Scalar segment_derivative(int k, const Scalar& t, int order) const {
    const Scalar h = duration(k);
    const Scalar u = (t - times_[static_cast<std::size_t>(k)]) / h;
    return trajectory_detail::physical_derivative(coefficients_.col(k), u, h, order);
  }

  static double sample_fraction(int i, int count) {
    return static_cast<double>(i) / static_cast<double>(count - 1);
  }

  // ---- validation --------------------------------------------------------------

  static void check_times(const std::vector<Scalar>& times) {
    if (times.size() < 2) {
      throw InputError("QuinticSpline: needs at least 2 via points, got " +
                                  std::to_string(times.size()));
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = trajectory_detail::primal(times[k]);
      if (!std::isfinite(t)) {
        throw InputError("QuinticSpline: via time t[" + std::to_string(k) + "] = " +
                                    format_number(t) + " is not finite");
      }
    }
    for (std::size_t k = 1; k < times.size(); ++k) {
      const double previous = trajectory_detail::primal(times[k - 1]);
      const double t = trajectory_detail::primal(times[k]);
      if (!(t > previous)) {
        throw InputError("QuinticSpline: via time t[" + std::to_string(k) +
                                    "] = " + format_number(t) +
                                    " is not greater than t[" + std::to_string(k - 1) +
                                    "] = " + format_number(previous) +
                                    " (times must be strictly increasing)");
      }
    }
  }

  static void check_interior_times_in_range(const std::vector<Scalar>& times) {
    const double begin = trajectory_detail::primal(times.front());
    const double end = trajectory_detail::primal(times.back());
    for (std::size_t k = 1; k + 1 < times.size(); ++k) {
      const double t = trajectory_detail::primal(times[k]);
      if (std::isfinite(t) && !(t > begin && t < end)) {
        throw InputError("QuinticSpline: interior via time t[" + std::to_string(k) +
                                    "] = " + format_number(t) +
                                    " lies outside (" + format_number(begin) +
                                    ", " + format_number(end) + ")");
      }
    }
  }

  static void check_values(const std::vector<Scalar>& values, std::size_t expected) {
    if (values.size() != expected) {
      throw InputError("QuinticSpline: got " + std::to_string(values.size()) +
                                  " via values for " + std::to_string(expected) + " via times");
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      const double y = trajectory_detail::primal(values[k]);
      if (!std::isfinite(y)) {
        throw InputError("QuinticSpline: via value y[" + std::to_string(k) + "] = " +
                                    format_number(y) + " is not finite");
      }
    }
  }

  static void check_end_conditions(const EndConditions& ends) {
    const double values[4] = {trajectory_detail::primal(ends.start_velocity),
                              trajectory_detail::primal(ends.start_acceleration),
                              trajectory_detail::primal(ends.end_velocity),
                              trajectory_detail::primal(ends.end_acceleration)};
    const char* names[4] = {"start velocity", "start acceleration", "end velocity",
                            "end acceleration"};
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(values[i])) {
        throw InputError(std::string("QuinticSpline: ") + names[i] + " = " +
                                    format_number(values[i]) + " is not finite");
      }
    }
  }

  static void check_sample_count(int count) {
    if (count < 2) {
      throw InputError("QuinticSpline: sample count " + std::to_string(count) +
                                  " must be at least 2 (both ends are sampled)");
    }
  }

  void check_segment(int k) const {
    if (k < 0 || k >= segment_count()) {
      throw InputError("QuinticSpline: segment " + std::to_string(k) + " outside [0, " +
                              std::to_string(segment_count() - 1) + "]");
    }
  }

  void check_time(const Scalar& t) const {
    const double time = trajectory_detail::primal(t);
    const double begin = trajectory_detail::primal(start_time());
    const double end = trajectory_detail::primal(end_time());
    const double slack = trajectory_detail::time_slack(begin, end);
    if (!(time >= begin - slack && time <= end + slack)) {
      throw InputError("QuinticSpline: t = " + format_number(time) +
                              " lies outside [" + format_number(begin) + ", " +
                              format_number(end) + "]");
    }
  }

  std::vector<Scalar> times_;
  std::vector<Scalar> values_;
  EndConditions end_conditions_;
  Matrix system_;  ///< A, kept for a solve that needs it (a tape node)
  Eigen::PartialPivLU<Matrix> lu_;
  Eigen::Matrix<Scalar, 6, Eigen::Dynamic> coefficients_;
};

extern template class QuinticSpline<double>;

}  // namespace landergait
