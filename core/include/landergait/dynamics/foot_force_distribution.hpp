#pragma once
// Foot forces of a redundantly supported lander (three or four feet down):
// the distribution that minimises the weighted sum of squared actuator drive
// forces subject to the whole lander's wrench balance (docs/dynamics.md,
// section 6). For a given motion the leg model is linear in the foot force,
// so each stance leg's drive forces are exactly f_i = f0_i + J_i F_i; the
// balance is A F = b. The equality-constrained least-squares problem is
// solved in closed form from its KKT system. Templated on the scalar (the
// cycle gradient runs it with ceres::Jet); the double entry point adds the
// conditioning check.
//
// The friction-aware method adds every stance foot's friction cone, as an
// inscribed pyramid (conservative), and a minimum normal force: a small
// convex QP. Its active set is found in double (a dual active-set method,
// foot_force_distribution.cpp); the solution is the equality-constrained
// KKT solve with that active set fixed, in any scalar, so its derivative is
// exact wherever the active set does not change (docs/dynamics.md, section 6).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "landergait/dynamics/ground_contact.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"

namespace landergait {

enum class DistributionMethod {
  LeastSquares,   ///< the wrench balance only: the feet may pull or slip (flagged)
  FrictionAware,  ///< plus each stance foot's friction pyramid and a minimum normal force
};
/// "least-squares", "friction-aware"
const char* distribution_method_name(DistributionMethod m);
/// false if `name` is none of distribution_method_name's values
bool parse_distribution_method(const std::string& name, DistributionMethod& m);

struct DistributionOptions {
  /// Weight of each actuator's squared drive force (1/N^2), per leg (lander
  /// order) and strut (main, left, right). Default 1: the sum of squared forces.
  std::array<std::array<double, 3>, kLegCount> weights{{{{1, 1, 1}}, {{1, 1, 1}}, {{1, 1, 1}}, {{1, 1, 1}}}};
  /// Below this conditioning of the wrench balance (DistributionSummary) the
  /// support cannot balance the lander (fewer than three feet, or feet on a line).
  double min_conditioning = 1e-12;
  /// Least squares by default: see docs/dynamics.md, section 6, for why.
  DistributionMethod method = DistributionMethod::LeastSquares;
  /// The ground's normal and friction coefficient (the gait cycle sets them from
  /// the gait's ground); the friction-aware method keeps every foot inside its cone.
  GroundContact ground;
  /// Facets of the pyramid inscribed in each friction cone (>= 3): its
  /// tangential reach is at least mu F_n cos(pi / facets), 92 % of mu F_n for 8.
  int friction_facets = 8;
  double min_normal_force = 1.0;  ///< N, every stance foot presses at least this hard (friction-aware)
  int max_iterations = 200;        ///< active-set steps before the QP reports non-convergence
};

/// The affine maps at one sample, for checks and for derivatives.
/// Unknowns: the stance feet's forces (W), three per stance foot in leg order.
template <class S> struct DistributionProblemT {
  using Vector12 = Eigen::Matrix<S, 12, 1>;
  int stance_count = 0;
  std::array<int, kLegCount> stance_legs{{-1, -1, -1, -1}};  ///< leg of unknown block k
  Vector12 drive_at_zero = Vector12::Zero();  ///< f0: drive forces with no foot force, per stance block
  Eigen::Matrix<S, 12, 12> drive_jacobian = Eigen::Matrix<S, 12, 12>::Zero();  ///< block-diagonal J_i (N per N)
  Eigen::Matrix<double, 12, 1> weights = Eigen::Matrix<double, 12, 1>::Zero();
  Vec3T<S> moment_point = Vec3T<S>::Zero();  ///< m, W: the body's origin, about which A and b take moments
  Eigen::Matrix<S, 6, 12> balance = Eigen::Matrix<S, 6, 12>::Zero();  ///< A: force and moment of the foot forces
  Eigen::Matrix<S, 6, 1> required = Eigen::Matrix<S, 6, 1>::Zero();  ///< b: the body's required wrench with no foot force
};
using DistributionProblem = DistributionProblemT<double>;

namespace detail {
/// d(drive forces)/d(foot force, W) of one leg, J_i: the leg is affine in its
/// foot force for a given motion, so J_i is solve_leg_dynamics' foot-force
/// part alone, its ball solves with no inertial wrench (a massless leg at
/// rest). There the auxiliary struts' across parts vanish (their revolute
/// conditions carry no foot force), so the main strut's two conditions alone
/// fix the ball forces, l_a along auxiliary strut a:
///   M l = (z_b . (tip x F), z_a . (tip x F)) = (F . (z_b x tip), F . (z_a x tip)),
/// M main_ball_solve's matrix, one 2x2 solve per column; each strut's drive
/// is the axial part of minus its tip load: -x_0 . F and -l_a |x_a|^2.
/// `rotation` takes O0 to W (the foot force in O0 is rotation^T F).
template <class S> Mat3T<S> foot_force_drive_jacobian(const LegModel& /*leg*/, const LegKinematics<S>& k, const Mat3T<S>& rotation) {
  const StrutState<S>& s = k.struts[kMain];
  const Vec3T<S>& zb = s.axis_b;
  const Vec3T<S>& za = s.axis_a;
  const std::array<Vec3T<S>, 2> along{{k.struts[1].rotation.col(0), k.struts[2].rotation.col(0)}};
  const Solve2x2<S> M(zb.cross(k.ball[0]).dot(along[0]), zb.cross(k.ball[1]).dot(along[1]), za.cross(k.ball[0]).dot(along[0]),
                      za.cross(k.ball[1]).dot(along[1]));
  const Vec3T<S> pb = zb.cross(s.tip), pa = za.cross(s.tip);
  const Vec3T<S> axis = s.rotation.col(0);
  const std::array<S, 2> length2{{along[0].squaredNorm(), along[1].squaredNorm()}};
  Mat3T<S> J;
  for (int c = 0; c < 3; ++c) {
    const Vec3T<S> foot(rotation.row(c).transpose());
    const std::array<S, 2> l = M.solve(foot.dot(pb), foot.dot(pa));
    J(0, c) = -axis.dot(foot);
    for (std::size_t a = 0; a < 2; ++a) J(static_cast<Eigen::Index>(a) + 1, c) = -l[a] * length2[a];
  }
  return J;
}
}  // namespace detail

/// The maps f0, J, A, b for `s` (its pose and feet set): its stance forces
/// are set to zero and it is solved (solve_lander_dynamics), and it keeps
/// that unloaded solve, which add_foot_forces_to_drives can then load.
template <class S>
DistributionProblemT<S> unloaded_distribution_problem(const LanderModel& lander, const DistributionOptions& options,
                                                      LanderSample<S>& s) {
  using detail::foot_force_drive_jacobian;  // unqualified below: for Taped, ADL finds the node
  DistributionProblemT<S> p;
  for (auto& f : s.feet) f.force.setZero();
  solve_lander_dynamics(lander, s);
  // Moments about the body's origin: lever arms of the order of the lander's
  // size wherever it walks, so the balance rows are well scaled.
  p.moment_point = s.pose.position;
  p.required.template head<3>() = s.body_required.force;
  p.required.template tail<3>() = s.body_required.moment - p.moment_point.cross(s.body_required.force);
  for (int i = 0; i < kLegCount; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (!s.feet[iu].stance) continue;
    const int k = p.stance_count++;
    p.stance_legs[static_cast<std::size_t>(k)] = i;
    const LegSample<S>& ls = s.legs[iu];
    p.drive_jacobian.template block<3, 3>(3 * k, 3 * k) = foot_force_drive_jacobian(lander.legs[iu], ls.kinematics, s.bases[iu].rotation);
    for (int j = 0; j < 3; ++j) {
      p.drive_at_zero(3 * k + j) = ls.dynamics.drive_force[static_cast<std::size_t>(j)];
      p.weights(3 * k + j) = options.weights[iu][static_cast<std::size_t>(j)];
    }
    const Vec3T<S> r = s.feet[iu].position - p.moment_point;
    p.balance.template block<3, 3>(0, 3 * k).setIdentity();
    Mat3T<S> rx;
    rx << S(0), -r.z(), r.y(), r.z(), S(0), -r.x(), -r.y(), r.x(), S(0);
    p.balance.template block<3, 3>(3, 3 * k) = rx;
  }
  return p;
}

/// The maps f0, J, A, b for `s` (its pose and feet set; stance forces are ignored).
template <class S>
DistributionProblemT<S> distribution_problem(const LanderModel& lander, const DistributionOptions& options,
                                             LanderSample<S> s) {
  return unloaded_distribution_problem(lander, options, s);
}

/// One stance leg's part of add_foot_forces_to_drives: its drive forces
/// f = f0 + J F and prismatic forces from the foot force F (W), `rotation`
/// its base's (O0 to W); sets leg.dynamics' foot_force, drive_force and
/// prismatic_force.
template <class S>
void add_foot_force_to_leg(const Vec3T<S>& f0, const Mat3T<S>& J, const Vec3T<S>& force, const Mat3T<S>& rotation,
                           LegSample<S>& leg) {
  LegDynamics<S>& d = leg.dynamics;
  d.foot_force = rotation.transpose() * force;
  const Vec3T<S> change = J * force;
  for (std::size_t j = 0; j < 3; ++j) d.drive_force[j] = f0(static_cast<Eigen::Index>(j)) + change(static_cast<Eigen::Index>(j));
  d.prismatic_force[0] -= d.foot_force;
  for (std::size_t j = 1; j < 3; ++j) d.prismatic_force[j] += change(static_cast<Eigen::Index>(j)) * leg.kinematics.struts[j].rotation.col(0);
}

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), one stance leg's load by its foot
/// force is a single tape node with a hand-written reverse
/// (core/src/dynamics/foot_load_node.cpp): found by argument-dependent lookup
/// in add_foot_forces_to_drives.
void add_foot_force_to_leg(const Vec3T<Taped>& f0, const Mat3T<Taped>& J, const Vec3T<Taped>& force,
                           const Mat3T<Taped>& rotation, LegSample<Taped>& leg);
}  // namespace autodiff

