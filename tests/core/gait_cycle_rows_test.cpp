// The cycle's sampled constraint rows (support edges, contact, leg limits,
// conditioning, clearance) and their exact derivatives: central differences
// on every row and every gait parameter, per-leg via points (more than the
// Jet's lanes: several passes), and the rows agree with evaluate()'s
// margins (one source).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <algorithm>
#include <limits>

#include "landergait/gait/gait_cycle.hpp"
#include "landergait/common/input_error.hpp"
#include "numdiff.hpp"
#include "gait_fixtures.hpp"

using namespace landergait;
using landergait::test::default_gait;
using landergait::test::default_gait_text;
using landergait::test::reference_lander;

namespace {


/// Central differences of every row and the energy against the exact
/// derivatives on every parameter: |exact - fd| <= 1e-6 (|fd| + the row's
/// largest derivative) + 64 eps (1 + |value|) / h, the last the differences'
/// own round-off (for rows that barely depend on a parameter, e.g. a swing
/// leg's force at lift-off on a via time).
void expect_rows_match_differences(const GaitSpec& g, const CycleRowOptions& options, const Smoothing& sm,
                                   numdiff::Stencil stencil = numdiff::Stencil::ThreePoint) {
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const CycleRowLayout layout = cycle.row_layout(options);
  const CycleRowsResult exact = cycle.evaluate_rows(EnergyMetric::Electrical, sm, layout, true);
  const Eigen::MatrixXd J = exact.dense_jacobian();
  const std::vector<std::string> names = gait_parameter_names(g);
  const Eigen::VectorXd theta = gait_parameters(g);
  ASSERT_EQ(J.cols(), theta.size());
  // Values without derivatives are the same numbers.
  const CycleRowsResult plain = cycle.evaluate_rows(EnergyMetric::Electrical, sm, layout, false);
  EXPECT_NEAR(plain.energy, exact.energy, 1e-12 * std::abs(exact.energy));
  EXPECT_LE((plain.values - exact.values).cwiseAbs().maxCoeff(), 1e-9);
  std::vector<std::string> legs;
  for (const auto& l : reference_lander().legs) legs.push_back(l.name);
  const numdiff::StepRule step = numdiff::relative_step(1e-6);
  // Row 0 the energy, then the rows: one evaluation per point.
  const Eigen::MatrixXd fd = numdiff::central_jacobian(
      [&](const Eigen::VectorXd& t) {
        const CycleRowsResult c = GaitCycleEvaluator(reference_lander(), with_gait_parameters(g, t)).evaluate_rows(EnergyMetric::Electrical, sm, layout, false);
        Eigen::VectorXd out(1 + c.values.size());
        out << c.energy, c.values;
        return out;
      },
      theta, step, stencil);
  const double gscale = exact.energy_gradient.cwiseAbs().maxCoeff();
  const numdiff::Mismatch energy = numdiff::worst_mismatch(
      exact.energy_gradient.transpose(), fd.topRows(1), [&](Eigen::Index, Eigen::Index, double, double d) { return 1e-6 * (gscale + std::abs(d)); });
  EXPECT_TRUE(energy.ok()) << "energy: " << energy << " (" << names[static_cast<std::size_t>(energy.col)] << ")";
  const numdiff::Mismatch rows = numdiff::worst_mismatch(J, fd.bottomRows(J.rows()), [&](Eigen::Index r, Eigen::Index k, double, double d) {
    return 1e-6 * (std::abs(d) + J.row(r).cwiseAbs().maxCoeff()) +
           64 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(exact.values(r))) / step(k, theta(k));
  });
  const auto r = static_cast<std::size_t>(std::max<Eigen::Index>(rows.row, 0));
  EXPECT_TRUE(rows.ok()) << rows << ": " << layout.row_what(static_cast<int>(r), legs) << " (phase " << layout.rows[r].phase
                         << ", sample " << layout.rows[r].sample << ") / " << names[static_cast<std::size_t>(std::max<Eigen::Index>(rows.col, 0))];
}

}  // namespace

TEST(GaitCycleRows, MatchCentralDifferencesOnEveryRowAndParameter) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  CycleRowOptions o;
  o.clearance_height = 0.02;
  expect_rows_match_differences(g, o, Smoothing());
}

TEST(GaitCycleRows, FrictionAwareOnASlopeMatchCentralDifferences) {
  // Cones bind at several samples; at this gait no active set changes within
  // the differences' steps, so the fixed-active-set derivative is exact.
  // Five-point differences: at 10 degrees front_right's strut 3 in shift 4
  // moves at 2-4 times the friction's smoothing speed (tanh(v / 1e-4 m/s)),
  // where its force has a third derivative of ~2e9 per unit shift_sideways1,
  // so three-point differences at 1e-6 miss by their h^2 truncation (7e-6
  // relative; the error falls as h^2 with the step, and five-point's as h^4).
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  g = test::friction_aware_on_a_slope(g);
  EXPECT_GT(test::held_cone_rows(g), 0);
  CycleRowOptions o;
  o.clearance_height = 0.02;
  expect_rows_match_differences(g, o, Smoothing(), numdiff::Stencil::FivePoint);
}

