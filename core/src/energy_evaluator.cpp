#include "landergait/energy_evaluator.hpp"

#include <ceres/jet.h>

#include <cmath>
#include <sstream>

#include "landergait/input_error.hpp"

namespace landergait {

namespace {

using Jet9 = ceres::Jet<double, 9>;

template <class S> struct SampleTerms {
  std::array<ActuatorSample<S>, 3> actuators;
  std::array<S, kMarginsPerSample> margins;
};

/// Everything the cost and the constraints need at one sample, from the
/// leg's kinematics and dynamics there.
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

std::string at_time(int leg, double t) {
  std::ostringstream s;
  s << "leg " << leg + 1 << " at t = " << t << " s";
  return s.str();
}

}  // namespace

std::vector<std::string> margin_names() {
  std::vector<std::string> n;
  for (int j = 1; j <= 3; ++j) n.push_back("stroke_lower_b" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("stroke_upper_b" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("force_f" + std::to_string(j));
  for (int j = 1; j <= 3; ++j) n.push_back("power_f" + std::to_string(j));
  for (int a = 1; a <= 6; ++a) {
    n.push_back("hooke_lower_theta" + std::to_string(a));
    n.push_back("hooke_upper_theta" + std::to_string(a));
  }
  return n;
}

std::string metric_name(EnergyMetric m) {
  switch (m) {
    case EnergyMetric::PositiveWork: return "positive_work";
    case EnergyMetric::AbsoluteWork: return "absolute_work";
    case EnergyMetric::NetWork: return "net_work";
    case EnergyMetric::Electrical: return "electrical";
  }
  return "?";
}

EnergyMetric metric_from_name(const std::string& name) {
  for (EnergyMetric m : {EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork, EnergyMetric::Electrical})
    if (metric_name(m) == name) return m;
  throw InputError("unknown energy metric '" + name + "' (positive_work, absolute_work, net_work, electrical)");
}

LegEnergyEvaluator::LegEnergyEvaluator(const LanderModel& lander, int leg, EnergyOptions options)
    : leg_(lander, leg), limits_(lander.limits), options_(options) {
  const Smoothing& s = options_.smoothing;
  if (!(s.velocity > 0.0) || !(s.power > 0.0) || !(s.force > 0.0) || !std::isfinite(s.velocity + s.power + s.force))
    throw InputError("energy options: smoothing parameters must be positive and finite (velocity " +
                     std::to_string(s.velocity) + " m/s, power " + std::to_string(s.power) + " W, force " +
                     std::to_string(s.force) + " N)");
}

EnergyReport LegEnergyEvaluator::evaluate(const FootTrajectory& trajectory) const {
  if (options_.gradient) throw InputError("energy evaluator: a gradient needs a ParametrizedTrajectory");
  return run(trajectory, nullptr);
}

EnergyReport LegEnergyEvaluator::evaluate(const ParametrizedTrajectory& tr) const {
  const std::size_t n = tr.samples.size();
  const auto P = static_cast<Eigen::Index>(tr.parameter_names.size());
  const auto N3 = static_cast<Eigen::Index>(3 * n);
  if (tr.d_position.rows() != N3 || tr.d_velocity.rows() != N3 || tr.d_acceleration.rows() != N3 ||
      tr.d_time.rows() != static_cast<Eigen::Index>(n) || tr.d_position.cols() != P || tr.d_velocity.cols() != P ||
      tr.d_acceleration.cols() != P || tr.d_time.cols() != P)
    throw InputError("energy evaluator: parametrized trajectory Jacobians have the wrong shape for " +
                     std::to_string(n) + " samples and " + std::to_string(P) + " parameters");
  return run(tr.samples, &tr);
}

EnergyReport LegEnergyEvaluator::run(const FootTrajectory& samples, const ParametrizedTrajectory* param) const {
  validate_trajectory(samples, "energy evaluator, " + at_time(leg_.index(), samples.empty() ? 0.0 : samples[0].time));
  const std::size_t n = samples.size();
  const bool want_grad = options_.gradient && param != nullptr;
  const bool want_margins = options_.margins || want_grad;
  const Eigen::Index P = want_grad ? param->parameter_count() : 0;
  const EnergyMetric metric = options_.metric;
  Smoothing exact = options_.smoothing;
  exact.enabled = false;

  EnergyReport r;
  r.leg = leg_.index();
  r.metric = metric;
  r.min_stroke_margin = r.min_force_margin = r.min_power_margin = r.min_hooke_margin = std::numeric_limits<double>::infinity();
  if (want_grad) r.gradient = Eigen::VectorXd::Zero(P);
  if (want_margins) r.margins.resize(static_cast<Eigen::Index>(kMarginsPerSample * n));
  if (want_grad) r.margin_jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(kMarginsPerSample * n), P);
  if (options_.time_series) {
    r.series.time.reserve(n);
    for (auto* v : {&r.series.force, &r.series.friction, &r.series.power, &r.series.current, &r.series.electrical}) v->reserve(n);
  }

  LegSample<double> ws;
  LegSample<Jet9> wj;
  SampleTerms<double> cost, rep;
  SampleTerms<Jet9> cj;
  std::array<double, 3> current_sq{{0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = samples[i].time;
    // Trapezoidal weights on the (possibly non-uniform) sample times.
    const double w = 0.5 * ((i + 1 < n ? samples[i + 1].time : t) - (i > 0 ? samples[i - 1].time : t));

    leg_.evaluate(samples[i], ws);
    sample_terms(leg_, metric, exact, ws, rep);
    if (options_.smoothing.enabled) {
      sample_terms(leg_, metric, options_.smoothing, ws, cost);
    } else {
      cost = rep;
    }
    double e_cost = 0.0, e_exact = 0.0;
    for (std::size_t j = 0; j < 3; ++j) {
      e_cost += cost.actuators[j].integrand;
      e_exact += rep.actuators[j].integrand;
    }
    if (!std::isfinite(e_cost) || !std::isfinite(e_exact))
      throw InputError("energy evaluator, " + at_time(leg_.index(), t) +
                       ": the energy is not finite (a singular configuration or an unreachable foot position)");
    r.total += w * e_cost;
    r.total_exact += w * e_exact;

    for (std::size_t j = 0; j < 3; ++j) {
      const ActuatorSample<double>& a = rep.actuators[j];
      ActuatorEnergyReport& ar = r.actuators[j];
      ar.energy += w * a.integrand;
      ar.positive_work += w * std::max(a.power, 0.0);
      ar.negative_work += w * std::min(a.power, 0.0);
      const double drawn = std::max(a.electrical, 0.0);
      ar.electrical += w * (drawn + leg_.model().struts[j].actuator.drive.regeneration_efficiency * (a.electrical - drawn));
      ar.peak_force = std::max(ar.peak_force, std::abs(a.force));
      ar.peak_power = std::max(ar.peak_power, std::abs(a.power));
      current_sq[j] += w * a.current * a.current;
      r.min_stroke_margin = std::min({r.min_stroke_margin, rep.margins[j], rep.margins[3 + j]});
      r.min_force_margin = std::min(r.min_force_margin, rep.margins[kForceMargin + j]);
      r.min_power_margin = std::min(r.min_power_margin, rep.margins[kPowerMargin + j]);
      if (rep.margins[kForceMargin + j] < 0.0)
        r.violations.push_back({leg_.index(), t, "force limit f" + std::to_string(j + 1), a.force, leg_.model().struts[j].force_limit});
      if (rep.margins[kPowerMargin + j] < 0.0)
        r.violations.push_back({leg_.index(), t, "power limit f" + std::to_string(j + 1), a.power, leg_.model().struts[j].power_limit});
    }
    for (int k = kHookeMargin; k < kMarginsPerSample; ++k) r.min_hooke_margin = std::min(r.min_hooke_margin, rep.margins[static_cast<std::size_t>(k)]);
    const double cond = actuator_condition_number(leg_.model(), ws.kinematics);
    check_leg_limits(leg_.model(), limits_, ws.kinematics, cond, leg_.index(), t, r.violations);
    r.max_condition_number = std::max(r.max_condition_number, cond);

    if (want_margins) {
      for (int k = 0; k < kMarginsPerSample; ++k)
        r.margins(static_cast<Eigen::Index>(kMarginsPerSample * i) + k) = cost.margins[static_cast<std::size_t>(k)];
    }
    if (options_.time_series) {
      r.series.time.push_back(t);
      std::array<double, 3> f, fr, p, c, e;
      for (std::size_t j = 0; j < 3; ++j) {
        f[j] = rep.actuators[j].force;
        fr[j] = rep.actuators[j].friction;
        p[j] = rep.actuators[j].power;
        c[j] = rep.actuators[j].current;
        e[j] = rep.actuators[j].electrical;
      }
      r.series.force.push_back(f);
      r.series.friction.push_back(fr);
      r.series.power.push_back(p);
      r.series.current.push_back(c);
      r.series.electrical.push_back(e);
    }

    if (want_grad) {
      // Forward-mode derivatives of the sample's integrand and margins with
      // respect to the 9 foot inputs (p, v, a), then the chain rule through
      // the trajectory's parameter Jacobian.
      FootSample<Jet9> fj;
      fj.time = Jet9(t);
      for (int k = 0; k < 3; ++k) {
        fj.position(k) = Jet9(samples[i].position(k), k);
        fj.velocity(k) = Jet9(samples[i].velocity(k), 3 + k);
        fj.acceleration(k) = Jet9(samples[i].acceleration(k), 6 + k);
      }
      leg_.evaluate(fj, wj);
      sample_terms(leg_, metric, options_.smoothing, wj, cj);
      Jet9 e = cj.actuators[0].integrand + cj.actuators[1].integrand + cj.actuators[2].integrand;
      const auto row = static_cast<Eigen::Index>(3 * i);
      auto chain = [&](const Eigen::Matrix<double, 9, 1>& g, auto&& dst) {
        dst.noalias() += g.head<3>().transpose() * param->d_position.middleRows<3>(row);
        dst.noalias() += g.segment<3>(3).transpose() * param->d_velocity.middleRows<3>(row);
        dst.noalias() += g.tail<3>().transpose() * param->d_acceleration.middleRows<3>(row);
      };
      const Eigen::Matrix<double, 9, 1> ge = w * e.v;
      chain(ge, r.gradient.transpose());
      // Weights move with the sample times: w_i = (t_{i+1} - t_{i-1}) / 2
      // inside, (t_1 - t_0) / 2 and (t_{n-1} - t_{n-2}) / 2 at the ends.
      const auto ii = static_cast<Eigen::Index>(i);
      r.gradient += 0.5 * e.a * param->d_time.row(i + 1 < n ? ii + 1 : ii).transpose();
      r.gradient -= 0.5 * e.a * param->d_time.row(i > 0 ? ii - 1 : ii).transpose();
      // All margins of the sample at once: (24 x 9) times the sample's (9 x P) input Jacobian.
      Eigen::Matrix<double, kMarginsPerSample, 9> G;
      for (int k = 0; k < kMarginsPerSample; ++k) G.row(k) = cj.margins[static_cast<std::size_t>(k)].v.transpose();
      auto rows = r.margin_jacobian.middleRows<kMarginsPerSample>(static_cast<Eigen::Index>(kMarginsPerSample * i));
      rows.noalias() = G.leftCols<3>() * param->d_position.middleRows<3>(row);
      rows.noalias() += G.middleCols<3>(3) * param->d_velocity.middleRows<3>(row);
      rows.noalias() += G.rightCols<3>() * param->d_acceleration.middleRows<3>(row);
    }
  }
  for (std::size_t j = 0; j < 3; ++j) {
    const double T = samples.back().time - samples.front().time;
    r.actuators[j].rms_current = std::sqrt(current_sq[j] / T);
  }
  r.phases.push_back({"swing", samples.front().time, samples.back().time, r.total_exact});
  return r;
}

}  // namespace landergait
