#pragma once
// Reference data for friction identification: per sample, the stroke, stroke
// velocity and measured force (or motor current) of one actuator, with the
// frictionless model force. The CSV format is in docs/friction-fit.md.
#include <array>
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "landergait/model/lander_model.hpp"

namespace landergait::fitting {

/// One row of the reference data. Actuator j = 1 main, 2 aux left, 3 aux right.
struct FrictionSample {
  std::string motion;             ///< name of the motion the sample belongs to
  double time = 0.0;              ///< s
  int leg = 1;                    ///< 1..4
  int actuator = 1;               ///< 1..3
  double stroke = 0.0;            ///< m, b_j
  double velocity = 0.0;          ///< m/s, b_j'
  double force = 0.0;             ///< N, measured actuator force along +x (converted from current if given)
  double model_force = 0.0;       ///< N, frictionless Newton-Euler drive force (0 without the column)
  double transverse_force = 0.0;  ///< N, |F_perp| of the joint (0 without the column)
  std::size_t line = 0;           ///< line in the file, for messages
};

struct FrictionData {
  std::string source;                  ///< file name, for messages
  std::vector<FrictionSample> samples;
  bool has_model_force = false;        ///< the file had model_force
  bool has_transverse_force = false;   ///< the file had transverse_force
  bool from_current = false;           ///< force was converted from motor current
  /// Names of the motions, in order of first appearance.
  std::vector<std::string> motions() const;
};

/// Reads the CSV strictly: every error names the file, line, column and what
/// is wrong (InputError). The lander supplies the motor constants when the
/// file gives current instead of force.
FrictionData read_friction_csv(const std::string& path, const LanderModel& lander);
FrictionData parse_friction_csv(std::istream& in, const std::string& source, const LanderModel& lander);

/// Writes the CSV format back (force, model_force and transverse_force columns).
void write_friction_csv(std::ostream& out, const FrictionData& data);

/// The actuator force of a ball-screw drive from its motor current at stroke
/// velocity v: the inverse of the drive model of docs/energy.md (exact form).
/// Returns nothing where the current does not determine the force (a holding
/// brake at rest, or a back-driven motor with zero backward efficiency).
std::optional<double> force_from_current(const DriveModel& drive, double current, double velocity);

/// True friction parameters per actuator (main, aux left, aux right), for
/// data whose truth is known (the rig generator writes them). YAML:
///   actuator_1: {coulomb: N, static_force: N, stribeck_velocity: m/s, stribeck_exponent: -, viscous: N s/m, load_coefficient: -}
using FrictionTruth = std::array<std::optional<FrictionModel>, 3>;
FrictionTruth read_friction_truth(const std::string& path);
void write_friction_truth(std::ostream& out, const FrictionTruth& truth);
/// One flow map `{coulomb: .., ...}` with 17 significant digits.
std::string friction_flow_map(const FrictionModel& m);

}  // namespace landergait::fitting
