// FootPath: the paper's swing step (section 4), its time-scaled fast
// variant, the general constructor, parameter derivatives and bad input.
#include "landergait/trajectory/foot_path.hpp"
#include "numdiff.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <type_traits>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace landergait {
namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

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

// Positions are centimetres, times up to 100 s: 1e-12 m is round-off level.
constexpr double kPositionTolerance = 1e-12;

// ---- the paper step ----------------------------------------------------------------

TEST(PaperSwingStep, HasThePapersViaPoints) {
  const FootPath<double> path = paper_swing_step();
  EXPECT_EQ(path.duration(), 100.0);
  EXPECT_EQ(path.via_point_count(), 3);
  const std::vector<double> knots{0.0, 20.0, 40.0, 80.0, 100.0};
  EXPECT_EQ(path.knot_times(), knots);
  const std::vector<double> heights{0.0, 0.020, 0.050, 0.020, 0.0};
  for (std::size_t k = 0; k < knots.size(); ++k) {
    const Vec3 p = path.position(knots[k]);
    EXPECT_NEAR(p.z(), heights[k], kPositionTolerance) << "t = " << knots[k];
    // Forward positions follow the minimum-jerk progress (the paper does not give them).
    EXPECT_NEAR(p.x(), 0.100 * minimum_jerk_progress(knots[k] / 100.0), kPositionTolerance);
    EXPECT_EQ(p.y(), 0.0);
  }
  // s(0.2) = 0.05792, s(0.4) = 0.31744, s(0.8) = 0.94208, by hand.
  EXPECT_NEAR(path.via_points()[0].forward, 0.005792, 1e-15);
  EXPECT_NEAR(path.via_points()[1].forward, 0.031744, 1e-15);
  EXPECT_NEAR(path.via_points()[2].forward, 0.094208, 1e-15);
}

TEST(PaperSwingStep, Samples400PointsFromRestToRest) {
  const FootPath<double> path = paper_swing_step();
  const FootSamples<double> samples = path.sample();  // 400 by default
  ASSERT_EQ(samples.t.size(), 400);
  ASSERT_EQ(samples.position.cols(), 400);
  ASSERT_EQ(samples.velocity.cols(), 400);
  ASSERT_EQ(samples.acceleration.cols(), 400);
  EXPECT_EQ(samples.t(0), 0.0);
  EXPECT_EQ(samples.t(399), 100.0);
  EXPECT_NEAR(samples.t(1), 100.0 / 399.0, 1e-13);
  EXPECT_LT(samples.position.col(0).norm(), kPositionTolerance);
  EXPECT_LT((samples.position.col(399) - Vec3(0.100, 0.0, 0.0)).norm(), kPositionTolerance);
  // Velocities are ~2e-3 m/s, accelerations ~1e-4 m/s^2 on this slow step; the
  // end values are zero to round-off (~1e-17).
  for (int end : {0, 399}) {
    EXPECT_LT(samples.velocity.col(end).norm(), 1e-15) << "sample " << end;
    EXPECT_LT(samples.acceleration.col(end).norm(), 1e-15) << "sample " << end;
  }
}

TEST(PaperSwingStep, ForwardMotionIsTheMinimumJerkProfile) {
  // The min-jerk profile is a quintic at rest at both ends, so the spline
  // through its samples reproduces it exactly, not just at the via points.
  const FootPath<double> path = paper_swing_step();
  const FootSamples<double> samples = path.sample(400);
  double largest_forward = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double u = samples.t(i) / 100.0;
    EXPECT_NEAR(samples.position(0, i), 0.100 * minimum_jerk_progress(u), kPositionTolerance);
    const double s_dot = 30.0 * u * u * (1.0 - u) * (1.0 - u);  // ds/du
    EXPECT_NEAR(samples.velocity(0, i), 0.100 * s_dot / 100.0, 1e-14);
    if (i > 0) {
      EXPECT_GE(samples.position(0, i), samples.position(0, i - 1) - 1e-15);
    }
    largest_forward = std::max(largest_forward, samples.position(0, i));
  }
  EXPECT_NEAR(largest_forward, 0.100, kPositionTolerance);
  EXPECT_EQ(samples.position.row(1).cwiseAbs().maxCoeff(), 0.0);  // no lateral motion
}

