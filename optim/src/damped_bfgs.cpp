#include "landergait/optim/damped_bfgs.hpp"

#include <stdexcept>
#include <utility>

namespace landergait::optim {

DampedBfgs::DampedBfgs(const Eigen::VectorXd& scales)
    : scales_(scales), b_(Eigen::MatrixXd::Identity(scales.size(), scales.size())) {
  if (!(scales_.array() > 0.0).all() || !scales_.allFinite())
    throw std::invalid_argument("DampedBfgs: every variable scale must be positive and finite");
}

bool DampedBfgs::update(const Eigen::VectorXd& s_raw, const Eigen::VectorXd& y_raw) {
  if (s_raw.size() != scales_.size() || y_raw.size() != scales_.size())
    throw std::invalid_argument("DampedBfgs::update: s and y must have one entry per variable");
  // x~ = x / d: s~ = s / d, and the gradient in x~ is d * gradient.
  const Eigen::VectorXd s = s_raw.cwiseQuotient(scales_);
  Eigen::VectorXd y = y_raw.cwiseProduct(scales_);
  if (!s.allFinite() || !y.allFinite() || s.squaredNorm() == 0.0 || y.squaredNorm() == 0.0) return false;

  // First pair: replace the identity by (y'y / s'y) I, the size of the
  // curvature along s (Nocedal & Wright, eq. 6.20), when that is positive.
  const double sy = s.dot(y);
  if (updates_ == 0 && sy > 0.0) b_ = (y.squaredNorm() / sy) * Eigen::MatrixXd::Identity(s.size(), s.size());

  const Eigen::VectorXd bs = b_ * s;
  const double sbs = s.dot(bs);
  if (!(sbs > 0.0)) return false;  // only by round-off: B is SPD
  if (sy < 0.2 * sbs) {  // Powell: r = theta y + (1 - theta) B s gives s'r = 0.2 s'Bs
    const double theta = 0.8 * sbs / (sbs - sy);
    y = theta * y + (1.0 - theta) * bs;
    ++damped_;
  }
  const double sr = s.dot(y);
  b_ += (y * y.transpose()) / sr - (bs * bs.transpose()) / sbs;
  b_ = 0.5 * (b_ + b_.transpose());  // keep round-off from breaking symmetry
  // Damping keeps B SPD in exact arithmetic, but where the true curvature
  // stays negative every damped pair leaves 0.2 of it, so the smallest
  // eigenvalue decays geometrically to round-off (about 60 such pairs). A
  // floor at kEigenvalueFloor times the largest keeps B numerically SPD
  // (condition at most 1e8); n is small, so the decomposition is cheap.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b_);
  const double floor = kEigenvalueFloor * eig.eigenvalues().cwiseAbs().maxCoeff();
  if (eig.eigenvalues().minCoeff() < floor)
    b_ = eig.eigenvectors() * eig.eigenvalues().cwiseMax(floor).asDiagonal() * eig.eigenvectors().transpose();
  ++updates_;
  return true;
}

Eigen::MatrixXd DampedBfgs::hessian() const {
  const Eigen::VectorXd inv = scales_.cwiseInverse();
  return inv.asDiagonal() * b_ * inv.asDiagonal();
}

LagrangianBfgs::LagrangianBfgs(const Eigen::VectorXd& scales, JacobianStructure structure)
    : structure_(std::move(structure)), lagrangian_{DampedBfgs(scales), {}, {}, {}},
      restoration_{DampedBfgs(scales), {}, {}, {}} {}

LagrangianBfgs::LagrangianBfgs(const DampedBfgs& warm, JacobianStructure structure)
    : structure_(std::move(structure)), lagrangian_{warm, {}, {}, {}}, restoration_{DampedBfgs(warm.scales()), {}, {}, {}} {}

const Eigen::MatrixXd& LagrangianBfgs::hessian_at(const Eigen::VectorXd& x, const Eigen::VectorXd& grad,
                                                  const Eigen::VectorXd& jacobian_values, double obj_factor,
                                                  const double* lambda) {
  if (grad.size() != x.size() || jacobian_values.size() != structure_.nonzeros())
    throw std::invalid_argument("LagrangianBfgs::hessian_at: gradient or Jacobian values of the wrong size");
  Phase& phase = obj_factor == 0.0 ? restoration_ : lagrangian_;
  if (phase.x.size() == x.size() && phase.x != x) {
    y_ = obj_factor * (grad - phase.grad);
    for (int k = 0; k < structure_.nonzeros(); ++k) {
      const auto kk = static_cast<std::size_t>(k);
      y_[structure_.cols[kk]] += (jacobian_values[k] - phase.jacobian_values[k]) * lambda[structure_.rows[kk]];
    }
    phase.bfgs.update(x - phase.x, y_);
  }
  phase.x = x;
  phase.grad = grad;
  phase.jacobian_values = jacobian_values;
  h_ = phase.bfgs.hessian();
  return h_;
}

}  // namespace landergait::optim
