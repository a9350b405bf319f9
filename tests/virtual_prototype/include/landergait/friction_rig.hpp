#pragma once
// The friction test rig: known motions of one swing leg run through the
// Simbody virtual prototype with friction in its prismatic joints
// (PrototypeOptions::joint_friction), written as friction reference data
// (landergait/fitting/friction_data.hpp) with the true parameters beside
// them. docs/friction-fit.md.
#include <cstdint>
#include <string>
#include <vector>

#include "landergait/fitting/friction_data.hpp"
#include "landergait/virtual_prototype.hpp"

namespace landergait {

/// One motion of the rig: the foot in O0, sampled at times
/// (i + offset) * duration / (samples - 1 + 2 offset), i = 0 .. samples-1.
struct RigMotion {
  std::string name;
  FootMotion foot;
  double duration = 1.0;  ///< s
  int samples = 100;
  double offset = 0.0;    ///< in sample steps: 0.5 keeps samples off a reversal at the ends
};

/// The standard programme on leg `leg` (0-based): constant-velocity sweeps of
/// the foot through its home position along each O0 axis, both directions, at
/// 0.02, 0.05, 0.1 and 0.2 m/s ("sweep-x+0.05"); slow sinusoidal reversals
/// through zero velocity along each axis ("reversal-x"); the paper step
/// ("paper", 100 s) and the fast step ("fast-paper", 2 s).
std::vector<RigMotion> standard_rig_motions(const LanderModel& lander, int leg);
/// Only the constant-velocity sweeps (data that cannot identify Stribeck terms).
std::vector<RigMotion> sweep_rig_motions(const LanderModel& lander, int leg);

/// Runs the motions with friction on; noise-free. Samples at rest (|v| below
/// 1e-9 m/s, where friction is static and indeterminate) are left out. Per
/// sample and actuator: force = the prototype's drive force with friction,
/// model_force = the same motion's frictionless drive force, transverse_force
/// = |F_perp|. The true friction is the lander's (rig_truth).
fitting::FrictionData run_friction_rig(const LanderModel& lander, int leg, const std::vector<RigMotion>& motions);

/// The true friction of the rig: the lander's friction of leg `leg`.
fitting::FrictionTruth rig_truth(const LanderModel& lander, int leg);

struct RigNoise {
  double force_std = 0.0;       ///< N, Gaussian noise on the measured force
  double outlier_share = 0.0;   ///< fraction of samples replaced by outliers
  double outlier_size = 0.0;    ///< N, outliers add +-(1..2) x this
  std::uint64_t seed = 1;
};
/// Adds seeded noise and outliers to the measured forces (model force untouched).
void add_rig_noise(fitting::FrictionData& data, const RigNoise& noise);

}  // namespace landergait
