// The results folder's data files: runs.csv, runs.json, the trajectory CSVs
// and summary.md (docs/studies.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/energy/friction_label.hpp"
#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/optim/multistart.hpp"
#include "study_detail.hpp"

namespace landergait::problems {

namespace fs = std::filesystem;

namespace {

/// "duration[s]", "lander.body.mass_properties.mass" (a key path has no unit).
std::string axis_column(const SweepAxis& a) { return a.unit.empty() ? a.name : a.name + "[" + a.unit + "]"; }

}  // namespace

std::string study_csv_header(const Study& study) {
  std::string columns = "sweep_point,point,gravity[m/s^2],";
  for (const SweepAxis& a : study.sweeps.axes)
    if (a.kind != SweepAxis::Kind::Gravity) columns += (a.name.find(',') == std::string::npos ? axis_column(a) : "\"" + axis_column(a) + "\"") + ",";
  return columns + "label," + optim::csv_header() + ",variables,active_bounds,active_constraints,exact_objective";
}

namespace detail {

namespace {

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string full(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json number_json(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

std::string md(const std::string& s) {  // a Markdown table cell
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

/// Write through a temporary file, so a reader (or an interruption) never sees half a file.
void write_atomically(const fs::path& file, const std::string& content) { write_file_atomically(file.string(), content); }

nlohmann::json point_json(const SweepPoint& p) {
  nlohmann::json values = nlohmann::json::array();
  for (const SweepValue& v : p.values) values.push_back({{"axis", v.axis}, {"unit", v.unit}, {"value", v.value}, {"text", v.text}});
  return {{"sweep_point", p.index + 1},
          {"label", p.label},
          {"gravity", p.gravity.label},
          {"gravity_vector", {p.gravity.vector.x(), p.gravity.vector.y(), p.gravity.vector.z()}},
          {"values", values}};
}

const char* status_text(optim::Status s) { return optim::to_string(s).data(); }

Eigen::VectorXd flat(const std::vector<double>& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

std::string joined(const std::vector<std::string>& v) {
  std::string o;
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? "; " : "") + v[i];
  return o;
}

/// "t1[s]=39.2;...;z1[m]=0.01;...;T[s]=100" (full precision).
std::string via_text(const PointReport& r) {
  std::string o;
  for (std::size_t i = 0; i < r.via.size(); ++i)
    o += (i ? ";" : "") + r.via[i].name + "[" + r.via[i].unit + "]=" + full(r.via[i].value);
  return o;
}

nlohmann::json report_json(const PointReport& r) {
  nlohmann::json via = nlohmann::json::array();
  for (const NamedQuantity& q : r.via) via.push_back({{"name", q.name}, {"unit", q.unit}, {"value", number_json(q.value)}});
  return {{"via_points", via},
          {"best_x_names", r.raw_names},
          {"active_bounds", r.active_bounds},
          {"active_constraints", r.active_constraints},
          {"exact_objective", number_json(r.exact_objective)}};
}

/// summary.md's sections on the smoothing continuation and the multi-start basins.
void write_continuation_and_basins(const StudyState& s, std::ostream& out) {
  const Study& study = *s.study;
  const std::string unit = study.problem->objective_unit();
  out << "\n## Smoothing continuation\n\n";
  out << "After each solver's best run, the smoothing widths are divided by 10 and the problem re-solved from the last point "
         "until the smoothed and exact objectives agree to 0.1 % (at most " << ContinuationOptions{}.max_rounds << " rounds; docs/studies.md).\n\n";
  out << "| point | solver | rounds | smoothing velocity [m/s] | smoothing power [W] | smoothing brake [m/s] | smoothed [" << unit
      << "] | exact [" << unit << "] | gap [%] | evaluations | agrees |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, b] : s.batches) {
    if (!b.continuation) continue;
    const ContinuationSummary& c = *b.continuation;
    const Smoothing& last = c.smoothing;
    out << "| " << key.first + 1 << " | " << md(study.solvers[static_cast<std::size_t>(key.second)].label) << " | " << c.rounds.size() - 1
        << " | " << format_number(last.velocity, 3) << " | " << format_number(last.power, 3) << " | " << format_number(last.brake, 3)
        << " | " << format_number(c.smoothed) << " | "
        << format_number(c.exact) << " | " << format_number(100.0 * c.gap, 3) << " | " << c.evaluations << " | "
        << (c.converged ? "yes" : "**no**") << " |\n";
  }
  out << "\n## Multi-start basins\n\n";
  out << "Final objectives of each solver's feasible runs, clustered with the agreement tolerance "
      << format_number(study.agreement_tolerance) << " (smoothed, as the runs ended; lowest first).\n\n";
  for (const auto& [key, b] : s.batches) {
    if (!b.started) continue;
    int runs = 0;
    for (const StudyRun& r : s.runs) runs += r.point == key.first && r.solver == key.second ? 1 : 0;
    const std::vector<optim::Basin> basins = batch_basins(s, key.first, key.second);
    out << "- point " << key.first + 1 << ", `" << study.solvers[static_cast<std::size_t>(key.second)].label << "`: ";
    if (basins.empty()) {
      out << "no feasible run of " << runs << "\n";
      continue;
    }
    out << basins.front().runs << " of " << runs << " starts reached the best value " << format_number(basins.front().objective, 8) << " "
        << unit;
    for (std::size_t i = 1; i < basins.size(); ++i)
      out << (i == 1 ? "; other basins: " : ", ") << format_number(basins[i].objective, 8) << " " << unit << " (" << basins[i].runs << ")";
    int feasible = 0;
    for (const optim::Basin& basin : basins) feasible += basin.runs;
    if (feasible < runs) out << "; infeasible: " << runs - feasible;
    out << "\n";
  }
}

}  // namespace

const PointReport& StudyState::batch_report(const Batch& b) const {
  static const PointReport none;
  if (b.continuation) return b.continued_report;
  return b.best >= 0 ? point_report(runs[static_cast<std::size_t>(b.best)]) : none;
}

double Batch::reported_smoothed(const std::vector<StudyRun>& runs) const {
  if (continuation) return continuation->smoothed;
  return best >= 0 ? runs[static_cast<std::size_t>(best)].record.best_objective : std::nan("");
}

const PointReport& StudyState::point_report(const StudyRun& run) const {
  const auto key = std::make_tuple(run.point, run.solver, run.record.run_index);
  auto it = point_reports.find(key);
  if (it == point_reports.end()) {
    PointReport r;
    if (optim::has_point(run.record)) {
      const StudyProblem& problem = *problems[static_cast<std::size_t>(run.point)];
      r = problem.describe(flat(run.record.best_x));
      r.exact_objective = problem.exact_objective(flat(run.record.best_x));
    }
    it = point_reports.emplace(key, std::move(r)).first;
  }
  return it->second;
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  const long t = std::lround(seconds);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

int best_run(const std::vector<StudyRun>& runs, int point, int solver) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const StudyRun& x = runs[static_cast<std::size_t>(i)];
    if (x.point != point || x.solver != solver || !optim::has_point(x.record)) continue;
    if (best < 0 || optim::better_run(x.record, runs[static_cast<std::size_t>(best)].record)) best = i;
  }
  return best;
}

const optim::RunRecord* best_record(const StudyState& s, int point, int solver) {
  const Batch* b = s.find_batch(point, solver);
  return b && b->best >= 0 ? &s.runs[static_cast<std::size_t>(b->best)].record : nullptr;
}

const ReferenceRun* reference_of(const StudyState& s, int point) {
  for (const ReferenceRun& r : s.references)
    if (r.point == point) return &r;
  return nullptr;
}

void sort_runs(std::vector<StudyRun>& runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const StudyRun& a, const StudyRun& b) {
    if (a.point != b.point) return a.point < b.point;
    if (a.solver != b.solver) return a.solver < b.solver;
    return a.record.run_index < b.record.run_index;
  });
}

void write_runs(const StudyState& s) {
  std::vector<StudyRun> runs = s.runs;
  sort_runs(runs);
  const Study& study = *s.study;

  std::ostringstream csv;
  csv << study_csv_header(study) << '\n';
  for (const StudyRun& r : runs) {
    const SweepPoint& p = s.points[static_cast<std::size_t>(r.point)];
    csv << p.index + 1 << ',' << quote(p.label) << ',' << full(p.gravity.vector.norm()) << ',';
    for (const SweepValue& v : p.values)
      if (v.kind != SweepAxis::Kind::Gravity) csv << full(v.value) << ',';
    csv << quote(study.solvers[static_cast<std::size_t>(r.solver)].label) << ',' << optim::csv_row(r.record);
    const PointReport& d = s.point_report(r);
    csv << ',' << quote(via_text(d)) << ',' << quote(joined(d.active_bounds)) << ',' << quote(joined(d.active_constraints)) << ','
        << full(d.exact_objective) << '\n';
  }
  write_atomically(s.out / "runs.csv", csv.str());

  nlohmann::json j;
  j["study"] = study.source;
  j["name"] = study.name;
  j["problem_type"] = study.problem_type;
  j["objective_unit"] = study.problem->objective_unit();
  j["reference_name"] = study.problem->reference_name();
  j["interrupted"] = s.interrupted;
  j["complete"] = s.complete;
  j["runs_total"] = s.runs_total;
  j["runs_finished"] = runs.size();
  j["sweep_points"] = nlohmann::json::array();
  for (const SweepPoint& p : s.points) j["sweep_points"].push_back(point_json(p));
  j["solvers"] = nlohmann::json::array();
  for (const StudySolver& v : study.solvers)
    j["solvers"].push_back({{"label", v.label}, {"name", v.name}, {"starts", v.starts}, {"seed", v.seed}});
  j["reference_runs"] = nlohmann::json::array();
  for (const ReferenceRun& r : s.references)
    j["reference_runs"].push_back({{"sweep_point", r.point + 1},
                                   {"objective", number_json(r.objective)},
                                   {"exact_energy", number_json(r.exact_energy)},
                                   {"max_violation", number_json(r.max_violation)},
                                   {"feasible", r.feasible},
                                   {"x", r.x}});
  j["batches"] = nlohmann::json::array();
  for (const auto& [key, b] : s.batches) {
    if (!b.started) continue;
    nlohmann::json batch = {{"sweep_point", key.first + 1}, {"label", study.solvers[static_cast<std::size_t>(key.second)].label}};
    nlohmann::json basins = nlohmann::json::array();
    for (const optim::Basin& basin : batch_basins(s, key.first, key.second))
      basins.push_back({{"objective", number_json(basin.objective)}, {"runs", basin.runs}});
    batch["basins"] = basins;  // feasible runs' final objectives clustered by the agreement tolerance
    if (b.continuation) {
      const ContinuationSummary& c = *b.continuation;
      nlohmann::json rounds = nlohmann::json::array();
      for (const ContinuationRound& r : c.rounds)
        rounds.push_back({{"smoothing_velocity", r.smoothing.velocity},
                          {"smoothing_power", r.smoothing.power},
                          {"smoothing_force", r.smoothing.force},
                          {"smoothing_brake", r.smoothing.brake},
                          {"smoothed", number_json(r.smoothed)},
                          {"exact", number_json(r.exact)},
                          {"gap", number_json(r.gap)},
                          {"evaluations", r.evaluations},
                          {"status", r.status},
                          {"feasible", r.feasible}});
      batch["continuation"] = {{"rounds", rounds},
                               {"smoothed", number_json(c.smoothed)},
                               {"exact", number_json(c.exact)},
                               {"gap", number_json(c.gap)},
                               {"converged", c.converged},
                               {"evaluations", c.evaluations},
                               {"x", std::vector<double>(c.x.data(), c.x.data() + c.x.size())},
                               {"best_point", report_json(b.continued_report)}};
    }
    j["batches"].push_back(batch);
  }
  j["runs"] = nlohmann::json::array();
  for (const StudyRun& r : runs)
    j["runs"].push_back({{"sweep_point", r.point + 1},
                         {"label", study.solvers[static_cast<std::size_t>(r.solver)].label},
                         {"record", optim::to_json(r.record)},
                         {"best_point", report_json(s.point_report(r))}});
  write_atomically(s.out / "runs.json", j.dump(1) + "\n");
}

void write_summary(const StudyState& s) {
  const Study& study = *s.study;
  const EnergyOptions& energy = study.energy;
  const std::string unit = study.problem->objective_unit(), ref = study.problem->reference_name();
  std::ostringstream md_out;
  auto& out = md_out;
  out << "# Study `" << study.name << "`" << (s.interrupted ? " (interrupted)" : "") << "\n\n";
  if (!study.description.empty()) out << study.description << "\n\n";
  int finished = static_cast<int>(s.runs.size());
  if (s.interrupted) {
    out << "> **Interrupted** (stop requested, e.g. Ctrl-C): " << finished << " of " << s.runs_total
        << " runs finished. Runs that were running returned their best point with status `Stopped`; runs that had not "
           "started are not listed. Everything below covers the finished runs only.\n\n";
  }
  out << "- study file: `" << study.source << "`\n";
  out << "- lander: " << study.lander.name << " (" << study.lander_source << ")\n";
  out << "- problem: " << study.problem->summary() << "\n";
  const Smoothing smoothing = study.problem->smoothing();  // the problem's (scaled defaults included)
  out << "- energy: " << metric_name(energy.metric) << ", smoothing "
      << (smoothing.enabled ? "power " + format_number(smoothing.power) + " W, velocity " + format_number(smoothing.velocity) + " m/s" +
                                  (study.smoothing_location.empty() ? " (default)" : "") +
                                  ", tightened after each solve until smoothed and exact agree to 0.1 %"
                            : std::string("off"))
      << "\n";
  out << "- friction included: " << friction_label(study.lander) << "\n";
  out << "- solvers:";
  for (std::size_t i = 0; i < study.solvers.size(); ++i) {
    const StudySolver& v = study.solvers[i];
    out << (i ? "," : "") << " `" << v.label << "`" << (v.label != v.name ? " (" + v.name + ")" : "") << " x " << v.starts
        << " start" << (v.starts == 1 ? "" : "s") << " (seed " << v.seed << ")";
  }
  out << "\n";
  out << "- sweep points: " << s.points.size() << "; runs: " << finished << " of " << s.runs_total << " finished; jobs "
      << s.jobs << "; wall time " << format_number(s.wall_time_s, 3) << " s\n\n";

  out << "Energies are in " << unit << ". *Smoothed* is the objective the solvers optimise (the " << metric_name(energy.metric)
      << " metric, smoothed), at the best point after the smoothing continuation; *exact* is the same without smoothing, and "
         "every saving, table and comparison below uses the exact values. The "
      << ref << " is the problem's reference point"
      << (ref == "paper" ? " (the paper's own via points; run 0 of every solver starts there)" : "") << "; saving = (" << ref
      << " exact - best exact) / " << ref << " exact.\n\n";

  out << "## Results\n\n";
  out << "| point | solver | smoothed [" << unit << "] | exact [" << unit << "] | " << ref << " exact [" << unit
      << "] | saving [%] | status | converged | feasible | "
         "evaluations (best run / all) | wall time [s] (all) | best point |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SweepPoint& p : s.points) {
    const ReferenceRun* reference = nullptr;
    for (const ReferenceRun& r : s.references)
      if (r.point == p.index) reference = &r;
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const int solver = static_cast<int>(si);
      const detail::Batch* b = s.find_batch(p.index, solver);
      if (!b || !b->started) continue;
      const BatchCounts counts = batch_counts(s, p.index, solver);
      const int runs = counts.runs, converged = counts.converged, feasible = counts.feasible;
      const long evals = counts.evaluations;
      const double wall = counts.wall_time_s;
      const StudySolver& v = study.solvers[si];
      out << "| " << p.index + 1 << " " << md(p.label) << " | " << md(v.label) << " | ";
      const optim::RunRecord* best = b->best >= 0 ? &s.runs[static_cast<std::size_t>(b->best)].record : nullptr;
      if (best && best->feasible) {
        out << format_number(b->reported_smoothed(s.runs)) << " | " << format_number(b->best_exact) << " | ";
      } else if (best) {
        out << "infeasible (violation " << format_number(best->max_violation, 3) << ") | - | ";
      } else {
        out << "- | - | ";
      }
      out << (reference ? format_number(reference->exact_energy) + (reference->feasible ? "" : " (infeasible)") : std::string("-")) << " | ";
      if (best && best->feasible && reference)
        out << std::fixed << std::setprecision(2) << 100.0 * (reference->exact_energy - b->best_exact) / reference->exact_energy
            << std::defaultfloat << std::setprecision(6);
      else
        out << "-";
      out << " | " << (best ? status_text(best->status) : "no run") << " | " << converged << "/" << runs << " | " << feasible
          << "/" << runs << " | " << (best ? std::to_string(best->objective_evaluations) : std::string("-")) << " / " << evals
          << " | " << format_number(wall, 3) << " | ";
      if (best) {
        const PointReport& d = s.batch_report(*b);
        for (std::size_t k = 0; k < d.via.size(); ++k)
          out << (k ? "; " : "") << d.via[k].name << " = " << format_number(d.via[k].value, 5) << " " << d.via[k].unit;
      } else {
        out << "-";
      }
      out << " |\n";
    }
  }

  if (s.points.size() > 1) {
    out << "\n## Sweep\n\n";
    out << "Best feasible exact objective [" << unit << "] of each solver and the " << ref << "'s at every sweep point"
        << " (plotted in `plots/sweep.png` against " << study.sweeps.axes.front().name << ").\n\n";
    out << "| point |";
    for (const SweepAxis& a : study.sweeps.axes) out << " " << md(a.name) << (a.unit.empty() ? "" : " [" + a.unit + "]") << " |";
    out << " " << ref << " |";
    for (const StudySolver& v : study.solvers) out << " " << md(v.label) << " |";
    out << "\n|---|";
    for (std::size_t k = 0; k < study.sweeps.axes.size() + 1 + study.solvers.size(); ++k) out << "---|";
    out << "\n";
    for (const SweepPoint& p : s.points) {
      out << "| " << p.index + 1 << " |";
      for (const SweepValue& v : p.values) {
        const bool as_text = v.kind == SweepAxis::Kind::Gravity || !study.sweeps.find(v.axis)->labels.empty();  // a choice's label
        out << " " << md(as_text ? v.text : format_number(v.value)) << " |";
      }
      const ReferenceRun* reference = reference_of(s, p.index);
      out << " " << (reference ? format_number(reference->exact_energy) + (reference->feasible ? "" : " (infeasible)") : std::string("-")) << " |";
      for (std::size_t si = 0; si < study.solvers.size(); ++si) {
        const optim::RunRecord* best = best_record(s, p.index, static_cast<int>(si));
        const Batch* b = s.find_batch(p.index, static_cast<int>(si));
        out << " " << (best && best->feasible ? format_number(b->best_exact) : best ? std::string("infeasible") : std::string("-")) << " |";
      }
      out << "\n";
    }
  }

  if (s.points.size() > 1) {
    // Every point's best over its solvers, and the best point: e.g. the best leg order ('leg_order: all').
    const std::vector<std::string> headline = study.problem->headline_quantities();
    const int best = best_point(s);
    out << "\n## Best over the sweep\n\n";
    out << "Each sweep point's best exact objective over all solvers, its status";
    for (const std::string& h : headline) out << ", " << h;
    out << "; the lowest feasible is marked.\n\n| point | label | best solver | exact [" << unit << "] | status |";
    for (const std::string& h : headline) out << " " << md(h) << " |";
    out << " best |\n|---|---|---|---|---|";
    for (std::size_t k = 0; k < headline.size(); ++k) out << "---|";
    out << "---|\n";
    for (const SweepPoint& p : s.points) {
      const PointBest b = point_best(s, p.index);
      out << "| " << p.index + 1 << " | " << md(p.label) << " | ";
      if (b.solver < 0) {
        out << "- | - | no run |";
        for (std::size_t k = 0; k < headline.size(); ++k) out << " - |";
        out << " |\n";
        continue;
      }
      out << md(study.solvers[static_cast<std::size_t>(b.solver)].label) << " | "
          << (b.feasible ? format_number(b.exact) : "infeasible (violation " + format_number(b.record->max_violation, 3) + ")") << " | "
          << status_text(b.record->status) << " |";
      for (const std::string& h : headline) {
        const auto q = std::find_if(b.headline.begin(), b.headline.end(), [&](const NamedQuantity& n) { return n.name == h; });
        out << " " << (q == b.headline.end() ? std::string("-") : format_number(q->value, 5) + " " + q->unit) << " |";
      }
      out << (p.index == best ? " **best** |" : " |") << "\n";
    }
    if (best >= 0)
      out << "\nBest: point " << best + 1 << " (" << s.points[static_cast<std::size_t>(best)].label << "), "
          << format_number(point_best(s, best).exact) << " " << unit << ".\n";
    else
      out << "\nBest: none (no point has a feasible result).\n";
  }

  out << "\n## Solver agreement\n\n";
  out << "Best feasible exact objectives of the different solvers at each sweep point, compared with the relative tolerance "
      << format_number(study.agreement_tolerance) << " (|a - b| / max(|a|, |b|) over the lowest and highest).\n\n";
  for (const SweepPoint& p : s.points) {
    const Agreement a = agreement_at(s, p.index);
    if (!a.ran) continue;
    out << "- point " << p.index + 1 << " (" << p.label << "): ";
    std::string values;
    for (std::size_t i = 0; i < a.bests.size(); ++i)
      values += (i ? ", " : "") + a.bests[i].first + " " + format_number(a.bests[i].second, 8) + " " + unit;
    if (!a.applicable) {
      out << "solvers agree: n/a (" << (study.solvers.size() < 2 ? "one solver" : "only one solver ran");
      if (!values.empty()) out << ": " << values;
      out << ")\n";
    } else if (!a.missing.empty()) {
      out << "solvers agree: **no**: no feasible result from ";
      for (std::size_t i = 0; i < a.missing.size(); ++i) out << (i ? ", " : "") << a.missing[i];
      if (!values.empty()) out << " (" << values << ")";
      out << "\n";
    } else {
      out << "solvers agree: " << (a.agree ? "**yes**" : "**no**") << " (" << values << "; largest relative difference "
          << format_number(a.relative_gap, 2) << (a.agree ? " <= " : " > ") << format_number(study.agreement_tolerance) << ")\n";
    }
  }

  out << "\n## Active set at the best points\n\n";
  out << "Bounds and constraint rows within " << format_number(kActiveTolerance)
      << " of their nominal scale at each best point, checked at every sample (docs/studies.md).\n\n";
  for (const SweepPoint& p : s.points)
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const detail::Batch* b = s.find_batch(p.index, static_cast<int>(si));
      if (!b || b->best < 0) continue;
      const SwingPointReport& d = s.batch_report(*b);
      out << "- point " << p.index + 1 << " (" << p.label << "), `" << study.solvers[si].label << "`:\n";
      out << "  - active bounds: " << (d.active_bounds.empty() ? std::string("none") : joined(d.active_bounds)) << "\n";
      out << "  - active constraints: " << (d.active_constraints.empty() ? std::string("none") : joined(d.active_constraints)) << "\n";
    }

  write_continuation_and_basins(s, out);

  out << "\n## Reference: the " << ref << (ref == "paper" ? " (the paper's own via points)" : "") << "\n\n";
  out << "| point | energy [" << unit << "] | exact [" << unit << "] | feasible | max violation |\n|---|---|---|---|---|\n";
  for (const ReferenceRun& r : s.references)
    out << "| " << r.point + 1 << " " << md(s.points[static_cast<std::size_t>(r.point)].label) << " | " << format_number(r.objective)
        << " | " << format_number(r.exact_energy) << " | " << (r.feasible ? "yes" : "no") << " | "
        << format_number(r.max_violation, 3) << " |\n";

  if (!s.warnings.empty()) {
    out << "\n## Warnings\n\n";
    for (const std::string& w : s.warnings) out << "- " << w << "\n";
  }
  out << "\n" << provenance_markdown(s.provenance);
  out << "\n## Files\n\n";
  for (const std::string& f : s.files) {
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".png") == 0)
      out << "- [" << f << "](" << f << ")\n";
    else
      out << "- `" << f << "`\n";
  }
  out << "\nFormats: docs/studies.md.\n";
  write_atomically(s.out / "summary.md", md_out.str());
}

std::vector<optim::Basin> batch_basins(const StudyState& s, int point, int solver) {
  std::vector<double> finals;
  for (const StudyRun& r : s.runs)
    if (r.point == point && r.solver == solver && r.record.feasible) finals.push_back(r.record.best_objective);
  return optim::cluster_basins(std::move(finals), s.study->agreement_tolerance);
}

}  // namespace detail
}  // namespace landergait::problems
