#pragma once
// Subcommands of the lander-gait executable; each file adds one.
#include <string>

#include <CLI/CLI.hpp>

#include "landergait/model/leg_number.hpp"

namespace landergait::app {
/// The leg of a `--leg` option (1..4); throws InputError naming the option.
inline LegNumber leg_option(int value) {
  if (value < 1 || value > 4) throw InputError("--leg: must be 1..4, got " + std::to_string(value));
  return LegNumber(value);
}
/// The command line as typed (main.cpp), for provenance.json.
const std::string& command_line();
void add_bench_command(CLI::App& app);
void add_energy_command(CLI::App& app);
void add_fit_friction_command(CLI::App& app);
void add_forces_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_gait_command(CLI::App& app);
void add_solvers_command(CLI::App& app);
}  // namespace landergait::app
