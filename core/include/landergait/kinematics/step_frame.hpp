#pragma once
// The step frame of a leg: where foot paths are written (x forward along
// the ground, y to the left, z up, origin at the standing foot) and its
// map into the leg base frame O0. Body level and at rest: forward is the
// body's +x, up is the world's +z (docs/conventions.md).
#include "landergait/model/lander_model.hpp"
#include "landergait/kinematics/leg_kinematics.hpp"

namespace landergait {

struct StepFrame {
  Vec3 origin = Vec3::Zero();         ///< m, the standing foot in O0
  Mat3 rotation = Mat3::Identity();   ///< columns: forward, left, up, in O0

  /// A point/velocity/acceleration in the step frame, mapped into O0.
  template <class S>
  FootSample<S> to_leg(const S& t, const Vec3T<S>& p, const Vec3T<S>& v, const Vec3T<S>& a) const {
    const Mat3T<S> R = rotation.template cast<S>();
    FootSample<S> f;
    f.time = t;
    f.position = origin.template cast<S>() + R * p;
    f.velocity = R * v;
    f.acceleration = R * a;
    return f;
  }
};

/// The step frame of a leg (1..4) of a lander standing level at its home pose.
inline StepFrame step_frame(const LanderModel& lander, LegNumber leg) {
  const LegModel& l = lander.legs.at(static_cast<std::size_t>(leg.index()));
  StepFrame f;
  f.origin = l.home_foot;
  const Mat3 Rt = l.mount_rotation.transpose();  // body -> O0
  f.rotation.col(0) = Rt * Vec3::UnitX();
  f.rotation.col(1) = Rt * Vec3::UnitY();
  f.rotation.col(2) = Rt * Vec3::UnitZ();
  return f;
}

}  // namespace landergait
