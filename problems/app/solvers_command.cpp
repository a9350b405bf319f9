// lander-gait solvers [--json]: every registered solver and NLopt algorithm
// with its kind, how it takes constraints and its options with their
// defaults, read from the solver registry (optim::describe_registered_solvers),
// so a solver a user registers is listed like the built-in ones.
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "landergait/optim/solver_registry.hpp"

namespace landergait::app {

namespace {

std::string value_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

void print_text(const nlohmann::json& l) {
  for (const nlohmann::json& s : l.at("solvers")) {
    std::cout << s.at("key").get<std::string>();
    if (s.at("takes_subsidiary").get<bool>()) std::cout << "(SUB), e.g. " << s.at("example").get<std::string>();
    std::cout << ": " << s.at("description").get<std::string>() << "\n"
              << "  kind: " << s.at("kind").get<std::string>() << (s.at("stochastic").get<bool>() ? ", stochastic (seeded)" : "")
              << (s.at("thread_safe").get<bool>() ? "" : ", parallel runs in worker processes") << "\n"
              << "  constraints: " << s.at("constraints").get<std::string>() << "\n"
              << "  options (defaults):";
    const nlohmann::json& options = s.at("options");
    if (options.empty()) std::cout << " not stated";
    std::string sep = " ";
    for (const auto& [k, v] : options.items()) {
      std::cout << sep << k << " = " << value_text(v);
      sep = ", ";
    }
    std::cout << "\n";
  }
  std::cout << "every solver also takes:";
  std::string sep = " ";
  for (const auto& [k, v] : l.at("common_options").items()) {
    std::cout << sep << k << " = " << value_text(v);
    sep = ", ";
  }
  std::cout << " (0: unlimited), and in a study starts and seed (docs/studies.md, docs/optimisation.md)\n";
}

}  // namespace

void add_solvers_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("solvers", "List every registered solver and NLopt algorithm: kind, constraints, options and defaults");
  c->add_flag("--json", *json, "Print the list as JSON");
  c->callback([json] {
    const nlohmann::json l = optim::describe_registered_solvers();
    if (*json)
      std::cout << l.dump(1) << "\n";
    else
      print_text(l);
  });
}

}  // namespace landergait::app
