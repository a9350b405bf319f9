#include "landergait/gait/gait.hpp"

#include <cmath>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/common/yaml_reader.hpp"

namespace landergait {

Vec3 GaitGround::uphill() const { return Vec3(std::cos(slope_direction), std::sin(slope_direction), 0.0); }

Vec3 GaitGround::normal() const {
  return Vec3(-std::sin(slope) * uphill().x(), -std::sin(slope) * uphill().y(), std::cos(slope));
}

double GaitGround::rise(double dx, double dy) const { return std::tan(slope) * (dx * uphill().x() + dy * uphill().y()); }

namespace {

int leg_by_name(const YamlReader& at, const std::string& name, const LanderModel& lander) {
  std::string known;
  for (std::size_t i = 0; i < lander.legs.size(); ++i) {
    if (lander.legs[i].name == name) return static_cast<int>(i);
    known += (i ? ", " : "") + lander.legs[i].name;
  }
  at.fail("unknown leg '" + name + "' (lander '" + lander.name + "' has " + known + ")");
}

double positive(YamlReader& r, const std::string& key) {
  const double v = r.number(key);
  if (!(v > 0.0)) r.fail_at(key, "must be positive, got " + format_number(v));
  return v;
}

/// A list of {time, forward, height}: times strictly inside (0, 1) and increasing.
std::vector<GaitViaPoint> read_via_points(YamlReader& via) {
  if (!via.is_sequence()) via.fail("expected a list of via points");
  std::vector<GaitViaPoint> out;
  for (std::size_t k = 0; k < via.size(); ++k) {
    YamlReader p = via.at(k);
    GaitViaPoint v;
    v.time_fraction = p.number("time");
    v.forward_fraction = p.number("forward");
    v.height = p.number("height");
    if (!(v.time_fraction > 0.0 && v.time_fraction < 1.0))
      p.fail_at("time", "must lie strictly inside (0, 1) (a fraction of the swing), got " + format_number(v.time_fraction));
    if (k > 0 && !(v.time_fraction > out.back().time_fraction)) p.fail_at("time", "via point times must increase");
    p.reject_unknown_keys();
    out.push_back(v);
  }
  return out;
}

}  // namespace

const std::vector<GaitViaPoint>& step_via_points(const GaitSpec& gait, int step) {
  const GaitStep& s = gait.steps[static_cast<std::size_t>(step)];
  return s.own_via_points ? s.via_points : gait.swing_via_points;
}

GaitSpec read_gait(YamlReader& r, const LanderModel& lander) {
  GaitSpec g;
  g.source = r.file();
  g.name = r.text("name");
  g.step_length = positive(r, "step_length");
  if (r.has("gravity")) {
    YamlReader gr = r.child("gravity");
    g.has_gravity = true;
    if (gr.is_scalar()) {
      if (!gravity_preset(gr.as_text(), g.gravity))
        gr.fail("unknown gravity preset '" + gr.as_text() + "' (moon, mars, earth, or a vector [gx, gy, gz] in m/s^2)");
    } else {
      g.gravity = gr.as_vec3();
    }
  }
  if (r.has("start_offset")) {
    YamlReader o = r.child("start_offset");
    if (!o.is_sequence() || o.size() != 2) o.fail("expected [forward, sideways] in m");
    g.start_forward = o.at(0).as_number();
    g.start_sideways = o.at(1).as_number();
  }
  if (r.has("ground")) {
    YamlReader gr = r.child("ground");
    g.ground.slope = gr.number_or("slope", 0.0);
    if (g.ground.slope < 0.0 || g.ground.slope >= M_PI / 3)
      gr.fail_at("slope", "must lie in [0, pi/3) rad (turn slope_direction for a descent), got " + format_number(g.ground.slope));
    g.ground.slope_direction = gr.number_or("slope_direction", 0.0);
    g.ground.friction_coefficient = gr.number_or("friction_coefficient", g.ground.friction_coefficient);
    if (!(g.ground.friction_coefficient > 0.0)) gr.fail_at("friction_coefficient", "must be positive");
    gr.reject_unknown_keys();
  }
  g.samples_per_phase = r.integer_or("samples_per_phase", g.samples_per_phase);
  if (g.samples_per_phase < 2 || g.samples_per_phase > 100000)
    r.fail_at("samples_per_phase", "must lie in [2, 100000], got " + std::to_string(g.samples_per_phase));
  g.require_static_stability = r.flag_or("static_stability", true);
  {
    YamlReader sw = r.child("swing");
    YamlReader via = sw.child("via_points");
    g.swing_via_points = read_via_points(via);
    sw.reject_unknown_keys();
  }
  {
    YamlReader seq = r.child("sequence");
    if (!seq.is_sequence() || seq.size() != 4) seq.fail("expected a list of 4 steps, one per leg");
    std::array<bool, 4> seen{{false, false, false, false}};
    for (std::size_t k = 0; k < 4; ++k) {
      YamlReader s = seq.at(k);
      GaitStep& st = g.steps[k];
      YamlReader leg = s.child("leg");
      st.leg = LegNumber::from_index(leg_by_name(leg, leg.as_text(), lander));
      if (seen[static_cast<std::size_t>(st.leg.index())]) leg.fail("leg '" + leg.as_text() + "' swings twice in one cycle");
      seen[static_cast<std::size_t>(st.leg.index())] = true;
      YamlReader shift = s.child("shift");
      if (!shift.is_sequence() || shift.size() != 2) shift.fail("expected [forward, sideways] in m");
      st.shift_forward = shift.at(0).as_number();
      st.shift_sideways = shift.at(1).as_number();
      st.shift_duration = positive(s, "shift_duration");
      st.swing_duration = positive(s, "swing_duration");
      if (s.has("via_points")) {
        YamlReader via = s.child("via_points");
        st.own_via_points = true;
        st.via_points = read_via_points(via);
      }
      s.reject_unknown_keys();
    }
  }
  if (r.has("distribution")) {
    YamlReader m = r.child("distribution");
    if (!parse_distribution_method(m.as_text(), g.distribution.method))
      m.fail("unknown distribution '" + m.as_text() + "' (least-squares or friction-aware)");
  }
  g.distribution.friction_facets = r.integer_or("distribution_facets", g.distribution.friction_facets);
  if (g.distribution.friction_facets < 3 || g.distribution.friction_facets > 32)
    r.fail_at("distribution_facets", "must lie in [3, 32], got " + std::to_string(g.distribution.friction_facets));
  g.distribution.min_normal_force = r.number_or("distribution_min_normal_force", g.distribution.min_normal_force);
  if (!(g.distribution.min_normal_force >= 0.0))
    r.fail_at("distribution_min_normal_force", "must be >= 0 N, got " + format_number(g.distribution.min_normal_force));
  if (r.has("distribution_weights")) {
    YamlReader w = r.child("distribution_weights");
    for (std::size_t i = 0; i < lander.legs.size(); ++i) {
      if (!w.has(lander.legs[i].name)) continue;
      const Vec3 v = w.vec3(lander.legs[i].name);
      for (int j = 0; j < 3; ++j) {
        if (!(v[j] > 0.0)) w.fail_at(lander.legs[i].name, "weights must be positive");
        g.distribution.weights[i][static_cast<std::size_t>(j)] = v[j];
      }
    }
    w.reject_unknown_keys();
  }
  r.reject_unknown_keys();
  validate_gait(g, lander);
  return g;
}

void validate_gait(const GaitSpec& g, const LanderModel& lander) {
  const std::string where = g.source.empty() ? std::string("gait") : g.source;
  if (!(g.step_length > 0.0) || !std::isfinite(g.step_length))
    throw InputError(where + ": step_length must be positive, got " + format_number(g.step_length) + " m");
  std::array<int, 4> count{{0, 0, 0, 0}};
  double forward = 0.0, sideways = 0.0;
  for (std::size_t k = 0; k < g.steps.size(); ++k) {
    const GaitStep& s = g.steps[k];
    ++count[static_cast<std::size_t>(s.leg.index())];
    const std::string phase = where + ": step " + std::to_string(k + 1) + " (leg '" + lander.legs[static_cast<std::size_t>(s.leg.index())].name + "')";
    if (!(s.shift_duration > 0.0) || !std::isfinite(s.shift_duration))
      throw InputError(phase + ": shift_duration must be positive, got " + format_number(s.shift_duration));
    if (!(s.swing_duration > 0.0) || !std::isfinite(s.swing_duration))
      throw InputError(phase + ": swing_duration must be positive, got " + format_number(s.swing_duration));
    forward += s.shift_forward;
    sideways += s.shift_sideways;
    const std::vector<GaitViaPoint>& via = step_via_points(g, static_cast<int>(k));
    for (std::size_t i = 0; i < via.size(); ++i) {
      const double t = via[i].time_fraction;
      if (!(t > 0.0 && t < 1.0) || (i > 0 && !(t > via[i - 1].time_fraction)) || !std::isfinite(via[i].forward_fraction) ||
          !std::isfinite(via[i].height))
        throw InputError(phase + ": via point " + std::to_string(i + 1) + ": times must increase strictly inside (0, 1) and values be finite, got time " +
                         format_number(t));
    }
  }
  for (std::size_t i = 0; i < count.size(); ++i)
    if (count[i] != 1)
      throw InputError(where + ": leg '" + lander.legs[i].name + "' swings " + std::to_string(count[i]) +
                       " times in the sequence (each leg exactly once)");
  // One cycle moves every foot one step on; the body must follow exactly.
  const double tol = 1e-9 * (1.0 + g.step_length);
  if (std::abs(forward - g.step_length) > tol)
    throw InputError(where + ": 'sequence': the forward shifts add up to " + format_number(forward) +
                     " m, not the step length " + format_number(g.step_length) + " m");
  if (std::abs(sideways) > tol)
    throw InputError(where + ": 'sequence': the sideways shifts add up to " + format_number(sideways) + " m, not 0");
}

GaitSpec parse_gait(const std::string& text, const std::string& source, const LanderModel& lander) {
  YamlReader r = YamlReader::from_string(text, source);
  return read_gait(r, lander);
}

GaitSpec load_gait(const std::string& path, const LanderModel& lander) {
  YamlReader r = YamlReader::from_file(path);
  return read_gait(r, lander);
}

}  // namespace landergait
