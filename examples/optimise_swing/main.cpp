// The swing via-point problem from C++: build it on the reference lander,
// solve it with Ipopt and with NLopt's SLSQP, and compare with the paper's
// own via points. The same problem runs from a study file with
// `lander-gait study data/studies/default.yaml`.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/swing_problem.hpp"

int main(int argc, char** argv) {
  using namespace landergait;
  CLI::App app("The swing via-point problem on the reference lander over a 30 mm ridge: Ipopt and SLSQP "
               "against the paper's via points (no options)");
  CLI11_PARSE(app, argc, argv);
  problems::SwingProblemOptions options;  // the paper's step: K = 3, 100 s, 0.1 m, 400 samples
  options.ground = problems::GroundProfile({problems::Obstacle::profile({0.01, 0.05, 0.09}, {0.0, 0.03, 0.0})});
  options.clearance = 0.005;              // m above the ridge
  options.energy.metric = EnergyMetric::PositiveWork;
  const auto setup = std::make_shared<const problems::SwingSetup>(default_lander(), options);
  const auto problem = problems::make_swing_problem(setup);
  std::printf("paper's via points: %.5f J\n", problem->objective(problem->start()));
  for (const char* solver : {"ipopt", "nlopt:slsqp"}) {
    const optim::RunRecord r = optim::solve(solver, *problem, optim::SolverOptions{});
    const problems::SwingCandidate c = setup->decode(Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size())));
    std::printf("%-12s %-20s %.5f J after %ld evaluations; via points (t s, z mm):", solver, std::string(to_string(r.status)).c_str(),
                r.best_objective, r.objective_evaluations);
    for (std::size_t k = 0; k < c.times.size(); ++k) std::printf(" (%.2f, %.2f)", c.times[k], 1e3 * c.heights[k]);
    std::printf("\n");
  }
  return 0;
}
