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
  return columns + "label," + optim::csv_header() + ",variables,active_bounds,active_constraints";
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
          {"active_constraints", r.active_constraints}};
}

}  // namespace

const PointReport& StudyState::point_report(const StudyRun& run) const {
  const auto key = std::make_tuple(run.point, run.solver, run.record.run_index);
  auto it = point_reports.find(key);
  if (it == point_reports.end()) {
    PointReport r;
    if (optim::has_point(run.record)) r = problems[static_cast<std::size_t>(run.point)]->describe(flat(run.record.best_x));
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

const SeedReference* reference_of(const StudyState& s, int point) {
  for (const SeedReference& r : s.seeds)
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
    csv << ',' << quote(via_text(d)) << ',' << quote(joined(d.active_bounds)) << ',' << quote(joined(d.active_constraints)) << '\n';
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
  j["seed_reference"] = nlohmann::json::array();
  for (const SeedReference& r : s.seeds)
    j["seed_reference"].push_back({{"sweep_point", r.point + 1},
                                   {"objective", number_json(r.objective)},
                                   {"exact_energy", number_json(r.exact_energy)},
                                   {"max_violation", number_json(r.max_violation)},
                                   {"feasible", r.feasible},
                                   {"x", r.x}});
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
  out << "- energy: " << metric_name(energy.metric) << ", smoothing "
      << (energy.smoothing.enabled ? "power " + format_number(energy.smoothing.power) + " W, velocity " +
                                           format_number(energy.smoothing.velocity) + " m/s"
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

  out << "Energies are the problem's objective (the " << metric_name(energy.metric) << " metric, smoothed as above) in "
      << unit << "; *exact* is the same without smoothing. The " << ref << " is the problem's reference point"
      << (ref == "seed" ? " (the seed's own via points; run 0 of every solver starts there)" : "") << "; saving = (" << ref
      << " - best) / " << ref << ".\n\n";

  out << "## Results\n\n";
  out << "| point | solver | best energy [" << unit << "] | exact [" << unit << "] | " << ref << " energy [" << unit
      << "] | saving [%] | status | converged | feasible | "
         "evaluations (best run / all) | wall time [s] (all) | best point |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SweepPoint& p : s.points) {
    const SeedReference* seed = nullptr;
    for (const SeedReference& r : s.seeds)
      if (r.point == p.index) seed = &r;
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const int solver = static_cast<int>(si);
      const detail::Batch* b = s.find_batch(p.index, solver);
      if (!b || !b->started) continue;
      int runs = 0, converged = 0, feasible = 0;
      long evals = 0;
      double wall = 0.0;
      for (const StudyRun& r : s.runs) {
        if (r.point != p.index || r.solver != solver) continue;
        ++runs;
        converged += optim::is_converged(r.record.status) ? 1 : 0;
        feasible += r.record.feasible ? 1 : 0;
        evals += r.record.objective_evaluations;
        wall += r.record.wall_time_s;
      }
      const StudySolver& v = study.solvers[si];
      out << "| " << p.index + 1 << " " << md(p.label) << " | " << md(v.label) << " | ";
      const optim::RunRecord* best = b->best >= 0 ? &s.runs[static_cast<std::size_t>(b->best)].record : nullptr;
      if (best && best->feasible) {
        out << format_number(best->best_objective) << " | " << format_number(b->best_exact) << " | ";
      } else if (best) {
        out << "infeasible (violation " << format_number(best->max_violation, 3) << ") | - | ";
      } else {
        out << "- | - | ";
      }
      out << (seed ? format_number(seed->objective) + (seed->feasible ? "" : " (infeasible)") : std::string("-")) << " | ";
      if (best && best->feasible && seed)
        out << std::fixed << std::setprecision(2) << 100.0 * (seed->objective - best->best_objective) / seed->objective
            << std::defaultfloat << std::setprecision(6);
      else
        out << "-";
      out << " | " << (best ? status_text(best->status) : "no run") << " | " << converged << "/" << runs << " | " << feasible
          << "/" << runs << " | " << (best ? std::to_string(best->objective_evaluations) : std::string("-")) << " / " << evals
          << " | " << format_number(wall, 3) << " | ";
      if (best) {
        const PointReport& d = s.point_report(s.runs[static_cast<std::size_t>(b->best)]);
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
    out << "Best feasible objective [" << unit << "] of each solver and the " << ref << "'s at every sweep point"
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
      for (const SweepValue& v : p.values) out << " " << md(v.kind == SweepAxis::Kind::Gravity ? v.text : format_number(v.value)) << " |";
      const SeedReference* seed = reference_of(s, p.index);
      out << " " << (seed ? format_number(seed->objective) + (seed->feasible ? "" : " (infeasible)") : std::string("-")) << " |";
      for (std::size_t si = 0; si < study.solvers.size(); ++si) {
        const optim::RunRecord* best = best_record(s, p.index, static_cast<int>(si));
        out << " " << (best && best->feasible ? format_number(best->best_objective) : best ? std::string("infeasible") : std::string("-")) << " |";
      }
      out << "\n";
    }
  }

  out << "\n## Solver agreement\n\n";
  out << "Best feasible objectives of the different solvers at each sweep point, compared with the relative tolerance "
      << format_number(study.agreement_tolerance) << " (|a - b| / max(|a|, |b|) over the lowest and highest).\n\n";
  for (const SweepPoint& p : s.points) {
    std::vector<std::pair<std::string, double>> bests;
    std::vector<std::string> missing;
    bool any = false;
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const detail::Batch* b = s.find_batch(p.index, static_cast<int>(si));
      if (!b || !b->started) continue;
      any = true;
      const optim::RunRecord* best = b->best >= 0 ? &s.runs[static_cast<std::size_t>(b->best)].record : nullptr;
      if (best && best->feasible)
        bests.emplace_back(study.solvers[si].label, best->best_objective);
      else
        missing.push_back(study.solvers[si].label);
    }
    if (!any) continue;
    out << "- point " << p.index + 1 << " (" << p.label << "): ";
    std::string values;
    for (std::size_t i = 0; i < bests.size(); ++i)
      values += (i ? ", " : "") + bests[i].first + " " + format_number(bests[i].second, 8) + " " + unit;
    if (bests.size() + missing.size() < 2) {
      out << "solvers agree: n/a (" << (study.solvers.size() < 2 ? "one solver" : "only one solver ran");
      if (!values.empty()) out << ": " << values;
      out << ")\n";
      continue;
    }
    double lo = 0.0, hi = 0.0;
    if (!bests.empty()) {
      lo = hi = bests.front().second;
      for (const auto& [name, v] : bests) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    const double rel = bests.empty() ? 0.0 : std::abs(hi - lo) / std::max({std::abs(hi), std::abs(lo), 1e-300});
    if (!missing.empty()) {
      out << "solvers agree: **no**: no feasible result from ";
      for (std::size_t i = 0; i < missing.size(); ++i) out << (i ? ", " : "") << missing[i];
      if (!values.empty()) out << " (" << values << ")";
      out << "\n";
    } else if (rel <= study.agreement_tolerance) {
      out << "solvers agree: **yes** (" << values << "; largest relative difference " << format_number(rel, 2) << " <= "
          << format_number(study.agreement_tolerance) << ")\n";
    } else {
      out << "solvers agree: **no** (" << values << "; largest relative difference " << format_number(rel, 2) << " > "
          << format_number(study.agreement_tolerance) << ")\n";
    }
  }

  out << "\n## Active set at the best points\n\n";
  out << "Bounds and constraint rows within " << format_number(kActiveTolerance)
      << " of their nominal scale at each best point, checked at every sample (docs/studies.md).\n\n";
  for (const SweepPoint& p : s.points)
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const detail::Batch* b = s.find_batch(p.index, static_cast<int>(si));
      if (!b || b->best < 0) continue;
      const SwingPointReport& d = s.point_report(s.runs[static_cast<std::size_t>(b->best)]);
      out << "- point " << p.index + 1 << " (" << p.label << "), `" << study.solvers[si].label << "`:\n";
      out << "  - active bounds: " << (d.active_bounds.empty() ? std::string("none") : joined(d.active_bounds)) << "\n";
      out << "  - active constraints: " << (d.active_constraints.empty() ? std::string("none") : joined(d.active_constraints)) << "\n";
    }

  out << "\n## Reference: the " << ref << (ref == "seed" ? " (the seed's own via points)" : "") << "\n\n";
  out << "| point | energy [" << unit << "] | exact [" << unit << "] | feasible | max violation |\n|---|---|---|---|---|\n";
  for (const SeedReference& r : s.seeds)
    out << "| " << r.point + 1 << " " << md(s.points[static_cast<std::size_t>(r.point)].label) << " | " << format_number(r.objective)
        << " | " << format_number(r.exact_energy) << " | " << (r.feasible ? "yes" : "no") << " | "
        << format_number(r.max_violation, 3) << " |\n";

  if (!s.warnings.empty()) {
    out << "\n## Warnings\n\n";
    for (const std::string& w : s.warnings) out << "- " << w << "\n";
  }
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

}  // namespace detail
}  // namespace landergait::problems
