#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {

double lander_mass(const LanderModel& lander) {
  double m = lander.body.inertia.mass;
  for (const LegModel& leg : lander.legs)
    for (int b = 0; b < kBodyCount; ++b) m += body_inertia(leg, b).mass;
  return m;
}

}  // namespace landergait
