#include "landergait/problems/benchmark_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace landergait::problems {

namespace {

bool solved(double c) { return std::isfinite(c) && c >= 0.0; }

void check_shape(const std::vector<std::vector<double>>& cost) {
  for (const auto& row : cost)
    if (row.size() != cost.front().size()) throw std::invalid_argument("profile: every instance needs one cost per solver");
}

/// Fraction of instances whose value is <= each breakpoint, per solver.
Profile steps(const std::vector<std::vector<double>>& value, std::size_t solvers, std::vector<double> x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  Profile p;
  p.x = x;
  p.y.assign(solvers, std::vector<double>(x.size(), 0.0));
  if (value.empty()) return p;
  const double n = static_cast<double>(value.size());
  for (std::size_t s = 0; s < solvers; ++s)
    for (std::size_t k = 0; k < x.size(); ++k) {
      double count = 0.0;
      for (const auto& row : value)
        if (solved(row[s]) && row[s] <= x[k]) count += 1.0;
      p.y[s][k] = count / n;
    }
  return p;
}

}  // namespace

const std::vector<double>& benchmark_target_tolerances() {
  static const std::vector<double> taus{1e-1, 1e-3, 1e-5, 1e-7};
  return taus;
}

double benchmark_target(double f0, double f_best, double tau) { return f_best + tau * (f0 - f_best); }

TargetHit hit_target(const optim::RunRecord& run, double target, double feasibility_tolerance) {
  TargetHit hit;
  if (!run.feasible || !(run.max_violation <= feasibility_tolerance)) return hit;
  for (const optim::HistoryPoint& h : run.history)
    if (h.best_feasible_objective <= target) {
      hit.evaluations = h.evaluation;
      hit.wall_time_s = h.wall_time_s;
      return hit;
    }
  return hit;
}

Profile performance_profile(const std::vector<std::vector<double>>& cost) {
  if (cost.empty()) return {};
  check_shape(cost);
  const std::size_t solvers = cost.front().size();
  std::vector<std::vector<double>> ratio(cost.size(), std::vector<double>(solvers, -1.0));
  std::vector<double> x;
  double largest = 1.0;
  for (std::size_t i = 0; i < cost.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (double c : cost[i])
      if (solved(c)) best = std::min(best, c);
    if (!std::isfinite(best)) continue;
    for (std::size_t s = 0; s < solvers; ++s) {
      if (!solved(cost[i][s])) continue;
      // A zero cost (solved at the start) ties with the best.
      ratio[i][s] = best > 0.0 ? cost[i][s] / best : (cost[i][s] > 0.0 ? std::numeric_limits<double>::infinity() : 1.0);
      if (std::isfinite(ratio[i][s])) {
        largest = std::max(largest, ratio[i][s]);
        x.push_back(ratio[i][s]);
      }
    }
  }
  Profile p = steps(ratio, solvers, x);
  p.failure_x = 2.0 * largest;
  if (p.x.empty() || p.x.back() < p.failure_x) {
    p.x.push_back(p.failure_x);
    for (auto& y : p.y) y.push_back(y.empty() ? 0.0 : y.back());
  }
  return p;
}

Profile data_profile(const std::vector<std::vector<double>>& cost) {
  if (cost.empty()) return {};
  check_shape(cost);
  std::vector<double> x;
  for (const auto& row : cost)
    for (double c : row)
      if (solved(c)) x.push_back(c);
  return steps(cost, cost.front().size(), x);
}

}  // namespace landergait::problems
