// The swing spline's linear solve as one tape node (autodiff/dense_solve_node.hpp,
// QuinticSpline<Taped>): against the recorded elimination (PartialPivLU on
// the tape) with every output seeded, and the spline's coefficients on the
// tape against the double spline (the same bits), ceres::Jet and central
// differences on every knot time and value.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <random>
#include <vector>

#include "landergait/autodiff/dense_solve_node.hpp"
#include "landergait/common/lu_solve.hpp"
#include "landergait/trajectory/quintic_spline.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;
using autodiff::TapedMatrix;
using autodiff::TapedVector;

namespace {

constexpr int kSize = 12;

/// A well-conditioned system whose entries depend on four variables (some
/// entries constant, as in the spline's), and its right-hand side.
struct System {
  TapedMatrix A;
  TapedVector b;
  std::vector<Taped> inputs;
};
System make_system() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  System s;
  for (int k = 0; k < 4; ++k) s.inputs.push_back(Taped::variable(0.5 + 0.3 * k));
  s.A.resize(kSize, kSize);
  for (int i = 0; i < kSize; ++i)
    for (int j = 0; j < kSize; ++j) {
      const double c = u(rng);
      const int k = (i + 2 * j) % 5;  // 4: a constant entry
      s.A(i, j) = (i == j ? Taped(4.0) : Taped(0.0)) + (k < 4 ? c * s.inputs[static_cast<std::size_t>(k)] * s.inputs[static_cast<std::size_t>((k + 1) % 4)] : Taped(c));
    }
  s.b.resize(kSize);
  for (int i = 0; i < kSize; ++i) {
    s.inputs.push_back(Taped::variable(u(rng)));
    s.b(i) = s.inputs.back() * (i % 3 == 0 ? s.inputs[0] : Taped(1.0));
  }
  return s;
}

/// x and, per output i, d x_i / d every input.
std::pair<Eigen::VectorXd, Eigen::MatrixXd> solve_and_adjoints(bool node) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const System s = make_system();
  const TapedVector x = node ? autodiff::dense_solve(s.A, s.b) : lu_solve(Eigen::PartialPivLU<TapedMatrix>(s.A), s.b);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  Eigen::VectorXd value(kSize);
  Eigen::MatrixXd d(kSize, static_cast<Eigen::Index>(s.inputs.size()));
  for (int i = 0; i < kSize; ++i) {
    value(i) = x(i).a;
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(x(i).index)] = 1.0;
    tape.sweep(0);
    for (std::size_t k = 0; k < s.inputs.size(); ++k)
      d(i, static_cast<Eigen::Index>(k)) = tape.adjoint[static_cast<std::size_t>(s.inputs[k].index)];
  }
  return {value, d};
}

TEST(SplineSystemNode, AdjointsAreTheRecordedElimination) {
  const auto [ref_x, ref] = solve_and_adjoints(false);
  const auto [x, d] = solve_and_adjoints(true);
  for (int i = 0; i < kSize; ++i) EXPECT_NEAR(x(i), ref_x(i), 1e-13 * std::max(1.0, std::abs(ref_x(i)))) << i;
  const double scale = ref.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index k = 0; k < d.cols(); ++k) EXPECT_NEAR(d(i, k), ref(i, k), 1e-12 * scale) << "output " << i << ", input " << k;
}

TEST(SplineSystemNode, ConstantSystemRecordsNothing) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  TapedMatrix A = TapedMatrix::Identity(3, 3) * Taped(2.0);
  TapedVector b(3);
  b << Taped(1.0), Taped(-2.0), Taped(4.0);
  const TapedVector x = autodiff::dense_solve(A, b);
  EXPECT_EQ(tape.size(), 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(x(i).constant());
    EXPECT_EQ(x(i).a, b(i).a / 2.0);
  }
}

// ---- the spline on the tape ----

const std::vector<double> kTimes{0.0, 0.45, 1.1, 1.5, 2.2};
const std::vector<double> kValues{0.0, 0.12, 0.3, 0.21, 0.05};

/// A weighted sum of the spline's normalised coefficients (every one seeded).
template <class S> S weighted_coefficients(const QuinticSpline<S>& spline) {
  const auto& c = spline.normalised_coefficients();
  S sum(0.0);
  for (Eigen::Index k = 0; k < c.cols(); ++k)
    for (Eigen::Index j = 0; j < 6; ++j) sum += S(std::sin(1.0 + static_cast<double>(6 * k + j))) * c(j, k);
  return sum;
}

/// Knot times and values, end velocity and acceleration as given (theta: times, then values).
template <class S> QuinticSpline<S> spline_of(const std::vector<S>& theta) {
  const std::size_t n = kTimes.size();
  SplineEndConditions<S> ends;
  ends.start_velocity = S(0.2);
  ends.end_acceleration = S(-0.4);
  return QuinticSpline<S>(std::vector<S>(theta.begin(), theta.begin() + static_cast<long>(n)),
                          std::vector<S>(theta.begin() + static_cast<long>(n), theta.end()), ends);
}

std::vector<double> knots() {
  std::vector<double> theta = kTimes;
  theta.insert(theta.end(), kValues.begin(), kValues.end());
  return theta;
}

TEST(SplineSystemNode, SplineOnTheTapeHasTheDoubleSplinesBits) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> theta;
  for (double v : knots()) theta.push_back(Taped::variable(v));
  const QuinticSpline<Taped> taped = spline_of(theta);
  const QuinticSpline<double> plain = spline_of(knots());
  EXPECT_EQ(tape.node_count(), 1u);
  const auto& a = taped.normalised_coefficients();
  const auto& b = plain.normalised_coefficients();
  for (Eigen::Index k = 0; k < b.cols(); ++k)
    for (Eigen::Index j = 0; j < 6; ++j) EXPECT_EQ(a(j, k).a, b(j, k)) << k << ", " << j;
}

TEST(SplineSystemNode, SplineAdjointsAreJetsAndCentralDifferences) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> x = knots();
  std::vector<Taped> theta;
  for (double v : x) theta.push_back(Taped::variable(v));
  const Taped y = weighted_coefficients(spline_of(theta));
  tape.reset_adjoints();
  tape.adjoint[static_cast<std::size_t>(y.index)] = 1.0;
  tape.sweep(0);
  using J = ceres::Jet<double, 10>;
  std::vector<J> jets;
  for (std::size_t k = 0; k < x.size(); ++k) jets.push_back(J(x[k], static_cast<int>(k)));
  const J yj = weighted_coefficients(spline_of(jets));
  const double scale = yj.v.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double g = tape.adjoint[static_cast<std::size_t>(theta[k].index)];
    EXPECT_NEAR(g, yj.v(static_cast<int>(k)), 1e-12 * scale) << "knot " << k;
    const double h = 1e-6;
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const double fd = (weighted_coefficients(spline_of(plus)) - weighted_coefficients(spline_of(minus))) / (2 * h);
    EXPECT_NEAR(g, fd, 1e-6 * scale) << "knot " << k;
  }
}

}  // namespace
