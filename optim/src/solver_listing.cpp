// The registry as a listing (lander-gait solvers): every registered solver
// made from its example name and asked for its traits, constraint handling
// and option values at SolverOptions{} (the defaults).
#include <memory>

#include "landergait/optim/solver.hpp"
#include "landergait/optim/solver_registry.hpp"

namespace landergait::optim {

nlohmann::json describe_registered_solvers() {
  nlohmann::json solvers = nlohmann::json::array();
  const std::vector<std::string> keys = registered_solver_keys(), examples = registered_solver_examples();
  for (std::size_t i = 0; i < keys.size() && i < examples.size(); ++i) {
    const std::unique_ptr<Solver> s = make_solver(examples[i]);
    const SolverTraits t = s->traits();
    solvers.push_back({{"key", keys[i]},
                       {"example", examples[i]},
                       {"takes_subsidiary", examples[i] != keys[i]},
                       {"description", solver_description(keys[i])},
                       {"kind", std::string(t.uses_gradient ? "gradient-based" : "derivative-free") + ", " + (t.global ? "global" : "local")},
                       {"gradient_based", t.uses_gradient},
                       {"global", t.global},
                       {"stochastic", t.stochastic},
                       {"thread_safe", t.thread_safe},
                       {"constraints", s->constraint_handling()},
                       {"options", s->option_values(SolverOptions{})}});
  }
  const nlohmann::json run = to_json(RunOptions{});
  const nlohmann::json common = {{"max_evaluations", run.at("max_evaluations")},
                                 {"max_wall_time", run.at("max_wall_time")},
                                 {"feasibility_tolerance", run.at("feasibility_tolerance")}};
  return {{"solvers", solvers}, {"common_options", common}};
}

}  // namespace landergait::optim
