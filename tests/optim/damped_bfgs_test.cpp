// Dense damped BFGS (the Ipopt backend's `hessian_approximation: dense-bfgs`):
// the matrix stays SPD under any pairs, recovers a quadratic's Hessian, and
// Ipopt converges with it.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "landergait/optim/damped_bfgs.hpp"
#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {
// Symmetric, and Cholesky succeeds on the matrix in scaled variables D H D
// (where the update works; the unscaled one only adds D's conditioning).
bool symmetric_positive_definite(const Eigen::MatrixXd& h, const Eigen::VectorXd& scales) {
  const Eigen::MatrixXd b = scales.asDiagonal() * h * scales.asDiagonal();
  if ((b - b.transpose()).norm() > 1e-12 * b.norm()) return false;
  return Eigen::LLT<Eigen::MatrixXd>(b).info() == Eigen::Success;
}
}  // namespace

// Pairs from a nonconvex function (y = A s, A symmetric indefinite and
// changing at every step, as a Lagrangian's Hessian along a path), half of
// them with negative curvature: plain BFGS would lose definiteness at the
// first; Powell's damping keeps it, and a damped pair leaves exactly 0.2 of
// the old curvature along s (s'B+s = 0.2 s'Bs, up to the eigenvalue floor:
// it moves s'Bs by at most floor * largest eigenvalue * |s/d|^2).
TEST(DampedBfgs, StaysPositiveDefiniteUnderNegativeCurvature) {
  const Eigen::VectorXd scales = (Eigen::VectorXd(5) << 1.0, 10.0, 0.01, 3.0, 0.5).finished();
  lo::DampedBfgs bfgs(scales);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  int negative = 0;
  for (int k = 0; k < 200; ++k) {
    Eigen::MatrixXd a(5, 5);  // in scaled variables, entries of order one
    for (int i = 0; i < 25; ++i) a(i / 5, i % 5) = normal(rng);
    a = 0.5 * (a + a.transpose());
    Eigen::VectorXd s_scaled(5);
    for (int i = 0; i < 5; ++i) s_scaled[i] = normal(rng);
    const bool make_negative = k % 2 == 1;
    if ((s_scaled.dot(a * s_scaled) > 0.0) == make_negative) a = -a;
    const Eigen::VectorXd s = s_scaled.cwiseProduct(scales);
    const Eigen::VectorXd y = (a * s_scaled).cwiseQuotient(scales);
    negative += make_negative;
    const double curvature_before = s.dot(bfgs.hessian() * s);
    const int damped_before = bfgs.damped_updates();
    ASSERT_TRUE(bfgs.update(s, y));
    ASSERT_TRUE(symmetric_positive_definite(bfgs.hessian(), scales)) << "after update " << k;
    const Eigen::MatrixXd b = scales.asDiagonal() * bfgs.hessian() * scales.asDiagonal();
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b).eigenvalues().maxCoeff();
    const double floor_effect = 2.0 * lo::DampedBfgs::kEigenvalueFloor * largest * s_scaled.squaredNorm();
    const double expected = bfgs.damped_updates() > damped_before ? 0.2 * curvature_before : s.dot(y);
    EXPECT_NEAR(s.dot(bfgs.hessian() * s), expected, 1e-9 * std::abs(expected) + floor_effect) << "update " << k;
  }
  EXPECT_EQ(bfgs.updates(), 200);
  EXPECT_GE(bfgs.damped_updates(), negative);  // every negative pair is damped
}

