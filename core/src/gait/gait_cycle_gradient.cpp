// The cycle's smoothed energy, its sampled constraint rows and their exact
// derivatives, from one templated source: phase_pass<S> runs with double for
// the values and with ceres::Jet<double, 15> for the derivatives. A phase
// depends on a few local variables (body place at its start and end, its
// duration, its swing's via points, the step length, which moves the feet
// swung before it and its swing step); their derivatives are chained to the
// gait parameters by a fixed linear map. A phase with more local variables
// than the Jet has lanes (more than 3 via points) runs several passes, each
// seeding the next 15. The foot forces' derivative lanes come from the
// distribution's KKT system factorised once in double (the implicit-function
// theorem, foot_force_derivative.hpp), not from elimination in Jets.
#include <ceres/jet.h>

#include <algorithm>
#include <optional>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/dynamics/foot_force_distribution.hpp"
#include "landergait/dynamics/foot_force_derivative.hpp"
#include "landergait/dynamics/taped_distribution.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/dynamics/ground_contact.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/kinematics/leg_limits.hpp"
#include "landergait/kinematics/support_polygon.hpp"

namespace landergait {

namespace {

constexpr int kLanes = 15;      // body_from x, y; body_to x, y; duration; 3 via points x (time, forward, height); step length
constexpr int kFewLanes = 5;   // a shift phase, or a swing whose via points are not wanted
constexpr int kStepLanes = 6;  // the same with the step length

/// Index of each gait parameter (gait_parameter_names order).
struct ParameterIndex {
  int K = 0;                                   ///< shared via points
  std::array<int, 4> own_count{{-1, -1, -1, -1}};  ///< per step: own via points, -1 none
  std::array<int, 4> own_offset{{0, 0, 0, 0}};
  int total = 0;
  explicit ParameterIndex(const GaitSpec& g) : K(static_cast<int>(g.swing_via_points.size())) {
    total = 17 + 3 * K;
    for (std::size_t k = 0; k < 4; ++k)
      if (g.steps[k].own_via_points) {
        own_count[k] = static_cast<int>(g.steps[k].via_points.size());
        own_offset[k] = total;
        total += 3 * own_count[k];
      }
  }
  int start(int axis) const { return axis; }
  int shift(int k, int axis) const { return 2 + 3 * axis + k; }  ///< k = 0..2
  int shift_duration(int k) const { return 8 + k; }
  int swing_duration(int k) const { return 12 + k; }
  int step_length() const { return 16; }
  int via(int i, int what) const { return 17 + what * K + i; }
  /// Parameter of via point i's `what` (time, forward, height) of step k's swing.
  int step_via(int k, int i, int what) const {
    const auto ku = static_cast<std::size_t>(k);
    return own_count[ku] < 0 ? via(i, what) : own_offset[ku] + what * own_count[ku] + i;
  }
  int via_count(int k) const { return own_count[static_cast<std::size_t>(k)] < 0 ? K : own_count[static_cast<std::size_t>(k)]; }
  int count() const { return total; }
};

/// Local variable l of a phase is sum_j coefficient_j theta(parameter_j).
struct LocalMap {
  int locals = 0;
  std::vector<std::array<int, 2>> terms;  ///< (local, parameter), coefficient 1
  std::vector<int> parameters;            ///< ascending, unique
  Eigen::MatrixXd chain() const {         ///< locals x parameters.size()
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(locals, static_cast<Eigen::Index>(parameters.size()));
    for (const auto& t : terms) {
      const auto at = std::lower_bound(parameters.begin(), parameters.end(), t[1]) - parameters.begin();
      C(t[0], at) += 1.0;
    }
    return C;
  }
};

/// Phase ph (shift k = ph / 2 or swing k): its locals in terms of the
/// parameters. Locals: body place at the start (x, y) and at the end (x, y),
/// duration, the swing's via points (time, forward, height each), then the
/// step length (the last), which moves the feet swung before this phase and
/// the swing's own step.
LocalMap local_map(const ParameterIndex& ix, int ph) {
  LocalMap m;
  const int step = ph / 2;
  const bool swing = ph % 2 == 1;
  // Body place after `shifts_done` shifts: the start plus the shifts so far;
  // step 4's closes the cycle one step length on.
  const auto place = [&](int local, int shifts_done, int axis) {
    m.terms.push_back({local, ix.start(axis)});
    if (shifts_done < 4)
      for (int k = 0; k < shifts_done; ++k) m.terms.push_back({local, ix.shift(k, axis)});
    else if (axis == 0)
      m.terms.push_back({local, ix.step_length()});
  };
  const int before = swing ? step + 1 : step, after = step + 1;
  place(0, before, 0);
  place(1, before, 1);
  place(2, after, 0);
  place(3, after, 1);
  m.terms.push_back({4, swing ? ix.swing_duration(step) : ix.shift_duration(step)});
  m.locals = 5;
  if (swing)
    for (int i = 0; i < ix.via_count(step); ++i)
      for (int w = 0; w < 3; ++w) m.terms.push_back({m.locals++, ix.step_via(step, i, w)});
  // Every phase after the first has a foot one step on (swung before it, or its own swing's).
  if (ph > 0) m.terms.push_back({m.locals, ix.step_length()});
  ++m.locals;
  for (const auto& t : m.terms) m.parameters.push_back(t[1]);
  std::sort(m.parameters.begin(), m.parameters.end());
  m.parameters.erase(std::unique(m.parameters.begin(), m.parameters.end()), m.parameters.end());
  return m;
}

std::array<Leg, kLegCount> lander_legs(const LanderModel& lander) {
  return {{Leg(lander, LegNumber(1)), Leg(lander, LegNumber(2)), Leg(lander, LegNumber(3)), Leg(lander, LegNumber(4))}};
}

GroundContact gait_contact(const GaitSpec& gait) {
  GroundContact contact;
  contact.normal = gait.ground.normal();
  contact.friction_coefficient = gait.ground.friction_coefficient;
  return contact;
}

/// A sample of a phase pass that has no foot-force distribution (the
/// friction-aware QP infeasible): evaluate_rows names the phase and the time.
struct SampleError : InputError {
  SampleError(int k, const std::string& what) : InputError(what), sample(k) {}
  int sample;
};

/// What every sample's rows read besides the motion.
struct RowContext {
  const LanderModel& lander;
  const GaitSpec& gait;
  const std::array<Leg, kLegCount>& legs;
  EnergyMetric metric;
  const Smoothing& smoothing;
  GroundContact contact;
  Vec3 plane_point;
  SupportPlane plane;
  double clearance_height;
};

double trapezoid_weight(int k, int N) { return k == 0 || k == N ? 0.5 : 1.0; }

/// The sample's unloaded distribution problem; on a recorded pass its compact
/// form (compact_distribution_problem.hpp), whose node takes J's stance
/// blocks and the feet's positions (no 12x12 fill, no [r]x recorded).
template <class S>
DistributionProblemT<S> sample_distribution_problem(const LanderModel& lander, const DistributionOptions& options, LanderSample<S>& s) {
  return unloaded_distribution_problem<S>(lander, options, s);
}
autodiff::CompactDistributionProblem sample_distribution_problem(const LanderModel& lander, const DistributionOptions& options,
                                                                 LanderSample<autodiff::Taped>& s) {
  return autodiff::unloaded_compact_problem(lander, options, s);
}

/// Sample k of N + 1 in a phase: the motion, the distribution's foot forces,
/// the lander's dynamics into `s`, and the sum of the twelve actuators'
/// energy integrands (their terms into `terms`). One whole-lander solve: the
/// distribution's, with no foot force; the foot forces then enter the stance
/// legs' drive and prismatic forces by their affine maps
/// (add_foot_forces_to_drives), which is all the terms and the rows read of
/// the dynamics. The other joint forces and the body's wrenches in `s` stay
/// those of no foot force (GaitCycleEvaluator::evaluate re-solves for them).
template <class S>
S sample_integrand(const RowContext& c, const PhaseMotion<S>& p, const FootPath<S>* path, int k, LanderSample<S>& s,
                   std::array<SampleTerms<S>, kLegCount>& terms) {
  const int N = c.gait.samples_per_phase;
  const S tau = k == N ? p.duration : p.duration * S(static_cast<double>(k) / N);
  phase_motion(p, S(0), tau, path, s);
  const auto problem = sample_distribution_problem(c.lander, c.gait.distribution, s);
  const auto F = [&] {
    try {
      return distributed_forces(problem, c.gait.distribution);
    } catch (const InputError& e) {
      std::string legs;
      for (int j = 0; j < problem.stance_count; ++j)
        legs += (j ? ", '" : "'") + c.lander.legs[static_cast<std::size_t>(problem.stance_legs[static_cast<std::size_t>(j)])].name + "'";
      throw SampleError(k, std::string(e.what()) + " (stance legs " + legs + ")");
    }
  }();
  add_foot_forces_to_drives(problem, F, s);
  S integrand(0);
  for (std::size_t i = 0; i < c.legs.size(); ++i) {
    sample_terms(c.legs[i], c.metric, c.smoothing, s.legs[i], terms[i]);
    for (const auto& a : terms[i].actuators) integrand += a.integrand;
  }
  return integrand;
}

/// One phase: the trapezoidal energy of all twelve actuators' integrands
/// with the distribution's foot forces, and the phase's rows (sample-major,
/// `rows` from its layout) into `out`.
template <class S>
S phase_pass(const RowContext& c, const PhaseMotion<S>& p, const CycleRow* rows, int row_count, S* out) {
  using std::sqrt;
  const int N = c.gait.samples_per_phase;
  S energy(0);
  LanderSample<S> s;
  std::array<SampleTerms<S>, kLegCount> terms;
  std::optional<FootPath<S>> path;  // the swing's spline, factorised once for the phase's samples
  if (p.swing_leg >= 0) path.emplace(swing_foot_path(p));
  int r = 0;
  for (int k = 0; k <= N; ++k) {
    energy += S(trapezoid_weight(k, N)) * sample_integrand(c, p, path ? &*path : nullptr, k, s, terms);
    if (r >= row_count || rows[r].sample != k) continue;
    const Vec3T<S> com = lander_mass_centre(c.lander, s);
    const Vec3T<S> n = c.contact.normal.template cast<S>();
    for (; r < row_count && rows[r].sample == k; ++r) {
      const CycleRow& row = rows[r];
      const auto leg = static_cast<std::size_t>(row.leg);
      switch (row.kind) {
        case CycleRowKind::SupportEdge:
          out[r] = support_edge_distance(c.plane, s.feet[leg].position, s.feet[static_cast<std::size_t>(row.index)].position, com);
          break;
        case CycleRowKind::NormalForce: out[r] = s.feet[leg].force.dot(n); break;
        case CycleRowKind::FrictionMargin: {
          const S fn = s.feet[leg].force.dot(n);
          const Vec3T<S> ft = s.feet[leg].force - fn * n;
          out[r] = S(c.contact.friction_coefficient) * fn - sqrt(ft.dot(ft));
          break;
        }
        case CycleRowKind::LegMargin: out[r] = terms[leg].margins[static_cast<std::size_t>(row.index)]; break;
        case CycleRowKind::Conditioning:
          out[r] = S(c.lander.limits.max_condition_number) - actuator_condition_number(actuator_jacobian(s.legs[leg].kinematics));
          break;
        case CycleRowKind::Clearance: {
          const double u = static_cast<double>(k) / N;
          out[r] = (s.feet[leg].position - c.plane_point.template cast<S>()).dot(n) - S(c.clearance_height * 4.0 * u * (1.0 - u));
          break;
        }
      }
    }
  }
  return energy * p.duration / S(N);
}

/// How the step length L moves a phase: each foot swung before it (`moved`)
/// sits L `direction` on (along the ground, W), and so does its swing foot's
/// touch-down.
struct StepMotion {
  double length = 0.0;
  Vec3 direction = Vec3::UnitX();
  std::array<bool, kLegCount> moved{{false, false, false, false}};
};

StepMotion step_motion(const GaitSpec& g, int phase) {
  StepMotion st;
  st.length = g.step_length;
  st.direction = Vec3(1.0, 0.0, g.ground.rise(1.0, 0.0));
  for (int k = 0; k < phase / 2; ++k) st.moved[static_cast<std::size_t>(g.steps[static_cast<std::size_t>(k)].leg.index())] = true;
  return st;
}

/// The phase's motion in scalar S, local l's value v made S by local(v, l)
/// (locals: body_from x, y; body_to x, y; duration; 3 per via point; the
/// step length last). The feet and the swing step keep the plan's values; the
/// step length's local moves them along `step.direction`.
template <class S, class Local>
PhaseMotion<S> phase_motion_in(const PhaseMotion<double>& m, const GaitGround& ground, const StepMotion& step, int locals,
                               const Local& local) {
  PhaseMotion<S> j;
  j.swing_leg = m.swing_leg;
  const S dL = local(step.length, locals - 1) - S(step.length);
  const Vec3T<S> along = step.direction.template cast<S>() * dL;
  for (std::size_t i = 0; i < m.feet.size(); ++i) j.feet[i] = m.feet[i].template cast<S>() + (step.moved[i] ? along : Vec3T<S>::Zero());
  j.swing_step = m.swing_step.template cast<S>() + along;
  j.duration = local(m.duration, 4);
  j.body_from = body_on_ground(ground, local(m.body_from.x(), 0), local(m.body_from.y(), 1));
  j.body_to = body_on_ground(ground, local(m.body_to.x(), 2), local(m.body_to.y(), 3));
  for (std::size_t i = 0; i < m.via.size(); ++i) {
    const int l = 5 + 3 * static_cast<int>(i);
    j.via.push_back({local(m.via[i][0], l), local(m.via[i][1], l + 1), local(m.via[i][2], l + 2)});
  }
  return j;
}

/// The phase's energy and its gradient w.r.t. all its locals (de) by one
/// reverse sweep of a recorded pass: the same sample_integrand as the values,
/// run with autodiff::Taped. The phase's shared part (the locals, the swing
/// spline's factorisation) is recorded once; each sample is recorded after
/// it, swept back to it with its trapezoid weight as seed, and dropped, so
/// the tape holds one sample at a time.
double phase_energy_reverse(const RowContext& c, const PhaseMotion<double>& m, const GaitGround& ground, const StepMotion& step,
                            Eigen::VectorXd& de) {
  using T = autodiff::Taped;
  thread_local autodiff::Tape tape;
  const autodiff::ActiveTape on(tape);
  tape.clear();
  const int locals = 6 + 3 * static_cast<int>(m.via.size());
  std::vector<int> input(static_cast<std::size_t>(locals));
  const PhaseMotion<T> p = phase_motion_in<T>(m, ground, step, locals, [&](double v, int l) {
    const T x = T::variable(v);
    input[static_cast<std::size_t>(l)] = x.index;
    return x;
  });
  std::optional<FootPath<T>> path;
  if (p.swing_leg >= 0) path.emplace(swing_foot_path(p));
  const int shared = tape.size();
  tape.reset_adjoints();
  const int N = c.gait.samples_per_phase;
  double sum = 0.0;  // sum_k w_k integrand_k
  LanderSample<T> s;  // not reset between samples: phase_motion and the solve write all of it
  std::array<SampleTerms<T>, kLegCount> terms;
  for (int k = 0; k <= N; ++k) {
    const T integrand = sample_integrand(c, p, path ? &*path : nullptr, k, s, terms);
    sum += trapezoid_weight(k, N) * integrand.a;
    tape.extend_adjoints();
    if (!integrand.constant()) tape.adjoint[static_cast<std::size_t>(integrand.index)] = trapezoid_weight(k, N) * m.duration / N;
    tape.sweep_and_clear(shared);  // leaves the sample's adjoints zero: the next needs no zero-fill
    tape.rewind(shared);
  }
  // energy = duration / N * sum: the duration's explicit part, then the shared part's sweep.
  tape.adjoint[static_cast<std::size_t>(input[4])] += sum / N;
  tape.sweep(0);
  de.resize(locals);
  for (int l = 0; l < locals; ++l) de(l) = tape.adjoint[static_cast<std::size_t>(input[static_cast<std::size_t>(l)])];
  return sum * m.duration / N;
}

/// The phase's values and the derivatives w.r.t. the `seeded` locals (in
/// passes of Lanes), into de (locals) and drows (rows x locals).
template <int Lanes>
void phase_derivatives(const RowContext& c, const PhaseMotion<double>& m, const GaitGround& ground, const StepMotion& step, const CycleRow* rows,
                       int row_count, const std::vector<int>& seeded, double& energy, double* values, Eigen::VectorXd& de, Eigen::MatrixXd& drows) {
  using J = ceres::Jet<double, Lanes>;
  std::vector<J> out(static_cast<std::size_t>(row_count));
  const int n = static_cast<int>(seeded.size());
  for (int first = 0; first == 0 || first < n; first += Lanes) {
    // This pass seeds seeded[first .. first + Lanes - 1]; the others carry no derivative.
    std::vector<int> lane(static_cast<std::size_t>(de.size()), -1);
    for (int k = first; k < std::min(n, first + Lanes); ++k) lane[static_cast<std::size_t>(seeded[static_cast<std::size_t>(k)])] = k - first;
    const auto jet = [&](double v, int local) {
      const int l = lane[static_cast<std::size_t>(local)];
      return l >= 0 ? J(v, l) : J(v);
    };
    const PhaseMotion<J> j = phase_motion_in<J>(m, ground, step, static_cast<int>(de.size()), jet);
    const J e = phase_pass(c, j, rows, row_count, out.data());
    if (first == 0) {
      energy = e.a;
      for (int r = 0; r < row_count; ++r) values[r] = out[static_cast<std::size_t>(r)].a;
    }
    for (int k = first; k < std::min(n, first + Lanes); ++k) {
      const int local = seeded[static_cast<std::size_t>(k)];
      de(local) = e.v(k - first);
      for (int r = 0; r < row_count; ++r) drows(r, local) = out[static_cast<std::size_t>(r)].v(k - first);
    }
  }
}

}  // namespace

std::vector<std::string> gait_parameter_names(const GaitSpec& gait) {
  std::vector<std::string> n{"start_forward", "start_sideways"};
  for (const char* a : {"shift_forward", "shift_sideways"})
    for (int k = 1; k <= 3; ++k) n.push_back(std::string(a) + std::to_string(k));
  for (int k = 1; k <= 4; ++k) n.push_back("shift_duration" + std::to_string(k));
  for (int k = 1; k <= 4; ++k) n.push_back("swing_duration" + std::to_string(k));
  n.push_back("step_length");
  for (const char* a : {"via_time", "via_forward", "via_height"})
    for (std::size_t i = 1; i <= gait.swing_via_points.size(); ++i) n.push_back(std::string(a) + std::to_string(i));
  for (std::size_t k = 0; k < 4; ++k)
    if (gait.steps[k].own_via_points)
      for (const char* a : {"via_time", "via_forward", "via_height"})
        for (std::size_t i = 1; i <= gait.steps[k].via_points.size(); ++i)
          n.push_back("step" + std::to_string(k + 1) + "_" + a + std::to_string(i));
  return n;
}

Eigen::VectorXd gait_parameters(const GaitSpec& g) {
  const ParameterIndex ix(g);
  Eigen::VectorXd theta(ix.count());
  theta(ix.start(0)) = g.start_forward;
  theta(ix.start(1)) = g.start_sideways;
  theta(ix.step_length()) = g.step_length;
  for (int k = 0; k < 4; ++k) {
    const GaitStep& s = g.steps[static_cast<std::size_t>(k)];
    if (k < 3) {
      theta(ix.shift(k, 0)) = s.shift_forward;
      theta(ix.shift(k, 1)) = s.shift_sideways;
    }
    theta(ix.shift_duration(k)) = s.shift_duration;
    theta(ix.swing_duration(k)) = s.swing_duration;
  }
  const auto put = [&](const GaitViaPoint& v, int k, int i) {
    theta(k < 0 ? ix.via(i, 0) : ix.step_via(k, i, 0)) = v.time_fraction;
    theta(k < 0 ? ix.via(i, 1) : ix.step_via(k, i, 1)) = v.forward_fraction;
    theta(k < 0 ? ix.via(i, 2) : ix.step_via(k, i, 2)) = v.height;
  };
  for (int i = 0; i < ix.K; ++i) put(g.swing_via_points[static_cast<std::size_t>(i)], -1, i);
  for (int k = 0; k < 4; ++k)
    if (g.steps[static_cast<std::size_t>(k)].own_via_points)
      for (int i = 0; i < ix.via_count(k); ++i) put(g.steps[static_cast<std::size_t>(k)].via_points[static_cast<std::size_t>(i)], k, i);
  return theta;
}

GaitSpec with_gait_parameters(GaitSpec g, const Eigen::VectorXd& theta) {
  const ParameterIndex ix(g);
  if (theta.size() != ix.count())
    throw InputError("gait parameters: " + std::to_string(theta.size()) + " values, expected " + std::to_string(ix.count()));
  g.start_forward = theta(ix.start(0));
  g.start_sideways = theta(ix.start(1));
  g.step_length = theta(ix.step_length());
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
  const auto get = [&](GaitViaPoint& v, int k, int i) {
    v.time_fraction = theta(k < 0 ? ix.via(i, 0) : ix.step_via(k, i, 0));
    v.forward_fraction = theta(k < 0 ? ix.via(i, 1) : ix.step_via(k, i, 1));
    v.height = theta(k < 0 ? ix.via(i, 2) : ix.step_via(k, i, 2));
  };
  for (int i = 0; i < ix.K; ++i) get(g.swing_via_points[static_cast<std::size_t>(i)], -1, i);
  for (int k = 0; k < 4; ++k)
    if (g.steps[static_cast<std::size_t>(k)].own_via_points)
      for (int i = 0; i < ix.via_count(k); ++i) get(g.steps[static_cast<std::size_t>(k)].via_points[static_cast<std::size_t>(i)], k, i);
  return g;
}

std::string CycleRowLayout::row_what(int row, const std::vector<std::string>& legs) const {
  static const std::vector<std::string> margins = margin_names();
  const CycleRow& r = rows.at(static_cast<std::size_t>(row));
  const auto leg = [&](int i) { return i >= 0 && i < static_cast<int>(legs.size()) ? legs[static_cast<std::size_t>(i)] : std::to_string(i); };
  switch (r.kind) {
    case CycleRowKind::SupportEdge: return "stability edge " + leg(r.leg) + "-" + leg(r.index);
    case CycleRowKind::NormalForce: return "normal_force " + leg(r.leg);
    case CycleRowKind::FrictionMargin: return "friction_margin " + leg(r.leg);
    case CycleRowKind::LegMargin: return margins.at(static_cast<std::size_t>(r.index)) + " " + leg(r.leg);
    case CycleRowKind::Conditioning: return "condition_number " + leg(r.leg);
    case CycleRowKind::Clearance: return "clearance " + leg(r.leg);
  }
  return "row";
}

Eigen::MatrixXd CycleRowsResult::dense_jacobian() const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(values.size(), parameter_count);
  if (!layout) return J;
  for (std::size_t ph = 0; ph < phase_jacobians.size(); ++ph) {
    const CyclePhaseRows& p = layout->phases[ph];
    for (std::size_t j = 0; j < p.parameters.size(); ++j)
      J.block(p.first_row, p.parameters[j], p.row_count, 1) = phase_jacobians[ph].col(static_cast<Eigen::Index>(j));
  }
  return J;
}

