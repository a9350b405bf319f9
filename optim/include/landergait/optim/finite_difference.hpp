#pragma once
// Central finite differences for blocks a component does not differentiate.

#include <functional>

#include <Eigen/Core>

namespace landergait::optim {

struct FiniteDifferenceOptions {
  // h_i = relative_step * max(|x_i|, minimum_scale). The default cbrt(DBL_EPSILON)
  // balances truncation O(h^2) against round-off O(eps/h) for central differences.
  double relative_step = 6.0554544523933395e-06;
  // Keeps the step from collapsing to zero for x_i near 0.
  double minimum_scale = 1.0;
  // Never evaluate outside [lower, upper]: near a bound fall back to a one-sided
  // (first-order) difference on the side that stays inside, with a shorter
  // step if the interval is narrower than h. A fixed variable (lower == upper)
  // is still differenced centrally, i.e. outside its bounds.
  bool respect_bounds = true;
};

// The step rule above, rounded so that (x + h) - x == h exactly.
double finite_difference_step(double x, const FiniteDifferenceOptions& options);

// Function of the full x writing its outputs into `out` (pre-sized, zeroed).
using VectorFunction = std::function<void(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> out)>;

// Differentiates f with respect to x[offset .. offset+columns) into jac
// (outputs x columns). lower/upper are the bounds of the full x.
void finite_difference_jacobian(const VectorFunction& f, const Eigen::VectorXd& x, int offset,
                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                const FiniteDifferenceOptions& options,
                                Eigen::Ref<Eigen::MatrixXd> jac);

}  // namespace landergait::optim
