// The listing of `lander-gait solvers`: built from the registry, so every
// registered key is in it with its solver's traits and accepted options
// (with the defaults of SolverOptions{}), a user's solver included.
#include <gtest/gtest.h>

#include <set>

#include "landergait/optim/solver.hpp"
#include "landergait/optim/solver_registry.hpp"

namespace lo = landergait::optim;

namespace {

class ListedSolver : public lo::Solver {
 public:
  std::string name() const override { return "test:listed"; }
  lo::SolverTraits traits() const override { return {false, true, true, true}; }
  std::vector<std::string> option_names() const override { return {}; }
  void apply_options(const nlohmann::json&, lo::SolverOptions&) const override {}
  lo::RunRecord run(const lo::Problem&, const lo::SolverOptions&) const override { return {}; }
};

}  // namespace

TEST(SolverListing, EveryRegisteredSolverWithItsOptionsAndDefaults) {
  const nlohmann::json l = lo::describe_registered_solvers();
  const std::vector<std::string> keys = lo::registered_solver_keys();
  ASSERT_EQ(l["solvers"].size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const nlohmann::json& s = l["solvers"][i];
    EXPECT_EQ(s["key"], keys[i]);
    const std::unique_ptr<lo::Solver> solver = lo::make_solver(s["example"].get<std::string>());
    const lo::SolverTraits t = solver->traits();
    EXPECT_EQ(s["gradient_based"], t.uses_gradient) << keys[i];
    EXPECT_EQ(s["global"], t.global) << keys[i];
    EXPECT_EQ(s["kind"], std::string(t.uses_gradient ? "gradient-based" : "derivative-free") + (t.global ? ", global" : ", local"));
    EXPECT_FALSE(s["constraints"].get<std::string>().empty()) << keys[i];
    EXPECT_EQ(s["description"], lo::solver_description(keys[i]));
    // Exactly the keys apply_options accepts, each with a value.
    std::set<std::string> listed, accepted;
    for (const auto& [k, v] : s["options"].items()) listed.insert(k);
    for (const std::string& k : solver->option_names()) accepted.insert(k);
    EXPECT_EQ(listed, accepted) << keys[i];
  }
  // The defaults are SolverOptions{}'s.
  const nlohmann::json& ipopt = l["solvers"][0];
  ASSERT_EQ(ipopt["key"], "ipopt");
  EXPECT_DOUBLE_EQ(ipopt["options"]["tol"].get<double>(), lo::IpoptOptions{}.tol);
  EXPECT_EQ(ipopt["options"]["max_iter"], lo::IpoptOptions{}.max_iter);
  EXPECT_EQ(ipopt["options"]["screening"]["enabled"], lo::ScreeningOptions{}.enabled);
  EXPECT_DOUBLE_EQ(l["common_options"]["feasibility_tolerance"].get<double>(), lo::RunOptions{}.feasibility_tolerance);
  for (const nlohmann::json& s : l["solvers"])
    if (s["key"] == "nlopt:slsqp") {
      EXPECT_DOUBLE_EQ(s["options"]["xtol_rel"].get<double>(), lo::NloptOptions{}.xtol_rel);
      EXPECT_EQ(s["constraints"], "inequality and equality rows, native");
      EXPECT_EQ(s["kind"], "gradient-based, local");
    } else if (s["key"] == "nlopt:direct_l") {
      EXPECT_EQ(s["kind"], "derivative-free, global");
    } else if (s["key"] == "nlopt:mlsl") {
      EXPECT_EQ(s["takes_subsidiary"], true);
    }
}

TEST(SolverListing, AUsersSolverIsListed) {
  lo::register_solver({"test:listed", "a solver registered by a test",
                       [](const std::string&, const std::string&) -> std::unique_ptr<lo::Solver> { return std::make_unique<ListedSolver>(); },
                       "test:listed"});
  const nlohmann::json l = lo::describe_registered_solvers();
  const nlohmann::json& last = l["solvers"].back();
  EXPECT_EQ(last["key"], "test:listed");
  EXPECT_EQ(last["kind"], "derivative-free, global");
  EXPECT_EQ(last["stochastic"], true);
  EXPECT_EQ(last["constraints"], "not stated");
  EXPECT_TRUE(last["options"].empty());
}
