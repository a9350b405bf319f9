// lander-gait: one executable, one subcommand per job. Exit codes follow
// from the error's kind (exit_codes.hpp, docs/conventions.md).
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "landergait/build_info.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/problems/provenance.hpp"

namespace landergait::app {
namespace {
std::string g_command_line;
}
const std::string& command_line() { return g_command_line; }
}  // namespace landergait::app

namespace {

int report(const std::string& what, int code) {
  std::cerr << "lander-gait: error: " << what << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace landergait::app;
  g_command_line = landergait::problems::format_command_line(argc, argv);
  CLI::App app{"LanderGait: gait and energy optimisation of a four-legged walking lander"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] { return landergait::format_build_info(landergait::build_info()); },
                       "Print the version, commit, libraries and sample kernel, and exit");
  add_forces_command(app);
  add_study_command(app);
  add_gait_command(app);
  add_fit_friction_command(app);
  add_bench_command(app);
  add_solvers_command(app);
  add_energy_command(app);
  // CLI11 reads an unknown first word as a stray argument ("A subcommand is
  // required"); name it for what it is.
  if (argc > 1 && argv[1][0] != '-' && app.get_subcommands({}).size() > 0) {
    bool known = false;
    std::string names;
    for (const CLI::App* c : app.get_subcommands({})) {
      known = known || c->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + c->get_name();
    }
    if (!known) return report("unknown subcommand '" + std::string(argv[1]) + "' (known: " + names + "; see --help)", kExitBadInput);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every argument error is bad input; CLI11's own codes stay inside.
    return report(std::string(e.what()) + " (see --help)", kExitBadInput);
  } catch (const Interrupted& i) {
    return i.exit_code;
  } catch (const landergait::InputError& e) {
    return report(e.what(), kExitBadInput);
  } catch (const landergait::OutputError& e) {
    return report(e.what(), kExitOutput);
  } catch (const landergait::ResultError& e) {
    return report(e.what(), kExitNoResult);
  } catch (const std::bad_alloc&) {
    return report("out of memory (internal error: an input that needs this much memory should have been refused)", kExitInternal);
  } catch (const std::exception& e) {
    return report(std::string("internal error: ") + e.what(), kExitInternal);
  }
  return kExitOk;
}