/// Loads `s`, solved with no foot force (unloaded_distribution_problem, whose
/// maps are `p`), with the stance feet's forces F (3 per stance block) by the
/// legs' affine maps instead of a second solve, for what the energy terms read
/// (sample_terms.hpp): each stance leg's drive forces f = f0 + J F and
/// prismatic forces. The main strut's sliding part carries the foot force
/// (its prismatic force loses it, in O0); an auxiliary strut's ball force
/// changes only along the strut (the foot force enters the main strut's two
/// conditions alone, not the auxiliary struts' across parts), so its
/// prismatic force changes by its drive's change along it. Sets
/// feet[i].force and legs[i].dynamics.foot_force. Everything else of `s`
/// (ball, Hooke and base joint forces, prismatic moments, leg_on_body,
/// body_required) stays that of no foot force: re-solve with
/// solve_lander_dynamics where those are read.
template <class S, class Forces>
void add_foot_forces_to_drives(const DistributionProblemT<S>& p, const Forces& F, LanderSample<S>& s) {
  for (int k = 0; k < p.stance_count; ++k) {
    const auto i = static_cast<std::size_t>(p.stance_legs[static_cast<std::size_t>(k)]);
    const Vec3T<S> force = F.template segment<3>(3 * k);
    s.feet[i].force = force;
    const Vec3T<S> f0 = p.drive_at_zero.template segment<3>(3 * k);
    const Mat3T<S> J = p.drive_jacobian.template block<3, 3>(3 * k, 3 * k);
    add_foot_force_to_leg(f0, J, force, s.bases[i].rotation, s.legs[i]);  // for Taped, ADL finds the node
  }
}

