// Legs are numbered 1..4 at every C++ surface (docs/conventions.md, "Leg
// numbers"): the API takes a LegNumber, never a bare index, reports it as
// one, and prints it as 1..4; a number outside 1..4 is an InputError.
#include <gtest/gtest.h>

#include <sstream>
#include <type_traits>
#include <utility>

#include "landergait/common/input_error.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/kinematics/step_frame.hpp"
#include "test_support.hpp"

using namespace landergait;
using landergait::test::reference_lander;

namespace {

// Whether step_frame / gravity_in_leg accept an argument of type T.
template <class T, class = void> struct StepFrameTakes : std::false_type {};
template <class T>
struct StepFrameTakes<T, std::void_t<decltype(step_frame(std::declval<const LanderModel&>(), std::declval<T>()))>>
    : std::true_type {};
template <class T, class = void> struct GravityTakes : std::false_type {};
template <class T>
struct GravityTakes<T, std::void_t<decltype(std::declval<const LanderModel&>().gravity_in_leg(std::declval<T>()))>>
    : std::true_type {};

// A bare int (index or number) does not pass for a leg anywhere.
static_assert(!std::is_convertible<int, LegNumber>::value, "LegNumber must be explicit");
static_assert(!std::is_constructible<Leg, const LanderModel&, int>::value, "Leg takes a LegNumber");
static_assert(std::is_constructible<Leg, const LanderModel&, LegNumber>::value, "Leg takes a LegNumber");
static_assert(!std::is_constructible<Leg, LegModel, Vec3, int>::value, "Leg takes a LegNumber");
static_assert(!std::is_constructible<LegEnergyEvaluator, const LanderModel&, int>::value, "evaluator takes a LegNumber");
static_assert(!StepFrameTakes<int>::value && StepFrameTakes<LegNumber>::value, "step_frame takes a LegNumber");
static_assert(!GravityTakes<int>::value && GravityTakes<LegNumber>::value, "gravity_in_leg takes a LegNumber");
static_assert(std::is_same<decltype(std::declval<Leg>().number()), LegNumber>::value, "a Leg reports its LegNumber");
static_assert(std::is_same<decltype(EnergyReport::leg), LegNumber>::value, "EnergyReport reports a LegNumber");
static_assert(std::is_same<decltype(LimitViolation::leg), LegNumber>::value, "LimitViolation reports a LegNumber");

/// The reference lander with force limits so low that any motion violates them.
LanderModel tiny_force_limits() {
  LanderModel m = reference_lander();
  for (LegModel& leg : m.legs)
    for (StrutModel& s : leg.struts) s.force_limit = 1e-6;
  return m;
}

}  // namespace

TEST(LegNumber, IsCheckedAndPrintsAsOneToFour) {
  for (int n = 1; n <= 4; ++n) {
    const LegNumber leg(n);
    EXPECT_EQ(leg.number(), n);
    EXPECT_EQ(leg.index(), n - 1);
    EXPECT_EQ(LegNumber::from_index(n - 1), leg);
    EXPECT_EQ(to_string(leg), std::to_string(n));
    std::ostringstream s;
    s << leg;
    EXPECT_EQ(s.str(), std::to_string(n));
  }
  for (int bad : {-1, 0, 5}) {
    try {
      (void)LegNumber(bad);
      ADD_FAILURE() << "LegNumber(" << bad << ") did not throw";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "leg number " + std::to_string(bad) + ": must be 1..4");
    }
  }
  EXPECT_THROW(LegNumber::from_index(4), InputError);
  EXPECT_EQ(all_legs()[0], LegNumber(1));
  EXPECT_EQ(all_legs()[3], LegNumber(4));
}

TEST(LegNumber, LegAndStepFrameTakeTheNumberOfTheLandersLeg) {
  const LanderModel& m = reference_lander();
  EXPECT_THROW(Leg(m, LegNumber{5}), InputError);
  EXPECT_THROW(Leg(m, LegNumber{0}), InputError);
  for (const LegNumber n : all_legs()) {
    const std::size_t i = static_cast<std::size_t>(n.index());
    const Leg leg(m, n);
    EXPECT_EQ(leg.number(), n);
    EXPECT_EQ(leg.model().name, m.legs[i].name);
    EXPECT_EQ(leg.gravity(), m.legs[i].mount_rotation.transpose() * m.gravity_world);
    EXPECT_EQ(m.gravity_in_leg(n), leg.gravity());
    EXPECT_EQ(step_frame(m, n).origin, m.legs[i].home_foot);  // the standing foot of leg n
  }
  EXPECT_EQ(Leg(m.legs[2], Vec3::Zero()).number(), LegNumber(1));  // a lone leg is leg 1 unless told
}

TEST(LegNumber, EnergyReportAndViolationsReportTheLegAsOneToFour) {
  const LanderModel m = tiny_force_limits();
  for (const LegNumber n : all_legs()) {
    const EnergyReport r = LegEnergyEvaluator(m, n).evaluate(sample_in_leg(fast_paper_swing_step(2.0), step_frame(m, n), 21));
    EXPECT_EQ(r.leg, n);
    ASSERT_FALSE(r.violations.empty());
    for (const LimitViolation& v : r.violations) {
      EXPECT_EQ(v.leg, n) << v.describe();
      EXPECT_EQ(v.describe().rfind("leg " + to_string(n) + " at t = ", 0), 0u) << v.describe();
    }
  }
}