TEST(PaperSwingStep, PeaksNearTheStepHeight) {
  const FootPath<double> path = paper_swing_step();
  const FootSamples<double> samples = path.sample(400);
  Eigen::Index peak_index = 0;
  const double peak = samples.position.row(2).maxCoeff(&peak_index);
  // The spline peaks at 55.05 mm near t = 51 s: it overshoots the 50 mm via at
  // 40 s because the next segment (40 -> 80 s) is twice as long as the one before.
  EXPECT_GE(peak, 0.050);
  EXPECT_LE(peak, 0.0551);
  EXPECT_GT(samples.t(peak_index), 40.0);
  EXPECT_LT(samples.t(peak_index), 60.0);
  // The foot never goes below the ground (beyond round-off).
  EXPECT_GE(samples.position.row(2).minCoeff(), -1e-15);
}

TEST(PaperSwingStep, FastStepIsTheSamePathOnAScaledClock) {
  const FootPath<double> slow = paper_swing_step();
  const FootPath<double> fast = fast_paper_swing_step();  // 2 s
  EXPECT_EQ(fast.duration(), 2.0);
  const std::vector<double> knots{0.0, 0.4, 0.8, 1.6, 2.0};
  for (std::size_t k = 0; k < knots.size(); ++k) {
    EXPECT_NEAR(fast.knot_times()[k], knots[k], 1e-15);
  }
  const double scale = 2.0 / 100.0;  // t_fast = scale * t_slow
  const FootSamples<double> a = slow.sample(400), b = fast.sample(400);
  for (int i = 0; i < 400; ++i) {
    EXPECT_NEAR(b.t(i), scale * a.t(i), 1e-14);
    EXPECT_LT((b.position.col(i) - a.position.col(i)).norm(), kPositionTolerance);
    // v scales by 1/scale (x50), a by 1/scale^2 (x2500): relative 1e-9.
    EXPECT_LT((b.velocity.col(i) - a.velocity.col(i) / scale).norm(), 1e-9 * 0.1);
    EXPECT_LT((b.acceleration.col(i) - a.acceleration.col(i) / (scale * scale)).norm(), 1e-9);
  }
  const FootPath<double> same = fast_paper_swing_step(100.0);
  EXPECT_EQ(same.knot_times(), slow.knot_times());
}

// ---- the general path ---------------------------------------------------------------

using Via = FootViaPoint<double>;

// Issue 15: positional {t, x, z, y} no longer compiles; fields go by name.
static_assert(!std::is_aggregate<FootViaPoint<double>>::value, "FootViaPoint must not be an aggregate");
static_assert(!std::is_constructible<FootViaPoint<double>, double, double, double, double>::value,
              "FootViaPoint must not take positional coordinates");

TEST(FootPath, ViaPointIsBuiltByName) {
  const FootViaPoint<double> p = FootViaPoint<double>::at(40.0).with_lateral(0.01).with_height(0.2).with_forward(0.1);
  EXPECT_EQ(p.time, 40.0);
  EXPECT_EQ(p.forward, 0.1);
  EXPECT_EQ(p.height, 0.2);
  EXPECT_EQ(p.lateral, 0.01);
  EXPECT_EQ(FootViaPoint<double>::at(1.0).lateral, 0.0);
}