namespace detail {
/// Gaussian elimination with partial pivoting (on the values) for a small
/// dense system, kept as its factors: U above the diagonal, each column's
/// multipliers below it (where the step made them: a pivot swaps only the
/// columns still to eliminate) and the pivots, so more right-hand sides and
/// transposed ones reuse one elimination. Written out because Eigen's
/// triangular solves skip right-hand-side entries equal to zero, which for a
/// ceres::Jet compares the value only and drops its derivative part. The
/// two-argument constructor eliminates b with A in one pass (solve_dense);
/// solve() does the same operations to each column of a later B.
template <class S, int Max> class DenseLu {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, Max, Max>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, Max, 1>;
  DenseLu() = default;
  explicit DenseLu(Matrix A) : lu_(std::move(A)) { factor(nullptr); }
  /// Factorises A and solves A x = b into b (b eliminated alongside A).
  DenseLu(Matrix A, Vector& b) : lu_(std::move(A)) {
    factor(&b);
    back_substitute(b, 0);
  }
  Eigen::Index rows() const { return lu_.rows(); }
  const Matrix& factors() const { return lu_; }
  const int* pivots() const { return pivot_.data(); }
  /// X with A X = B, column by column.
  template <class B> B solve(B b) const {
    const Eigen::Index n = lu_.rows();
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      for (Eigen::Index c = 0; c < n; ++c) {
        std::swap(b(c, j), b(pivot_[static_cast<std::size_t>(c)], j));
        for (Eigen::Index r = c + 1; r < n; ++r) b(r, j) -= lu_(r, c) * b(c, j);
      }
      back_substitute(b, j);
    }
    return b;
  }
  /// Y with A^T Y = B: U^T Z = B, then the steps' transposes, last first.
  template <class B> B solve_transposed(B b) const { return solve_transposed(lu_.data(), pivot_.data(), lu_.rows(), std::move(b)); }
  /// The same with the n x n factors (column-major, contiguous) and pivots
  /// of an earlier elimination kept elsewhere, read in place: a tape node's
  /// reverse solves with the values it kept, without copying them.
  template <class B> static B solve_transposed(const S* factors, const int* pivots, Eigen::Index n, B b) {
    const auto lu = [&](Eigen::Index r, Eigen::Index c) -> const S& { return factors[r + n * c]; };
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      for (Eigen::Index c = 0; c < n; ++c) {
        S sum = b(c, j);
        for (Eigen::Index k = 0; k < c; ++k) sum -= lu(k, c) * b(k, j);
        b(c, j) = sum / lu(c, c);
      }
      for (Eigen::Index c = n - 1; c >= 0; --c) {
        for (Eigen::Index r = c + 1; r < n; ++r) b(c, j) -= lu(r, c) * b(r, j);
        std::swap(b(c, j), b(pivots[static_cast<std::size_t>(c)], j));
      }
    }
    return b;
  }

 private:
  void factor(Vector* b) {
    using std::abs;
    const Eigen::Index n = lu_.rows();
    for (Eigen::Index c = 0; c < n; ++c) {
      Eigen::Index pivot = c;
      for (Eigen::Index r = c + 1; r < n; ++r)
        if (abs(lu_(r, c)) > abs(lu_(pivot, c))) pivot = r;
      lu_.row(c).tail(n - c).swap(lu_.row(pivot).tail(n - c));
      pivot_[static_cast<std::size_t>(c)] = static_cast<int>(pivot);
      if (b) std::swap((*b)(c), (*b)(pivot));
      for (Eigen::Index r = c + 1; r < n; ++r) {
        const S f = lu_(r, c) / lu_(c, c);
        lu_.row(r).tail(n - c - 1) -= f * lu_.row(c).tail(n - c - 1);
        lu_(r, c) = f;
        if (b) (*b)(r) -= f * (*b)(c);
      }
    }
  }
  template <class B> void back_substitute(B& b, Eigen::Index j) const {
    for (Eigen::Index c = lu_.rows() - 1; c >= 0; --c) {
      S sum = b(c, j);
      for (Eigen::Index k = c + 1; k < lu_.rows(); ++k) sum -= lu_(c, k) * b(k, j);
      b(c, j) = sum / lu_(c, c);
    }
  }
  Matrix lu_;
  std::array<int, static_cast<std::size_t>(Max)> pivot_{};
};

