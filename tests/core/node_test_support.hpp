#pragma once
// Checks shared by the tape nodes' tests: a tape swept with every output
// of a node (or of the template it replaces) seeded by a weight, and a
// node's adjoints of its inputs against central differences of the weighted
// double function.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait::test {

/// What a tape gives with every output seeded: the outputs' values (in
/// their walk's order) and the adjoints at the inputs' tape indices.
struct SeededSweep {
  std::vector<double> outputs;
  Eigen::VectorXd gradient;
};

/// Seeds each Taped output that for_each_output(f) walks (f(Taped&)) with
/// weight(o), o its place in the walk (a constant output takes none), sweeps
/// the whole tape and gathers the adjoints at the tape indices `inputs`
/// (-1, a constant input: 0).
template <class ForEachOutput, class Weight>
SeededSweep sweep_seeded_outputs(autodiff::Tape& tape, ForEachOutput&& for_each_output, Weight&& weight,
                                 const std::vector<std::int32_t>& inputs) {
  tape.reset_adjoints();
  SeededSweep r;
  std::size_t o = 0;
  for_each_output([&](autodiff::Taped& x) {
    r.outputs.push_back(x.a);
    if (!x.constant()) tape.adjoint[static_cast<std::size_t>(x.index)] += weight(o);
    ++o;
  });
  tape.sweep(0);
  r.gradient.resize(static_cast<Eigen::Index>(inputs.size()));
  for (std::size_t k = 0; k < inputs.size(); ++k)
    r.gradient(static_cast<Eigen::Index>(k)) = inputs[k] < 0 ? 0.0 : tape.adjoint[static_cast<std::size_t>(inputs[k])];
  return r;
}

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
