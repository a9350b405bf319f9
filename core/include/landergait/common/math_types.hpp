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

/// Rotation about z by angle a (columns are the rotated frame's axes).
template <class S> Mat3T<S> rot_z(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  Mat3T<S> R;
  R << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return R;
}

/// Rotation about x by angle a.
template <class S> Mat3T<S> rot_x(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  Mat3T<S> R;
  R << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return R;
}

/// Rotation about y by angle a.
template <class S> Mat3T<S> rot_y(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  Mat3T<S> R;
  R << c, S(0), s, S(0), S(1), S(0), -s, S(0), c;
  return R;
}

}  // namespace landergait
