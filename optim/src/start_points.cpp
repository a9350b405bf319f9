#include <algorithm>
#include <cmath>
#include <random>

#include "landergait/optim/multistart.hpp"

namespace landergait::optim {

namespace {
// splitmix64 finaliser: neighbouring inputs give unrelated outputs.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::uint64_t derive_run_seed(std::uint64_t base_seed, int run_index) {
  // Mixing the base first keeps (base, k) and (base + 1, k - 1) apart.
  return mix(mix(base_seed) + static_cast<std::uint64_t>(run_index));
}

Eigen::VectorXd draw_start_point(const Problem& problem, std::uint64_t seed, const StartPointOptions& options) {
  std::mt19937_64 rng(seed);
  // Not std::uniform_real_distribution: its algorithm is unspecified, so the
  // same seed could give different points with another standard library.
  const auto uniform01 = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };

  const Eigen::VectorXd lo = problem.lower_bounds(), up = problem.upper_bounds(), s = problem.start();
  Eigen::VectorXd x(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    double a = lo[i], b = up[i];
    if (!std::isfinite(a) || !std::isfinite(b)) {
      const double center = std::clamp(s[i], a, b);
      const double w = options.infinite_bound_spread * std::max(std::abs(center), 1.0);
      a = std::isfinite(a) ? std::max(a, center - w) : center - w;
      b = std::isfinite(b) ? std::min(b, center + w) : center + w;
    }
    const double u = uniform01();  // drawn for every component so streams stay aligned
    x[i] = std::clamp(a + u * (b - a), lo[i], up[i]);
  }
  return x;
}

}  // namespace landergait::optim
