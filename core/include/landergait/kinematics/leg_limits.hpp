#pragma once
// Joint limits and near-singular configurations of one leg at one sample.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "landergait/model/lander_model.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"
#include "landergait/common/scalar_ops.hpp"

namespace landergait {

/// One limit that a sample violates.
struct LimitViolation {
  LegNumber leg{1};            ///< 1..4
  double time = 0.0;           ///< s
  std::string limit;           ///< e.g. "stroke b2", "hooke U1 theta_b", "condition number"
  double value = 0.0;          ///< the offending value (SI)
  double bound = 0.0;          ///< the bound it crossed
  std::string describe() const;
};

/// Margins to every limit at one sample (positive = inside).
struct LegMargins {
  std::array<double, 3> stroke_lower{{0, 0, 0}};   ///< m, b_i - b_min
  std::array<double, 3> stroke_upper{{0, 0, 0}};   ///< m, b_max - b_i
  std::array<double, 6> hooke{{0, 0, 0, 0, 0, 0}}; ///< rad, distance to the nearer angle limit (U1a, U1b, U2a, ...)
  double condition_number = 1.0;                   ///< of the actuator Jacobian db/dp
};

/// The actuator Jacobian db/dp (dimensionless) at a pose: rows b1, b2, b3.
template <class S> Mat3T<S> actuator_jacobian(const LegKinematics<S>& k) {
  const StrutState<S>& m = k.struts[kMain];
  // omega_1 = W v for a foot velocity v (see strut_kinematics.hpp).
  const Mat3T<S> W = m.axis_a * (m.axis_b / (m.length * m.cos_b)).transpose() +
                     m.axis_b * (m.rotation.col(1) / m.length).transpose();
  Mat3T<S> J;
  J.row(0) = m.rotation.col(0).transpose();
  for (std::size_t a = 0; a < 2; ++a) {
    const Vec3T<S> u = k.struts[a + 1].rotation.col(0);
    J.row(static_cast<Eigen::Index>(a + 1)) = k.ball[a].cross(u).transpose() * W;
  }
  return J;
}
Mat3 actuator_jacobian(const LegModel& leg, const LegKinematics<double>& k);

namespace detail {
/// Largest eigenvalue of a symmetric positive semi-definite 3x3 matrix, by
/// the closed-form trigonometric solution of its characteristic cubic
/// (Smith 1961), branch-free. The angle acos(r)/3 lies in [0, pi/3], where
/// a Taylor series to x^22 gives cos to round-off.
template <class S> S largest_eigenvalue(const Mat3T<S>& A) {
  using std::atan2;
  using std::sqrt;
  const S q = (A(0, 0) + A(1, 1) + A(2, 2)) / S(3);
  const S p1 = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
  const S d0 = A(0, 0) - q, d1 = A(1, 1) - q, d2 = A(2, 2) - q;
  const S p2 = d0 * d0 + d1 * d1 + d2 * d2 + S(2) * p1;
  const S p = sqrt(p2 / S(6));
  const auto spread = S(0) < p;  // else A = q I
  const S ip = select(spread, S(1) / p, S(0));
  const S b00 = d0 * ip, b11 = d1 * ip, b22 = d2 * ip;
  const S b01 = A(0, 1) * ip, b02 = A(0, 2) * ip, b12 = A(1, 2) * ip;
  const S det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const S r = min_of(max_of(det / S(2), S(-1)), S(1));
  const S phi = atan2(sqrt((S(1) - r) * (S(1) + r)), r) / S(3);
  // cos(phi) = sum_k (-1)^k phi^(2k) / (2k)!, Horner in phi^2 from k = 11.
  static constexpr double kCos[12] = {1.0, -0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-05, -2.755731922398589e-07, 2.08767569878681e-09, -1.1470745597729725e-11, 4.779477332387385e-14, -1.5619206968586225e-16, 4.110317623312165e-19, -8.896791392450574e-22};
  const S x2 = phi * phi;
  S c(kCos[11]);
  for (int k = 10; k >= 0; --k) c = S(kCos[k]) + x2 * c;
  return q + S(2) * p * c;
}
}  // namespace detail

/// Condition number of the actuator Jacobian, sqrt(lambda_max(J^T J) *
/// lambda_max((J J^T)^-1)): both from largest eigenvalues, so accurate up
/// to round-off also when J is ill-conditioned. Infinite when J is singular.
template <class S> S actuator_condition_number(const Mat3T<S>& J) {
  using std::abs;
  using std::sqrt;
  Mat3T<S> adj;  // adjugate: J^-1 = adj / det
  adj(0, 0) = J(1, 1) * J(2, 2) - J(1, 2) * J(2, 1);
  adj(0, 1) = J(0, 2) * J(2, 1) - J(0, 1) * J(2, 2);
  adj(0, 2) = J(0, 1) * J(1, 2) - J(0, 2) * J(1, 1);
  adj(1, 0) = J(1, 2) * J(2, 0) - J(1, 0) * J(2, 2);
  adj(1, 1) = J(0, 0) * J(2, 2) - J(0, 2) * J(2, 0);
  adj(1, 2) = J(0, 2) * J(1, 0) - J(0, 0) * J(1, 2);
  adj(2, 0) = J(1, 0) * J(2, 1) - J(1, 1) * J(2, 0);
  adj(2, 1) = J(0, 1) * J(2, 0) - J(0, 0) * J(2, 1);
  adj(2, 2) = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
  const S det = J(0, 0) * adj(0, 0) + J(0, 1) * adj(1, 0) + J(0, 2) * adj(2, 0);
  const Mat3T<S> JtJ = J.transpose() * J;
  const Mat3T<S> AtA = adj.transpose() * adj;
  const S k = sqrt(detail::largest_eigenvalue(JtJ) * detail::largest_eigenvalue(AtA)) / abs(det);
  return select(S(0) < abs(det), k, S(std::numeric_limits<double>::infinity()));
}

/// Condition number of the actuator Jacobian at a pose.
double actuator_condition_number(const LegModel& leg, const LegKinematics<double>& k);

/// The position-level joint values that the limit checks read at one sample.
struct JointLimitState {
  std::array<double, 3> extension{{0, 0, 0}};  ///< m, b1..b3
  std::array<double, 3> angle_a{{0, 0, 0}};    ///< rad, theta1, theta3, theta5
  std::array<double, 3> angle_b{{0, 0, 0}};    ///< rad, theta2, theta4, theta6
  std::array<double, 3> cos_b{{1, 1, 1}};      ///< cos(theta_b) per Hooke joint
  double condition_number = 1.0;
};
/// Violations from the joint values (appends to `out`).
void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const JointLimitState& state,
                      LegNumber leg_number, double time, std::vector<LimitViolation>& out);

/// Margins at a pose.
LegMargins leg_margins(const LegModel& leg, const LegKinematics<double>& k);

/// Violations at a pose (appends to `out`).
void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      LegNumber leg_number, double time, std::vector<LimitViolation>& out);
/// The same with the condition number already computed.
void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      double condition_number, LegNumber leg_number, double time, std::vector<LimitViolation>& out);

/// Forward kinematics in actuator space: the foot position for extensions
/// (b1, b2, b3), by Newton's method from `guess`. Throws InputError if it
/// does not converge (extensions outside the assembly range).
Vec3 foot_from_extensions(const LegModel& leg, const Vec3& extensions, const Vec3& guess,
                          double tolerance = 1e-13, int max_iterations = 50);

}  // namespace landergait
