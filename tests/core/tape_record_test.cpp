// The tape's one-step record of a one/two-operand statement (tape_scalar.hpp)
// against the general push/close form, the adjoints' rule across rewinds
// (sweep_and_clear leaves a swept sample's adjoints zero, rewind keeps the
// buffer and zeroes only what a plain sweep left), and the factor-once elimination of
// the distribution's KKT system (foot_force_distribution.hpp, DenseLu)
// against the one-pass elimination it replaced, to the last bit; and |x|'s
// slope on the tape against ceres::abs's at both zeros.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

/// d out / d (x, y) of out = sum over n steps of the statements below, on `tape`.
std::array<double, 2> sweep_back(Tape& tape, int out, int x, int y) {
  tape.reset_adjoints();
  tape.adjoint[static_cast<std::size_t>(out)] = 1.0;
  tape.sweep(0);
  return {tape.adjoint[static_cast<std::size_t>(x)], tape.adjoint[static_cast<std::size_t>(y)]};
}

}  // namespace

TEST(TapeRecord, IsPushAndCloseAndGrowsPastItsCapacity) {
  // Past the initial buffers (2^16 operations, 2^15 statements) so both grow
  // while recording; constants (-1) and zero partials leave no operand.
  Tape a, b;
  const int n = 70000;
  const int xa = a.close(), ya = a.close();
  const int xb = b.close(), yb = b.close();
  int last_a = ya, last_b = yb;
  double dx = 0.0, dy = 1.0;  // d last / d (x, y), carried forward
  for (int k = 0; k < n; ++k) {
    const double p = k % 1000 == 500 ? 0.0 : (k % 2 == 0 ? 1.0 : -1.0), q = k % 7 == 0 ? 0.0 : -0.5;
    const int c = k % 3 == 0 ? -1 : xa;
    const int ra = k % 2 == 0 ? a.record(last_a, p, c, q) : a.record(last_a, p);
    if (k % 2 == 0) {
      b.push(last_b, p);
      b.push(k % 3 == 0 ? -1 : xb, q);
    } else {
      b.push(last_b, p);
    }
    const int rb = b.close();
    ASSERT_EQ(ra, rb);
    ASSERT_EQ(a.operation_count(), b.operation_count()) << "statement " << k;
    last_a = ra;
    last_b = rb;
    dx = p * dx + (k % 2 == 0 && c >= 0 ? q : 0.0);
    dy = p * dy;
  }
  EXPECT_EQ(a.size(), n + 2);
  const auto ga = sweep_back(a, last_a, xa, ya), gb = sweep_back(b, last_b, xb, yb);
  EXPECT_EQ(ga[0], gb[0]);
  EXPECT_EQ(ga[1], gb[1]);
  EXPECT_EQ(ga[0], dx);  // sums of +-0.5: exact in either order
  EXPECT_EQ(ga[1], dy);
}

namespace {

using KktMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 30, 30>;
using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 30, 1>;
using KktColumns = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 30, 3>;

/// The one-pass elimination solve_dense was (b eliminated with A), written out.
#if defined(__GNUC__)
__attribute__((noinline))
#endif
KktVector one_pass_solve(KktMatrix M, KktVector x) {
  const Eigen::Index n = M.rows();
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index pivot = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(M(r, c)) > std::abs(M(pivot, c))) pivot = r;
    M.row(c).swap(M.row(pivot));
    std::swap(x(c), x(pivot));
    for (Eigen::Index r = c + 1; r < n; ++r) {
      const double f = M(r, c) / M(c, c);
      M.row(r).tail(n - c) -= f * M.row(c).tail(n - c);
      x(r) -= f * x(c);
    }
  }
  for (Eigen::Index c = n - 1; c >= 0; --c) {
    double sum = x(c);
    for (Eigen::Index k = c + 1; k < n; ++k) sum -= M(c, k) * x(k);
    x(c) = sum / M(c, c);
  }
  return x;
}

