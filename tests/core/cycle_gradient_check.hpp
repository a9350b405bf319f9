#pragma once
// The whole cycle's energy gradient by the reverse sweep
// (GaitCycleEvaluator::energy_gradient) against evaluate_rows' forward-mode
// Jet gradient, shared by the reverse-gradient and tape-node tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/gait/gait_cycle.hpp"

namespace landergait::test {

/// Reverse against Jet on every gait parameter, to 1e-10 of the gradient's
/// largest entry, and the value to 1e-12, for every metric (smoothing on
/// unless `sm` turns it off).
inline void expect_cycle_reverse_is_the_jet(const LanderModel& lander, const GaitSpec& g, const Smoothing& sm = Smoothing()) {
  const GaitCycleEvaluator cycle(lander, g);
  CycleRowOptions no_rows;
  no_rows.support_edges = no_rows.contact = no_rows.conditioning = no_rows.clearance = false;
  no_rows.leg_margins.clear();
  const CycleRowLayout layout = cycle.row_layout(no_rows);
  const std::vector<std::string> names = gait_parameter_names(g);
  for (EnergyMetric metric : {EnergyMetric::Electrical, EnergyMetric::PositiveWork, EnergyMetric::AbsoluteWork, EnergyMetric::NetWork}) {
    const CycleRowsResult jet = cycle.evaluate_rows(metric, sm, layout, true);
    const CycleEnergyGradient rev = cycle.energy_gradient(metric, sm);
    EXPECT_NEAR(rev.value, jet.energy, 1e-12 * std::abs(jet.energy)) << metric_name(metric) << (sm.enabled ? "" : " (exact)");
    ASSERT_EQ(rev.gradient.size(), jet.energy_gradient.size());
    const double scale = jet.energy_gradient.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (Eigen::Index k = 0; k < rev.gradient.size(); ++k)
      EXPECT_NEAR(rev.gradient(k), jet.energy_gradient(k), 1e-10 * scale) << names[static_cast<std::size_t>(k)] << " (" << metric_name(metric) << (sm.enabled ? ")" : ", exact)");
  }
}

}  // namespace landergait::test
