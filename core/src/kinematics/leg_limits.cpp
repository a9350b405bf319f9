#include "landergait/kinematics/leg_limits.hpp"

#include <cmath>
#include <sstream>

#include "landergait/common/input_error.hpp"

namespace landergait {

std::string LimitViolation::describe() const {
  std::ostringstream s;
  s << "leg " << leg << " at t = " << time << " s: " << limit << " = " << value << " beyond limit " << bound;
  return s.str();
}

Mat3 actuator_jacobian(const LegModel& leg, const LegKinematics<double>& k) {
  (void)leg;
  return actuator_jacobian<double>(k);
}

LegMargins leg_margins(const LegModel& leg, const LegKinematics<double>& k) {
  LegMargins m;
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& s = k.struts[j];
    const auto& lim = leg.struts[j].stroke_limits;
    m.stroke_lower[j] = s.extension - lim[0];
    m.stroke_upper[j] = lim[1] - s.extension;
    const auto& la = leg.hooke[j].first_angle_limits;
    const auto& lb = leg.hooke[j].second_angle_limits;
    m.hooke[2 * j] = std::min(s.angle_a - la[0], la[1] - s.angle_a);
    m.hooke[2 * j + 1] = std::min(s.angle_b - lb[0], lb[1] - s.angle_b);
  }
  m.condition_number = actuator_condition_number(leg, k);
  return m;
}

double actuator_condition_number(const LegModel& leg, const LegKinematics<double>& k) {
  (void)leg;
  return actuator_condition_number(actuator_jacobian<double>(k));
}

namespace {
JointLimitState joint_limit_state(const LegKinematics<double>& k, double condition_number) {
  JointLimitState s;
  for (std::size_t j = 0; j < 3; ++j) {
    s.extension[j] = k.struts[j].extension;
    s.angle_a[j] = k.struts[j].angle_a;
    s.angle_b[j] = k.struts[j].angle_b;
    s.cos_b[j] = k.struts[j].cos_b;
  }
  s.condition_number = condition_number;
  return s;
}
}  // namespace

void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      LegNumber leg_number, double time, std::vector<LimitViolation>& out) {
  check_leg_limits(leg, limits, joint_limit_state(k, actuator_condition_number(leg, k)), leg_number, time, out);
}

void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const LegKinematics<double>& k,
                      double condition_number, LegNumber leg_number, double time, std::vector<LimitViolation>& out) {
  check_leg_limits(leg, limits, joint_limit_state(k, condition_number), leg_number, time, out);
}

void check_leg_limits(const LegModel& leg, const KinematicLimits& limits, const JointLimitState& st,
                      LegNumber leg_number, double time, std::vector<LimitViolation>& out) {
  static const char* const kStrut[3] = {"b1", "b2", "b3"};
  static const char* const kAngle[6] = {"theta1", "theta2", "theta3", "theta4", "theta5", "theta6"};
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& lim = leg.struts[j].stroke_limits;
    const double b = st.extension[j];
    if (b < lim[0]) out.push_back({leg_number, time, std::string("stroke ") + kStrut[j] + " (min)", b, lim[0]});
    if (b > lim[1]) out.push_back({leg_number, time, std::string("stroke ") + kStrut[j] + " (max)", b, lim[1]});
    const std::array<double, 2>* ang[2] = {&leg.hooke[j].first_angle_limits, &leg.hooke[j].second_angle_limits};
    const double val[2] = {st.angle_a[j], st.angle_b[j]};
    for (int q = 0; q < 2; ++q) {
      // Names are built only for a violation: the common path allocates nothing.
      auto name = [&] { return std::string("Hooke U") + std::to_string(j + 1) + " " + kAngle[2 * j + static_cast<std::size_t>(q)]; };
      if (val[q] < (*ang[q])[0]) out.push_back({leg_number, time, name() + " (min)", val[q], (*ang[q])[0]});
      if (val[q] > (*ang[q])[1]) out.push_back({leg_number, time, name() + " (max)", val[q], (*ang[q])[1]});
    }
    if (st.cos_b[j] < limits.min_hooke_cos) {
      out.push_back({leg_number, time, std::string("Hooke U") + std::to_string(j + 1) + " gimbal lock cos(theta_b)",
                     st.cos_b[j], limits.min_hooke_cos});
    }
  }
  if (!(st.condition_number <= limits.max_condition_number)) {
    out.push_back({leg_number, time, "actuator Jacobian condition number", st.condition_number, limits.max_condition_number});
  }
}

Vec3 foot_from_extensions(const LegModel& leg, const Vec3& extensions, const Vec3& guess, double tolerance,
                          int max_iterations) {
  Vec3 p = guess;
  FootSample<double> f;
  LegKinematics<double> k;
  for (int it = 0; it < max_iterations; ++it) {
    f.position = p;
    solve_leg_kinematics(leg, f, k);
    const Vec3 b(k.struts[0].extension, k.struts[1].extension, k.struts[2].extension);
    const Vec3 r = b - extensions;
    if (!r.allFinite()) break;
    if (r.lpNorm<Eigen::Infinity>() < tolerance) return p;
    p -= actuator_jacobian(leg, k).partialPivLu().solve(r);
  }
  std::ostringstream s;
  s << "leg '" << leg.name << "': forward kinematics did not converge for extensions (" << extensions.transpose()
    << ") m: outside the assembly range or singular";
  throw InputError(s.str());
}

}  // namespace landergait