template <class S, int Max>
Eigen::Matrix<S, Eigen::Dynamic, 1, 0, Max, 1> solve_dense(Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, Max, Max> A,
                                                          Eigen::Matrix<S, Eigen::Dynamic, 1, 0, Max, 1> b) {
  const DenseLu<S, Max> lu(std::move(A), b);
  return b;
}
}  // namespace detail

/// The friction-aware method's inequalities C F >= d (they depend only on the
/// ground and the stance layout, so they are double for every scalar). Per
/// stance block k, rows (facets + 1) k + 0: the normal force n.F_k >= F_min;
/// rows (facets + 1) k + 1 + j: facet j of the inscribed pyramid,
/// (mu cos(pi/m) n - cos(phi_j) t1 - sin(phi_j) t2).F_k >= 0, phi_j = 2 pi (j + 1/2) / m.
struct ConeRows {
  static constexpr int kMaxRows = 4 * 33;  ///< up to 32 facets per foot
  int per_foot = 0;                        ///< facets + 1
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, 12> C;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1> d;
};
ConeRows cone_rows(int stance_count, const DistributionOptions& options);

/// No cone rows (least squares). Not `ConeRows()`: value-initialisation
/// zeroes the whole fixed capacity (13.7 KB) first, twice per sample of the
/// evaluation; this leaves it untouched (every size is zero).
inline ConeRows no_cone_rows() {
  ConeRows r;
  r.C.resize(0, 0);
  r.d.resize(0);
  return r;
}

