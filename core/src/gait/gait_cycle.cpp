#include "landergait/gait/gait_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/kinematics/support_polygon.hpp"

namespace landergait {

const CycleEnergy& GaitCycleResult::energy_of(EnergyMetric m) const {
  for (const CycleEnergy& e : energy)
    if (e.metric == m) return e;
  return energy.back();
}

GaitCycleEvaluator::GaitCycleEvaluator(const LanderModel& lander, GaitSpec gait, CycleOptions options)
    : lander_(lander), gait_(std::move(gait)), options_(std::move(options)) {
  validate_gait(gait_, lander_);
  if (gait_.has_gravity) lander_.gravity_world = gait_.gravity;
  const GaitGround& ground = gait_.ground;
  gait_.distribution.ground.normal = ground.normal();  // the friction-aware distribution's cones
  gait_.distribution.ground.friction_coefficient = ground.friction_coefficient;
  // Ground points: the home feet of the body at rest and level at W's origin,
  // moved along z onto the ground plane through their centroid.
  std::array<Vec3, kLegCount> feet;
  Vec3 centroid = Vec3::Zero();
  const BodyPose<double> rest;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const LegBase<double> b = leg_base(lander_.legs[i], rest, lander_.gravity_world);
    feet[i] = b.origin + b.rotation * lander_.legs[i].home_foot;
    centroid += feet[i] / kLegCount;
  }
  for (Vec3& f : feet) f.z() = centroid.z() + ground.rise(f.x() - centroid.x(), f.y() - centroid.y());
  // Body places (x, y) on the ground before each phase; z follows the plane.
  double x = gait_.start_forward, y = gait_.start_sideways;
  double t = 0.0;
  for (std::size_t k = 0; k < gait_.steps.size(); ++k) {
    const GaitStep& s = gait_.steps[k];
    PhasePlan shift;
    shift.name = "shift " + std::to_string(k + 1);
    shift.start = t;
    shift.motion.duration = s.shift_duration;
    shift.motion.body_from = body_on_ground(ground, x, y);
    x += s.shift_forward;
    y += s.shift_sideways;
    shift.motion.body_to = body_on_ground(ground, x, y);
    shift.motion.feet = feet;
    plan_.push_back(shift);
    t += s.shift_duration;
    PhasePlan swing;
    swing.name = "swing " + std::to_string(k + 1) + " (" + lander_.legs[static_cast<std::size_t>(s.leg.index())].name + ")";
    swing.start = t;
    swing.motion.swing_leg = s.leg.index();
    swing.motion.duration = s.swing_duration;
    swing.motion.body_from = swing.motion.body_to = body_on_ground(ground, x, y);
    swing.motion.feet = feet;
    swing.motion.swing_step = Vec3(gait_.step_length, 0.0, ground.rise(gait_.step_length, 0.0));
    for (const GaitViaPoint& v : step_via_points(gait_, static_cast<int>(k)))
      swing.motion.via.push_back({v.time_fraction, v.forward_fraction, v.height});
    feet[static_cast<std::size_t>(s.leg.index())] += swing.motion.swing_step;
    plan_.push_back(swing);
    t += s.swing_duration;
  }
}

double GaitCycleEvaluator::duration() const { return plan_.back().start + plan_.back().motion.duration; }

LanderSample<double> GaitCycleEvaluator::motion_at(double t) const {
  if (!(t >= 0.0 && t <= duration()))
    throw InputError("gait '" + gait_.name + "': t = " + format_number(t) + " s lies outside the cycle [0, " +
                     format_number(duration()) + "] s");
  for (const PhasePlan& p : plan_)
    if (t <= p.start + p.motion.duration || &p == &plan_.back()) {
      LanderSample<double> s;
      phase_motion(p.motion, p.start, std::clamp(t - p.start, 0.0, p.motion.duration), s);
      return s;
    }
  return LanderSample<double>();
}

