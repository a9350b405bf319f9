// Kinematics of the hybrid leg: round trips, the auxiliary mapping against
// direct distances (paper eqs 5-11 written out independently), and exact
// rates against high-order finite differences.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "landergait/kinematics/leg_limits.hpp"
#include "numdiff.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::AnalyticStep;
using landergait::test::reference_lander;

namespace {

LegKinematics<double> solve_at(const LegModel& leg, const Vec3& p) {
  FootSample<double> f;
  f.position = p;
  LegKinematics<double> k;
  solve_leg_kinematics(leg, f, k);
  return k;
}

}  // namespace

TEST(MainStrutKinematics, ForwardInverseRoundTripOverTheWorkspace) {
  const LegModel& leg = reference_lander().legs[0];
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> t1(-1.4, 0.6), t2(-0.9, 0.9), b1(0.25, 0.85);
  for (int i = 0; i < 2000; ++i) {
    const double a = t1(rng), b = t2(rng), e = b1(rng);
    const Vec3 p = strut_tip<double>(Mat3::Identity(), Vec3::Zero(), leg.struts[0].fixed_length, a, b, e);
    // Paper eq. 3 written out.
    const double L = leg.struts[0].fixed_length + e;
    const Vec3 eq3(L * std::cos(a) * std::cos(b), L * std::sin(a) * std::cos(b), -L * std::sin(b));
    ASSERT_LT((p - eq3).norm(), 1e-14);
    const LegKinematics<double> k = solve_at(leg, p);
    EXPECT_NEAR(k.struts[0].angle_a, a, 1e-12);
    EXPECT_NEAR(k.struts[0].angle_b, b, 1e-12);
    EXPECT_NEAR(k.struts[0].extension, e, 1e-12);
  }
}

TEST(MainStrutKinematics, InverseIsRegularAtThetaTwoZero) {
  // The paper's eq. 4 divides by sin(theta2); ours must not care.
  const LegModel& leg = reference_lander().legs[0];
  const Vec3 p = strut_tip<double>(Mat3::Identity(), Vec3::Zero(), 1.0, -0.5, 0.0, 0.5);
  const LegKinematics<double> k = solve_at(leg, p);
  EXPECT_NEAR(k.struts[0].angle_b, 0.0, 1e-15);
  EXPECT_NEAR(k.struts[0].extension, 0.5, 1e-14);
}

TEST(AuxiliaryMapping, MatchesDirectDistancesAndPaperEquations) {
  const LegModel& leg = reference_lander().legs[0];
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-0.12, 0.12);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p = leg.home_foot + Vec3(d(rng), d(rng), d(rng));
    const LegKinematics<double> k = solve_at(leg, p);
    const double t1 = k.struts[0].angle_a, t2 = k.struts[0].angle_b, B1 = leg.struts[0].fixed_length;
    for (int a = 0; a < 2; ++a) {
      const Vec3 s3 = leg.ball_in_o3[static_cast<std::size_t>(a)];
      const double x = s3.x(), y = s3.y(), z = s3.z();
      const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
      // Paper eqs. 7 and 9 with the corrected sign of the (3,2) entry (docs/kinematics.md).
      const Vec3 S((B1 + x) * c1 * c2 - y * c1 * s2 - z * s1, (B1 + x) * s1 * c2 - y * s1 * s2 + z * c1,
                   -(B1 + x) * s2 - y * c2);
      EXPECT_LT((S - k.ball[static_cast<std::size_t>(a)]).norm(), 1e-13);
      const auto j = static_cast<std::size_t>(a + 1);
      const Vec3 U = leg.hooke[j].position;
      // Paper eqs. 10-11.
      EXPECT_NEAR(k.struts[j].extension, (S - U).norm() - leg.struts[j].fixed_length, 1e-13);
      // The auxiliary Hooke angles put the strut's end back on the ball.
      const Vec3 tip = strut_tip<double>(leg.hooke[j].rotation, U, leg.struts[j].fixed_length, k.struts[j].angle_a,
                                         k.struts[j].angle_b, k.struts[j].extension);
      EXPECT_LT((tip - S).norm(), 1e-13);
    }
  }
}

TEST(ActuatorSpace, ForwardKinematicsInvertsExtensions) {
  const LegModel& leg = reference_lander().legs[0];
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-0.15, 0.15);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p = leg.home_foot + Vec3(d(rng), d(rng), d(rng));
    const Vec3 b = actuator_extensions<double>(leg, p);
    const Vec3 q = foot_from_extensions(leg, b, leg.home_foot);
    EXPECT_LT((q - p).norm(), 1e-11);
  }
}

TEST(ActuatorSpace, JacobianMatchesFiniteDifferences) {
  const LegModel& leg = reference_lander().legs[0];
  const Vec3 p = leg.home_foot + Vec3(0.03, -0.02, 0.04);
  const Mat3 J = actuator_jacobian(leg, solve_at(leg, p));
  const Eigen::MatrixXd fd = numdiff::central_jacobian(
      [&](const Eigen::VectorXd& q) { return Eigen::VectorXd(actuator_extensions<double>(leg, Vec3(q))); },
      Eigen::VectorXd(p), numdiff::fixed_step(1e-5));
  for (int c = 0; c < 3; ++c) EXPECT_LT((fd.col(c) - J.col(c)).norm(), 1e-9) << "column " << c;
}

