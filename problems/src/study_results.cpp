// The results folder's data files: runs.csv, runs.json, the trajectory CSVs
// and summary.md (docs/studies.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "landergait/energy_evaluator.hpp"
#include "landergait/file_output.hpp"
#include "landergait/input_error.hpp"
#include "study_detail.hpp"

namespace landergait::problems {

namespace fs = std::filesystem;

std::string study_csv_header() {
  return "sweep_point,point,gravity[m/s^2],step_length[m],obstacle_height[m],duration[s],label," + optim::csv_header() +
         ",via_points,active_bounds,active_constraints";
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
  return {{"sweep_point", p.index + 1},
          {"label", p.label},
          {"gravity", p.gravity.label},
          {"gravity_vector", {p.gravity.vector.x(), p.gravity.vector.y(), p.gravity.vector.z()}},
          {"step_length", p.step_length},
          {"obstacle_height", p.obstacle_height},
          {"duration", p.duration}};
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
std::string via_text(const SwingPointReport& r) {
  std::string o;
  for (std::size_t i = 0; i < r.via.size(); ++i)
    o += (i ? ";" : "") + r.via[i].name + "[" + r.via[i].unit + "]=" + full(r.via[i].value);
  return o;
}

nlohmann::json report_json(const SwingPointReport& r) {
  nlohmann::json via = nlohmann::json::array();
  for (const NamedQuantity& q : r.via) via.push_back({{"name", q.name}, {"unit", q.unit}, {"value", number_json(q.value)}});
  return {{"via_points", via},
          {"best_x_names", r.raw_names},
          {"active_bounds", r.active_bounds},
          {"active_constraints", r.active_constraints}};
}

}  // namespace

const SwingPointReport& StudyState::point_report(const StudyRun& run) const {
  const auto key = std::make_tuple(run.point, run.solver, run.record.run_index);
  auto it = point_reports.find(key);
  if (it == point_reports.end()) {
    SwingPointReport r;
    if (optim::has_point(run.record))
      r = describe_swing_point(*setups[static_cast<std::size_t>(run.point)], flat(run.record.best_x));
    it = point_reports.emplace(key, std::move(r)).first;
  }
  return it->second;
}

std::string format_number(double v, int precision) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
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
  csv << study_csv_header() << '\n';
  for (const StudyRun& r : runs) {
    const SweepPoint& p = s.points[static_cast<std::size_t>(r.point)];
    csv << p.index + 1 << ',' << quote(p.label) << ',' << full(p.gravity.vector.norm()) << ',' << full(p.step_length) << ','
        << full(p.obstacle_height) << ',' << full(p.duration) << ',' << quote(study.solvers[static_cast<std::size_t>(r.solver)].label)
        << ',' << optim::csv_row(r.record);
    const SwingPointReport& d = s.point_report(r);
    csv << ',' << quote(via_text(d)) << ',' << quote(joined(d.active_bounds)) << ',' << quote(joined(d.active_constraints)) << '\n';
  }
  write_atomically(s.out / "runs.csv", csv.str());

  nlohmann::json j;
  j["study"] = study.source;
  j["name"] = study.name;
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
  const SwingProblemOptions& o = study.problem;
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
  out << "- problem: swing_via_points, leg " << o.leg + 1 << ", K = " << o.via_points << " via points, duration "
      << format_number(o.duration) << " s" << (o.optimise_duration ? " (optimised)" : "") << ", step "
      << format_number(o.step_length) << " m, " << o.samples << " samples, " << o.ground.obstacles().size()
      << " obstacle(s), clearance " << format_number(o.clearance) << " m\n";
  out << "- energy: " << metric_name(o.energy.metric) << ", smoothing "
      << (o.energy.smoothing.enabled ? "power " + format_number(o.energy.smoothing.power) + " W, velocity " +
                                           format_number(o.energy.smoothing.velocity) + " m/s"
                                     : std::string("off"))
      << "\n";
  out << "- solvers:";
  for (std::size_t i = 0; i < study.solvers.size(); ++i) {
    const StudySolver& v = study.solvers[i];
    out << (i ? "," : "") << " `" << v.label << "`" << (v.label != v.name ? " (" + v.name + ")" : "") << " x " << v.starts
        << " start" << (v.starts == 1 ? "" : "s") << " (seed " << v.seed << ")";
  }
  out << "\n";
  out << "- sweep points: " << s.points.size() << "; runs: " << finished << " of " << s.runs_total << " finished; jobs "
      << s.jobs << "; wall time " << format_number(s.wall_time_s, 3) << " s\n\n";

  out << "Energies are the problem's objective (the " << metric_name(o.energy.metric)
      << " metric, smoothed as above) in J; *exact* is the same without smoothing. The seed is the seed's own via points "
         "(run 0 of every solver starts there); saving = (seed - best) / seed.\n\n";

  out << "## Results\n\n";
  out << "| point | solver | best energy [J] | exact [J] | seed energy [J] | saving [%] | status | converged | feasible | "
         "evaluations (best run / all) | wall time [s] (all) | via points t [s] / x [mm] / z [mm] |\n";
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
        const SwingCandidate c = s.setups[static_cast<std::size_t>(p.index)]->decode(
            Eigen::Map<const Eigen::VectorXd>(best->best_x.data(), static_cast<Eigen::Index>(best->best_x.size())));
        for (std::size_t k = 0; k < c.times.size(); ++k) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s%.4g / %.3g / %.3g", k ? "; " : "", c.times[k], 1e3 * c.forward[k], 1e3 * c.heights[k]);
          out << buf;
        }
        if (o.optimise_duration) out << "; T = " << format_number(c.duration, 5) << " s";
      } else {
        out << "-";
      }
      out << " |\n";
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
      values += (i ? ", " : "") + bests[i].first + " " + format_number(bests[i].second, 8) + " J";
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

  out << "\n## Seed reference (the seed's own via points)\n\n";
  out << "| point | energy [J] | exact [J] | feasible | max violation |\n|---|---|---|---|---|\n";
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
