#pragma once
// One finite-difference helper for the tests (in the manner of Crocoddyl's
// NumDiff): central differences of a function of a scalar or of a vector,
// with the step rule and the stencil a test needs, and a comparison of an
// exact derivative with the differences that names the worst entry. Every
// test keeps its own tolerance (from its numerics); this file only does the
// arithmetic, the same arithmetic each test used to write out by hand.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <type_traits>
#include <utility>

namespace landergait::numdiff {

/// The step for coordinate k of value x.
using StepRule = std::function<double(Eigen::Index k, double x)>;
/// h, whatever the coordinate.
inline StepRule fixed_step(double h) {
  return [h](Eigen::Index, double) { return h; };
}
/// relative (offset + |x|): relative to x, floored at relative * offset.
inline StepRule relative_step(double relative, double offset = 1.0) {
  return [relative, offset](Eigen::Index, double x) { return relative * (offset + std::abs(x)); };
}

/// Central stencils: three points (error O(h^2)), five (O(h^4)) or nine (O(h^8)).
enum class Stencil { ThreePoint, FivePoint, NinePoint };

namespace detail {
inline double plain(double v) { return v; }
template <class D> typename D::PlainObject plain(const Eigen::DenseBase<D>& v) { return v.derived(); }
}  // namespace detail

/// d f / d t at t by central differences with step h; f maps a double to a
/// double or to any Eigen vector or matrix.
template <class F> auto central_derivative(F&& f, double t, double h, Stencil stencil = Stencil::ThreePoint) {
  using detail::plain;
  if (stencil == Stencil::ThreePoint) return plain((plain(f(t + h)) - plain(f(t - h))) / (2 * h));
  if (stencil == Stencil::FivePoint)
    return plain((8.0 * (plain(f(t + h)) - plain(f(t - h))) - (plain(f(t + 2 * h)) - plain(f(t - 2 * h)))) / (12.0 * h));
  static const double c[4] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  auto s = plain(c[0] * (plain(f(t + h)) - plain(f(t - h))));
  for (int k = 2; k <= 4; ++k) s += c[k - 1] * (plain(f(t + k * h)) - plain(f(t - k * h)));
  return plain(s / h);
}

/// The Jacobian (m x n) of f: R^n -> R^m at x, column k by central
/// differences along x_k with the step step(k, x_k). f returns an Eigen vector,
/// or a double (then the Jacobian is 1 x n: the gradient's transpose).
template <class F>
Eigen::MatrixXd central_jacobian(F&& f, const Eigen::VectorXd& x, const StepRule& step,
                                 Stencil stencil = Stencil::ThreePoint) {
  Eigen::MatrixXd J;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const auto along = [&](double xk) {
      Eigen::VectorXd y = x;
      y(k) = xk;
      return f(std::as_const(y));
    };
    const auto column = central_derivative(along, x(k), step(k, x(k)), stencil);
    if constexpr (std::is_same_v<std::decay_t<decltype(column)>, double>) {
      if (k == 0) J.resize(1, x.size());
      J(0, k) = column;
    } else {
      if (k == 0) J.resize(column.size(), x.size());
      J.col(k) = column;
    }
  }
  return J;
}

/// The gradient of a scalar f at x by central differences.
template <class F>
Eigen::VectorXd central_gradient(F&& f, const Eigen::VectorXd& x, const StepRule& step,
                                 Stencil stencil = Stencil::ThreePoint) {
  return central_jacobian(std::forward<F>(f), x, step, stencil).transpose();
}

/// The worst entry of a comparison of an exact derivative with differences
/// (the largest |exact - differences| / tolerance) and how many entries fail.
struct Mismatch {
  Eigen::Index row = -1, col = -1;  ///< of the worst entry; -1: nothing compared
  double exact = 0.0, differences = 0.0, tolerance = 0.0;
  double ratio = 0.0;               ///< |exact - differences| / tolerance of the worst entry
  Eigen::Index failures = 0;        ///< entries with |exact - differences| > tolerance (or NaN)
  bool ok() const { return failures == 0; }
};

inline std::ostream& operator<<(std::ostream& o, const Mismatch& m) {
  return o << m.failures << " entries fail; worst (" << m.row << ", " << m.col << "): exact " << m.exact
           << ", differences " << m.differences << ", |error| " << std::abs(m.exact - m.differences)
           << " against tolerance " << m.tolerance;
}

/// Compares every entry: tolerance(row, col, exact, differences) is its
/// bound, and an entry passes when |exact - differences| <= the bound (as
/// EXPECT_NEAR). Matrices of different shapes fail whole.
template <class Tolerance>
Mismatch worst_mismatch(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& differences, Tolerance&& tolerance) {
  Mismatch worst;
  if (exact.rows() != differences.rows() || exact.cols() != differences.cols()) {
    worst.failures = std::max<Eigen::Index>(1, exact.size());
    worst.ratio = std::numeric_limits<double>::infinity();
    return worst;
  }
  for (Eigen::Index c = 0; c < exact.cols(); ++c)
    for (Eigen::Index r = 0; r < exact.rows(); ++r) {
      const double e = exact(r, c), d = differences(r, c);
      const double tol = tolerance(r, c, e, d);
      const double err = std::abs(e - d);
      const bool pass = err <= tol;
      const double ratio = pass ? (tol > 0.0 ? err / tol : 0.0)
                                : (tol > 0.0 && !std::isnan(err) ? err / tol : std::numeric_limits<double>::infinity());
      if (!pass) ++worst.failures;
      if (worst.row < 0 || ratio > worst.ratio) worst = {r, c, e, d, tol, ratio, worst.failures};
    }
  return worst;
}

/// Column-wise relative error of a against differences b:
/// max_j ||a_j - b_j||_inf / max(||b_j||_inf, floor); with floor 0 a zero
/// column of b compares absolutely.
inline double column_relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const double scale = std::max(floor, b.col(j).cwiseAbs().maxCoeff());
    const double error = (a.col(j) - b.col(j)).cwiseAbs().maxCoeff();
    worst = std::max(worst, scale == 0.0 ? error : error / scale);
  }
  return worst;
}

}  // namespace landergait::numdiff
