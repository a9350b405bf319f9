// summary.json: summary.md's results for programs (docs/studies.md,
// "summary.json"): per sweep point the reference and every solver's best
// run, and the solvers' agreement with its gap.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "landergait/common/file_output.hpp"
#include "landergait/energy/energy_evaluator.hpp"
#include "study_detail.hpp"

namespace landergait::problems::detail {

namespace {

nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

nlohmann::json quantity(double v, const std::string& unit) { return {{"value", number(v)}, {"unit", unit}}; }

}  // namespace

BatchCounts batch_counts(const StudyState& s, int point, int solver) {
  BatchCounts c;
  for (const StudyRun& r : s.runs) {
    if (r.point != point || r.solver != solver) continue;
    ++c.runs;
    c.converged += optim::is_converged(r.record.status) ? 1 : 0;
    c.feasible += r.record.feasible ? 1 : 0;
    c.evaluations += r.record.objective_evaluations;
    c.wall_time_s += r.record.wall_time_s;
  }
  return c;
}

Agreement agreement_at(const StudyState& s, int point) {
  Agreement a;
  const Study& study = *s.study;
  for (std::size_t si = 0; si < study.solvers.size(); ++si) {
    const Batch* b = s.find_batch(point, static_cast<int>(si));
    if (!b || !b->started) continue;
    a.ran = true;
    const optim::RunRecord* best = best_record(s, point, static_cast<int>(si));
    if (best && best->feasible)
      a.bests.emplace_back(study.solvers[si].label, b->best_exact);  // exact, as every saving
    else
      a.missing.push_back(study.solvers[si].label);
  }
  a.applicable = a.bests.size() + a.missing.size() >= 2;
  if (!a.bests.empty()) {
    double lo = a.bests.front().second, hi = lo;
    for (const auto& [label, v] : a.bests) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    a.relative_gap = std::abs(hi - lo) / std::max({std::abs(hi), std::abs(lo), 1e-300});
  }
  a.agree = a.applicable && a.missing.empty() && a.relative_gap <= study.agreement_tolerance;
  return a;
}

PointBest point_best(const StudyState& s, int point) {
  PointBest out;
  for (std::size_t si = 0; si < s.study->solvers.size(); ++si) {
    const Batch* b = s.find_batch(point, static_cast<int>(si));
    const optim::RunRecord* r = b && b->started ? best_record(s, point, static_cast<int>(si)) : nullptr;
    if (!r) continue;
    const bool better = out.solver < 0 || (r->feasible && !out.feasible) ||
                        (r->feasible == out.feasible && (r->feasible ? b->best_exact < out.exact : r->max_violation < out.record->max_violation));
    if (!better) continue;
    out.solver = static_cast<int>(si);
    out.feasible = r->feasible;
    out.exact = b->best_exact;
    out.record = r;
  }
  if (out.solver < 0) return out;
  const auto at = static_cast<std::size_t>(point);
  const std::vector<std::string> wanted = (at < s.problems.size() && s.problems[at] ? s.problems[at] : s.study->problem)->headline_quantities();
  const PointReport& d = s.batch_report(*s.find_batch(point, out.solver));
  for (const std::string& name : wanted)
    for (const NamedQuantity& q : d.via)
      if (q.name == name) out.headline.push_back(q);
  return out;
}

int best_point(const StudyState& s) {
  int best = -1;
  double lowest = 0.0;
  for (const SweepPoint& p : s.points) {
    const PointBest b = point_best(s, p.index);
    if (b.solver >= 0 && b.feasible && (best < 0 || b.exact < lowest)) {
      best = p.index;
      lowest = b.exact;
    }
  }
  return best;
}

void write_summary_json(const StudyState& s) {
  const Study& study = *s.study;
  const std::string unit = study.problem->objective_unit();
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : s.points) {
    nlohmann::json solvers = nlohmann::json::array();
    for (std::size_t si = 0; si < study.solvers.size(); ++si) {
      const int solver = static_cast<int>(si);
      const Batch* b = s.find_batch(p.index, solver);
      if (!b || !b->started) continue;
      const BatchCounts counts = batch_counts(s, p.index, solver);
      nlohmann::json entry = {{"label", study.solvers[si].label},
                              {"solver", study.solvers[si].name},
                              {"runs", counts.runs},
                              {"runs_converged", counts.converged},
                              {"runs_feasible", counts.feasible},
                              {"objective_evaluations_all_runs", counts.evaluations}};
      const optim::RunRecord* best = best_record(s, p.index, solver);
      if (best) {
        entry["best"] = {{"run_index", best->run_index},
                         {"status", std::string(optim::to_string(best->status))},
                         {"feasible", best->feasible},
                         {"objective", quantity(best->best_objective, unit)},
                         {"objective_exact", quantity(b->best_exact, unit)},
                         {"max_violation", number(best->max_violation)},
                         {"objective_evaluations", best->objective_evaluations},
                         {"gradient_evaluations", best->gradient_evaluations},
                         {"trajectory", b->trajectory}};
        nlohmann::json basins = nlohmann::json::array();
        for (const optim::Basin& basin : batch_basins(s, p.index, solver))
          basins.push_back({{"objective", quantity(basin.objective, unit)}, {"runs", basin.runs}});
        entry["basins"] = basins;  // best first: how many starts reached each value
        if (b->continuation)
          entry["smoothing_continuation"] = {{"rounds", b->continuation->rounds.size()},
                                             {"smoothed", number(b->continuation->smoothed)},
                                             {"exact", number(b->continuation->exact)},
                                             {"relative_gap", number(b->continuation->gap)},
                                             {"converged", b->continuation->converged}};
      } else {
        entry["best"] = nullptr;
      }
      solvers.push_back(entry);
    }
    nlohmann::json reference = nullptr;
    if (const ReferenceRun* r = reference_of(s, p.index))
      reference = {{"name", study.problem->reference_name()},
                   {"objective", quantity(r->objective, unit)},
                   {"objective_exact", quantity(r->exact_energy, unit)},
                   {"max_violation", number(r->max_violation)},
                   {"feasible", r->feasible}};
    const Agreement a = agreement_at(s, p.index);
    nlohmann::json agreement = {{"verdict", !a.ran ? "not run" : !a.applicable ? "n/a" : a.agree ? "yes" : "no"},
                                {"relative_gap", a.bests.size() >= 2 ? number(a.relative_gap) : nlohmann::json(nullptr)},
                                {"tolerance", study.agreement_tolerance},
                                {"without_feasible_result", a.missing}};
    const PointBest pb = point_best(s, p.index);
    nlohmann::json best_over_solvers = nullptr;
    if (pb.solver >= 0) {
      nlohmann::json headline = nlohmann::json::object();
      for (const NamedQuantity& q : pb.headline) headline[q.name] = quantity(q.value, q.unit);
      best_over_solvers = {{"solver", study.solvers[static_cast<std::size_t>(pb.solver)].label},
                           {"feasible", pb.feasible},
                           {"status", std::string(optim::to_string(pb.record->status))},
                           {"objective_exact", pb.feasible ? quantity(pb.exact, unit) : nlohmann::json(nullptr)},
                           {"headline", headline}};
    }
    points.push_back({{"sweep_point", p.index + 1},
                      {"label", p.label},
                      {"reference", reference},
                      {"solvers", solvers},
                      {"agreement", agreement},
                      {"best_over_solvers", best_over_solvers}});
  }
  nlohmann::json best_over_sweep = nullptr;
  if (const int bp = best_point(s); bp >= 0) {
    const PointBest pb = point_best(s, bp);
    best_over_sweep = {{"sweep_point", bp + 1},
                       {"label", s.points[static_cast<std::size_t>(bp)].label},
                       {"solver", study.solvers[static_cast<std::size_t>(pb.solver)].label},
                       {"objective_exact", quantity(pb.exact, unit)}};
  }
  nlohmann::json j = {{"study", study.name},
                      {"problem_type", study.problem_type},
                      {"objective", {{"name", metric_name(study.energy.metric)}, {"unit", unit}, {"smoothed", study.energy.smoothing.enabled}}},
                      {"interrupted", s.interrupted},
                      {"complete", s.complete},
                      {"runs_total", s.runs_total},
                      {"runs_finished", s.runs.size()},
                      {"sweep_points", points},
                      {"best_over_sweep", best_over_sweep}};
  write_file_atomically((s.out / "summary.json").string(), j.dump(1) + "\n");
}

}  // namespace landergait::problems::detail