CycleRowLayout GaitCycleEvaluator::row_layout(const CycleRowOptions& o) const {
  const ParameterIndex ix(gait_);
  CycleRowLayout layout;
  layout.options = o;
  layout.parameter_count = ix.count();
  for (int m : o.leg_margins)
    if (m < 0 || m >= kMarginsPerSample) throw InputError("cycle rows: leg margin " + std::to_string(m) + " outside 0..23");
  const int N = gait_.samples_per_phase;
  for (std::size_t ph = 0; ph < plan_.size(); ++ph) {
    const PhaseMotion<double>& m = plan_[ph].motion;
    CyclePhaseRows pr;
    pr.first_row = static_cast<int>(layout.rows.size());
    pr.parameters = local_map(ix, static_cast<int>(ph)).parameters;
    std::vector<int> stance;
    std::vector<Vec3> feet;
    for (int i = 0; i < kLegCount; ++i)
      if (i != m.swing_leg) {
        stance.push_back(i);
        feet.push_back(m.feet[static_cast<std::size_t>(i)]);
      }
    if (o.support_edges) {
      for (const auto& e : support_polygon_edges(feet, lander_.gravity_world))
        pr.edges.push_back({stance[static_cast<std::size_t>(e[0])], stance[static_cast<std::size_t>(e[1])]});
      if (pr.edges.size() != stance.size())
        throw InputError("gait '" + gait_.name + "', phase '" + plan_[ph].name + "': the support polygon of " +
                         std::to_string(stance.size()) + " feet has " + std::to_string(pr.edges.size()) +
                         " edges (a foot inside the others' hull or feet on a line)");
    }
    const int phase = static_cast<int>(ph);
    for (int k = 0; k <= N; ++k) {
      for (const auto& e : pr.edges) layout.rows.push_back({CycleRowKind::SupportEdge, phase, k, e[0], e[1]});
      if (o.contact)
        for (int i : stance) {
          layout.rows.push_back({CycleRowKind::NormalForce, phase, k, i, 0});
          layout.rows.push_back({CycleRowKind::FrictionMargin, phase, k, i, 0});
        }
      for (int i = 0; i < kLegCount; ++i) {
        for (int mg : o.leg_margins) layout.rows.push_back({CycleRowKind::LegMargin, phase, k, i, mg});
        if (o.conditioning) layout.rows.push_back({CycleRowKind::Conditioning, phase, k, i, 0});
      }
      if (o.clearance && m.swing_leg >= 0 && k > 0 && k < N) layout.rows.push_back({CycleRowKind::Clearance, phase, k, m.swing_leg, 0});
    }
    pr.row_count = static_cast<int>(layout.rows.size()) - pr.first_row;
    layout.phases.push_back(std::move(pr));
  }
  return layout;
}

