// The friction test rig. See include/landergait/friction_rig.hpp.
#include "landergait/friction_rig.hpp"

#include <cmath>
#include <random>

#include "landergait/trajectory/foot_path.hpp"

namespace landergait {

namespace {

constexpr double kRestVelocity = 1e-9;  // m/s: below this a joint counts as at rest

FootMotion line(const Vec3& start, const Vec3& velocity) {
  return [start, velocity](double t) {
    FootSample<double> f;
    f.time = t;
    f.position = start + velocity * t;
    f.velocity = velocity;
    f.acceleration = Vec3::Zero();
    return f;
  };
}

FootMotion oscillation(const Vec3& centre, const Vec3& amplitude, double period) {
  const double w = 2.0 * M_PI / period;
  return [centre, amplitude, w](double t) {
    FootSample<double> f;
    f.time = t;
    f.position = centre + amplitude * std::sin(w * t);
    f.velocity = amplitude * (w * std::cos(w * t));
    f.acceleration = amplitude * (-w * w * std::sin(w * t));
    return f;
  };
}

const char* const kAxis[3] = {"x", "y", "z"};

}  // namespace

std::vector<RigMotion> sweep_rig_motions(const LanderModel& lander, int leg) {
  const Vec3 home = lander.legs.at(static_cast<std::size_t>(leg)).home_foot;
  const double travel = 0.1;  // m, through the home position
  std::vector<RigMotion> out;
  for (int a = 0; a < 3; ++a)
    for (double speed : {0.02, 0.05, 0.1, 0.2})
      for (double dir : {1.0, -1.0}) {
        const Vec3 e = Vec3::Unit(a) * dir;
        const double duration = travel / speed;
        char name[48];
        std::snprintf(name, sizeof name, "sweep-%s%s%g", kAxis[a], dir > 0 ? "+" : "-", speed);
        out.push_back({name, line(home - 0.5 * travel * e, speed * e), duration, std::max(20, static_cast<int>(duration / 0.02)), 0.0});
      }
  return out;
}

std::vector<RigMotion> standard_rig_motions(const LanderModel& lander, int leg) {
  std::vector<RigMotion> out = sweep_rig_motions(lander, leg);
  const Vec3 home = lander.legs.at(static_cast<std::size_t>(leg)).home_foot;
  // Two reversals a period; half-step offsets keep samples off the exact zeros.
  for (int a = 0; a < 3; ++a)
    out.push_back({std::string("reversal-") + kAxis[a], oscillation(home, 0.02 * Vec3::Unit(a), 4.0), 4.0, 800, 0.5});
  out.push_back({"paper", step_foot_motion(lander, leg, paper_swing_step()), 100.0, kPaperSampleCount, 0.0});
  out.push_back({"fast-paper", step_foot_motion(lander, leg, fast_paper_swing_step(2.0)), 2.0, kPaperSampleCount, 0.0});
  return out;
}

fitting::FrictionTruth rig_truth(const LanderModel& lander, int leg) {
  fitting::FrictionTruth t;
  for (std::size_t j = 0; j < 3; ++j) t[j] = lander.legs.at(static_cast<std::size_t>(leg)).struts[j].actuator.friction;
  return t;
}

fitting::FrictionData run_friction_rig(const LanderModel& lander, int leg, const std::vector<RigMotion>& motions) {
  PrototypeOptions options;
  options.joint_friction = true;
  VirtualPrototype rig(lander, leg, options);
  fitting::FrictionData data;
  data.source = "friction rig (Simbody virtual prototype, leg " + std::to_string(leg + 1) + ")";
  data.has_model_force = true;
  data.has_transverse_force = true;
  for (const RigMotion& m : motions) {
    rig.set_foot_motion(m.foot);
    const double step = m.duration / (m.samples - 1 + 2.0 * m.offset);
    for (int i = 0; i < m.samples; ++i) {
      const PrototypeSample p = rig.evaluate((i + m.offset) * step);
      for (std::size_t j = 0; j < 3; ++j) {
        if (std::abs(p.extension_rate[j]) < kRestVelocity) continue;
        fitting::FrictionSample s;
        s.motion = m.name;
        s.time = p.time;
        s.leg = leg + 1;
        s.actuator = static_cast<int>(j) + 1;
        s.stroke = p.extension[j];
        s.velocity = p.extension_rate[j];
        s.force = p.drive_force[j];
        s.model_force = p.frictionless_drive_force[j];
        s.transverse_force = p.transverse_force[j];
        data.samples.push_back(s);
      }
    }
  }
  return data;
}

void add_rig_noise(fitting::FrictionData& data, const RigNoise& n) {
  std::mt19937_64 rng(n.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (fitting::FrictionSample& s : data.samples) {
    s.force += n.force_std * gauss(rng);
    if (n.outlier_share > 0.0 && unit(rng) < n.outlier_share) s.force += (unit(rng) < 0.5 ? -1.0 : 1.0) * n.outlier_size * (1.0 + unit(rng));
  }
}

}  // namespace landergait
