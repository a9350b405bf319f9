// lander-gait: one executable, one subcommand per job.
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "landergait/build_info.hpp"
#include "landergait/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"LanderGait: gait and energy optimisation of a four-legged walking lander"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] { return landergait::format_build_info(landergait::build_info()); },
                       "Print the version, commit, libraries and sample kernel, and exit");
  landergait::app::add_forces_command(app);
  landergait::app::add_study_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const landergait::InputError& e) {
    std::cerr << "lander-gait: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lander-gait: error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
