#pragma once
// Subcommands of the lander-gait executable; each file adds one.
#include <string>

#include <CLI/CLI.hpp>

namespace landergait::app {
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