TEST(GaitCycleRows, PerLegViaPointsBeyondTheJetsLanesMatchCentralDifferences) {
  // Step 2 has five own via points: its swing has 20 local variables, two passes of 14 lanes.
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  g = test::with_own_via_points(g);
  const std::vector<std::string> names = gait_parameter_names(g);
  ASSERT_EQ(names.size(), 26u + 15u + 3u);
  EXPECT_EQ(names[16], "step_length");
  EXPECT_EQ(names[26], "step2_via_time1");
  EXPECT_EQ(names.back(), "step4_via_height1");
  CycleRowOptions o;
  o.leg_margins = {kStrokeLowerMargin, kForceMargin + 1, kPowerMargin, kHookeMargin + 3};  // a few of each kind, for speed
  o.clearance_height = 0.02;
  expect_rows_match_differences(g, o, Smoothing());
  // The shared via points no longer move steps 2 and 4, and the own ones move only their swing.
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const CycleRowLayout layout = cycle.row_layout(o);
  const auto has = [&](int phase, const std::string& name) {
    const auto at = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
    const auto& p = layout.phases[static_cast<std::size_t>(phase)].parameters;
    return std::find(p.begin(), p.end(), at) != p.end();
  };
  EXPECT_TRUE(has(1, "via_height1"));
  EXPECT_FALSE(has(3, "via_height1"));
  EXPECT_TRUE(has(3, "step2_via_height5"));
  EXPECT_FALSE(has(5, "step2_via_height5"));
  EXPECT_TRUE(has(7, "step4_via_time1"));
  EXPECT_FALSE(has(2, "swing_duration1"));
  // The step length moves every phase but the first (no foot is one step on before swing 1).
  EXPECT_FALSE(has(0, "step_length"));
  for (int phase = 1; phase < 8; ++phase) EXPECT_TRUE(has(phase, "step_length")) << phase;
}

TEST(GaitCycleRows, AgreeWithTheEvaluatedCycle) {
  GaitSpec g = default_gait();
  g.samples_per_phase = 6;
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const GaitCycleResult r = cycle.evaluate();
  Smoothing exact;
  exact.enabled = false;
  CycleRowOptions o;
  const CycleRowLayout layout = cycle.row_layout(o);
  const CycleRowsResult rows = cycle.evaluate_rows(EnergyMetric::Electrical, exact, layout, false);
  EXPECT_NEAR(rows.energy, r.energy_of(EnergyMetric::Electrical).total, 1e-12 * r.energy_of(EnergyMetric::Electrical).total);
  const int N = g.samples_per_phase;
  std::vector<double> least_edge(r.samples.size(), 1e300);
  int checked = 0;
  for (std::size_t i = 0; i < layout.rows.size(); ++i) {
    const CycleRow& row = layout.rows[i];
    const auto s = static_cast<std::size_t>(row.phase * (N + 1) + row.sample);
    const CycleSample& cs = r.samples[s];
    const double v = rows.values(static_cast<Eigen::Index>(i));
    EXPECT_NEAR(rows.times(static_cast<Eigen::Index>(i)), cs.lander.time, 1e-12);
    const auto leg = static_cast<std::size_t>(row.leg);
    switch (row.kind) {
      case CycleRowKind::SupportEdge: least_edge[s] = std::min(least_edge[s], v); break;
      case CycleRowKind::NormalForce: EXPECT_NEAR(v, cs.contacts[leg].normal_force, 1e-9 * (1 + std::abs(v))); ++checked; break;
      case CycleRowKind::FrictionMargin: EXPECT_NEAR(v, cs.contacts[leg].friction_margin, 1e-9 * (1 + std::abs(v))); ++checked; break;
      case CycleRowKind::LegMargin:
        EXPECT_NEAR(v, cs.terms[leg].margins[static_cast<std::size_t>(row.index)], 1e-9 * (1 + std::abs(v)));
        ++checked;
        break;
      case CycleRowKind::Conditioning: EXPECT_GT(v, 0.0); break;
      case CycleRowKind::Clearance: EXPECT_GT(v, 0.0); break;
    }
  }
  EXPECT_GT(checked, 1000);
  // Inside a convex polygon, the margin (distance to the nearest edge) is the least edge-line distance.
  for (std::size_t s = 0; s < r.samples.size(); ++s) EXPECT_NEAR(least_edge[s], r.samples[s].stability_margin, 1e-12) << "sample " << s;
}

