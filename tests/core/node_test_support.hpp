#pragma once
// Checks shared by the tape nodes' tests: a node's adjoints of its inputs
// against central differences of the weighted double function; the
// weighted outputs on a tape swept back.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "landergait/autodiff/tape_scalar.hpp"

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

/// On `tape` (active): y = sum_o w_o y_o over the outputs (visit(f) calls
/// f(Taped&) on each), swept back. Returns y's value; each output's value
/// goes to `values`, the adjoints of the inputs at tape indices `index`
/// (-1: a constant, adjoint 0) to `gradient`.
template <class Visit>
double sweep_weighted_outputs(autodiff::Tape& tape, Visit&& visit, const std::vector<double>& w,
                              const std::vector<std::int32_t>& index, std::vector<double>& values, Eigen::VectorXd& gradient) {
  autodiff::Taped sum(0.0);
  std::size_t o = 0;
  visit([&](autodiff::Taped& x) {
    values.push_back(x.a);
    sum += autodiff::Taped(w[o++]) * x;
  });
  tape.reset_adjoints();
  tape.adjoint[static_cast<std::size_t>(sum.index)] = 1.0;
  tape.sweep(0);
  gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(index.size()));
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i] >= 0) gradient(static_cast<Eigen::Index>(i)) = tape.adjoint[static_cast<std::size_t>(index[i])];
  return sum.a;
}

}  // namespace landergait::test
