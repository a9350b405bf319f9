// lander-gait fit-friction: friction parameters of the actuators from
// measured forces (docs/friction-fit.md): a report, plots and a copy of the
// lander file with the fitted friction.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/fitting/friction_fit.hpp"
#include "landergait/fitting/friction_report.hpp"
#include "landergait/common/format.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/provenance.hpp"

namespace landergait::app {

namespace {
struct FitFrictionOptions {
  std::string lander, data, output, model = "stribeck", loss = "squared", truth;
  std::vector<std::string> holdout;
  bool load_dependent = false, asymmetric = false, quiet = false, check = false;
  double exponent = 2.0;
};

void run_fit_friction(const FitFrictionOptions& o) {
  namespace fs = std::filesystem;
  const LanderModel lander = load_lander(o.lander);
  fitting::FrictionFitOptions options;
  options.form = fitting::parse_friction_form(o.model);
  fitting::parse_robust_loss(o.loss, options);
  options.load_dependent = o.load_dependent;
  options.asymmetric = o.asymmetric;
  options.stribeck_exponent = o.exponent;
  options.holdout = o.holdout;
  if (!(o.exponent >= options.min_stribeck_exponent && o.exponent <= options.max_stribeck_exponent))
    throw InputError("--exponent: must lie in [" + format_number(options.min_stribeck_exponent) + ", " + format_number(options.max_stribeck_exponent) +
                     "], got " + format_number(o.exponent));
  const fitting::FrictionData data = fitting::read_friction_csv(o.data, lander);
  fitting::FrictionTruth truth;
  if (!o.truth.empty()) truth = fitting::read_friction_truth(o.truth);
  if (o.check) {
    fitting::check_friction_fit(data, options);
    if (!o.quiet) {
      std::cout << "fit-friction: " << data.samples.size() << " samples of " << data.motions().size() << " motions in " << data.source
                << " are valid for the " << o.model << " model with the " << o.loss << " loss";
      if (!o.holdout.empty()) std::cout << " (" << o.holdout.size() << " held out)";
      std::cout << "; it would write friction_report.md, fitted_lander.yaml, plots, provenance.json and inputs/ to " << o.output
                << "/. Nothing was fitted or written.\n";
    }
    return;
  }
  fitting::FrictionFitSummary summary = fitting::fit_friction(data, options);
  summary.set_truth(truth);

  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec) throw OutputError(o.output + ": cannot create the output folder: " + ec.message());
  const fs::path report = fs::path(o.output) / "friction_report.md";
  write_file_atomically(report.string(), [&summary](std::ostream& out) { fitting::write_friction_report(out, summary); });
  const fs::path lander_copy = fs::path(o.output) / "fitted_lander.yaml";
  fitting::write_fitted_lander(o.lander, lander_copy.string(), summary);
  const std::vector<std::string> plots = fitting::write_friction_plots(o.output, data, summary, truth);
  std::vector<problems::InputToRecord> inputs{{"lander", o.lander, nullptr}, {"data", o.data, nullptr}};
  if (!o.truth.empty()) inputs.push_back({"truth", o.truth, nullptr});
  const nlohmann::json fit_options = {{"model", o.model}, {"exponent", o.exponent}, {"loss", o.loss}, {"load_dependent", o.load_dependent},
                                      {"asymmetric", o.asymmetric}, {"holdout", o.holdout}};
  problems::record_provenance(o.output, command_line(), fit_options, inputs, "friction_report.md");
  std::ostream null_stream(nullptr);  // --quiet: nothing on stdout
  std::ostream& out = o.quiet ? null_stream : std::cout;

  for (const fitting::ActuatorFrictionFit& a : summary.actuators) {
    out << "actuator " << a.actuator << ": " << a.termination << ", " << a.iterations << " iterations, RMS residual "
        << format_number(a.rms_fit) << " N (fit)";
    if (a.holdout_samples) out << ", " << format_number(a.rms_holdout) << " N (held out)";
    out << "\n";
    for (const fitting::ParameterEstimate& e : a.estimates) {
      if (!e.estimated) continue;
      out << "  " << e.name << " = " << format_number(e.value) << " +- " << format_number(e.std_error) << " " << e.unit
          << (e.identifiable() ? "" : "   NOT IDENTIFIABLE: " + e.flags()) << "\n";
    }
    if (!a.covariance_message.empty()) out << "  covariance: " << a.covariance_message << "\n";
  }
  for (const std::string& n : summary.notes) out << "note: " << n << "\n";
  out << "wrote " << report.string() << ", " << lander_copy.string() << ", " << (fs::path(o.output) / "provenance.json").string() << ", "
      << (fs::path(o.output) / "inputs").string() << "/";
  for (const std::string& p : plots) out << ", " << p;
  out << "\n";
}
}  // namespace

void add_fit_friction_command(CLI::App& app) {
  auto o = std::make_shared<FitFrictionOptions>();
  CLI::App* c = app.add_subcommand("fit-friction", "Fit the actuators' friction to measured forces (Ceres), with uncertainty");
  c->add_option("--lander", o->lander, "Lander file (YAML): motor constants, and the file the fit is written into a copy of")->required();
  c->add_option("--data", o->data, "Reference data (CSV, docs/friction-fit.md)")->required();
  c->add_option("--model", o->model, "coulomb-viscous, stribeck or stribeck-free-exponent")->capture_default_str();
  c->add_option("--exponent", o->exponent, "Stribeck exponent delta when it is not fitted")->capture_default_str();
  c->add_flag("--load-dependent", o->load_dependent, "Also fit mu of mu |F_perp| (needs the transverse_force column)");
  c->add_flag("--asymmetric", o->asymmetric,
              "Fit separate extension and retraction Fc, Fs, vs, c (delta and mu shared); the lander copy gets a retraction block");
  c->add_option("--loss", o->loss, "squared, huber:SCALE or cauchy:SCALE (SCALE in N)")->capture_default_str();
  c->add_option("--holdout", o->holdout, "Motions left out of the fit and reported separately");
  c->add_option("--truth", o->truth, "True parameters (YAML, as the rig generator writes) for the report and plots");
  c->add_option("-o,--output", o->output, "Output folder")->required();
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->add_flag("--check", o->check, "Validate the lander, data, truth and options and say what would be written; fit and write nothing");
  c->callback([o] { run_fit_friction(*o); });
}

}  // namespace landergait::app
