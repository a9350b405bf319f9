// lander-gait gait: one crawl-gait cycle of the lander, written as CSV
// series, a Markdown summary and gnuplot plots (docs/gait.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/friction_label.hpp"
#include "landergait/common/format.hpp"
#include "landergait/gait/gait_cycle.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/problems/gait_report.hpp"
#include "landergait/problems/provenance.hpp"

namespace landergait::app {

namespace {
struct GaitOptions {
  std::string gait;
  std::string lander;
  std::string output = "gait-results";
  bool quiet = false;
  bool check = false;
};

void run_gait(const GaitOptions& o) {
  const LanderModel lander = o.lander.empty() ? default_lander() : load_lander(o.lander);
  const GaitSpec gait = load_gait(o.gait, lander);
  const GaitCycleEvaluator evaluator(lander, gait);
  if (o.check) {
    if (!o.quiet)
      std::cout << "gait '" << gait.name << "' (" << o.gait << ") on " << lander.name << " is valid: 4 steps, " << gait.samples_per_phase
                << " intervals per phase, step length " << format_number(gait.step_length) << " m; it would write the series, summary.md, plots, "
                << "provenance.json and inputs/ to " << o.output << "/. Nothing was evaluated or written.\n";
    return;
  }
  const GaitCycleResult r = evaluator.evaluate();
  const problems::GaitReportFiles files = problems::write_gait_report(r, evaluator.lander(), o.output);
  std::vector<problems::InputToRecord> inputs{{"gait", o.gait, nullptr}};
  if (!o.lander.empty()) inputs.push_back({"lander", o.lander, nullptr});
  const std::vector<std::string> recorded = problems::record_provenance(
      o.output, command_line(), {{"gait", o.gait}, {"lander", o.lander.empty() ? std::string("embedded") : o.lander}}, inputs, "summary.md");
  std::ostream null_stream(nullptr);  // --quiet: nothing on stdout
  std::ostream& out = o.quiet ? null_stream : std::cout;
  out << "gait '" << r.gait << "' on " << lander.name << ": " << format_number(r.duration) << " s, "
            << format_number(r.distance) << " m\n";
  out << "  friction included: " << friction_label(lander) << "\n";
  for (const CycleEnergy& e : r.energy)
    out << "  " << metric_name(e.metric) << ": " << format_number(e.total) << " J per cycle, "
              << format_number(e.per_metre) << " J/m, E/(m g d) = " << format_number(e.dimensionless) << "\n";
  out << "  minimum static stability margin " << format_number(r.min_stability_margin) << " m; "
            << r.contact_flags.size() << " pulling or slipping stance-foot samples\n";
  int active_facets = 0;
  for (const CycleSample& s : r.samples) active_facets += s.distribution.active_facets;
  out << "  foot-force distribution: " << distribution_method_name(gait.distribution.method) << ", " << active_facets
      << " active friction-pyramid facets over the samples\n";
  for (const std::string& w : files.warnings) std::cerr << "warning: " << w << "\n";
  out << "wrote " << r.samples.size() << " samples x " << problems::gait_csv_columns().size() << " columns and "
            << files.written.size() + recorded.size() << " files to " << o.output << "\n";
}
}  // namespace

void add_gait_command(CLI::App& app) {
  auto o = std::make_shared<GaitOptions>();
  CLI::App* c = app.add_subcommand("gait", "One crawl-gait cycle: actuators, foot forces, margins, energy (CSV, Markdown, plots)");
  c->add_option("gait", o->gait, "Gait file (YAML), e.g. data/gaits/crawl.yaml")->required();
  c->add_option("--lander", o->lander, "Lander file (YAML); default: the embedded reference lander");
  c->add_option("-o,--output", o->output, "Output folder")->capture_default_str();
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->add_flag("--check", o->check, "Validate the gait and lander files and say what would be written; evaluate and write nothing");
  c->callback([o] { run_gait(*o); });
}

}  // namespace landergait::app