TEST(DampedBfgs, UninformativePairIsSkipped) {
  lo::DampedBfgs bfgs(Eigen::VectorXd::Ones(2));
  EXPECT_FALSE(bfgs.update(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)));
  EXPECT_FALSE(bfgs.update(Eigen::VectorXd::Ones(2), Eigen::VectorXd::Constant(2, NAN)));
  EXPECT_EQ(bfgs.updates(), 0);
  EXPECT_EQ(bfgs.hessian(), Eigen::MatrixXd::Identity(2, 2));
  EXPECT_THROW(lo::DampedBfgs(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(DampedBfgs, SatisfiesTheSecantCondition) {
  const Eigen::VectorXd scales = (Eigen::VectorXd(3) << 2.0, 0.1, 5.0).finished();
  const Eigen::VectorXd inv = scales.cwiseInverse();
  // Curvature 1 to 1.6 in scaled variables: no pair needs damping.
  const Eigen::MatrixXd curvature = Eigen::Vector3d(1.0, 1.3, 1.6).asDiagonal();
  const Eigen::MatrixXd a = inv.asDiagonal() * curvature * inv.asDiagonal();
  lo::DampedBfgs bfgs(scales);
  const Eigen::Vector3d s1(0.3, -0.02, 1.0), s2(-0.1, 0.05, 2.0);
  ASSERT_TRUE(bfgs.update(s1, a * s1));
  const Eigen::Vector3d y2 = a * s2;
  ASSERT_TRUE(bfgs.update(s2, y2));
  ASSERT_EQ(bfgs.damped_updates(), 0);
  EXPECT_LE((bfgs.hessian() * s2 - y2).norm(), 1e-12 * y2.norm());
}

// BFGS with exact line searches on a quadratic: after n steps the matrix is
// the quadratic's Hessian (hereditary secant conditions along n conjugate steps).
TEST(DampedBfgs, RecoversTheHessianOfAQuadratic) {
  const int n = 4;
  Eigen::MatrixXd q = Eigen::MatrixXd::Random(n, n);
  q = Eigen::HouseholderQR<Eigen::MatrixXd>(q).householderQ();
  const Eigen::Vector4d eig(1.0, 1.5, 2.2, 3.0);
  const Eigen::VectorXd scales = (Eigen::VectorXd(n) << 1.0, 2.0, 0.5, 1.0).finished();
  const Eigen::VectorXd inv = scales.cwiseInverse();
  // In scaled variables the Hessian is q diag(eig) q'; in the problem's own: D^-1 (that) D^-1.
  const Eigen::MatrixXd a = inv.asDiagonal() * (q * eig.asDiagonal() * q.transpose()) * inv.asDiagonal();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);

  lo::DampedBfgs bfgs(scales);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd g = a * x - b;
    const Eigen::VectorXd p = -bfgs.hessian().ldlt().solve(g);
    const double alpha = -g.dot(p) / p.dot(a * p);  // exact line search
    const Eigen::VectorXd s = alpha * p;
    ASSERT_TRUE(bfgs.update(s, a * s));
    x += s;
  }
  ASSERT_EQ(bfgs.damped_updates(), 0);
  EXPECT_LE((bfgs.hessian() - a).norm(), 1e-9 * a.norm());
  EXPECT_LE((a * x - b).norm(), 1e-9 * b.norm());  // and the quadratic's minimum in n steps
}

TEST(DampedBfgs, IpoptConvergesWithIt) {
  for (const bool constrained : {true, false}) {
    auto p = constrained ? lo::testing::make_hs071() : lo::testing::make_rosenbrock();
    lo::SolverOptions o;
    o.ipopt.hessian_approximation = "dense-bfgs";
    const lo::RunRecord r = lo::solve("ipopt", *p, o);
    ASSERT_EQ(r.status, lo::Status::Converged) << r.message;
    EXPECT_EQ(r.options.at("ipopt").at("hessian_approximation"), "dense-bfgs");
    EXPECT_NE(r.message.find("dense BFGS"), std::string::npos) << r.message;
    if (constrained) {
      EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-5);
    } else {
      EXPECT_NEAR(r.best_x[0], 1.0, 1e-5);
      EXPECT_NEAR(r.best_x[1], 1.0, 1e-5);
    }
  }
}