/// Rows of ConeRows held as equalities, at most 12.
struct ActiveSet {
  int count = 0;
  std::array<int, 12> rows{};
};

/// F, and the multipliers with H F + g = A^T lambda + C_a^T nu (nu >= 0 at the
/// optimum), H = 2 J^T W J, g = 2 J^T W f0 (N^2 / N units).
template <class S> struct DistributionSolutionT {
  Eigen::Matrix<S, Eigen::Dynamic, 1, 0, 12, 1> forces;
  Eigen::Matrix<S, 6, 1> balance_multipliers;
  Eigen::Matrix<S, Eigen::Dynamic, 1, 0, 12, 1> cone_multipliers;  ///< one per active row
};
using DistributionSolution = DistributionSolutionT<double>;

namespace detail {
template <class S> using KktMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, 30, 30>;
template <class S> using KktVector = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, 30, 1>;

/// The KKT matrix and right-hand side of solve_distribution; returns the
/// Hessian's scale (its largest diagonal).
template <class S>
S distribution_kkt(const DistributionProblemT<S>& p, const ConeRows& cones, const ActiveSet& active, KktMatrix<S>& K, KktVector<S>& rhs) {
  const int n = 3 * p.stance_count, a = active.count;
  const auto J = p.drive_jacobian.topLeftCorner(n, n);
  const Eigen::Matrix<S, Eigen::Dynamic, 1, 0, 12, 1> w = p.weights.head(n).template cast<S>();
  const KktMatrix<S> H = S(2) * J.transpose() * w.asDiagonal() * J;
  const KktVector<S> g = S(2) * J.transpose() * (w.asDiagonal() * p.drive_at_zero.head(n));
  S scale(1);
  for (int k = 0; k < n; ++k) scale = k == 0 ? H(0, 0) : max_of(scale, H(k, k));
  K = KktMatrix<S>::Zero(n + 6 + a, n + 6 + a);
  K.topLeftCorner(n, n) = H / scale;
  K.block(0, n, n, 6) = p.balance.leftCols(n).transpose();
  K.block(n, 0, 6, n) = p.balance.leftCols(n);
  rhs.resize(n + 6 + a);
  rhs.head(n) = -g / scale;
  rhs.segment(n, 6) = p.required;
  for (int r = 0; r < a; ++r) {
    const auto row = active.rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < n; ++c) K(n + 6 + r, c) = K(c, n + 6 + r) = S(cones.C(row, c));
    rhs(n + 6 + r) = S(cones.d(row));
  }
  return scale;
}
}  // namespace detail

