#pragma once
// Reading and validating lander description files (YAML, SI units; the
// format is documented in docs/lander-file.md).
#include <string>

#include "landergait/model/lander_model.hpp"

namespace landergait {

class YamlReader;

/// Load a lander file. Throws InputError naming the file, key path and problem.
LanderModel load_lander(const std::string& path);

/// Parse lander text; `source` names it in messages.
LanderModel parse_lander(const std::string& text, const std::string& source);

/// Parse from an already opened reader (a study file embeds a lander).
LanderModel read_lander(YamlReader& reader);

/// The reference lunar lander shipped in data/reference_lander.yaml,
/// embedded in the library at build time.
LanderModel default_lander();

/// The embedded text of the reference lander.
const std::string& default_lander_text();

/// Checks that cannot be done key by key (home pose reachable, inertia
/// physically valid, rotations orthonormal). Throws InputError.
void validate_lander(const LanderModel& model);

/// Gravity presets: "moon" 1.62, "mars" 3.71, "earth" 9.81 m/s^2 (down, -z).
bool gravity_preset(const std::string& name, Vec3& g);

}  // namespace landergait
