#pragma once
// A dense linear solve A x = b on a recorded pass (autodiff/tape_scalar.hpp)
// as a single tape node: the forward is Eigen's PartialPivLU in double on the
// values (the double path's own solve, so the values are its to the last
// bit), the reverse the implicit-function theorem instead of the recorded
// elimination: with x = A^-1 b,
//   b_bar = A^-T x_bar,   A_bar = -b_bar x^T.
// The node keeps A's and x's values and factorises A again in its reverse.
// The swing spline's system (QuinticSpline<Taped>, quintic_spline.hpp) is
// solved by it.
#include <Eigen/Core>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {

using TapedMatrix = Eigen::Matrix<Taped, Eigen::Dynamic, Eigen::Dynamic>;
using TapedVector = Eigen::Matrix<Taped, Eigen::Dynamic, 1>;

/// x with A x = b (A square, invertible); constant outputs when no entry of A or b is on the tape.
TapedVector dense_solve(const TapedMatrix& A, const TapedVector& b);

}  // namespace autodiff
}  // namespace landergait
