#include "landergait/optim/finite_difference.hpp"

#include <algorithm>
#include <cmath>

namespace landergait::optim {

double finite_difference_step(double x, const FiniteDifferenceOptions& options) {
  const double h = options.relative_step * std::max(std::abs(x), options.minimum_scale);
  // Round so the step is exactly representable relative to x: the divisor
  // then equals the perturbation actually applied.
  volatile double shifted = x + h;
  return shifted - x;
}

void finite_difference_jacobian(const VectorFunction& f, const Eigen::VectorXd& x, int offset,
                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                const FiniteDifferenceOptions& options,
                                Eigen::Ref<Eigen::MatrixXd> jac) {
  const Eigen::Index outputs = jac.rows();
  Eigen::VectorXd xp = x;
  Eigen::VectorXd plus(outputs), minus(outputs), center(outputs);
  bool have_center = false;

  for (Eigen::Index c = 0; c < jac.cols(); ++c) {
    const Eigen::Index i = offset + c;
    const double xi = x[i];
    const double h = finite_difference_step(xi, options);
    bool up_ok = true, down_ok = true;
    if (options.respect_bounds) {
      up_ok = xi + h <= upper[i];
      down_ok = xi - h >= lower[i];
    }
    double step = h;  // > 0 forward, < 0 backward
    bool central = up_ok && down_ok;
    if (!central) {
      if (up_ok) {
        step = h;
      } else if (down_ok) {
        step = -h;
      } else {  // interval narrower than h on both sides: use the roomier side
        const double room_up = upper[i] - xi, room_down = xi - lower[i];
        if (room_up <= 0.0 && room_down <= 0.0) {
          central = true;  // fixed variable: nothing inside the bounds to step to
        } else {
          step = room_up >= room_down ? room_up : -room_down;
          volatile double shifted = xi + step;
          step = shifted - xi;
        }
      }
    }
    if (central) {
      xp[i] = xi + h;
      plus.setZero();
      f(xp, plus);
      xp[i] = xi - h;
      minus.setZero();
      f(xp, minus);
      jac.col(c) = (plus - minus) / (2.0 * h);
    } else {
      if (!have_center) {
        center.setZero();
        f(x, center);
        have_center = true;
      }
      xp[i] = xi + step;
      plus.setZero();
      f(xp, plus);
      jac.col(c) = (plus - center) / step;
    }
    xp[i] = xi;
  }
}

}  // namespace landergait::optim
