// The body's inertial-minus-gravity wrench as one tape node
// (body_inertial_wrench on autodiff::Taped, core/src/dynamics/body_wrench_node.cpp):
// against the template recorded operation by operation with every output
// seeded (1e-12), by central differences on every input (1e-6), and with
// constant inputs; its layout's walks against its declared counts. A
// turning, tilted body whose centre of mass is off its origin and whose
// inertia has products, so every term of the reverse counts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/body_wrench_node.hpp"
#include "landergait/dynamics/lander_dynamics.hpp"
#include "node_test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

RigidBodyInertia body() {
  RigidBodyInertia m;
  m.mass = 612.0;
  m.com = Vec3(0.031, -0.017, 0.22);
  m.inertia << 180.0, 4.5, -2.1, 4.5, 165.0, 3.2, -2.1, 3.2, 240.0;
  return m;
}
const Vec3 kGravity(0.0, 0.0, -1.62);

/// The pose's 21 entries in the node's order: position, acceleration,
/// rotation (column-major), angular velocity and acceleration.
std::vector<double> pose_values() {
  const Mat3 R = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) * Eigen::AngleAxisd(0.1, Vec3::UnitX()))
                     .toRotationMatrix();
  std::vector<double> x{0.4, -0.1, 1.3, 0.25, -0.6, 0.9};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) x.push_back(R(r, c));
  for (double v : {0.21, -0.35, 0.5, -0.8, 0.45, 1.1}) x.push_back(v);
  return x;
}
template <class S> BodyPose<S> pose_of(const std::vector<S>& x) {
  BodyPose<S> p;
  std::size_t k = 0;
  for (int i = 0; i < 3; ++i) p.position(i) = x[k++];
  for (int i = 0; i < 3; ++i) p.acceleration(i) = x[k++];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) p.rotation(r, c) = x[k++];
  for (int i = 0; i < 3; ++i) p.angular_velocity(i) = x[k++];
  for (int i = 0; i < 3; ++i) p.angular_acceleration(i) = x[k++];
  return p;
}
std::array<double, 6> weights() { return {{0.7, -1.3, 0.4, 2.1, -0.5, 0.9}}; }

/// The wrench's values and the adjoint of each output on every input, by the
/// node or by the recorded template (each input through a product, so the
/// inputs are results on the tape as in the cycle).
struct Recorded {
  std::array<double, 6> value{};
  std::array<std::vector<double>, 6> adjoint;
  std::size_t nodes = 0;
};
Recorded record(bool node) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> x = pose_values();
  std::vector<Taped> v;
  const Taped one = Taped::variable(1.0);
  for (double xi : x) v.push_back(Taped::variable(xi));
  std::vector<Taped> in;
  for (const Taped& vi : v) in.push_back(vi * one);
  const BodyPose<Taped> pose = pose_of(in);
  const RigidBodyInertia m = body();
  const Wrench<Taped> w = node ? body_inertial_wrench(m, pose, kGravity) : landergait::body_inertial_wrench<Taped>(m, pose, kGravity);
  Recorded r;
  r.nodes = tape.node_count();
  const std::array<Taped, 6> y{{w.force(0), w.force(1), w.force(2), w.moment(0), w.moment(1), w.moment(2)}};
  for (std::size_t o = 0; o < 6; ++o) {
    r.value[o] = y[o].a;
    tape.reset_adjoints();
    tape.adjoint[static_cast<std::size_t>(y[o].index)] = 1.0;
    tape.sweep(0);
    for (const Taped& vi : v) r.adjoint[o].push_back(tape.adjoint[static_cast<std::size_t>(vi.index)]);
  }
  return r;
}

}  // namespace

TEST(BodyWrenchNode, IsTheRecordedTemplate) {
  const Recorded ref = record(false);
  const Recorded got = record(true);
  EXPECT_EQ(ref.nodes, 0u);
  EXPECT_EQ(got.nodes, 1u);
  // The node's values are the double template's to the last bit (the
  // evaluation's); the recorded template's sum Eigen's products in another order.
  const Wrench<double> d = body_inertial_wrench(body(), pose_of(pose_values()), kGravity);
  const std::array<double, 6> plain{{d.force(0), d.force(1), d.force(2), d.moment(0), d.moment(1), d.moment(2)}};
  for (std::size_t o = 0; o < 6; ++o) {
    EXPECT_EQ(got.value[o], plain[o]) << "output " << o;
    EXPECT_NEAR(got.value[o], ref.value[o], 1e-13 * std::abs(ref.value[o])) << "output " << o;
    double scale = 0.0;
    for (double a : ref.adjoint[o]) scale = std::max(scale, std::abs(a));
    ASSERT_GT(scale, 0.0);
    for (std::size_t i = 0; i < ref.adjoint[o].size(); ++i)
      EXPECT_NEAR(got.adjoint[o][i], ref.adjoint[o][i], 1e-12 * scale) << "output " << o << ", input " << i;
  }
}

TEST(BodyWrenchNode, AdjointsAreCentralDifferences) {
  const Recorded got = record(true);
  const std::array<double, 6> c = weights();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(got.adjoint[0].size()));
  for (std::size_t o = 0; o < 6; ++o)
    for (std::size_t i = 0; i < got.adjoint[o].size(); ++i) g(static_cast<Eigen::Index>(i)) += c[o] * got.adjoint[o][i];
  test::expect_central_differences(pose_values(), g, [&](const std::vector<double>& x) {
    const Wrench<double> w = body_inertial_wrench(body(), pose_of(x), kGravity);
    return c[0] * w.force(0) + c[1] * w.force(1) + c[2] * w.force(2) + c[3] * w.moment(0) + c[4] * w.moment(1) + c[5] * w.moment(2);
  });
}

TEST(BodyWrenchNode, WalksItsDeclaredInputsAndOutputs) {
  // The node keeps every input its walk lists, no more: the pose's 21 in
  // this test's order, then gravity (a constant on the tape).
  const BodyPose<double> pose = pose_of(pose_values());
  std::vector<double> walked;
  body_wrench_node_detail::for_each_input(pose, kGravity, [&](double x) { walked.push_back(x); });
  ASSERT_EQ(walked.size(), static_cast<std::size_t>(body_wrench_node_detail::kInputCount));
  std::vector<double> expected = pose_values();
  expected.insert(expected.end(), kGravity.data(), kGravity.data() + 3);
  EXPECT_EQ(walked, expected);
  Wrench<double> w;
  int outputs = 0;
  body_wrench_node_detail::for_each_output(w, [&](double& /*y*/) { ++outputs; });
  EXPECT_EQ(outputs, body_wrench_node_detail::kOutputCount);
}

TEST(BodyWrenchNode, ConstantPoseRecordsNothing) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  std::vector<Taped> in;
  for (double xi : pose_values()) in.push_back(Taped(xi));
  const Wrench<Taped> w = body_inertial_wrench(body(), pose_of(in), kGravity);
  const Wrench<double> d = body_inertial_wrench(body(), pose_of(pose_values()), kGravity);
  EXPECT_EQ(tape.size(), 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(w.force(i).constant());
    EXPECT_TRUE(w.moment(i).constant());
    EXPECT_EQ(w.force(i).a, d.force(i));
    EXPECT_EQ(w.moment(i).a, d.moment(i));
  }
}