TEST(FootPath, PassesThroughItsViaPointsOnEveryAxis) {
  const std::vector<Via> points{Via::at(0.3).with_forward(0.01).with_height(0.03).with_lateral(0.002),
                                Via::at(0.7).with_forward(0.05).with_height(0.06).with_lateral(-0.001),
                                Via::at(1.1).with_forward(0.09).with_height(0.04),
                                Via::at(1.4).with_forward(0.11).with_height(0.02).with_lateral(0.001),
                                Via::at(1.7).with_forward(0.12).with_height(0.01)};
  const Vec3 end(0.13, 0.0, 0.005);  // a step onto slightly higher ground
  const FootPath<double> path(2.0, end, points);
  EXPECT_EQ(path.via_point_count(), 5);
  for (const auto& p : points) {
    const Vec3 q = path.position(p.time);
    EXPECT_NEAR(q.x(), p.forward, kPositionTolerance);
    EXPECT_NEAR(q.y(), p.lateral, kPositionTolerance);
    EXPECT_NEAR(q.z(), p.height, kPositionTolerance);
  }
  const FootState<double> at_end = path.evaluate(2.0);
  EXPECT_LT((at_end.position - end).norm(), kPositionTolerance);
  EXPECT_LT(at_end.velocity.norm(), 1e-12);
  EXPECT_LT(at_end.acceleration.norm(), 1e-12);
  const FootState<double> at_start = path.evaluate(0.0);
  EXPECT_LT(at_start.position.norm(), kPositionTolerance);
  EXPECT_LT(at_start.velocity.norm(), 1e-12);
  EXPECT_LT(at_start.acceleration.norm(), 1e-12);
}

TEST(FootPath, WithoutViaPointsIsOneMinimumJerkSegment) {
  const FootPath<double> path(4.0, Vec3(0.2, 0.0, 0.0), {});
  EXPECT_EQ(path.parameter_count(), 0);
  for (double t = 0.0; t <= 4.0; t += 0.25) {
    EXPECT_NEAR(path.position(t).x(), 0.2 * minimum_jerk_progress(t / 4.0), kPositionTolerance);
  }
  EXPECT_EQ(path.sample_jacobian(10).position.cols(), 0);
}

TEST(FootPath, ParametersAreTimesThenForwardThenHeight) {
  FootPath<double> path = fast_paper_swing_step(2.0);
  const std::vector<std::string> names{"t1", "t2", "t3", "x1", "x2", "x3", "z1", "z2", "z3"};
  EXPECT_EQ(path.parameter_names(), names);
  Vector expected(9);
  expected << 0.4, 0.8, 1.6, 0.005792, 0.031744, 0.094208, 0.02, 0.05, 0.02;
  EXPECT_LT((path.parameters() - expected).cwiseAbs().maxCoeff(), 1e-15);
  Vector theta(9);
  theta << 0.5, 1.0, 1.5, 0.01, 0.05, 0.09, 0.03, 0.06, 0.03;
  path.set_parameters(theta);
  EXPECT_EQ(path.parameters(), theta);
  EXPECT_NEAR(path.position(1.0).z(), 0.06, kPositionTolerance);
  EXPECT_NEAR(path.position(1.0).x(), 0.05, kPositionTolerance);
  EXPECT_EQ(path.duration(), 2.0);  // fixed
}

// ---- derivatives ----------------------------------------------------------------------

// Column-wise relative error: max_j ||a_j - b_j||_inf / ||b_j||_inf (absolute where b_j = 0).
double column_relative_error(const Matrix& a, const Matrix& b) {
  return numdiff::column_relative_error(a, b, 0.0);
}

// Stack the 3 x N samples column by column into rows 3 i + axis.
Vector stacked(const Eigen::Matrix<double, 3, Eigen::Dynamic>& m) {
  return Eigen::Map<const Vector>(m.data(), m.size());
}

