#pragma once
// What the ground can take at a stance foot: the normal force and the
// friction-cone margin mu F_n - |F_t| (docs/dynamics.md, section 7). A foot
// that would pull on the ground (F_n < 0) or slip (margin < 0) is flagged
// with its leg, time and margin, never passed on as a plain number.
#include <vector>

#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {

/// The ground under the feet: a plane with its outward normal and a
/// Coulomb friction coefficient.
struct GroundContact {
  Vec3 normal = Vec3::UnitZ();        ///< unit, W (level ground: +z)
  double friction_coefficient = 0.5;  ///< mu (dimensionless)
};

struct ContactMargins {
  double normal_force = 0.0;      ///< N, F . n (positive: the ground pushes)
  double tangential_force = 0.0;  ///< N, |F - (F . n) n|
  double friction_margin = 0.0;   ///< N, mu F_n - |F_t| (negative: the foot slips)
};

/// Margins of a ground force F (W) on a foot.
inline ContactMargins contact_margins(const Vec3& force, const GroundContact& ground) {
  ContactMargins m;
  m.normal_force = force.dot(ground.normal);
  m.tangential_force = (force - m.normal_force * ground.normal).norm();
  m.friction_margin = ground.friction_coefficient * m.normal_force - m.tangential_force;
  return m;
}

/// A stance foot that pulls or slips.
struct ContactFlag {
  LegNumber leg{1};             ///< 1..4
  double time = 0.0;            ///< s
  ContactMargins margins;
  bool pulling = false;         ///< F_n < 0
  bool slipping = false;        ///< friction margin < 0
};

/// Append a flag for every stance foot of `s` that pulls or slips.
inline void flag_contacts(const LanderSample<double>& s, const GroundContact& ground, std::vector<ContactFlag>& flags) {
  for (int i = 0; i < kLegCount; ++i) {
    const LanderFoot<double>& f = s.feet[static_cast<std::size_t>(i)];
    if (!f.stance) continue;
    const ContactMargins m = contact_margins(f.force, ground);
    const bool pulling = m.normal_force < 0.0, slipping = m.friction_margin < 0.0;
    if (pulling || slipping) flags.push_back({LegNumber::from_index(i), s.time, m, pulling, slipping});
  }
}

}  // namespace landergait
