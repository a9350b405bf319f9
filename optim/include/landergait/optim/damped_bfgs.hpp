#pragma once
// Dense damped BFGS approximation of a Hessian (Powell's damping, Nocedal &
// Wright, Procedure 18.2), kept in scaled variables x~ = x / d. Ipopt's
// `hessian_approximation: dense-bfgs` supplies it through TNLP::eval_h: for
// a handful of variables a dense n x n matrix costs nothing next to one
// energy gradient, and it keeps curvature that the limited-memory update
// forgets after its few pairs.

#include <Eigen/Dense>

namespace landergait::optim {

class DampedBfgs {
 public:
  // Eigenvalues of the scaled matrix are kept at least this fraction of the largest.
  static constexpr double kEigenvalueFloor = 1e-8;

  // `scales` d > 0: the variables' nominal sizes; the update and its initial
  // matrix (identity until the first pair) live in x / d.
  explicit DampedBfgs(const Eigen::VectorXd& scales);

  // One secant pair in the problem's own variables: s = x+ - x, y = the
  // change of the gradient (of the Lagrangian) along s. Returns false and
  // keeps the matrix when the pair carries no information (s = 0 or y = 0 or
  // not finite). With s'y < 0.2 s'Bs, y is damped towards Bs, so the matrix
  // stays symmetric positive definite whatever the curvature (numerically
  // too: see kEigenvalueFloor).
  bool update(const Eigen::VectorXd& s, const Eigen::VectorXd& y);

  // The approximation in the problem's own variables: D^-1 B~ D^-1.
  Eigen::MatrixXd hessian() const;

  int updates() const { return updates_; }
  int damped_updates() const { return damped_; }

 private:
  Eigen::VectorXd scales_;
  Eigen::MatrixXd b_;  // in scaled variables
  int updates_ = 0;
  int damped_ = 0;
};

}  // namespace landergait::optim