TEST(FootPath, JacobianMatchesCentralDifferences) {
  // The 2 s step: times ~1 s, positions ~0.05 m. Step 1e-6: truncation
  // ~h^2 |y'''| ~ 1e-12, round-off ~eps |y| / h ~ 1e-11, far below 1e-6 relative.
  const FootPath<double> path = fast_paper_swing_step(2.0);
  const int count = 50;
  const FootSampleJacobian<double> analytic = path.sample_jacobian(count);
  ASSERT_EQ(analytic.position.rows(), 3 * count);
  ASSERT_EQ(analytic.position.cols(), 9);
  // Rows: positions, then velocities, then accelerations (3 count each).
  const Matrix fd = numdiff::central_jacobian(
      [&](const Vector& theta) {
        FootPath<double> moved = path;
        moved.set_parameters(theta);
        const auto s = moved.sample(count);
        Vector out(9 * count);
        out << stacked(s.position), stacked(s.velocity), stacked(s.acceleration);
        return out;
      },
      path.parameters(), numdiff::fixed_step(1e-6));
  const Matrix dp = fd.topRows(3 * count), dv = fd.middleRows(3 * count, 3 * count), da = fd.bottomRows(3 * count);
  EXPECT_LT(column_relative_error(analytic.position, dp), 1e-6);
  EXPECT_LT(column_relative_error(analytic.velocity, dv), 1e-6);
  EXPECT_LT(column_relative_error(analytic.acceleration, da), 1e-6);
  // Forward values move only x, heights only z, and nothing moves y (zero lateral vias).
  for (int i = 0; i < count; ++i) {
    EXPECT_EQ(analytic.position.row(3 * i).segment(6, 3).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(analytic.position.row(3 * i + 2).segment(3, 3).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT(analytic.position.row(3 * i + 1).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(FootPath, JacobianMatchesJet) {
  constexpr int P = 9;
  using J = ceres::Jet<double, P>;
  const FootPath<double> path = fast_paper_swing_step(2.0);
  std::vector<FootViaPoint<J>> points;
  for (int k = 0; k < 3; ++k) {
    const auto& p = path.via_points()[static_cast<std::size_t>(k)];
    FootViaPoint<J> q;
    q.time = J(p.time, k);
    q.forward = J(p.forward, 3 + k);
    q.height = J(p.height, 6 + k);
    points.push_back(q);
  }
  const FootPath<J> jet_path(J(2.0), Vec3T<J>(J(kPaperStepLength), J(0.0), J(0.0)), points);
  const int count = 50;
  const FootSamples<J> samples = jet_path.sample(count);
  Matrix dp(3 * count, P), da(3 * count, P);
  for (int i = 0; i < count; ++i) {
    for (int a = 0; a < 3; ++a) {
      dp.row(3 * i + a) = samples.position(a, i).v.transpose();
      da.row(3 * i + a) = samples.acceleration(a, i).v.transpose();
    }
  }
  const FootSampleJacobian<double> analytic = path.sample_jacobian(count);
  // Both exact up to round-off.
  EXPECT_LT(column_relative_error(analytic.position, dp), 1e-10);
  EXPECT_LT(column_relative_error(analytic.acceleration, da), 1e-10);
  // The Jet path evaluates like the double one.
  EXPECT_NEAR(jet_path.evaluate(J(0.9)).position.z().a, path.evaluate(0.9).position.z(), 1e-15);
}

TEST(FootPath, JetShiftWithZeroComponentsIsTheClosedFormMinimumJerkPath) {
  // A body shift's path: no via points, the end (0.025, 0, 0) m after 3 s, every
  // coordinate and the duration carrying a derivative. The zero-valued ones
  // used to lose theirs in the spline's solve (see lu_solve.hpp); the closed
  // form s(u) = 10u^3 - 15u^4 + 6u^5 carries them exactly.
  using J = ceres::Jet<double, 4>;
  const J T(3.0, 0);
  const Vec3T<J> end(J(0.025, 1), J(0.0, 2), J(0.0, 3));
  const FootPath<J> path(T, end, {});
  double worst = 0.0;
  for (double time : {0.0, 0.4, 1.1, 1.5, 2.2, 2.9, 3.0}) {
    const J t(time);
    const FootState<J> s = path.evaluate(t);
    const J u = t / T;
    const J rate = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
    const J curvature = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
    for (int a = 0; a < 3; ++a) {
      const J expected[3] = {minimum_jerk_progress(u) * end(a), rate * end(a), curvature * end(a)};
      const J got[3] = {s.position(a), s.velocity(a), s.acceleration(a)};
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(got[d].a, expected[d].a, 1e-14) << "t = " << time << ", axis " << a << ", order " << d;
        worst = std::max(worst, (got[d].v - expected[d].v).cwiseAbs().maxCoeff());
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// ---- bad input ---------------------------------------------------------------------------

TEST(FootPath, RejectsBadDurations) {
  const Vec3 end(0.1, 0.0, 0.0);
  for (double duration : {0.0, -2.0, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()}) {
    const std::string message =
        invalid_argument_message([&] { FootPath<double>(duration, end, {}); });
    EXPECT_TRUE(contains(message, "duration")) << message;
    EXPECT_THROW(fast_paper_swing_step(duration), landergait::InputError);
  }
}

TEST(FootPath, RejectsViaTimesOutsideTheStep) {
  const Vec3 end(0.1, 0.0, 0.0);
  const std::string late = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(20.0).with_forward(0.01).with_height(0.02), Via::at(120.0).with_forward(0.05).with_height(0.05)});
  });
  EXPECT_TRUE(contains(late, "via point 2 time = 120")) << late;
  EXPECT_TRUE(contains(late, "outside (0, 100)")) << late;
  const std::string early = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(-5.0).with_forward(0.01).with_height(0.02)});
  });
  EXPECT_TRUE(contains(early, "via point 1 time = -5")) << early;
  // The ends themselves are fixed knots, not via points.
  EXPECT_THROW(FootPath<double>(100.0, end, {Via::at(0.0).with_forward(0.0).with_height(0.01)}), landergait::InputError);
  EXPECT_THROW(FootPath<double>(100.0, end, {Via::at(100.0).with_forward(0.1).with_height(0.01)}), landergait::InputError);
}

