// One quintic segment's state at a time as one tape node
// (quintic_segment_state, core/src/trajectory/spline_sample_node.cpp):
// against the same template recorded operation by operation
// (quintic_column_state on Taped) with every output seeded, by central
// differences on every input, with constant inputs, and QuinticSpline<Taped>
// against the double spline (the same bits, at knots too); its layout's
// walks against its declared counts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/trajectory/quintic_spline.hpp"
#include "landergait/trajectory/spline_sample_node.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

constexpr int kInputs = 9;  // a_0..a_5, t0, t1, t
using Inputs = std::array<double, kInputs>;
const Inputs kAt{{0.3, -1.2, 2.5, 0.7, -3.1, 1.9, 0.4, 1.15, 0.83}};

/// The state of the segment with coefficients, times x, each through a
/// product with a second variable (so the inputs are on the tape as results,
/// not only as variables) or, with `node`, the tape node.
struct Recorded {
  std::array<double, 4> value{};
  std::array<std::array<double, kInputs>, 4> adjoint{};  // d output / d x_i
  int nodes = 0;
};
Recorded record(const Inputs& x, bool node) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::array<Taped, kInputs> v;
  for (int i = 0; i < kInputs; ++i) v[static_cast<std::size_t>(i)] = Taped::variable(x[static_cast<std::size_t>(i)]);
  const Taped one = Taped::variable(1.0);
  Eigen::Matrix<Taped, 6, Eigen::Dynamic> c(6, 2);
  for (int j = 0; j < 6; ++j) {
    c(j, 0) = Taped(0.0);
    c(j, 1) = v[static_cast<std::size_t>(j)] * one;
  }
  const Taped t0 = v[6] * one, t1 = v[7] * one, t = v[8] * one;
  const QuinticState<Taped> s = node ? quintic_segment_state(c, 1, t0, t1, t) : quintic_column_state(c.col(1), t0, t1, t);
  Recorded r;
  r.nodes = static_cast<int>(tape.node_count());
  const std::array<Taped, 4> y{{s.position, s.velocity, s.acceleration, s.jerk}};
  for (std::size_t d = 0; d < 4; ++d) {
    r.value[d] = y[d].a;
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(y[d].index)] = 1.0;
    tape.sweep(0);
    for (std::size_t i = 0; i < kInputs; ++i) r.adjoint[d][i] = tape.adjoint[static_cast<std::size_t>(v[i].index)];
  }
  return r;
}

std::array<double, 4> state_of(const Inputs& x) {
  const QuinticState<double> s = quintic_column_state(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(x.data()), x[6], x[7], x[8]);
  return {{s.position, s.velocity, s.acceleration, s.jerk}};
}

}  // namespace

TEST(SplineSampleNode, IsTheRecordedTemplate) {
  const Recorded ref = record(kAt, false);
  const Recorded got = record(kAt, true);
  EXPECT_EQ(ref.nodes, 0);
  EXPECT_EQ(got.nodes, 1);
  for (std::size_t d = 0; d < 4; ++d) {
    EXPECT_EQ(got.value[d], ref.value[d]) << "order " << d;  // the same operations on the same values
    double scale = 0.0;
    for (double a : ref.adjoint[d]) scale = std::max(scale, std::abs(a));
    ASSERT_GT(scale, 0.0);
    for (std::size_t i = 0; i < kInputs; ++i) EXPECT_NEAR(got.adjoint[d][i], ref.adjoint[d][i], 1e-12 * scale) << "order " << d << ", input " << i;
  }
}

TEST(SplineSampleNode, AdjointsAreCentralDifferences) {
  const Recorded got = record(kAt, true);
  for (std::size_t i = 0; i < kInputs; ++i) {
    const double step = 1e-6 * std::max(1.0, std::abs(kAt[i]));
    Inputs plus = kAt, minus = kAt;
    plus[i] += step;
    minus[i] -= step;
    const std::array<double, 4> yp = state_of(plus), ym = state_of(minus);
    for (std::size_t d = 0; d < 4; ++d) {
      const double fd = (yp[d] - ym[d]) / (2.0 * step);
      EXPECT_NEAR(got.adjoint[d][i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "order " << d << ", input " << i;
    }
  }
}

TEST(SplineSampleNode, WalksItsDeclaredInputsAndOutputs) {
  // The node keeps every input its walk lists, no more, in this test's order.
  const Eigen::Matrix<double, 6, 1> a = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(kAt.data());
  std::vector<double> walked;
  spline_sample_node_detail::for_each_input(a, kAt[6], kAt[7], kAt[8], [&](double x) { walked.push_back(x); });
  ASSERT_EQ(walked.size(), static_cast<std::size_t>(spline_sample_node_detail::kInputCount));
  EXPECT_EQ(walked, std::vector<double>(kAt.begin(), kAt.end()));
  QuinticState<double> s;
  int outputs = 0;
  spline_sample_node_detail::for_each_output(s, [&](double& /*y*/) { ++outputs; });
  EXPECT_EQ(outputs, spline_sample_node_detail::kOutputCount);
}

TEST(SplineSampleNode, ConstantInputsRecordNothing) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  Eigen::Matrix<Taped, 6, Eigen::Dynamic> c(6, 1);
  for (int j = 0; j < 6; ++j) c(j, 0) = Taped(kAt[static_cast<std::size_t>(j)]);
  const QuinticState<Taped> s = quintic_segment_state(c, 0, Taped(kAt[6]), Taped(kAt[7]), Taped(kAt[8]));
  EXPECT_EQ(tape.size(), 0);
  const std::array<double, 4> y = state_of(kAt);
  const std::array<Taped, 4> got{{s.position, s.velocity, s.acceleration, s.jerk}};
  for (std::size_t d = 0; d < 4; ++d) {
    EXPECT_TRUE(got[d].constant());
    EXPECT_EQ(got[d].a, y[d]);
  }
}

TEST(SplineSampleNode, TapedSplineEvaluatesToTheDoubleSplinesBits) {
  const std::vector<double> times{0.0, 0.45, 1.1, 1.5, 2.2};
  const std::vector<double> values{0.0, 0.12, 0.3, 0.21, 0.05};
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> taped_times, taped_values;
  for (double t : times) taped_times.push_back(Taped::variable(t));
  for (double y : values) taped_values.push_back(Taped::variable(y));
  const QuinticSpline<Taped> taped(taped_times, taped_values);
  const QuinticSpline<double> plain(times, values);
  // Inside segments, and at every knot (a knot starts the next segment; the last ends the last).
  std::vector<double> at{0.1, 0.7, 1.3, 2.0};
  at.insert(at.end(), times.begin(), times.end());
  for (double t : at) {
    const std::size_t nodes = tape.node_count();
    const QuinticState<Taped> a = taped.evaluate(Taped::variable(t));
    const QuinticState<double> b = plain.evaluate(t);
    EXPECT_EQ(tape.node_count(), nodes + 1) << t;
    EXPECT_EQ(a.position.a, b.position) << t;
    EXPECT_EQ(a.velocity.a, b.velocity) << t;
    EXPECT_EQ(a.acceleration.a, b.acceleration) << t;
    EXPECT_EQ(a.jerk.a, b.jerk) << t;
  }
}