#if defined(__GNUC__)
__attribute__((noinline))
#endif
void check_dense_lu(const KktMatrix& A, const KktColumns& B) {
  const Eigen::Index n = A.rows();
  const detail::DenseLu<double, 30> lu(A);
  const KktColumns X = lu.solve(B), Y = lu.solve_transposed(B);
  for (Eigen::Index j = 0; j < 3; ++j) {
    const KktVector x = one_pass_solve(A, B.col(j));
    for (Eigen::Index r = 0; r < n; ++r) EXPECT_EQ(X(r, j), x(r)) << "n " << n << " row " << r;
  }
  const KktVector x0 = one_pass_solve(A, B.col(0));
  const KktVector z = detail::solve_dense<double, 30>(A, B.col(0));
  KktVector v = B.col(0);
  const detail::DenseLu<double, 30> with_b(A, v);
  for (Eigen::Index r = 0; r < n; ++r) {
    EXPECT_EQ(z(r), x0(r)) << "n " << n << " row " << r;
    EXPECT_EQ(v(r), x0(r)) << "n " << n << " row " << r;
  }
  EXPECT_LT((A * X - B).norm(), 1e-12 * (1.0 + X.norm()) * static_cast<double>(n)) << "n " << n;
  EXPECT_LT((A.transpose() * Y - B).norm(), 1e-12 * (1.0 + Y.norm()) * static_cast<double>(n)) << "n " << n;
}

}  // namespace

/// A sample of `length` statements on x, y (and a node of two outputs), its
/// output's index: longer samples reach past the adjoints of shorter ones.
int record_sample(const Taped& x, const Taped& y, int length) {
  Taped z = x * y + Taped(0.5);
  for (int k = 0; k < length; ++k) z = k % 2 == 0 ? z * x + y : sin(z) - y * Taped(0.25 * k);
  const double v[2] = {z.a, x.a};
  const std::int32_t in[2] = {z.index, x.index};
  const auto reverse = [](const void*, const double* values, const std::int32_t* inputs, const double* bar, double* a) {
    a[inputs[0]] += bar[0] * values[1] + bar[1];  // outputs z x, z + x
    a[inputs[1]] += bar[0] * values[0] + bar[1];
  };
  const int first = autodiff::Tape::active()->node(reverse, nullptr, v, 2, in, 2, 2);
  return (Taped(v[0] * v[1], first) * Taped(v[0] + v[1], first + 1)).index;
}

TEST(TapeAdjoints, SweepAndClearLeavesRewoundSamplesZero) {
  // Samples of several lengths after a shared part, each swept back to it
  // and rewound, the adjoints kept across them: the shared adjoints are
  // those of fresh tapes' sums, bit for bit, and every adjoint past the
  // shared part is zero after each sweep_and_clear.
  const std::array<int, 5> lengths{{40, 7, 90, 3, 60}};
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const Taped x = Taped::variable(0.7), y = Taped::variable(-0.4);
  const Taped u = x * y, w = sin(x) + y;  // the shared part
  const int shared = tape.size();
  tape.reset_adjoints();
  double ref_x = 0.0, ref_y = 0.0;
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    const double weight = 0.5 + static_cast<double>(s);
    const int out = record_sample(u, w, lengths[s]);
    tape.extend_adjoints();
    ASSERT_GE(tape.adjoint.size(), static_cast<std::size_t>(tape.size()));
    for (std::size_t i = static_cast<std::size_t>(shared); i < tape.adjoint.size(); ++i) ASSERT_EQ(tape.adjoint[i], 0.0) << "sample " << s << ", " << i;
    tape.adjoint[static_cast<std::size_t>(out)] = weight;
    tape.sweep_and_clear(shared);
    for (std::size_t i = static_cast<std::size_t>(shared); i < tape.adjoint.size(); ++i) EXPECT_EQ(tape.adjoint[i], 0.0) << "sample " << s << ", " << i;
    tape.rewind(shared);
    // The same sample alone on a fresh tape, swept to its inputs.
    Tape fresh;
    const autodiff::ActiveTape on_fresh(fresh);
    const Taped fx = Taped::variable(0.7), fy = Taped::variable(-0.4);
    const Taped fu = fx * fy, fw = sin(fx) + fy;
    const int fout = record_sample(fu, fw, lengths[s]);
    fresh.reset_adjoints();
    fresh.adjoint[static_cast<std::size_t>(fout)] = weight;
    fresh.sweep(0);
    ref_x += fresh.adjoint[static_cast<std::size_t>(fx.index)];
    ref_y += fresh.adjoint[static_cast<std::size_t>(fy.index)];
  }
  tape.sweep(0);
  EXPECT_NEAR(tape.adjoint[static_cast<std::size_t>(x.index)], ref_x, 1e-13 * std::abs(ref_x));
  EXPECT_NEAR(tape.adjoint[static_cast<std::size_t>(y.index)], ref_y, 1e-13 * std::abs(ref_y));
  EXPECT_NE(ref_x, 0.0);
}