CycleRowsResult GaitCycleEvaluator::evaluate_rows(EnergyMetric metric, const Smoothing& sm, const CycleRowLayout& layout,
                                                  bool derivatives, const std::vector<bool>* wanted) const {
  const ParameterIndex ix(gait_);
  if (layout.parameter_count != ix.count() || layout.phases.size() != plan_.size() ||
      (wanted && static_cast<int>(wanted->size()) != ix.count()))
    throw InputError("gait '" + gait_.name + "': the row layout was made for a gait of another structure");
  const std::array<Leg, kLegCount> legs = lander_legs(lander_);
  const RowContext c{lander_, gait_, legs, metric, sm, gait_contact(gait_), plan_.front().motion.feet[0], SupportPlane(lander_.gravity_world),
                     layout.options.clearance_height};
  const int N = gait_.samples_per_phase;
  CycleRowsResult res;
  res.layout = &layout;
  res.parameter_count = ix.count();
  res.values.resize(static_cast<Eigen::Index>(layout.rows.size()));
  res.times.resize(res.values.size());
  if (derivatives) res.energy_gradient = Eigen::VectorXd::Zero(ix.count());
  const GaitGround& ground = gait_.ground;
  for (std::size_t ph = 0; ph < plan_.size(); ++ph) try {
    const PhaseMotion<double>& m = plan_[ph].motion;
    const CyclePhaseRows& pr = layout.phases[ph];
    const CycleRow* rows = layout.rows.data() + pr.first_row;
    for (int r = 0; r < pr.row_count; ++r)
      res.times(pr.first_row + r) = plan_[ph].start + m.duration * rows[r].sample / N;
    if (!derivatives) {
      res.energy += phase_pass(c, m, rows, pr.row_count, res.values.data() + pr.first_row);
      continue;
    }
    const LocalMap map = local_map(ix, static_cast<int>(ph));
    if (static_cast<int>(m.via.size()) * 3 + 6 != map.locals)
      throw InputError("gait '" + gait_.name + "': phase '" + plan_[ph].name + "' has via points unlike its parameters");
    // Seed only the locals that move a wanted parameter; the others keep zero derivatives.
    std::vector<int> seeded;
    for (int l = 0; l < map.locals; ++l)
      for (const auto& t : map.terms)
        if (t[0] == l && (!wanted || (*wanted)[static_cast<std::size_t>(t[1])])) {
          seeded.push_back(l);
          break;
        }
    Eigen::VectorXd de = Eigen::VectorXd::Zero(map.locals);
    Eigen::MatrixXd drows = Eigen::MatrixXd::Zero(pr.row_count, map.locals);
    double e = 0.0;
    const StepMotion step = step_motion(gait_, static_cast<int>(ph));
    double* values = res.values.data() + pr.first_row;
    if (seeded.size() <= static_cast<std::size_t>(kFewLanes))
      phase_derivatives<kFewLanes>(c, m, ground, step, rows, pr.row_count, seeded, e, values, de, drows);
    else if (seeded.size() <= static_cast<std::size_t>(kStepLanes))
      phase_derivatives<kStepLanes>(c, m, ground, step, rows, pr.row_count, seeded, e, values, de, drows);
    else
      phase_derivatives<kLanes>(c, m, ground, step, rows, pr.row_count, seeded, e, values, de, drows);
    res.energy += e;
    Eigen::MatrixXd chain = map.chain();
    // A seeded local may move an unwanted parameter too (the closing body place moves with the start and the
    // step length): its column would be partial; unwanted parameters come back zero.
    for (std::size_t k = 0; k < map.parameters.size(); ++k)
      if (wanted && !(*wanted)[static_cast<std::size_t>(map.parameters[k])]) chain.col(static_cast<Eigen::Index>(k)).setZero();
    const Eigen::VectorXd g = chain.transpose() * de;
    for (std::size_t k = 0; k < map.parameters.size(); ++k) res.energy_gradient(map.parameters[k]) += g(static_cast<Eigen::Index>(k));
    res.phase_jacobians.push_back(drows * chain);
  } catch (const SampleError& e) {
    throw InputError("gait '" + gait_.name + "', phase '" + plan_[ph].name + "', t = " +
                     format_number(plan_[ph].start + plan_[ph].motion.duration * e.sample / N) + " s: " + e.what());
  }
  return res;
}

