#pragma once
// Dense damped BFGS approximation of a Hessian (Powell's damping, Nocedal &
// Wright, Procedure 18.2), kept in scaled variables x~ = x / d. Ipopt's
// `hessian_approximation: dense-bfgs` supplies it through TNLP::eval_h: for
// a handful of variables a dense n x n matrix costs nothing next to one
// energy gradient, and it keeps curvature that the limited-memory update
// forgets after its few pairs.

#include <Eigen/Dense>

#include "landergait/optim/sparsity.hpp"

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
  const Eigen::VectorXd& scales() const { return scales_; }
  int damped_updates() const { return damped_; }

 private:
  Eigen::VectorXd scales_;
  Eigen::MatrixXd b_;  // in scaled variables
  int updates_ = 0;
  int damped_ = 0;
};

// The pairs Ipopt's TNLP::eval_h offers, sorted by phase. Ipopt asks for the
// Hessian of obj_factor * f + lambda' g; in its restoration phase obj_factor
// is 0, the objective term is absent, and lambda are the restoration
// problem's multipliers. A pair from such a call is not a secant of the
// Lagrangian the main matrix approximates, so it must not enter it: each
// phase keeps its own matrix and its own last point (a pair spans two calls
// of the same phase), and the restoration phase gets its own approximation
// of lambda' g''.
class LagrangianBfgs {
 public:
  LagrangianBfgs(const Eigen::VectorXd& scales, JacobianStructure structure);
  // Starts the Lagrangian's matrix from `warm` (a previous solve's, same
  // variables and scales) instead of the identity; its first pair then
  // updates that matrix (no initial rescaling).
  LagrangianBfgs(const DampedBfgs& warm, JacobianStructure structure);
  // At x, with the objective's gradient and the Jacobian's values (in
  // `structure` order) there: takes the secant pair from this phase's last
  // point, y = obj_factor (grad - grad_last) + (J - J_last)' lambda (this
  // call's multipliers, one per row), and returns this phase's matrix.
  const Eigen::MatrixXd& hessian_at(const Eigen::VectorXd& x, const Eigen::VectorXd& grad,
                                    const Eigen::VectorXd& jacobian_values, double obj_factor, const double* lambda);
  // obj_factor > 0 (the Lagrangian) and obj_factor = 0 (restoration: lambda' g'').
  const DampedBfgs& lagrangian() const { return lagrangian_.bfgs; }
  const DampedBfgs& restoration() const { return restoration_.bfgs; }

 private:
  struct Phase {
    DampedBfgs bfgs;
    Eigen::VectorXd x, grad, jacobian_values;  // the last point of this phase
  };
  JacobianStructure structure_;
  Phase lagrangian_, restoration_;
  Eigen::VectorXd y_;
  Eigen::MatrixXd h_;
};

}  // namespace landergait::optim