TEST(GaitCycleRows, PerLegViaPointsAreReadFromTheGaitFile) {
  std::string t = default_gait_text();
  const std::string from = "shift_duration: 2.0, swing_duration: 8.0}";
  const std::size_t at = t.find(from);
  ASSERT_NE(at, std::string::npos);
  t.replace(at, from.size(), "shift_duration: 2.0, swing_duration: 8.0,\n     via_points: [{time: 0.5, forward: 0.5, height: 0.04}]}");
  const GaitSpec g = parse_gait(t, "own.yaml", reference_lander());
  EXPECT_FALSE(g.steps[0].own_via_points);
  ASSERT_TRUE(g.steps[1].own_via_points);
  ASSERT_EQ(step_via_points(g, 1).size(), 1u);
  EXPECT_DOUBLE_EQ(step_via_points(g, 1)[0].height, 0.04);
  EXPECT_EQ(step_via_points(g, 0).size(), 3u);
  EXPECT_NO_THROW(GaitCycleEvaluator(reference_lander(), g).evaluate());
  std::string bad = t;
  bad.replace(bad.find("time: 0.5, forward: 0.5, height: 0.04"), 9, "time: 1.5");
  try {
    parse_gait(bad, "own.yaml", reference_lander());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sequence[1].via_points[0].time"), std::string::npos) << e.what();
  }
}

TEST(GaitCycleRows, WantedParametersGiveTheSameDerivativesWithFewerLanes) {
  // Durations and shifts only: every phase runs the 5-lane Jet; with the step
  // length too, the 6-lane one; their columns equal the full pass's.
  GaitSpec g = default_gait();
  g.samples_per_phase = 4;
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const CycleRowLayout layout = cycle.row_layout(CycleRowOptions());
  const std::vector<std::string> names = gait_parameter_names(g);
  const CycleRowsResult all = cycle.evaluate_rows(EnergyMetric::Electrical, Smoothing(), layout, true);
  const Eigen::MatrixXd Ja = all.dense_jacobian();
  for (const bool with_step_length : {false, true}) {
    std::vector<bool> wanted(names.size(), false);
    for (std::size_t k = 0; k < names.size(); ++k) wanted[k] = names[k].rfind("via_", 0) != 0 && (with_step_length || names[k] != "step_length");
    const CycleRowsResult some = cycle.evaluate_rows(EnergyMetric::Electrical, Smoothing(), layout, true, &wanted);
    const Eigen::MatrixXd Js = some.dense_jacobian();
    EXPECT_EQ(all.energy, some.energy);
    EXPECT_EQ((all.values - some.values).cwiseAbs().maxCoeff(), 0.0);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      if (wanted[k]) {
        EXPECT_LE((Ja.col(c) - Js.col(c)).cwiseAbs().maxCoeff(), 1e-12 * (1 + Ja.col(c).cwiseAbs().maxCoeff())) << names[k];
        EXPECT_NEAR(all.energy_gradient(c), some.energy_gradient(c), 1e-12 * (1 + std::abs(all.energy_gradient(c)))) << names[k];
      } else {
        EXPECT_EQ(Js.col(c).cwiseAbs().maxCoeff(), 0.0) << names[k];
        EXPECT_EQ(some.energy_gradient(c), 0.0) << names[k];
      }
    }
  }
}

TEST(GaitCycleRows, NoFootForceDistributionNamesThePhaseTheStanceLegsAndTheTime) {
  // Up 10 degrees with the friction-aware distribution, a 0.1 s first shift
  // needs more friction than mu = 0.8 gives: no foot forces inside the cones
  // exist. Values and derivatives both say where (the cycle's time, not the phase's).
  GaitSpec g = load_gait(std::string(LANDERGAIT_DATA_DIR) + "/gaits/slope10.yaml", reference_lander());
  g.samples_per_phase = 4;
  g.steps[0].shift_duration = 0.1;
  g.steps[1].shift_duration = 0.1;
  const GaitCycleEvaluator cycle(reference_lander(), g);
  const CycleRowLayout layout = cycle.row_layout(CycleRowOptions());
  for (const bool derivatives : {false, true}) {
    std::string what = "no error";
    try {
      cycle.evaluate_rows(EnergyMetric::Electrical, Smoothing(), layout, derivatives);
    } catch (const InputError& e) {
      what = e.what();
    }
    for (const char* part : {"gait 'reference crawl on a 10 degree slope', phase 'shift ", "', t = ", " s: friction-aware foot-force distribution",
                             "friction cones (stance legs '"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " not in: " << what;
  }
}
