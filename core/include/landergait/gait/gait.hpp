#pragma once
// A static crawl gait: the order in which the legs swing, the step length,
// the body shift (forward, sideways) before each swing, the duration of
// every phase, the swing foot's via points and the ground. Read from a gait
// file (YAML, strict: docs/gait.md) with the project's YAML reader.
#include <array>
#include <string>
#include <vector>

#include "landergait/common/with_field.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"
#include "landergait/dynamics/ground_contact.hpp"
#include "landergait/model/lander_model.hpp"

namespace landergait {

class YamlReader;

/// One interior via point of every swing, as fractions of the swing. Not an
/// aggregate: `{time, forward, height}` does not compile. Build one by name,
/// `GaitViaPoint::at(time).with_forward(fraction).with_height(z)`, or set the
/// fields by name (unset ones keep the defaults below).
struct GaitViaPoint {
  GaitViaPoint() {}  // user-provided: keeps the type from being an aggregate

  static GaitViaPoint at(double time_fraction) { return detail::with_field(GaitViaPoint(), &GaitViaPoint::time_fraction, time_fraction); }
  GaitViaPoint with_forward(double fraction) const { return detail::with_field(*this, &GaitViaPoint::forward_fraction, fraction); }
  GaitViaPoint with_height(double z) const { return detail::with_field(*this, &GaitViaPoint::height, z); }

  double time_fraction = 0.5;     ///< of the swing duration, in (0, 1)
  double forward_fraction = 0.5;  ///< of the step length
  double height = 0.05;           ///< m, above the straight line from lift-off to touch-down
};

/// A body shift with four feet down, then one leg's swing with three.
struct GaitStep {
  LegNumber leg{1};               ///< the swing leg, 1..4
  double shift_forward = 0.0;     ///< m, body +x, during the shift phase
  double shift_sideways = 0.0;    ///< m, body +y
  double shift_duration = 1.0;    ///< s
  double swing_duration = 1.0;    ///< s
  /// This swing's own via points (the step's optional `via_points`); when
  /// false the swing uses the gait's shared swing.via_points.
  bool own_via_points = false;
  std::vector<GaitViaPoint> via_points;
};

/// Level ground or a uniform slope: the plane through the home feet rises
/// by tan(slope) along the azimuth `slope_direction` (from W's x towards y).
struct GaitGround {
  double slope = 0.0;             ///< rad, in [0, pi/3)
  double slope_direction = 0.0;   ///< rad
  double friction_coefficient = 0.5;

  Vec3 normal() const;            ///< unit, W
  Vec3 uphill() const;            ///< horizontal unit vector of the steepest rise, W
  /// Height rise of the plane for a horizontal displacement d (W x, y).
  double rise(double dx, double dy) const;
};

struct GaitSpec {
  std::string name;
  std::string source;                          ///< file it came from (messages)
  double step_length = 0.1;                    ///< m, every foot moves this far forward per cycle
  /// m, body origin at t = 0 relative to where it stands over the home feet
  /// (forward, sideways): a crawl starts with the body off the diagonals.
  double start_forward = 0.0, start_sideways = 0.0;
  std::array<GaitStep, 4> steps;               ///< in swing order; each leg exactly once
  std::vector<GaitViaPoint> swing_via_points;  ///< shared by every swing without its own
  GaitGround ground;
  bool has_gravity = false;                    ///< gravity overrides the lander's
  Vec3 gravity = Vec3(0, 0, -1.62);            ///< m/s^2, W
  int samples_per_phase = 40;                  ///< intervals per phase (samples = this + 1)
  bool require_static_stability = true;        ///< a centre of mass outside the support polygon is an error
  DistributionOptions distribution;            ///< actuator weights of the foot-force distribution
};

/// The via points of step k's swing: its own, or the shared ones.
const std::vector<GaitViaPoint>& step_via_points(const GaitSpec& gait, int step);

/// Load a gait file; leg names are looked up in `lander`. Throws InputError
/// naming the file, key path and problem.
GaitSpec load_gait(const std::string& path, const LanderModel& lander);
GaitSpec parse_gait(const std::string& text, const std::string& source, const LanderModel& lander);
GaitSpec read_gait(YamlReader& reader, const LanderModel& lander);

/// Checks across keys (each leg once, shifts returning the body one step
/// further on, positive durations, via points inside the swing). Throws InputError.
void validate_gait(const GaitSpec& gait, const LanderModel& lander);

}  // namespace landergait
