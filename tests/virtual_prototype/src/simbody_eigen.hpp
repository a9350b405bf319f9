#pragma once
// Conversions between Eigen and Simbody types, shared by the Simbody models
// (swing and whole-lander prototypes). Internal to the prototype library.
#include <Simbody.h>

#include <algorithm>
#include <cmath>

#include "landergait/model/lander_model.hpp"

namespace landergait::simbody_eigen {

inline Vec3 to_eigen(const SimTK::Vec3& v) { return Vec3(v[0], v[1], v[2]); }

inline SimTK::Vec3 to_simtk(const Vec3& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

inline Mat3 to_eigen(const SimTK::Mat33& R) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return m;
}

inline Mat3 to_eigen(const SimTK::Rotation& R) { return to_eigen(R.asMat33()); }

inline SimTK::Mat33 to_simtk(const Mat3& m) {
  return SimTK::Mat33(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

/// Simbody's mass properties take the inertia about the body frame origin;
/// ours is about the centre of mass (body-frame axes).
inline SimTK::MassProperties mass_properties(const RigidBodyInertia& b) {
  const Mat3 sym = 0.5 * (b.inertia + b.inertia.transpose());
  const SimTK::Inertia about_com(to_simtk(sym));
  const SimTK::Vec3 com = to_simtk(b.com);
  return SimTK::MassProperties(b.mass, com, about_com.shiftFromMassCenter(-com, b.mass));
}

inline double max_abs(const SimTK::Vector& v) {
  double m = 0.0;
  for (int i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

}  // namespace landergait::simbody_eigen
