#pragma once
// What one solve leaves for the next solve of the same variables: the
// screening rounds (optim::solve) re-solve with more rows from the last
// round's point, and a solver that can use its last state need not start
// cold. Solvers that cannot use it ignore it.

#include <optional>

#include <Eigen/Core>

#include "landergait/optim/damped_bfgs.hpp"

namespace landergait::optim {

struct WarmStart {
  // Ipopt with the dense BFGS Hessian: the Lagrangian's matrix at the end of
  // the last solve. New rows start with multiplier 0, so it is still an
  // approximation of the new Lagrangian's Hessian at that point.
  std::optional<DampedBfgs> lagrangian_hessian;
};

}  // namespace landergait::optim
