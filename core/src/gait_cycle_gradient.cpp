// The cycle's smoothed energy and its exact gradient, from one templated
// source: phase_energy<S> runs with double for the value and with
// ceres::Jet<double, 14> for the gradient. A phase depends on 14 local
// variables at most (body start and end place, duration, three via points);
// their derivatives are chained to the gait parameters by a fixed linear map.
#include <ceres/jet.h>

#include "landergait/foot_force_distribution.hpp"
#include "landergait/gait_cycle.hpp"
#include "landergait/input_error.hpp"

namespace landergait {

namespace {

constexpr int kLocal = 14;  // body_from x, y; body_to x, y; duration; 3 via points x (time, forward, height)
constexpr int kMaxVia = 3;
using Jet = ceres::Jet<double, kLocal>;

/// Energy of one phase: trapezoidal rule over its samples of the summed
/// integrands of all twelve actuators, with the distribution's foot forces.
template <class S>
S phase_energy(const LanderModel& lander, const GaitSpec& gait, const std::array<Leg, kLegCount>& legs,
               const PhaseMotion<S>& p, EnergyMetric metric, const Smoothing& sm) {
  const int N = gait.samples_per_phase;
  S energy(0);
  LanderSample<S> s;
  for (int k = 0; k <= N; ++k) {
    const S tau = k == N ? p.duration : p.duration * S(static_cast<double>(k) / N);
    phase_motion(p, S(0), tau, s);
    const DistributionProblemT<S> problem = distribution_problem<S>(lander, gait.distribution, s);
    const auto F = solve_distribution(problem);
    for (int j = 0; j < problem.stance_count; ++j)
      s.feet[static_cast<std::size_t>(problem.stance_legs[static_cast<std::size_t>(j)])].force = F.template segment<3>(3 * j);
    solve_lander_dynamics(lander, s);
    S integrand(0);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      SampleTerms<S> terms;
      sample_terms(legs[i], metric, sm, s.legs[i], terms);
      for (const auto& a : terms.actuators) integrand += a.integrand;
    }
    energy += (k == 0 || k == N ? S(0.5) : S(1)) * integrand;
  }
  return energy * p.duration / S(N);
}

/// Index of each gait parameter (gait_parameter_names order).
struct ParameterIndex {
  int K;
  int start(int axis) const { return axis; }
  int shift(int k, int axis) const { return 2 + 3 * axis + k; }  ///< k = 0..2
  int shift_duration(int k) const { return 8 + k; }
  int swing_duration(int k) const { return 12 + k; }
  int via(int i, int what) const { return 16 + what * K + i; }
  int count() const { return 16 + 3 * K; }
};

/// d(place before shift phase k's end)/dtheta for axis: the start plus the shifts so far (step 4 closes the cycle).
Eigen::RowVectorXd place_derivative(const ParameterIndex& ix, int shifts_done, int axis) {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(ix.count());
  row(ix.start(axis)) = 1.0;
  if (shifts_done < 4)
    for (int k = 0; k < shifts_done; ++k) row(ix.shift(k, axis)) = 1.0;
  return row;
}

}  // namespace

std::vector<std::string> gait_parameter_names(const GaitSpec& gait) {
  std::vector<std::string> n{"start_forward", "start_sideways"};
  for (const char* a : {"shift_forward", "shift_sideways"})
    for (int k = 1; k <= 3; ++k) n.push_back(std::string(a) + std::to_string(k));
  for (int k = 1; k <= 4; ++k) n.push_back("shift_duration" + std::to_string(k));
  for (int k = 1; k <= 4; ++k) n.push_back("swing_duration" + std::to_string(k));
  for (const char* a : {"via_time", "via_forward", "via_height"})
    for (std::size_t i = 1; i <= gait.swing_via_points.size(); ++i) n.push_back(std::string(a) + std::to_string(i));
  return n;
}

Eigen::VectorXd gait_parameters(const GaitSpec& g) {
  const ParameterIndex ix{static_cast<int>(g.swing_via_points.size())};
  Eigen::VectorXd theta(ix.count());
  theta(ix.start(0)) = g.start_forward;
  theta(ix.start(1)) = g.start_sideways;
  for (int k = 0; k < 4; ++k) {
    const GaitStep& s = g.steps[static_cast<std::size_t>(k)];
    if (k < 3) {
      theta(ix.shift(k, 0)) = s.shift_forward;
      theta(ix.shift(k, 1)) = s.shift_sideways;
    }
    theta(ix.shift_duration(k)) = s.shift_duration;
    theta(ix.swing_duration(k)) = s.swing_duration;
  }
  for (int i = 0; i < ix.K; ++i) {
    const GaitViaPoint& v = g.swing_via_points[static_cast<std::size_t>(i)];
    theta(ix.via(i, 0)) = v.time_fraction;
    theta(ix.via(i, 1)) = v.forward_fraction;
    theta(ix.via(i, 2)) = v.height;
  }
  return theta;
}

