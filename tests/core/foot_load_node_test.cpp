// One stance leg's load by its foot force as a single tape node
// (dynamics/foot_load_node.hpp, core/src/dynamics/foot_load_node.cpp): the
// node's adjoint of every input (each matrix entry independent) against the
// recorded tape of the template add_foot_force_to_leg<Taped>, seeded on all
// 15 outputs; central differences of the double function; constant inputs
// record nothing. End to end (the node wired into add_foot_forces_to_drives
// by ADL): the cycle's reverse gradient against Jets (reverse_gradient_test.cpp).
#include <gtest/gtest.h>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/dynamics/foot_load_node.hpp"
#include "node_test_support.hpp"
#include "test_support.hpp"

using namespace landergait;
using autodiff::Tape;
using autodiff::Taped;

namespace {

struct LoadCase {
  Vec3 f0, force;
  Mat3 J, rotation;
  LegSample<double> leg;
};

/// Leg 2 solved unloaded with its foot off home and moving, under a turned base.
LoadCase load_case() {
  const LegModel& leg = test::reference_lander().legs[1];
  LoadCase c;
  c.rotation = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.1, Vec3::UnitY()) *
                Eigen::AngleAxisd(0.05, Vec3::UnitX())).toRotationMatrix();
  FootSample<double> f;
  f.position = leg.home_foot + Vec3(0.03, -0.02, 0.04);
  f.velocity = Vec3(0.3, -0.1, 0.2);
  BaseMotion<double> m;
  m.gravity = c.rotation.transpose() * test::reference_lander().gravity_world;
  Leg(leg, m.gravity).evaluate(f, m, Vec3::Zero(), c.leg);
  for (std::size_t j = 0; j < 3; ++j) c.f0(static_cast<Eigen::Index>(j)) = c.leg.dynamics.drive_force[j];
  c.J = detail::foot_force_drive_jacobian(leg, c.leg.kinematics, c.rotation);
  c.force = Vec3(12.0, -7.0, 95.0);
  return c;
}

template <class F> void for_each_input(LoadCase& c, F&& f) { foot_load_node_detail::for_each_input(c.f0, c.J, c.force, c.rotation, c.leg, f); }
std::vector<double> inputs_of(LoadCase c) {
  std::vector<double> v;
  for_each_input(c, [&](double& x) { v.push_back(x); });
  return v;
}
LoadCase with_inputs(LoadCase c, const std::vector<double>& v) {
  std::size_t i = 0;
  for_each_input(c, [&](double& x) { x = v[i++]; });
  return c;
}

double weight(std::size_t o) { return 0.4 + 0.23 * static_cast<double>(o) * (o % 2 ? -1.0 : 1.0); }

/// The outputs and the adjoints of every input, by the node or the template's operations.
test::SeededSweep record(const LoadCase& c, bool node) {
  Tape tape;
  const autodiff::ActiveTape on(tape);
  const std::vector<double> v = inputs_of(c);
  Vec3T<Taped> f0, force;
  Mat3T<Taped> J, rotation;
  LegSample<Taped> leg;
  std::vector<std::int32_t> index;
  std::size_t i = 0;
  foot_load_node_detail::for_each_input(f0, J, force, rotation, leg, [&](Taped& x) {
    x = Taped::variable(v[i++]);
    index.push_back(x.index);
  });
  if (node)
    add_foot_force_to_leg(f0, J, force, rotation, leg);  // ADL: the node
  else
    landergait::add_foot_force_to_leg<Taped>(f0, J, force, rotation, leg);
  EXPECT_EQ(tape.node_count(), node ? 1u : 0u);
  return test::sweep_seeded_outputs(tape, [&](auto&& f) { foot_load_node_detail::for_each_output(leg.dynamics, f); }, weight, index);
}

TEST(FootLoadNode, AdjointsAreTheRecordedTemplate) {
  const LoadCase c = load_case();
  const auto [ref_out, ref] = record(c, false);
  const auto [out, g] = record(c, true);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(foot_load_node_detail::kOutputCount));
  for (std::size_t o = 0; o < out.size(); ++o) EXPECT_NEAR(out[o], ref_out[o], 1e-13 * std::max(1.0, std::abs(ref_out[o]))) << o;
  const double scale = ref.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    EXPECT_NEAR(g(i), ref(i), 1e-12 * scale) << "input " << i;
    EXPECT_NE(ref(i), 0.0) << "input " << i;  // every input reaches an output
  }
}

TEST(FootLoadNode, AdjointsAreCentralDifferences) {
  const LoadCase c = load_case();
  const auto [out, g] = record(c, true);
  const std::vector<double> x = inputs_of(c);
  ASSERT_EQ(x.size(), static_cast<std::size_t>(foot_load_node_detail::kInputCount));  // the node keeps every input it lists, no more
  const auto weighted = [&](const std::vector<double>& v) {
    LoadCase p = with_inputs(c, v);
    add_foot_force_to_leg(p.f0, p.J, p.force, p.rotation, p.leg);
    double sum = 0.0;
    std::size_t o = 0;
    foot_load_node_detail::for_each_output(p.leg.dynamics, [&](double& y) { sum += weight(o++) * y; });
    return sum;
  };
  test::expect_central_differences(x, g, weighted);
}

TEST(FootLoadNode, ConstantInputsRecordNothing) {
  LoadCase c = load_case();
  Tape tape;
  const autodiff::ActiveTape on(tape);
  Vec3T<Taped> f0, force;
  Mat3T<Taped> J, rotation;
  LegSample<Taped> leg;
  const std::vector<double> v = inputs_of(c);
  std::size_t i = 0;
  foot_load_node_detail::for_each_input(f0, J, force, rotation, leg, [&](Taped& x) { x = Taped(v[i++]); });
  add_foot_force_to_leg(f0, J, force, rotation, leg);
  EXPECT_EQ(tape.size(), 0);
  add_foot_force_to_leg(c.f0, c.J, c.force, c.rotation, c.leg);
  std::vector<double> ref;
  foot_load_node_detail::for_each_output(c.leg.dynamics, [&](double& y) { ref.push_back(y); });
  std::size_t o = 0;
  foot_load_node_detail::for_each_output(leg.dynamics, [&](Taped& y) {
    EXPECT_TRUE(y.constant());
    EXPECT_EQ(y.a, ref[o++]);
  });
}

}  // namespace