// The closed-form condition number against the singular values of a full SVD,
// on the leg's workspace and on matrices of any conditioning up to 1e7.
TEST(ActuatorSpace, ConditionNumberMatchesTheSingularValues) {
  const LegModel& leg = reference_lander().legs[0];
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-0.15, 0.15), u(-1.0, 1.0);
  auto svd_condition = [](const Mat3& J) {
    const Vec3 s = Eigen::JacobiSVD<Mat3>(J).singularValues();
    return s(0) / s(2);
  };
  for (int i = 0; i < 200; ++i) {
    const Mat3 J = actuator_jacobian(leg, solve_at(leg, leg.home_foot + Vec3(d(rng), d(rng), d(rng))));
    const double ref = svd_condition(J);
    EXPECT_NEAR(actuator_condition_number(J), ref, 1e-12 * ref);
  }
  for (double kappa : {1.0, 1.0 + 1e-9, 2.0, 1e3, 1e7}) {
    for (int i = 0; i < 50; ++i) {
      // U diag(1, s2, 1/kappa) V^T with random orthogonal U, V.
      const Mat3 U = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
      const Mat3 V = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
      const double s2 = 1.0 + (1.0 / kappa - 1.0) * 0.5 * (1.0 + u(rng));
      const Mat3 J = U * Vec3(1.0, s2, 1.0 / kappa).asDiagonal() * V.transpose();
      EXPECT_NEAR(actuator_condition_number(J), kappa, 1e-9 * kappa) << "kappa " << kappa;
    }
  }
  EXPECT_TRUE(std::isinf(actuator_condition_number(Mat3(Vec3(1.0, 0.5, 0.0).asDiagonal()))));
  EXPECT_EQ(actuator_condition_number(Mat3(2.0 * Mat3::Identity())), 1.0);
}

// Eighth-order central differences of f along t.
template <class F> double fd8(F f, double t, double h) {
  return numdiff::central_derivative(f, t, h, numdiff::Stencil::NinePoint);
}

TEST(ExactRates, MatchHighOrderFiniteDifferencesAlongASmoothStep) {
  const LanderModel& m = reference_lander();
  const Leg leg(m, LegNumber(1));
  const AnalyticStep step(m, 0, 0.1, 0.05, 1.0);
  auto coord = [&](int j, int which, int order) {
    return [&, j, which, order](double t) {
      LegKinematics<double> k;
      solve_leg_kinematics(leg.model(), step.at(t), k);
      const auto& s = k.struts[static_cast<std::size_t>(j)];
      const double q[3][3] = {{s.angle_a, s.angle_b, s.extension},
                              {s.rate_a, s.rate_b, s.extension_rate},
                              {s.acc_a, s.acc_b, s.extension_acc}};
      return q[order][which];
    };
  };
  double worst = 0;
  for (double t : {0.13, 0.37, 0.5, 0.71, 0.93}) {
    for (int j = 0; j < 3; ++j) {
      for (int w = 0; w < 3; ++w) {
        const double h = 1e-3;
        const double v_fd = fd8(coord(j, w, 0), t, h), v = coord(j, w, 1)(t);
        const double a_fd = fd8(coord(j, w, 1), t, h), a = coord(j, w, 2)(t);
        EXPECT_NEAR(v, v_fd, 1e-9 * (1 + std::abs(v))) << "strut " << j << " coord " << w << " t " << t;
        EXPECT_NEAR(a, a_fd, 1e-8 * (1 + std::abs(a))) << "strut " << j << " coord " << w << " t " << t;
        worst = std::max(worst, std::abs(v - v_fd));
      }
    }
  }
  RecordProperty("worst_rate_error", std::to_string(worst));
}

TEST(Limits, StrokeAndHookeAndSingularityAreReportedWithLegTimeAndLimit) {
  const LanderModel& m = reference_lander();
  const LegModel& leg = m.legs[2];
  // Far beyond the main stroke: pull the foot straight out.
  const Vec3 p = leg.home_foot.normalized() * (leg.struts[0].fixed_length + 1.0);
  std::vector<LimitViolation> v;
  check_leg_limits(leg, m.limits, solve_at(leg, p), LegNumber(3), 1.25, v);
  ASSERT_FALSE(v.empty());
  bool stroke = false;
  for (const auto& x : v) {
    if (x.limit == "stroke b1 (max)") {
      stroke = true;
      EXPECT_EQ(x.leg, LegNumber(3));
      EXPECT_DOUBLE_EQ(x.time, 1.25);
      EXPECT_NEAR(x.value, 1.0, 1e-12);
      EXPECT_DOUBLE_EQ(x.bound, leg.struts[0].stroke_limits[1]);
      EXPECT_NE(x.describe().find("leg 3 at t = 1.25 s"), std::string::npos) << x.describe();
    }
  }
  EXPECT_TRUE(stroke);
  // The home pose is clean.
  v.clear();
  check_leg_limits(leg, m.limits, solve_at(leg, leg.home_foot), LegNumber(3), 0.0, v);
  EXPECT_TRUE(v.empty());
  // Near the Hooke gimbal lock of U1 (strut along Z0).
  v.clear();
  check_leg_limits(leg, m.limits, solve_at(leg, Vec3(0.01, 0.0, -1.5)), LegNumber(3), 0.0, v);
  bool lock = false;
  for (const auto& x : v) lock |= x.limit.find("gimbal lock") != std::string::npos;
  EXPECT_TRUE(lock);
}

TEST(Limits, ConditionNumberOfTheReferenceLegIsModestAtHome) {
  const LegModel& leg = reference_lander().legs[0];
  const LegMargins mg = leg_margins(leg, solve_at(leg, leg.home_foot));
  EXPECT_GT(mg.condition_number, 1.0);
  EXPECT_LT(mg.condition_number, 50.0);
  RecordProperty("home_condition_number", std::to_string(mg.condition_number));
  std::cout << "reference leg: actuator Jacobian condition number at home = " << mg.condition_number << "\n";
}