// Ipopt's restoration phase calls eval_h with obj_factor = 0 and its own
// multipliers. f = x'Ax/2, one row g = x'Cx/2, Jacobian x'C. Restoration calls
// between the Lagrangian's leave its matrix exactly as if they had not
// happened (they would fold a pair without the objective term into it), and
// get a matrix of their own that satisfies their secant condition.
TEST(LagrangianBfgs, RestorationCallsWithObjFactorZeroLeaveTheLagrangiansMatrixAlone) {
  const Eigen::Matrix3d a = (Eigen::Matrix3d() << 4.0, 1.0, 0.0, 1.0, 3.0, 0.5, 0.0, 0.5, 2.0).finished();
  const Eigen::Matrix3d c = (Eigen::Matrix3d() << 1.5, 0.2, 0.0, 0.2, 1.2, 0.1, 0.0, 0.1, 1.0).finished();
  const Eigen::VectorXd scales = (Eigen::VectorXd(3) << 1.2, 0.9, 1.0).finished();
  const lo::JacobianStructure structure{{0, 0, 0}, {0, 1, 2}};
  lo::LagrangianBfgs with_restoration(scales, structure), without(scales, structure);
  const auto call = [&](lo::LagrangianBfgs& b, const Eigen::Vector3d& x, double obj_factor, double lambda) {
    const Eigen::VectorXd grad = a * x, jac = c * x;  // the one row's Jacobian, as values in `structure` order
    return b.hessian_at(x, grad, jac, obj_factor, &lambda);
  };
  const double lambda = 0.7, lambda_restoration = 5.0;
  const std::vector<Eigen::Vector3d> main_points = {
      {0.1, 0.2, 0.3}, {0.4, -0.1, 0.2}, {0.3, 0.5, -0.2}, {-0.2, 0.1, 0.6}};
  const std::vector<Eigen::Vector3d> restoration_points = {{1.0, 1.0, 1.0}, {0.2, 0.9, -0.4}, {1.1, -0.3, 0.5}};
  for (std::size_t k = 0; k < main_points.size(); ++k) {
    call(with_restoration, main_points[k], 1.0, lambda);
    call(without, main_points[k], 1.0, lambda);
    if (k == 1)  // a restoration phase in the middle of the solve
      for (const Eigen::Vector3d& r : restoration_points) call(with_restoration, r, 0.0, lambda_restoration);
  }
  ASSERT_EQ(with_restoration.lagrangian().updates(), 3);
  EXPECT_EQ(with_restoration.lagrangian().hessian(), without.lagrangian().hessian());  // bit for bit
  // The Lagrangian's matrix satisfies its last secant pair, y = (A + lambda C) s.
  const Eigen::Vector3d s = main_points[3] - main_points[2];
  EXPECT_LE((with_restoration.lagrangian().hessian() * s - (a + lambda * c) * s).norm(), 1e-12 * s.norm());
  // The restoration's matrix: two pairs without the objective term, y = lambda_r C s.
  ASSERT_EQ(with_restoration.restoration().updates(), 2);
  ASSERT_EQ(with_restoration.restoration().damped_updates(), 0);
  const Eigen::Vector3d sr = restoration_points[2] - restoration_points[1];
  EXPECT_LE((with_restoration.restoration().hessian() * sr - lambda_restoration * c * sr).norm(), 1e-12 * sr.norm());
  // What the restoration calls return is the restoration's matrix, not the Lagrangian's.
  const double lr = lambda_restoration;
  const Eigen::VectorXd g0 = a * restoration_points[2], j0 = c * restoration_points[2];
  EXPECT_EQ(with_restoration.hessian_at(restoration_points[2], g0, j0, 0.0, &lr), with_restoration.restoration().hessian());
}

// A warm start (the screening rounds): the Lagrangian's matrix starts as the
// last solve's, is returned unchanged until the first pair of the new solve,
// and that pair updates it (BFGS from the warm matrix, no initial rescaling).
TEST(LagrangianBfgs, WarmStartContinuesFromTheGivenMatrix) {
  const Eigen::VectorXd scales = (Eigen::VectorXd(2) << 1.0, 2.0).finished();
  lo::DampedBfgs warm(scales);
  ASSERT_TRUE(warm.update((Eigen::VectorXd(2) << 0.3, 0.1).finished(), (Eigen::VectorXd(2) << 1.0, 0.2).finished()));
  ASSERT_TRUE(warm.update((Eigen::VectorXd(2) << -0.1, 0.4).finished(), (Eigen::VectorXd(2) << -0.2, 0.3).finished()));
  const lo::JacobianStructure no_rows{{}, {}};
  lo::LagrangianBfgs b(warm, no_rows);
  const Eigen::Vector2d x0(0.5, 0.5), x1(0.7, 0.4);
  const Eigen::Matrix2d a = (Eigen::Matrix2d() << 3.0, 0.5, 0.5, 2.0).finished();  // the new objective's Hessian
  const Eigen::VectorXd none(0);
  EXPECT_EQ(b.hessian_at(x0, a * x0, none, 1.0, nullptr), warm.hessian());  // first call: no pair yet
  const Eigen::MatrixXd h = b.hessian_at(x1, a * x1, none, 1.0, nullptr);
  lo::DampedBfgs expected = warm;
  ASSERT_TRUE(expected.update(x1 - x0, a * (x1 - x0)));
  EXPECT_LE((h - expected.hessian()).norm(), 1e-14 * h.norm());  // y's round-off differs: a x1 - a x0 against a (x1 - x0)
  EXPECT_EQ(b.lagrangian().updates(), warm.updates() + 1);
  EXPECT_LE((h * (x1 - x0) - a * (x1 - x0)).norm(), 1e-12);  // the new secant pair holds
}