namespace {
CycleRowOptions no_rows() {
  CycleRowOptions o;
  o.support_edges = o.contact = o.conditioning = o.clearance = false;
  o.leg_margins.clear();
  return o;
}
}  // namespace

double GaitCycleEvaluator::smoothed_energy(EnergyMetric metric, const Smoothing& sm) const {
  return evaluate_rows(metric, sm, row_layout(no_rows()), false).energy;
}

CycleEnergyGradient GaitCycleEvaluator::energy_gradient(EnergyMetric metric, const Smoothing& sm) const {
  // The energy alone: one reverse sweep per phase (phase_energy_reverse), not the Jet lanes of evaluate_rows.
  const ParameterIndex ix(gait_);
  const std::array<Leg, kLegCount> legs = lander_legs(lander_);
  const RowContext c{lander_, gait_, legs, metric, sm, gait_contact(gait_), plan_.front().motion.feet[0], SupportPlane(lander_.gravity_world), 0.0};
  const int N = gait_.samples_per_phase;
  CycleEnergyGradient out;
  out.names = gait_parameter_names(gait_);
  out.gradient = Eigen::VectorXd::Zero(ix.count());
  Eigen::VectorXd de;
  for (std::size_t ph = 0; ph < plan_.size(); ++ph) try {
    const PhaseMotion<double>& m = plan_[ph].motion;
    const LocalMap map = local_map(ix, static_cast<int>(ph));
    if (static_cast<int>(m.via.size()) * 3 + 6 != map.locals)
      throw InputError("gait '" + gait_.name + "': phase '" + plan_[ph].name + "' has via points unlike its parameters");
    out.value += phase_energy_reverse(c, m, gait_.ground, step_motion(gait_, static_cast<int>(ph)), de);
    const Eigen::VectorXd g = map.chain().transpose() * de;
    for (std::size_t k = 0; k < map.parameters.size(); ++k) out.gradient(map.parameters[k]) += g(static_cast<Eigen::Index>(k));
  } catch (const SampleError& e) {
    throw InputError("gait '" + gait_.name + "', phase '" + plan_[ph].name + "', t = " +
                     format_number(plan_[ph].start + plan_[ph].motion.duration * e.sample / N) + " s: " + e.what());
  }
  return out;
}

}  // namespace landergait