/// The KKT solution of min (f0 + J F)^T W (f0 + J F) s.t. A F = b and the
/// `active` cone rows as equalities C_a F = d_a:
///   [H A^T C_a^T; A 0 0; C_a 0 0] [F; -lambda; -nu] = [-g; b; d_a],
/// with H and g scaled by the largest diagonal of H so the blocks are O(1).
/// No conditioning check: see distribute_foot_forces.
template <class S>
DistributionSolutionT<S> solve_distribution(const DistributionProblemT<S>& p, const ConeRows& cones, const ActiveSet& active) {
  const int n = 3 * p.stance_count, a = active.count;
  detail::KktMatrix<S> K;
  detail::KktVector<S> rhs;
  const S scale = detail::distribution_kkt(p, cones, active, K, rhs);
  const detail::KktVector<S> x = detail::solve_dense(K, rhs);
  DistributionSolutionT<S> out;
  out.forces = x.head(n);
  out.balance_multipliers = -scale * x.segment(n, 6);
  out.cone_multipliers = -scale * x.segment(n + 6, a);
  return out;
}

/// The least-squares distribution's F (3 per stance foot): no cone rows.
template <class S> Eigen::Matrix<S, Eigen::Dynamic, 1, 0, 12, 1> solve_distribution(const DistributionProblemT<S>& p) {
  return solve_distribution(p, no_cone_rows(), ActiveSet()).forces;
}

/// Outcome of the active-set search (double).
struct ActiveSetSearch {
  ActiveSet active;
  bool feasible = true;  ///< false: no F meets the balance and every cone row
  int iterations = 0;
};

/// The optimal active set of the friction-aware QP by the dual active-set
/// method of Goldfarb and Idnani (from the least-squares solution, adding the
/// most violated cone row and dropping rows whose multiplier would turn
/// negative), each step an exact KKT solve. Throws ResultError after
/// options.max_iterations steps.
ActiveSetSearch find_active_set(const DistributionProblem& p, const ConeRows& cones, const DistributionOptions& options);

struct DistributionSummary {
  int stance_count = 0;
  double conditioning = 0.0;      ///< of the support: sigma_min / sigma_max of A (moment rows per largest lever arm), in [0, 1]
  double cost = 0.0;              ///< N^2, sum of weighted squared drive forces of the stance legs
  double wrench_residual = 0.0;   ///< |body_required| after the distribution (N and N m), ~round-off
  int active_facets = 0;          ///< friction-pyramid facets held (friction-aware)
  int active_normals = 0;         ///< stance feet held at the minimum normal force (friction-aware)
};

namespace autodiff {
struct Taped;
/// On a recorded pass (autodiff::Taped), a stance leg's drive Jacobian is a
/// single tape node with a hand-written reverse
/// (core/src/dynamics/drive_jacobian_node.cpp): found by argument-dependent
/// lookup in unloaded_distribution_problem, so every translation unit gets
/// the same function.
Mat3T<Taped> foot_force_drive_jacobian(const LegModel& leg, const LegKinematics<Taped>& k, const Mat3T<Taped>& rotation);
}  // namespace autodiff

/// Set the stance feet's forces of `sample` to the distribution and re-solve
/// it. Throws InputError naming the time when the support cannot balance the
/// lander, or (friction-aware) when no foot forces within the cones can, with
/// the stance legs.
DistributionSummary distribute_foot_forces(const LanderModel& lander, const DistributionOptions& options,
                                           LanderSample<double>& sample);

}  // namespace landergait
