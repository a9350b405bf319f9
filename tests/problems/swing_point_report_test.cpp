// The best point in the user's terms: via times, not gaps; active bounds and
// active constraint rows named by what they limit and where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/swing_point_report.hpp"

using namespace landergait;
using namespace landergait::problems;

namespace {

const LanderModel& lander() {
  static const LanderModel m = default_lander();
  return m;
}

bool contains(const std::vector<std::string>& v, const std::string& part) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

std::string all(const std::vector<std::string>& v) {
  std::string o;
  for (const auto& s : v) o += s + "\n";
  return o;
}

}  // namespace

TEST(SwingPointReport, ViaTimesAndActiveBoundsInTheUsersTerms) {
  SwingProblemOptions o;
  o.samples = 41;
  const double T = o.duration, gap = o.min_time_gap * T;
  // t1 at the smallest gap from the start, z2 at the height bound.
  using Via = FootViaPoint<double>;
  o.start = {Via::at(gap).with_forward(0.0).with_height(0.02), Via::at(0.5 * T).with_forward(0.0).with_height(o.max_height),
             Via::at(0.8 * T).with_forward(0.0).with_height(0.03)};
  const SwingSetup setup(lander(), o);
  const SwingPointReport r = describe_swing_point(setup, setup.start());

  ASSERT_EQ(r.via.size(), 10u);  // t1..t3, x1..x3, z1..z3, T
  EXPECT_EQ(r.via[0].name, "t1");
  EXPECT_EQ(r.via[0].unit, "s");
  EXPECT_DOUBLE_EQ(r.via[0].value, gap);
  EXPECT_DOUBLE_EQ(r.via[1].value, 0.5 * T);  // a time, not the gap t2 - t1
  EXPECT_EQ(r.via[7].name, "z2");
  EXPECT_DOUBLE_EQ(r.via[7].value, o.max_height);
  EXPECT_EQ(r.via[9].name, "T");
  EXPECT_DOUBLE_EQ(r.via[9].value, T);
  ASSERT_EQ(r.raw_names.size(), 7u);
  EXPECT_EQ(r.raw_names[0], "via_time_gaps.dt0");

  ASSERT_EQ(r.active_bounds.size(), 2u) << all(r.active_bounds);
  EXPECT_TRUE(contains(r.active_bounds, "t1 = ")) << all(r.active_bounds);
  EXPECT_TRUE(contains(r.active_bounds, "lower bound")) << all(r.active_bounds);
  EXPECT_TRUE(contains(r.active_bounds, "z2 = 0.15 m: at its upper bound 0.15 m")) << all(r.active_bounds);
}

TEST(SwingPointReport, ActiveLimitNamedByActuatorAndTimeAtAnySample) {
  SwingProblemOptions o;
  o.samples = 41;
  o.limit_samples = 5;  // the report must not depend on the solver's subset of samples
  const SwingSetup probe(lander(), o);
  EnergyOptions eo = probe.evaluator().options();
  eo.gradient = eo.margin_jacobian = false;
  eo.margins = true;  // at every sample
  const LegEnergyEvaluator ev(lander(), o.leg, eo);
  const EnergyReport e = ev.evaluate(sample_in_leg(probe.decode(probe.start()).path, step_frame(lander(), o.leg), o.samples));
  ASSERT_EQ(e.margins.size(), kMarginsPerSample * o.samples);
  // Put the stroke margin (one value for every stroke limit) exactly at the
  // smallest stroke margin along the path: that row is active, none is violated.
  int sample = 0, margin = 0;
  for (int i = 0; i < o.samples; ++i)
    for (int m = 0; m < 6; ++m)  // stroke_lower_b1..b3, stroke_upper_b1..b3
      if (e.margins(kMarginsPerSample * i + m) < e.margins(kMarginsPerSample * sample + margin)) sample = i, margin = m;
  ASSERT_GT(e.margins(kMarginsPerSample * sample + margin), 0.0);
  o.stroke_margin = e.margins(kMarginsPerSample * sample + margin);
  const SwingSetup setup(lander(), o);
  const SwingPointReport r = describe_swing_point(setup, setup.start());
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", o.duration * sample / (o.samples - 1));
  // The row, or the interval of consecutive active samples holding it (the
  // foot slows to rest at the ends), names the actuator and the time.
  const std::string limit = std::string("stroke ") + (margin < 3 ? "lower" : "upper") + " limit of actuator b" +
                            std::to_string(margin % 3 + 1) + ", leg 1 at t = ";
  const auto it = std::find_if(r.active_constraints.begin(), r.active_constraints.end(),
                               [&](const std::string& s) { return s.rfind(limit, 0) == 0; });
  ASSERT_NE(it, r.active_constraints.end()) << limit << "\n" << all(r.active_constraints);
  EXPECT_TRUE(it->find(std::string(t) + " s (sample " + std::to_string(sample) + ")") != std::string::npos ||
              it->find("-" + std::string(t) + " s (samples ") != std::string::npos ||
              it->find(" = " + std::string(t) + "-") != std::string::npos)
      << *it;
  EXPECT_FALSE(contains(r.active_constraints, "VIOLATED")) << all(r.active_constraints);
}

TEST(SwingPointReport, WrongSizeIsAnInputError) {
  const SwingSetup setup(lander(), SwingProblemOptions{});
  EXPECT_THROW(describe_swing_point(setup, Eigen::VectorXd::Zero(3)), InputError);
}