TEST(TapeAbs, TakesCeresSlopeOnBothSidesOfZero) {
  // |x|'s slope on the tape is ceres::abs's, copysign(1, x): at -0 it is -1
  // (a rate of exactly zero under a negative force), so recorded templates
  // and evaluate_rows' Jets take the same branch at the kink.
  for (const double v : {-2.5, -0.0, 0.0, 1.5}) {
    Tape tape;
    const autodiff::ActiveTape on(tape);
    const Taped x = Taped::variable(v);
    const Taped y = abs(x);
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(y.index)] = 1.0;
    tape.sweep(0);
    const ceres::Jet<double, 1> j = abs(ceres::Jet<double, 1>(v, 0));
    EXPECT_EQ(y.a, j.a) << v;
    EXPECT_EQ(tape.adjoint[static_cast<std::size_t>(x.index)], j.v(0)) << v;
    EXPECT_EQ(tape.adjoint[static_cast<std::size_t>(x.index)], std::copysign(1.0, v)) << v;
  }
}

TEST(TapeAdjoints, RewindAfterAPlainSweepZeroesTheRewoundAdjoints) {
  // A plain sweep leaves the sample's adjoints non-zero: rewind zeroes them,
  // so the next, shorter sample starts from zeros too.
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const Taped x = Taped::variable(0.7), y = Taped::variable(-0.4);
  const int shared = tape.size();
  tape.reset_adjoints();
  const int out = record_sample(x, y, 30);
  tape.extend_adjoints();
  tape.adjoint[static_cast<std::size_t>(out)] = 1.0;
  tape.sweep(shared);
  bool dirty = false;
  for (std::size_t i = static_cast<std::size_t>(shared); i < tape.adjoint.size(); ++i) dirty = dirty || tape.adjoint[i] != 0.0;
  EXPECT_TRUE(dirty);
  tape.rewind(shared);
  for (std::size_t i = static_cast<std::size_t>(shared); i < tape.adjoint.size(); ++i) EXPECT_EQ(tape.adjoint[i], 0.0) << i;
  record_sample(x, y, 5);
  tape.extend_adjoints();
  for (std::size_t i = static_cast<std::size_t>(shared); i < tape.adjoint.size(); ++i) EXPECT_EQ(tape.adjoint[i], 0.0) << i;
}

TEST(DenseLu, SolvesAsTheOnePassEliminationAndTransposed) {
  // DenseLu's solve (and solve_dense, and the constructor with b) must give
  // the one-pass elimination's bits; its transposed solve A^T Y = B holds to
  // round-off.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 5, 18, 30}) {
    const KktMatrix A = KktMatrix::NullaryExpr(n, n, [&]() { return u(rng); });
    const KktColumns B = KktColumns::NullaryExpr(n, 3, [&]() { return u(rng); });
    check_dense_lu(A, B);
  }
}
