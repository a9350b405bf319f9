// Friction identification from C++: read reference data, fit the Stribeck
// model with a Huber loss holding out the paper steps, print the parameters
// with their 95 % intervals, and write the report.
//   build/examples/fit_friction LANDER.yaml DATA.csv
#include <cstdio>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "landergait/common/file_output.hpp"
#include "landergait/fitting/friction_fit.hpp"
#include "landergait/fitting/friction_report.hpp"
#include "landergait/model/lander_io.hpp"

int main(int argc, char** argv) {
  using namespace landergait;
  CLI::App app("Fit the Stribeck friction model to reference data; writes friction_report.md");
  std::string lander_file, data_file;
  app.add_option("LANDER", lander_file, "lander file (YAML)")->required();
  app.add_option("DATA", data_file, "reference data (CSV, docs/friction-fit.md)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const LanderModel lander = load_lander(lander_file);
    const fitting::FrictionData data = fitting::read_friction_csv(data_file, lander);
    fitting::FrictionFitOptions options;  // Stribeck, exponent 2
    options.load_dependent = data.has_transverse_force;
    options.loss = fitting::RobustLoss::Huber;
    options.loss_scale = 20.0;  // N
    options.holdout = {"paper", "fast-paper"};
    const fitting::FrictionFitSummary fit = fitting::fit_friction(data, options);
    for (const fitting::ActuatorFrictionFit& a : fit.actuators) {
      std::printf("actuator %d: %s, RMS %.3g N (fit), %.3g N (held out)\n", a.actuator, a.termination.c_str(), a.rms_fit, a.rms_holdout);
      for (const fitting::ParameterEstimate& e : a.estimates)
        if (e.estimated)
          std::printf("  %-18s %12.6g  95 %% [%.6g, %.6g] %s  %s\n", e.name.c_str(), e.value, e.lower_95, e.upper_95, e.unit.c_str(), e.flags().c_str());
    }
    write_file_atomically("friction_report.md", [&fit](std::ostream& out) { fitting::write_friction_report(out, fit); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fit_friction: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