GaitSpec with_gait_parameters(GaitSpec g, const Eigen::VectorXd& theta) {
  const ParameterIndex ix{static_cast<int>(g.swing_via_points.size())};
  if (theta.size() != ix.count())
    throw InputError("gait parameters: " + std::to_string(theta.size()) + " values, expected " + std::to_string(ix.count()));
  g.start_forward = theta(ix.start(0));
  g.start_sideways = theta(ix.start(1));
  double forward = 0.0, sideways = 0.0;
  for (int k = 0; k < 4; ++k) {
    GaitStep& s = g.steps[static_cast<std::size_t>(k)];
    if (k < 3) {
      s.shift_forward = theta(ix.shift(k, 0));
      s.shift_sideways = theta(ix.shift(k, 1));
      forward += s.shift_forward;
      sideways += s.shift_sideways;
    } else {
      s.shift_forward = g.step_length - forward;
      s.shift_sideways = -sideways;
    }
    s.shift_duration = theta(ix.shift_duration(k));
    s.swing_duration = theta(ix.swing_duration(k));
  }
  for (int i = 0; i < ix.K; ++i) {
    GaitViaPoint& v = g.swing_via_points[static_cast<std::size_t>(i)];
    v.time_fraction = theta(ix.via(i, 0));
    v.forward_fraction = theta(ix.via(i, 1));
    v.height = theta(ix.via(i, 2));
  }
  return g;
}

double GaitCycleEvaluator::smoothed_energy(EnergyMetric metric, const Smoothing& sm) const {
  const std::array<Leg, kLegCount> legs{{Leg(lander_, 0), Leg(lander_, 1), Leg(lander_, 2), Leg(lander_, 3)}};
  double e = 0.0;
  for (const PhasePlan& p : plan_) e += phase_energy(lander_, gait_, legs, p.motion, metric, sm);
  return e;
}

CycleEnergyGradient GaitCycleEvaluator::energy_gradient(EnergyMetric metric, const Smoothing& sm) const {
  const ParameterIndex ix{static_cast<int>(gait_.swing_via_points.size())};
  if (ix.K > kMaxVia)
    throw InputError("gait '" + gait_.name + "': the cycle gradient supports at most " + std::to_string(kMaxVia) +
                     " swing via points, got " + std::to_string(ix.K));
  const std::array<Leg, kLegCount> legs{{Leg(lander_, 0), Leg(lander_, 1), Leg(lander_, 2), Leg(lander_, 3)}};
  CycleEnergyGradient out;
  out.names = gait_parameter_names(gait_);
  out.gradient = Eigen::VectorXd::Zero(ix.count());
  const GaitGround& ground = gait_.ground;
  for (std::size_t ph = 0; ph < plan_.size(); ++ph) {
    const PhaseMotion<double>& m = plan_[ph].motion;
    const int step = static_cast<int>(ph / 2);
    const bool swing = m.swing_leg >= 0;
    // Local variables, seeded, and their map to the gait parameters.
    Eigen::Matrix<double, kLocal, Eigen::Dynamic> chain = Eigen::MatrixXd::Zero(kLocal, ix.count());
    const int before = swing ? step + 1 : step, after = step + 1;
    chain.row(0) = place_derivative(ix, before, 0);
    chain.row(1) = place_derivative(ix, before, 1);
    chain.row(2) = place_derivative(ix, after, 0);
    chain.row(3) = place_derivative(ix, after, 1);
    chain(4, swing ? ix.swing_duration(step) : ix.shift_duration(step)) = 1.0;
    PhaseMotion<Jet> j;
    j.swing_leg = m.swing_leg;
    j.feet = m.feet;
    j.swing_step = m.swing_step;
    j.duration = Jet(m.duration, 4);
    j.body_from = body_on_ground(ground, Jet(m.body_from.x(), 0), Jet(m.body_from.y(), 1));
    j.body_to = body_on_ground(ground, Jet(m.body_to.x(), 2), Jet(m.body_to.y(), 3));
    if (swing)
      for (int i = 0; i < ix.K; ++i) {
        const auto& v = m.via[static_cast<std::size_t>(i)];
        j.via.push_back({Jet(v[0], 5 + 3 * i), Jet(v[1], 6 + 3 * i), Jet(v[2], 7 + 3 * i)});
        for (int w = 0; w < 3; ++w) chain(5 + 3 * i + w, ix.via(i, w)) = 1.0;
      }
    const Jet e = phase_energy(lander_, gait_, legs, j, metric, sm);
    out.value += e.a;
    out.gradient += chain.transpose() * e.v;
  }
  return out;
}

}  // namespace landergait
