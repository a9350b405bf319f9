// QuinticSegment and QuinticSpline: end conditions, interpolation, C4
// continuity, exactness on quintics, parameter derivatives (against central
// differences and ceres::Jet) and the errors for bad input.
#include "landergait/trajectory/quintic_spline.hpp"
#include "numdiff.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace landergait {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// A deliberately uneven spline: segment durations 1.3, 0.8, 1.6, 1.3 s, and
// non-zero end velocity and acceleration so every code path is exercised.
const std::vector<double> kTimes{0.0, 1.3, 2.1, 3.7, 5.0};
const std::vector<double> kValues{0.2, 1.0, -0.5, 0.7, 0.3};
SplineEndConditions<double> uneven_ends() {
  SplineEndConditions<double> ends;
  ends.start_velocity = 0.4;
  ends.start_acceleration = -1.1;
  ends.end_velocity = -0.3;
  ends.end_acceleration = 0.6;
  return ends;
}
QuinticSpline<double> uneven_spline() {
  return QuinticSpline<double>(kTimes, kValues, uneven_ends());
}

// The message of the landergait::InputError that f throws ("" and a failure otherwise).
std::string invalid_argument_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const landergait::InputError& e) {
    return e.what();
  } catch (...) {
    ADD_FAILURE() << "threw something other than landergait::InputError";
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- QuinticSegment -------------------------------------------------------------

TEST(QuinticSegment, MeetsItsEndStates) {
  const QuinticEndState<double> start{0.3, -0.7, 2.0}, end{1.9, 0.5, -4.0};
  const double T = 2.5;
  const QuinticSegment<double> segment(T, start, end);
  // Values of order 1-10 on a 2.5 s segment: round-off is ~1e-14.
  EXPECT_NEAR(segment.position(0.0), start.position, 1e-13);
  EXPECT_NEAR(segment.velocity(0.0), start.velocity, 1e-13);
  EXPECT_NEAR(segment.acceleration(0.0), start.acceleration, 1e-13);
  EXPECT_NEAR(segment.position(T), end.position, 1e-12);
  EXPECT_NEAR(segment.velocity(T), end.velocity, 1e-12);
  EXPECT_NEAR(segment.acceleration(T), end.acceleration, 1e-12);
}

TEST(QuinticSegment, RecoversAQuinticFromItsEndStates) {
  Eigen::Matrix<double, 6, 1> c;
  c << 0.5, -1.0, 0.75, 0.3, -0.2, 0.05;
  const double T = 1.7;
  const auto reference = QuinticSegment<double>::from_coefficients(T, c);
  const QuinticEndState<double> start{reference.position(0), reference.velocity(0),
                                      reference.acceleration(0)};
  const QuinticEndState<double> end{reference.position(T), reference.velocity(T),
                                    reference.acceleration(T)};
  const QuinticSegment<double> segment(T, start, end);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(segment.coefficients()(j), c(j), 1e-12) << "c_" << j;
  // Derivatives by hand at t = 0.9: p''' = 6 c3 + 24 c4 t + 60 c5 t^2, p'''' = 24 c4 + 120 c5 t.
  const double t = 0.9;
  EXPECT_NEAR(segment.jerk(t), 6 * c(3) + 24 * c(4) * t + 60 * c(5) * t * t, 1e-12);
  EXPECT_NEAR(segment.derivative(t, 4), 24 * c(4) + 120 * c(5) * t, 1e-12);
  EXPECT_NEAR(segment.derivative(t, 5), 120 * c(5), 1e-12);
  EXPECT_EQ(segment.derivative(t, 6), 0.0);
  const QuinticState<double> state = segment.evaluate(t);
  EXPECT_EQ(state.position, segment.position(t));
  EXPECT_EQ(state.velocity, segment.velocity(t));
  EXPECT_EQ(state.acceleration, segment.acceleration(t));
  EXPECT_EQ(state.jerk, segment.jerk(t));
}

TEST(QuinticSegment, RejectsBadInput) {
  const QuinticEndState<double> rest{0.0, 0.0, 0.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(QuinticSegment<double>(0.0, rest, rest), landergait::InputError);
  EXPECT_THROW(QuinticSegment<double>(-1.0, rest, rest), landergait::InputError);
  EXPECT_THROW(QuinticSegment<double>(nan, rest, rest), landergait::InputError);
  EXPECT_THROW(QuinticSegment<double>(1.0, QuinticEndState<double>{nan, 0, 0}, rest),
               landergait::InputError);
  EXPECT_THROW(QuinticSegment<double>(1.0, rest, QuinticEndState<double>{0, 0, inf}),
               landergait::InputError);
  const QuinticSegment<double> segment(2.0, rest, QuinticEndState<double>{1.0, 0.0, 0.0});
  EXPECT_THROW(segment.position(-0.1), landergait::InputError);
  EXPECT_THROW(segment.position(2.1), landergait::InputError);
  EXPECT_THROW(segment.derivative(1.0, -1), landergait::InputError);
}

// ---- QuinticSpline: shape ---------------------------------------------------------

TEST(QuinticSpline, InterpolatesItsViaPoints) {
  const auto spline = uneven_spline();
  ASSERT_EQ(spline.segment_count(), 4);
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    EXPECT_NEAR(spline.position(kTimes[k]), kValues[k], 1e-12) << "knot " << k;
  }
}

TEST(QuinticSpline, MeetsItsEndConditions) {
  const auto spline = uneven_spline();
  const auto ends = uneven_ends();
  EXPECT_NEAR(spline.velocity(kTimes.front()), ends.start_velocity, 1e-12);
  EXPECT_NEAR(spline.acceleration(kTimes.front()), ends.start_acceleration, 1e-12);
  EXPECT_NEAR(spline.velocity(kTimes.back()), ends.end_velocity, 1e-12);
  EXPECT_NEAR(spline.acceleration(kTimes.back()), ends.end_acceleration, 1e-12);
}

TEST(QuinticSpline, StartsAndEndsAtRestByDefault) {
  const QuinticSpline<double> spline(kTimes, kValues);
  EXPECT_NEAR(spline.velocity(kTimes.front()), 0.0, 1e-12);
  EXPECT_NEAR(spline.acceleration(kTimes.front()), 0.0, 1e-12);
  EXPECT_NEAR(spline.velocity(kTimes.back()), 0.0, 1e-12);
  EXPECT_NEAR(spline.acceleration(kTimes.back()), 0.0, 1e-12);
}

TEST(QuinticSpline, IsC4AtInteriorKnots) {
  const auto spline = uneven_spline();
  for (int k = 1; k < spline.segment_count(); ++k) {
    const QuinticSegment<double> left = spline.segment(k - 1);
    const QuinticSegment<double> right = spline.segment(k);
    double largest_jump_of_fifth = 0.0;
    for (int d = 0; d <= 4; ++d) {
      // Left limit: the left segment's polynomial at its end; right limit: the
      // right one's at its start. Derivative d scales like 1/h^d, values ~1:
      // compare relative to the larger limit.
      const double from_left = left.derivative(left.duration(), d);
      const double from_right = right.derivative(0.0, d);
      const double scale = std::max({1.0, std::fabs(from_left), std::fabs(from_right)});
      EXPECT_NEAR(from_left, from_right, 1e-10 * scale) << "knot " << k << ", derivative " << d;
    }
    // The 4th derivative straight from the monomial coefficients, 24 c4 + 120 c5 t.
    const auto& cl = left.coefficients();
    const auto& cr = right.coefficients();
    const double snap_left = 24.0 * cl(4) + 120.0 * cl(5) * left.duration();
    const double snap_right = 24.0 * cr(4);
    EXPECT_NEAR(snap_left, snap_right, 1e-10 * std::max(1.0, std::fabs(snap_left)));
    largest_jump_of_fifth = std::fabs(120.0 * cl(5) - 120.0 * cr(5));
    // Not C5 in general: a non-zero jump shows the knots are not over-constrained.
    EXPECT_GT(largest_jump_of_fifth, 1e-3) << "knot " << k;
  }
}

TEST(QuinticSpline, SingleSegmentIsTheQuinticSegment) {
  const auto ends = uneven_ends();
  const QuinticSpline<double> spline({1.0, 3.5}, {0.4, -0.8}, ends);
  const QuinticSegment<double> segment(2.5, {0.4, ends.start_velocity, ends.start_acceleration},
                                       {-0.8, ends.end_velocity, ends.end_acceleration});
  const QuinticSegment<double> only = spline.segment(0);
  const auto& c = only.coefficients();
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(c(j), segment.coefficients()(j), 1e-12) << "c_" << j;
  for (double t = 1.0; t <= 3.5; t += 0.25) {
    const auto a = spline.evaluate(t);
    const auto b = segment.evaluate(t - 1.0);
    EXPECT_NEAR(a.position, b.position, 1e-12);
    EXPECT_NEAR(a.velocity, b.velocity, 1e-12);
    EXPECT_NEAR(a.acceleration, b.acceleration, 1e-12);
    EXPECT_NEAR(a.jerk, b.jerk, 1e-12);
  }
}

TEST(QuinticSpline, ReproducesAGlobalQuinticExactly) {
  // Q(t) = sum q_j t^j: a spline through its samples with Q's end velocity and
  // acceleration has Q as the unique solution.
  Eigen::Matrix<double, 6, 1> q;
  q << 0.3, -0.5, 0.8, -0.25, 0.04, -0.002;
  const auto Q = QuinticSegment<double>::from_coefficients(7.0, q);
  const std::vector<double> times{0.0, 0.6, 2.0, 2.5, 4.4, 7.0};
  std::vector<double> values;
  for (double t : times) values.push_back(Q.position(t));
  SplineEndConditions<double> ends;
  ends.start_velocity = Q.velocity(0.0);
  ends.start_acceleration = Q.acceleration(0.0);
  ends.end_velocity = Q.velocity(7.0);
  ends.end_acceleration = Q.acceleration(7.0);
  const QuinticSpline<double> spline(times, values, ends);
  for (double t = 0.0; t <= 7.0; t += 0.05) {
    // |Q| and its derivatives stay below ~5 on [0, 7]: absolute 1e-10.
    EXPECT_NEAR(spline.position(t), Q.position(t), 1e-10) << "t = " << t;
    EXPECT_NEAR(spline.velocity(t), Q.velocity(t), 1e-10) << "t = " << t;
    EXPECT_NEAR(spline.acceleration(t), Q.acceleration(t), 1e-10) << "t = " << t;
    EXPECT_NEAR(spline.jerk(t), Q.jerk(t), 1e-10) << "t = " << t;
  }
}

TEST(QuinticSpline, SamplesIncludeBothEndsUniformly) {
  const auto spline = uneven_spline();
  const int count = 37;
  const auto samples = spline.sample(count);
  ASSERT_EQ(samples.t.size(), count);
  ASSERT_EQ(samples.y.size(), count);
  ASSERT_EQ(samples.ydot.size(), count);
  ASSERT_EQ(samples.yddot.size(), count);
  EXPECT_EQ(samples.t(0), kTimes.front());
  EXPECT_EQ(samples.t(count - 1), kTimes.back());
  const double spacing = (kTimes.back() - kTimes.front()) / (count - 1);
  for (int i = 1; i < count; ++i) EXPECT_NEAR(samples.t(i) - samples.t(i - 1), spacing, 1e-14);
  for (int i = 0; i < count; ++i) {
    const auto state = spline.evaluate(samples.t(i));
    EXPECT_EQ(samples.y(i), state.position);
    EXPECT_EQ(samples.ydot(i), state.velocity);
    EXPECT_EQ(samples.yddot(i), state.acceleration);
  }
}

TEST(QuinticSpline, UpdatesMatchAFreshConstruction) {
  auto spline = uneven_spline();
  const std::vector<double> new_values{0.2, 0.1, 0.9, -0.4, 0.3};
  spline.set_values(new_values);
  const QuinticSpline<double> fresh_values(kTimes, new_values, uneven_ends());
  const std::vector<double> new_times{0.0, 0.5, 2.9, 3.1, 5.0};
  auto retimed = uneven_spline();
  retimed.set_times(new_times);
  const QuinticSpline<double> fresh_times(new_times, kValues, uneven_ends());
  for (double t = 0.0; t <= 5.0; t += 0.1) {
    EXPECT_NEAR(spline.position(t), fresh_values.position(t), 1e-12);
    EXPECT_NEAR(spline.acceleration(t), fresh_values.acceleration(t), 1e-12);
    EXPECT_NEAR(retimed.position(t), fresh_times.position(t), 1e-12);
    EXPECT_NEAR(retimed.acceleration(t), fresh_times.acceleration(t), 1e-12);
  }
}

TEST(QuinticSpline, SegmentLookupPutsKnotsInTheNextSegment) {
  const auto spline = uneven_spline();
  EXPECT_EQ(spline.segment_index(0.0), 0);
  EXPECT_EQ(spline.segment_index(1.2999), 0);
  EXPECT_EQ(spline.segment_index(1.3), 1);
  EXPECT_EQ(spline.segment_index(3.7), 3);
  EXPECT_EQ(spline.segment_index(5.0), 3);
}

// ---- parameters -------------------------------------------------------------------

TEST(QuinticSpline, ParametersAreInteriorTimesThenInteriorValues) {
  auto spline = uneven_spline();
  ASSERT_EQ(spline.parameter_count(), 6);
  const std::vector<std::string> expected{"t1", "t2", "t3", "y1", "y2", "y3"};
  EXPECT_EQ(spline.parameter_names(), expected);
  Vector theta(6);
  theta << 1.3, 2.1, 3.7, 1.0, -0.5, 0.7;
  EXPECT_EQ(spline.parameters(), theta);
  theta << 1.0, 2.5, 3.0, 0.1, 0.2, 0.3;
  spline.set_parameters(theta);
  EXPECT_EQ(spline.parameters(), theta);
  EXPECT_EQ(spline.times().front(), 0.0);  // the ends stay fixed
  EXPECT_EQ(spline.times().back(), 5.0);
  EXPECT_EQ(spline.values().front(), 0.2);
  EXPECT_EQ(spline.values().back(), 0.3);
  EXPECT_NEAR(spline.position(2.5), 0.2, 1e-12);
}

// ---- derivatives --------------------------------------------------------------------

using SampleJacobian = SplineSampleJacobian<double>;

// Central differences of sample(count) in each column direction of `perturb`.
SampleJacobian central_differences(const std::function<QuinticSpline<double>(int, double)>& perturb,
                                   int columns, int count, double step) {
  SampleJacobian fd;
  fd.dy.resize(count, columns);
  fd.dydot.resize(count, columns);
  fd.dyddot.resize(count, columns);
  for (int j = 0; j < columns; ++j) {
    // Rows: y, then ydot, then yddot.
    const Vector d = numdiff::central_derivative(
        [&](double offset) {
          const auto s = perturb(j, offset).sample(count);
          Vector out(3 * count);
          out << s.y, s.ydot, s.yddot;
          return out;
        },
        0.0, step);
    fd.dy.col(j) = d.head(count);
    fd.dydot.col(j) = d.segment(count, count);
    fd.dyddot.col(j) = d.tail(count);
  }
  return fd;
}

// Column-wise relative error: max_j ||a_j - b_j||_inf / max(||b_j||_inf, 1).
double column_relative_error(const Matrix& a, const Matrix& b) {
  return numdiff::column_relative_error(a, b, 1.0);
}

// 21 samples on [0, 5] land every 0.25 s, so knots at t = 0.5, 2.0, 4.0 get a sample
// each: the derivatives are checked exactly on the knots too.
const std::vector<double> kKnotHittingTimes{0.0, 0.5, 2.0, 4.0, 5.0};
constexpr int kSampleCount = 21;

// Step 1e-5 on times and values of order 1: central-difference truncation
// ~h^2 |y'''| / 6 ~ 1e-10 and round-off ~eps / h ~ 1e-11, so 1e-7 has margin.
constexpr double kStep = 1e-5;
constexpr double kDifferenceTolerance = 1e-7;

TEST(QuinticSpline, ParameterJacobianMatchesCentralDifferences) {
  const QuinticSpline<double> spline(kKnotHittingTimes, kValues, uneven_ends());
  const auto analytic = spline.sample_jacobian(kSampleCount);
  ASSERT_EQ(analytic.dy.rows(), kSampleCount);
  ASSERT_EQ(analytic.dy.cols(), spline.parameter_count());
  const auto fd = central_differences(
      [&](int j, double step) {
        QuinticSpline<double> moved = spline;
        Vector theta = spline.parameters();
        theta(j) += step;
        moved.set_parameters(theta);
        return moved;
      },
      spline.parameter_count(), kSampleCount, kStep);
  EXPECT_LT(column_relative_error(analytic.dy, fd.dy), kDifferenceTolerance);
  EXPECT_LT(column_relative_error(analytic.dydot, fd.dydot), kDifferenceTolerance);
  EXPECT_LT(column_relative_error(analytic.dyddot, fd.dyddot), kDifferenceTolerance);
  // The fixed end points do not move.
  EXPECT_LT(analytic.dy.row(0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(analytic.dy.row(kSampleCount - 1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(QuinticSpline, KnotJacobianMatchesCentralDifferences) {
  const QuinticSpline<double> spline(kKnotHittingTimes, kValues, uneven_ends());
  const int knots = spline.segment_count() + 1;
  const auto analytic = spline.sample_jacobian_wrt_knots(kSampleCount);
  ASSERT_EQ(analytic.dy.cols(), 2 * knots);
  const auto fd = central_differences(
      [&](int j, double step) {
        std::vector<double> times = spline.times(), values = spline.values();
        if (j < knots) {
          times[static_cast<std::size_t>(j)] += step;
        } else {
          values[static_cast<std::size_t>(j - knots)] += step;
        }
        return QuinticSpline<double>(times, values, uneven_ends());
      },
      2 * knots, kSampleCount, kStep);
  EXPECT_LT(column_relative_error(analytic.dy, fd.dy), kDifferenceTolerance);
  EXPECT_LT(column_relative_error(analytic.dydot, fd.dydot), kDifferenceTolerance);
  EXPECT_LT(column_relative_error(analytic.dyddot, fd.dyddot), kDifferenceTolerance);
  // The spline is linear in the values: influence functions at the knots are Kronecker deltas.
  for (int i = 0; i < kSampleCount; i += 2) {
    for (int k = 0; k < knots; ++k) {
      if (std::fabs(spline.sample_times(kSampleCount)(i) - kKnotHittingTimes[k]) < 1e-12) {
        for (int m = 0; m < knots; ++m) {
          EXPECT_NEAR(analytic.dy(i, knots + m), m == k ? 1.0 : 0.0, 1e-12);
        }
      }
    }
  }
}

// The same derivatives by forward-mode automatic differentiation.
template <int N>
using Jet = ceres::Jet<double, N>;

template <int N>
SplineEndConditions<Jet<N>> jet_ends() {
  const auto ends = uneven_ends();
  SplineEndConditions<Jet<N>> jet;
  jet.start_velocity = Jet<N>(ends.start_velocity);
  jet.start_acceleration = Jet<N>(ends.start_acceleration);
  jet.end_velocity = Jet<N>(ends.end_velocity);
  jet.end_acceleration = Jet<N>(ends.end_acceleration);
  return jet;
}

// Derivative part of a vector of jets as a (size x N) matrix.
template <int N>
Matrix jet_derivatives(const Eigen::Matrix<Jet<N>, Eigen::Dynamic, 1>& v) {
  Matrix d(v.size(), N);
  for (int i = 0; i < v.size(); ++i) d.row(i) = v(i).v.transpose();
  return d;
}

// Analytic and automatic derivatives are both exact up to round-off.
constexpr double kJetTolerance = 1e-10;

TEST(QuinticSpline, ParameterJacobianMatchesJet) {
  constexpr int P = 6;  // 3 interior times + 3 interior values
  using J = Jet<P>;
  std::vector<J> times, values;
  for (std::size_t k = 0; k < kKnotHittingTimes.size(); ++k) {
    times.emplace_back(kKnotHittingTimes[k]);
    values.emplace_back(kValues[k]);
  }
  for (int k = 1; k <= 3; ++k) {
    times[static_cast<std::size_t>(k)].v[k - 1] = 1.0;
    values[static_cast<std::size_t>(k)].v[3 + k - 1] = 1.0;
  }
  const QuinticSpline<J> jet_spline(times, values, jet_ends<P>());
  const auto samples = jet_spline.sample(kSampleCount);

  const QuinticSpline<double> spline(kKnotHittingTimes, kValues, uneven_ends());
  const auto analytic = spline.sample_jacobian(kSampleCount);
  EXPECT_LT(column_relative_error(analytic.dy, jet_derivatives<P>(samples.y)), kJetTolerance);
  EXPECT_LT(column_relative_error(analytic.dydot, jet_derivatives<P>(samples.ydot)), kJetTolerance);
  EXPECT_LT(column_relative_error(analytic.dyddot, jet_derivatives<P>(samples.yddot)),
            kJetTolerance);

  // The Jet spline's own analytic Jacobian has the double one as its value part.
  const auto jet_analytic = jet_spline.sample_jacobian(kSampleCount);
  for (int i = 0; i < kSampleCount; ++i) {
    for (int j = 0; j < P; ++j) EXPECT_NEAR(jet_analytic.dy(i, j).a, analytic.dy(i, j), 1e-12);
  }
}

TEST(QuinticSpline, KnotJacobianMatchesJet) {
  constexpr int P = 10;  // t_0..t_4, y_0..y_4
  using J = Jet<P>;
  std::vector<J> times, values;
  for (std::size_t k = 0; k < kKnotHittingTimes.size(); ++k) {
    times.emplace_back(kKnotHittingTimes[k], static_cast<int>(k));
    values.emplace_back(kValues[k], static_cast<int>(5 + k));
  }
  const QuinticSpline<J> jet_spline(times, values, jet_ends<P>());
  const auto samples = jet_spline.sample(kSampleCount);  // sample times carry d/dt_0, d/dt_n

  const QuinticSpline<double> spline(kKnotHittingTimes, kValues, uneven_ends());
  const auto analytic = spline.sample_jacobian_wrt_knots(kSampleCount);
  EXPECT_LT(column_relative_error(analytic.dy, jet_derivatives<P>(samples.y)), kJetTolerance);
  EXPECT_LT(column_relative_error(analytic.dydot, jet_derivatives<P>(samples.ydot)), kJetTolerance);
  EXPECT_LT(column_relative_error(analytic.dyddot, jet_derivatives<P>(samples.yddot)),
            kJetTolerance);
}

TEST(QuinticSpline, JacobianOfThePaperScaleSplineMatchesCentralDifferences) {
  // Paper-like scales: times of tens of seconds, heights of centimetres.
  const QuinticSpline<double> spline({0.0, 20.0, 40.0, 80.0, 100.0}, {0.0, 0.02, 0.05, 0.02, 0.0});
  const int count = 41;
  const auto analytic = spline.sample_jacobian(count);
  const std::vector<double> steps{1e-4, 1e-4, 1e-4, 1e-7, 1e-7, 1e-7};  // ~1e-6 of each scale
  SampleJacobian fd;
  fd.dy = numdiff::central_jacobian(
      [&](const Vector& theta) {
        QuinticSpline<double> moved = spline;
        moved.set_parameters(theta);
        return Vector(moved.sample(count).y);
      },
      spline.parameters(), [&](Eigen::Index j, double) { return steps[static_cast<std::size_t>(j)]; });
  for (int j = 0; j < 6; ++j) {
    const double scale = analytic.dy.col(j).cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((analytic.dy.col(j) - fd.dy.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
        << spline.parameter_names()[static_cast<std::size_t>(j)];
  }
}

TEST(QuinticSpline, JetThroughZeroValuedCoordinatesMatchesCentralDifferences) {
  // Coordinates whose value is 0 but which carry derivatives: the first, a
  // middle and the last via value, the end velocity and the start
  // acceleration (a body shift of zero sideways is one). Eigen's triangular
  // solves skip a right-hand-side entry that compares equal to 0, and for a
  // Jet that compares the value only: the derivative part was dropped.
  constexpr int P = 6;
  using J = Jet<P>;
  // theta = (y_0, y_2, y_4, end velocity, start acceleration, t_2), all but t_2 zero.
  const std::vector<double> theta{0.0, 0.0, 0.0, 0.0, 0.0, 2.1};
  auto build = [](const auto& th) {
    using S = std::decay_t<decltype(th[0])>;
    const std::vector<S> times{S(0.0), S(1.3), th[5], S(3.7), S(5.0)};
    const std::vector<S> values{th[0], S(1.0), th[1], S(0.7), th[2]};
    SplineEndConditions<S> ends;
    ends.start_velocity = S(0.4);
    ends.start_acceleration = th[4];
    ends.end_velocity = th[3];
    ends.end_acceleration = S(0.6);
    return QuinticSpline<S>(times, values, ends);
  };
  std::vector<J> jet_theta;
  for (int k = 0; k < P; ++k) jet_theta.emplace_back(theta[static_cast<std::size_t>(k)], k);
  const auto samples = build(jet_theta).sample(kSampleCount);
  const Matrix dy = jet_derivatives<P>(samples.y), dydot = jet_derivatives<P>(samples.ydot),
               dyddot = jet_derivatives<P>(samples.yddot);
  // Rows: y, then ydot, then yddot.
  const Matrix fd_all = numdiff::central_jacobian(
      [&](const Vector& t) {
        const auto s = build(std::vector<double>(t.data(), t.data() + t.size())).sample(kSampleCount);
        Vector out(3 * kSampleCount);
        out << s.y, s.ydot, s.yddot;
        return out;
      },
      Eigen::Map<const Vector>(theta.data(), P), numdiff::fixed_step(1e-5));
  for (int k = 0; k < P; ++k) {
    const Vector fd_y = fd_all.col(k).head(kSampleCount), fd_ydot = fd_all.col(k).segment(kSampleCount, kSampleCount),
                 fd_yddot = fd_all.col(k).tail(kSampleCount);
    const Vector* fd[3] = {&fd_y, &fd_ydot, &fd_yddot};
    const Matrix* jet[3] = {&dy, &dydot, &dyddot};
    for (int d = 0; d < 3; ++d) {
      const double scale = fd[d]->cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 1e-3) << "parameter " << k << " order " << d;
      EXPECT_LT((jet[d]->col(k) - *fd[d]).cwiseAbs().maxCoeff(), 1e-7 * scale) << "parameter " << k << ", derivative order " << d;
    }
  }
}

// ---- bad input ---------------------------------------------------------------------

TEST(QuinticSpline, RejectsTooFewPoints) {
  const std::string none = invalid_argument_message([] { QuinticSpline<double>({}, {}); });
  EXPECT_TRUE(contains(none, "at least 2")) << none;
  const std::string one = invalid_argument_message([] { QuinticSpline<double>({0.0}, {1.0}); });
  EXPECT_TRUE(contains(one, "got 1")) << one;
  EXPECT_THROW(QuinticSpline<double>({0.0, 1.0}, {1.0}), landergait::InputError);
}

TEST(QuinticSpline, RejectsTimesNotStrictlyIncreasing) {
  const std::string equal = invalid_argument_message([] {
    QuinticSpline<double>({0.0, 1.0, 1.0, 2.0}, {0, 0, 0, 0});
  });
  EXPECT_TRUE(contains(equal, "t[2] = 1")) << equal;
  EXPECT_TRUE(contains(equal, "strictly increasing")) << equal;
  const std::string decreasing = invalid_argument_message([] {
    QuinticSpline<double>({0.0, 2.5, 1.5, 3.0}, {0, 0, 0, 0});
  });
  EXPECT_TRUE(contains(decreasing, "t[2] = 1.5")) << decreasing;
}

TEST(QuinticSpline, RejectsNonFiniteTimesAndValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string nan_time = invalid_argument_message([&] {
    QuinticSpline<double>({0.0, nan, 2.0}, {0, 0, 0});
  });
  EXPECT_TRUE(contains(nan_time, "t[1] = nan")) << nan_time;
  const std::string inf_time = invalid_argument_message([&] {
    QuinticSpline<double>({0.0, 1.0, inf}, {0, 0, 0});
  });
  EXPECT_TRUE(contains(inf_time, "t[2] = inf")) << inf_time;
  const std::string nan_value = invalid_argument_message([&] {
    QuinticSpline<double>({0.0, 1.0, 2.0}, {0, nan, 0});
  });
  EXPECT_TRUE(contains(nan_value, "y[1] = nan")) << nan_value;
  const std::string inf_value = invalid_argument_message([&] {
    QuinticSpline<double>({0.0, 1.0, 2.0}, {-inf, 0, 0});
  });
  EXPECT_TRUE(contains(inf_value, "y[0] = -inf")) << inf_value;
  SplineEndConditions<double> ends;
  ends.end_acceleration = nan;
  const std::string nan_end = invalid_argument_message([&] {
    QuinticSpline<double>({0.0, 1.0}, {0, 1}, ends);
  });
  EXPECT_TRUE(contains(nan_end, "end acceleration")) << nan_end;

  auto spline = uneven_spline();
  EXPECT_THROW(spline.set_values({0, 0, nan, 0, 0}), landergait::InputError);
  EXPECT_THROW(spline.set_times({0, 1, 2, 3}), landergait::InputError);  // wrong count
}

TEST(QuinticSpline, RejectsParametersOutsideTheInterval) {
  auto spline = uneven_spline();  // interval [0, 5]
  Vector theta = spline.parameters();
  theta(2) = 6.5;  // t3 beyond t_n
  const std::string beyond = invalid_argument_message([&] { spline.set_parameters(theta); });
  EXPECT_TRUE(contains(beyond, "t[3] = 6.5")) << beyond;
  EXPECT_TRUE(contains(beyond, "outside (0, 5)")) << beyond;
  theta = spline.parameters();
  theta(0) = -0.5;
  const std::string before = invalid_argument_message([&] { spline.set_parameters(theta); });
  EXPECT_TRUE(contains(before, "t[1] = -0.5")) << before;
  theta = spline.parameters();
  theta(0) = 2.5;  // t1 beyond t2 = 2.1
  const std::string order = invalid_argument_message([&] { spline.set_parameters(theta); });
  EXPECT_TRUE(contains(order, "t[2] = 2.1")) << order;
  EXPECT_THROW(spline.set_parameters(Vector::Zero(5)), landergait::InputError);
  theta = spline.parameters();
  theta(4) = std::numeric_limits<double>::quiet_NaN();
  const std::string nan_value = invalid_argument_message([&] { spline.set_parameters(theta); });
  EXPECT_TRUE(contains(nan_value, "y[2] = nan")) << nan_value;
  // A failed update leaves the spline as it was.
  EXPECT_EQ(spline.parameters(), uneven_spline().parameters());
}

TEST(QuinticSpline, RejectsBadSampleCounts) {
  const auto spline = uneven_spline();
  for (int count : {0, -3, 1}) {
    const std::string message = invalid_argument_message([&] { spline.sample(count); });
    EXPECT_TRUE(contains(message, "sample count " + std::to_string(count))) << message;
    EXPECT_THROW(spline.sample_jacobian(count), landergait::InputError);
  }
}

TEST(QuinticSpline, RejectsTimesOutsideItsInterval) {
  const auto spline = uneven_spline();
  EXPECT_THROW(spline.position(-1e-3), landergait::InputError);
  EXPECT_THROW(spline.evaluate(5.001), landergait::InputError);
  EXPECT_THROW(spline.derivative(2.0, -1), landergait::InputError);
  EXPECT_THROW(spline.segment(4), landergait::InputError);
  EXPECT_NO_THROW(spline.position(5.0));
}

}  // namespace
}  // namespace landergait
