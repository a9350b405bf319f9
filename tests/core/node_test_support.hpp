#pragma once
// Checks shared by the tape nodes' tests: a node's adjoints of its inputs
// against central differences of the weighted double function.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace landergait::test {

/// Expects g(i) = d weighted / d x_i by central differences (step 1e-6
/// relative, within 1e-6 of g's largest entry).
template <class Weighted> void expect_central_differences(const std::vector<double>& x, const Eigen::VectorXd& g, Weighted&& weighted) {
  const double scale = g.cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    EXPECT_NEAR(g(static_cast<Eigen::Index>(i)), (weighted(xp) - weighted(xm)) / (2.0 * h), 1e-6 * scale) << "input " << i;
  }
}

}  // namespace landergait::test