TEST(FootPath, RejectsViaTimesNotStrictlyIncreasing) {
  const Vec3 end(0.1, 0.0, 0.0);
  const std::string message = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(20.0).with_forward(0.01).with_height(0.02), Via::at(60.0).with_forward(0.05).with_height(0.05), Via::at(40.0).with_forward(0.09).with_height(0.02)});
  });
  EXPECT_TRUE(contains(message, "via point 3 time = 40")) << message;
  EXPECT_TRUE(contains(message, "strictly increasing")) << message;
  EXPECT_THROW(FootPath<double>(100.0, end, {Via::at(20.0).with_forward(0.01).with_height(0.02), Via::at(20.0).with_forward(0.05).with_height(0.05)}),
               landergait::InputError);
}

TEST(FootPath, RejectsNonFiniteCoordinates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Vec3 end(0.1, 0.0, 0.0);
  const std::string forward = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(20.0).with_forward(nan).with_height(0.02)});
  });
  EXPECT_TRUE(contains(forward, "via point 1 forward x = nan")) << forward;
  const std::string height = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(20.0).with_forward(0.01).with_height(0.02), Via::at(50.0).with_forward(0.05).with_height(inf)});
  });
  EXPECT_TRUE(contains(height, "via point 2 height z = inf")) << height;
  const std::string time = invalid_argument_message([&] {
    FootPath<double>(100.0, end, {Via::at(nan).with_forward(0.01).with_height(0.02)});
  });
  EXPECT_TRUE(contains(time, "via point 1 time = nan")) << time;
  const std::string end_z =
      invalid_argument_message([&] { FootPath<double>(100.0, Vec3(0.1, 0.0, nan), {}); });
  EXPECT_TRUE(contains(end_z, "end position z = nan")) << end_z;
}

TEST(FootPath, RejectsBadParametersAndSampleCounts) {
  FootPath<double> path = paper_swing_step();
  EXPECT_THROW(path.set_parameters(Vector::Zero(4)), landergait::InputError);
  Vector theta = path.parameters();
  theta(1) = 150.0;  // t2 beyond the 100 s step
  const std::string late = invalid_argument_message([&] { path.set_parameters(theta); });
  EXPECT_TRUE(contains(late, "via point 2 time = 150")) << late;
  EXPECT_EQ(path.parameters(), paper_swing_step().parameters());  // unchanged after the error
  for (int count : {0, -1}) {
    EXPECT_THROW(path.sample(count), landergait::InputError);
    EXPECT_THROW(path.sample_jacobian(count), landergait::InputError);
  }
  EXPECT_THROW(path.evaluate(100.5), landergait::InputError);
  EXPECT_THROW(path.evaluate(-0.5), landergait::InputError);
  EXPECT_THROW(path.axis(3), landergait::InputError);
}

}  // namespace
}  // namespace landergait
