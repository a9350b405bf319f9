#pragma once
// Fixed-size Eigen aliases templated on the scalar, so every algorithm runs
// with double and with an automatic-differentiation scalar (ceres::Jet).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace landergait {

template <class S> using Vec3T = Eigen::Matrix<S, 3, 1>;
template <class S> using Mat3T = Eigen::Matrix<S, 3, 3>;
using Vec3 = Vec3T<double>;
using Mat3 = Mat3T<double>;

/// Rotation by angle a about coordinate axis k (0: x, 1: y, 2: z): the
/// plane of the two following axes turns (columns are the rotated frame's axes).
template <class S> Mat3T<S> axis_rotation(int k, const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Mat3T<S> R = Mat3T<S>::Identity();
  R(i, i) = c;
  R(i, j) = -s;
  R(j, i) = s;
  R(j, j) = c;
  return R;
}
/// Rotations about z, x and y by angle a.
template <class S> Mat3T<S> rot_z(const S& a) { return axis_rotation(2, a); }
template <class S> Mat3T<S> rot_x(const S& a) { return axis_rotation(0, a); }
template <class S> Mat3T<S> rot_y(const S& a) { return axis_rotation(1, a); }

}  // namespace landergait
