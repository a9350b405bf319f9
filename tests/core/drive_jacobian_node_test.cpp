// One stance leg's drive Jacobian as a single tape node
// (dynamics/drive_jacobian_node.hpp, core/src/dynamics/drive_jacobian_node.cpp):
// the node's adjoint of every input (each rotation entry independent)
// against the recorded tape of the template
// detail::foot_force_drive_jacobian<Taped>, seeded on all nine outputs;
// central differences of the double function; constant inputs record
// nothing. End to end (the node wired into unloaded_distribution_problem by
// ADL): the cycle's reverse gradient against Jets (reverse_gradient_test.cpp,
// leg_dynamics_node_test.cpp).
#include <gtest/gtest.h>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/drive_jacobian_node.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

struct JacobianCase {
  LegKinematics<double> k;
  Mat3 rotation;
};

/// Leg 2's kinematics with its foot off home, under a turned base.
JacobianCase jacobian_case() {
  const LegModel& leg = test::reference_lander().legs[1];
  JacobianCase c;
  FootSample<double> f;
  f.position = leg.home_foot + Vec3(0.03, -0.02, 0.04);
  f.velocity = Vec3(0.3, -0.1, 0.2);
  solve_leg_kinematics(leg, f, c.k);
  c.rotation = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.1, Vec3::UnitY()) *
                Eigen::AngleAxisd(0.05, Vec3::UnitX())).toRotationMatrix();
  return c;
}

std::vector<double> inputs_of(JacobianCase c) {
  std::vector<double> v;
  drive_jacobian_node_detail::for_each_input(c.k, c.rotation, [&](double& x) { v.push_back(x); });
  return v;
}
JacobianCase with_inputs(JacobianCase c, const std::vector<double>& v) {
  std::size_t i = 0;
  drive_jacobian_node_detail::for_each_input(c.k, c.rotation, [&](double& x) { x = v[i++]; });
  return c;
}

const std::array<double, 9> kWeights{{0.7, -1.3, 0.4, 2.1, -0.6, 0.9, -0.35, 1.15, 0.55}};

/// J and the adjoints of every input, by the node or the template's operations.
test::SeededSweep record(const JacobianCase& c, bool node) {
  const LegModel& leg = test::reference_lander().legs[1];
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> v = inputs_of(c);
  LegKinematics<Taped> k;
  Mat3T<Taped> rotation;
  std::vector<std::int32_t> index;
  std::size_t i = 0;
  drive_jacobian_node_detail::for_each_input(k, rotation, [&](Taped& x) {
    x = Taped::variable(v[i++]);
    index.push_back(x.index);
  });
  Mat3T<Taped> J;
  if (node)
    J = autodiff::foot_force_drive_jacobian(leg, k, rotation);
  else
    J = landergait::detail::foot_force_drive_jacobian<Taped>(leg, k, rotation);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  return test::sweep_seeded_outputs(
      tape, [&](auto&& f) { drive_jacobian_node_detail::for_each_output(J, f); }, [](std::size_t o) { return kWeights[o]; },
      index);
}

TEST(DriveJacobianNode, AdjointsAreTheRecordedTemplate) {
  const JacobianCase c = jacobian_case();
  const auto [ref_out, ref] = record(c, false);
  const auto [out, g] = record(c, true);
  for (std::size_t o = 0; o < 9; ++o) EXPECT_NEAR(out[o], ref_out[o], 1e-13 * std::max(1.0, std::abs(ref_out[o]))) << o;
  const double scale = ref.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    EXPECT_NEAR(g(i), ref(i), 1e-12 * scale) << "input " << i;
    EXPECT_NE(ref(i), 0.0) << "input " << i;  // every input reaches J
  }
}

TEST(DriveJacobianNode, AdjointsAreCentralDifferences) {
  const LegModel& leg = test::reference_lander().legs[1];
  const JacobianCase c = jacobian_case();
  const auto [out, g] = record(c, true);
  const std::vector<double> x = inputs_of(c);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(drive_jacobian_node_detail::kInputCount));  // the node keeps every input it lists, no more
  const auto weighted = [&](const std::vector<double>& v) {
    const JacobianCase p = with_inputs(c, v);
    Mat3 J = detail::foot_force_drive_jacobian(leg, p.k, p.rotation);
    double sum = 0.0;
    std::size_t o = 0;
    drive_jacobian_node_detail::for_each_output(J, [&](double& y) { sum += kWeights[o++] * y; });
    return sum;
  };
  test::expect_central_differences(x, g, weighted);
}

TEST(DriveJacobianNode, ConstantInputsRecordNothing) {
  const LegModel& leg = test::reference_lander().legs[1];
  const JacobianCase c = jacobian_case();
  Tape tape;
  const autodiff::ActiveTape on(tape);
  LegKinematics<Taped> k;
  Mat3T<Taped> rotation;
  const std::vector<double> v = inputs_of(c);
  std::size_t i = 0;
  drive_jacobian_node_detail::for_each_input(k, rotation, [&](Taped& x) { x = Taped(v[i++]); });
  const Mat3T<Taped> J = autodiff::foot_force_drive_jacobian(leg, k, rotation);
  EXPECT_EQ(tape.size(), 0);
  const Mat3 ref = detail::foot_force_drive_jacobian(leg, c.k, c.rotation);
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) {
      EXPECT_TRUE(J(r, col).constant());
      EXPECT_EQ(J(r, col).a, ref(r, col));
    }
}

}  // namespace