GaitCycleResult GaitCycleEvaluator::evaluate() const {
  GaitCycleResult r;
  r.gait = gait_.name;
  r.duration = duration();
  r.mass = lander_mass(lander_);
  r.gravity = lander_.gravity_world.norm();
  r.distance = (plan_.back().motion.body_to - plan_.front().motion.body_from).norm();  // one step along the ground
  const std::array<Leg, kLegCount> legs{{Leg(lander_, LegNumber(1)), Leg(lander_, LegNumber(2)), Leg(lander_, LegNumber(3)), Leg(lander_, LegNumber(4))}};
  Smoothing exact;
  exact.enabled = false;
  const GaitGround& ground = gait_.ground;
  GroundContact contact;
  contact.normal = ground.normal();
  contact.friction_coefficient = ground.friction_coefficient;
  const Vec3 plane_point = plan_.front().motion.feet[0];
  for (std::size_t m = 0; m < kEnergyMetrics.size(); ++m) {
    r.energy[m].metric = kEnergyMetrics[m];
    r.energy[m].per_phase.assign(plan_.size(), 0.0);
  }
  r.min_stability_margin = std::numeric_limits<double>::infinity();
  const int N = gait_.samples_per_phase;
  std::vector<LimitViolation> violations;
  for (std::size_t ph = 0; ph < plan_.size(); ++ph) {
    const PhasePlan& plan = plan_[ph];
    const PhaseMotion<double>& p = plan.motion;
    CyclePhase phase;
    phase.name = plan.name;
    if (p.swing_leg >= 0) phase.swing_leg = LegNumber::from_index(p.swing_leg);
    phase.start = plan.start;
    phase.end = plan.start + p.duration;
    phase.first_sample = static_cast<int>(r.samples.size());
    phase.min_stability_margin = std::numeric_limits<double>::infinity();
    std::optional<FootPath<double>> path;  // the swing's spline, factorised once for the phase's samples
    if (p.swing_leg >= 0) path.emplace(swing_foot_path(p));
    for (int k = 0; k <= N; ++k) {
      const double tau = k == N ? p.duration : p.duration * k / N;
      CycleSample cs;
      cs.phase = static_cast<int>(ph);
      LanderSample<double>& s = cs.lander;
      phase_motion(p, plan.start, tau, path ? &*path : nullptr, s);
      const std::string at = "gait '" + gait_.name + "', phase '" + plan.name + "', t = " + format_number(s.time) + " s";
      // Geometry first: the workspace, the ground, the support.
      solve_lander_dynamics(lander_, s);
      for (int i = 0; i < kLegCount; ++i) {
        violations.clear();
        check_leg_limits(lander_.legs[static_cast<std::size_t>(i)], lander_.limits, s.legs[static_cast<std::size_t>(i)].kinematics,
                         LegNumber::from_index(i), s.time, violations);
        if (!violations.empty())
          throw InputError(at + ": leg '" + lander_.legs[static_cast<std::size_t>(i)].name +
                           "': foot outside the leg's workspace: " + violations.front().describe());
      }
      if (p.swing_leg >= 0) {
        const double clearance = (s.feet[static_cast<std::size_t>(p.swing_leg)].position - plane_point).dot(contact.normal);
        if (clearance < -1e-9)
          throw InputError(at + ": leg '" + lander_.legs[static_cast<std::size_t>(p.swing_leg)].name +
                           "': the swing foot sinks " + format_number(-clearance) + " m into the ground");
      }
      cs.mass_centre = lander_mass_centre(lander_, s);
      std::vector<Vec3> support;
      for (const LanderFoot<double>& f : s.feet)
        if (f.stance) support.push_back(f.position);
      cs.stability_margin = static_stability_margin(support, cs.mass_centre, lander_.gravity_world);
      if (gait_.require_static_stability && cs.stability_margin < 0.0)
        throw InputError(at + (p.swing_leg >= 0 ? ", leg '" + lander_.legs[static_cast<std::size_t>(p.swing_leg)].name + "' swinging" : std::string()) +
                         ": the centre of mass lies " + format_number(-cs.stability_margin) +
                         " m outside the support polygon (static stability is required)");
      phase.min_stability_margin = std::min(phase.min_stability_margin, cs.stability_margin);
      // Foot forces: given, or the distribution.
      if (options_.foot_forces) {
        for (int i = 0; i < kLegCount; ++i)
          if (s.feet[static_cast<std::size_t>(i)].stance) s.feet[static_cast<std::size_t>(i)].force = options_.foot_forces(LegNumber::from_index(i), s.time);
        solve_lander_dynamics(lander_, s);
      } else {
        try {
          cs.distribution = distribute_foot_forces(lander_, gait_.distribution, s);
        } catch (const InputError& e) {
          throw InputError("gait '" + gait_.name + "', phase '" + plan.name + "': " + e.what());
        }
      }
      for (int i = 0; i < kLegCount; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        if (s.feet[iu].stance) cs.contacts[iu] = contact_margins(s.feet[iu].force, contact);
      }
      flag_contacts(s, contact, r.contact_flags);
      // Energy terms of every leg and metric (the swing evaluator's per-sample code).
      const double w = (k == 0 || k == N ? 0.5 : 1.0) * p.duration / N;  // trapezoidal weight
      for (std::size_t m = 0; m < kEnergyMetrics.size(); ++m) {
        CycleEnergy& e = r.energy[m];
        for (std::size_t i = 0; i < legs.size(); ++i) {
          SampleTerms<double> terms;
          sample_terms(legs[i], kEnergyMetrics[m], exact, s.legs[i], terms);
          for (std::size_t j = 0; j < 3; ++j) {
            const double x = terms.actuators[j].integrand;
            if (!std::isfinite(x))
              throw InputError(at + ": leg '" + lander_.legs[i].name + "': non-finite actuator " + std::to_string(j + 1) + " terms");
            e.per_phase[ph] += w * x;
            e.per_leg[i] += w * x;
            e.per_actuator[i][j] += w * x;
          }
          if (kEnergyMetrics[m] == EnergyMetric::Electrical) cs.terms[i] = terms;
        }
      }
      r.samples.push_back(std::move(cs));
    }
    phase.last_sample = static_cast<int>(r.samples.size()) - 1;
    r.min_stability_margin = std::min(r.min_stability_margin, phase.min_stability_margin);
    r.phases.push_back(phase);
  }
  for (CycleEnergy& e : r.energy) {
    for (double x : e.per_phase) e.total += x;
    e.per_metre = e.total / r.distance;
    e.dimensionless = e.total / (r.mass * r.gravity * r.distance);
  }
  return r;
}

}  // namespace landergait
