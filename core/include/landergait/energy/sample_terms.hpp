#pragma once
// What the cost and the constraints read at one sample: the three
// actuators' energy terms and the 24 margins, from the leg's kinematics and
// dynamics there. Templated on the scalar (double, ceres::Jet, a SIMD
// batch); the evaluator, the reverse sweep and the tests share it.
#include <array>

#include "landergait/energy/energy_model.hpp"
#include "landergait/model/leg.hpp"

namespace landergait {

/// Per-sample margins (positive = inside the limit), in this order per sample:
/// stroke lower b1..b3 (m), stroke upper b1..b3 (m), force f1..f3 (N),
/// power f1..f3 (W), Hooke angle (theta1 lower, theta1 upper, theta2 lower,
/// ..., theta6 upper) (rad).
inline constexpr int kMarginsPerSample = 24;
enum MarginOffset : int { kStrokeLowerMargin = 0, kStrokeUpperMargin = 3, kForceMargin = 6, kPowerMargin = 9, kHookeMargin = 12 };
template <class S> struct SampleTerms {
  std::array<ActuatorSample<S>, 3> actuators;
  std::array<S, kMarginsPerSample> margins;
};

/// The terms at one sample; force and power margins use the smoothing's |.|.
template <class S>
void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<S>& ws,
                  SampleTerms<S>& out) {
  const LegModel& m = leg.model();
  for (std::size_t j = 0; j < 3; ++j) {
    const StrutState<S>& s = ws.kinematics.struts[j];
    // Transverse force of the prismatic joint in the link frame.
    const Vec3T<S> F = s.rotation.transpose() * ws.dynamics.prismatic_force[j];
    out.actuators[j] = actuator_sample(m.struts[j].actuator, metric, sm, ws.dynamics.drive_force[j], s.extension_rate,
                                       F.y(), F.z());
    const auto& stroke = m.struts[j].stroke_limits;
    out.margins[j] = s.extension - S(stroke[0]);
    out.margins[3 + j] = S(stroke[1]) - s.extension;
    out.margins[kForceMargin + j] = S(m.struts[j].force_limit) - smooth::abs(out.actuators[j].force, sm.force, sm.enabled);
    out.margins[kPowerMargin + j] = S(m.struts[j].power_limit) - smooth::abs(out.actuators[j].power, sm.power, sm.enabled);
    const auto& la = m.hooke[j].first_angle_limits;
    const auto& lb = m.hooke[j].second_angle_limits;
    out.margins[kHookeMargin + 4 * j] = s.angle_a - S(la[0]);
    out.margins[kHookeMargin + 1 + 4 * j] = S(la[1]) - s.angle_a;
    out.margins[kHookeMargin + 2 + 4 * j] = s.angle_b - S(lb[0]);
    out.margins[kHookeMargin + 3 + 4 * j] = S(lb[1]) - s.angle_b;
  }
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), one leg's energy terms are a single
/// tape node with a hand-written reverse (core/src/energy/sample_terms_node.cpp):
/// found by argument-dependent lookup wherever the template above would run
/// with Taped, so every translation unit gets the same function.
void sample_terms(const Leg& leg, EnergyMetric metric, const Smoothing& sm, const LegSample<Taped>& ws,
                  SampleTerms<Taped>& out);
}  // namespace autodiff

}  // namespace landergait
