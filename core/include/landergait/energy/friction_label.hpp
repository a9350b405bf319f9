#pragma once
// The words every output uses to say which friction its forces, work and
// energy include (docs/energy.md, "Friction labels").
#include <string>

#include "landergait/model/actuator_model.hpp"
#include "landergait/model/lander_model.hpp"

namespace landergait {

/// One actuator's friction model and parameters, e.g. "Coulomb + Stribeck +
/// viscous (Fc = 12 N, Fs = 15 N, vs = 0.01 m/s, delta = 2, c = 80 N s/m)",
/// or "none" when every term is zero.
std::string friction_label(const FrictionModel& friction);

/// A leg's three actuators: one label when they agree ("... , all three
/// struts"), else one per strut ("b1: ...; b2: ...; b3: ...").
std::string friction_label(const LegModel& leg);

/// The four legs: one label when they agree ("..., every leg"), else "leg 1: ...; leg 2: ...".
std::string friction_label(const LanderModel& lander);

}  // namespace landergait
