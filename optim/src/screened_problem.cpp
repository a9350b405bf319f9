#include "screened_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "landergait/optim/cpu_time.hpp"
#include "landergait/optim/warm_start.hpp"

namespace landergait::optim::detail {

namespace {

template <class T>
std::vector<T> pick(const std::vector<T>& all, const std::vector<int>& rows) {
  std::vector<T> out;
  out.reserve(rows.size());
  for (int r : rows) out.push_back(all[static_cast<std::size_t>(r)]);
  return out;
}

// The rows `rows` of another set, by reference (the full problem outlives the view).
class RowSubset : public ConstraintSet {
 public:
  RowSubset(const ConstraintSet& full, std::vector<int> rows)
      : ConstraintSet(full.name(), pick(full.bounds(), rows), pick(full.row_names(), rows)),
        full_(full), rows_(std::move(rows)) {
    if (!full.row_scales().empty()) set_row_scales(pick(full.row_scales(), rows_));
  }
  void evaluate(const VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    Eigen::VectorXd all = Eigen::VectorXd::Zero(full_.rows());
    full_.evaluate(x, all);
    for (std::size_t i = 0; i < rows_.size(); ++i) g[static_cast<Eigen::Index>(i)] = all[rows_[i]];
  }
  bool fill_jacobian_block(const std::string& var_set, const VariableValues& x,
                           Eigen::Ref<Eigen::MatrixXd> block) const override {
    return full_.fill_jacobian_rows(var_set, x, rows_, block);
  }
  bool depends_on(const std::string& var_set) const override { return full_.depends_on(var_set); }
  std::optional<SparsityPattern> jacobian_pattern(const std::string& var_set) const override {
    const std::optional<SparsityPattern> all = full_.jacobian_pattern(var_set);
    if (!all) return std::nullopt;
    std::vector<int> index(static_cast<std::size_t>(full_.rows()), -1);
    for (std::size_t i = 0; i < rows_.size(); ++i) index[static_cast<std::size_t>(rows_[i])] = static_cast<int>(i);
    SparsityPattern kept;
    for (const JacobianEntry& e : *all)
      if (index[static_cast<std::size_t>(e.row)] >= 0) kept.push_back({index[static_cast<std::size_t>(e.row)], e.col});
    return kept;
  }

 private:
  const ConstraintSet& full_;
  std::vector<int> rows_;
};

class CostView : public CostTerm {
 public:
  explicit CostView(const CostTerm& full) : CostTerm(full.name()), full_(full) {}
  double value(const VariableValues& x) const override { return full_.value(x); }
  bool fill_gradient_block(const std::string& var_set, const VariableValues& x,
                           Eigen::Ref<Eigen::VectorXd> grad) const override {
    return full_.fill_gradient_block(var_set, x, grad);
  }
  bool depends_on(const std::string& var_set) const override { return full_.depends_on(var_set); }

 private:
  const CostTerm& full_;
};

// rows[k]: the rows of set k in the NLP (every row of a set that is not screenable).
Problem view(const Problem& full, const std::vector<std::vector<int>>& rows) {
  Problem p(full.name(), full.finite_difference_options());
  for (const auto& v : full.variable_sets()) p.add_variable_set(v);
  for (int k = 0; k < full.num_constraint_sets(); ++k)
    p.add_constraint_set(std::make_unique<RowSubset>(full.constraint_set(k), rows[static_cast<std::size_t>(k)]));
  for (int k = 0; k < full.num_cost_terms(); ++k) p.add_cost_term(std::make_unique<CostView>(full.cost_term(k)));
  p.set_objective_scale(full.objective_scale());
  return p;
}

// Adds to rows[k] every row of a screenable set that is violated or near its
// bound at g; returns how many violated rows were missing.
int screen(const Problem& full, const Eigen::VectorXd& g, double near, double tolerance,
           std::vector<std::vector<int>>& rows) {
  const Eigen::VectorXd lo = full.constraint_lower_bounds(), up = full.constraint_upper_bounds();
  const Eigen::VectorXd scale = full.constraint_scales();
  int missing = 0;
  for (int k = 0; k < full.num_constraint_sets(); ++k) {
    const ConstraintSet& c = full.constraint_set(k);
    if (!c.screenable()) continue;
    const int row0 = full.constraint_offset(c.name());
    std::set<int> keep(rows[static_cast<std::size_t>(k)].begin(), rows[static_cast<std::size_t>(k)].end());
    for (int r = 0; r < c.rows(); ++r) {
      const int i = row0 + r;
      const double distance = std::isnan(g[i]) ? -kInfinity : std::min(g[i] - lo[i], up[i] - g[i]);
      if (distance < near * scale[i] && keep.insert(r).second && distance < -tolerance) ++missing;
    }
    rows[static_cast<std::size_t>(k)].assign(keep.begin(), keep.end());
  }
  return missing;
}

bool ends_the_run(Status s) {
  return s == Status::Stopped || s == Status::MaxEvaluations || s == Status::MaxTime || s == Status::Failed ||
         s == Status::InvalidInput;
}

}  // namespace

bool has_screenable_rows(const Problem& problem) {
  for (int k = 0; k < problem.num_constraint_sets(); ++k)
    if (problem.constraint_set(k).screenable() && problem.constraint_set(k).rows() > 0) return true;
  return false;
}

RunRecord solve_screened(const Problem& full, const SolverOptions& options, const DirectSolve& solve) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_seconds();
  const RunOptions& run = options.run;
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(full.num_constraint_sets()));
  for (int k = 0; k < full.num_constraint_sets(); ++k)
    if (!full.constraint_set(k).screenable())
      for (int r = 0; r < full.constraint_set(k).rows(); ++r) rows[static_cast<std::size_t>(k)].push_back(r);

  Eigen::VectorXd x = run.start ? *run.start : full.start();
  if (x.size() == full.num_variables()) {
    x = x.cwiseMax(full.lower_bounds()).cwiseMin(full.upper_bounds());
    screen(full, full.constraints(x), options.screening.near, run.feasibility_tolerance, rows);
  }

  // One state for every round; a caller's own (if any) is continued.
  std::shared_ptr<WarmStart> warm = run.warm_start;
  if (!warm && options.screening.warm_start) warm = std::make_shared<WarmStart>();

  RunRecord total;
  long used = 0;
  std::vector<int> sizes;
  for (int round = 1;; ++round) {
    SolverOptions o = options;
    o.run.start = x;
    o.run.warm_start = warm;
    if (run.max_evaluations > 0) o.run.max_evaluations = std::max(1L, run.max_evaluations - used);
    if (run.max_wall_time > 0.0) {
      const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - t0;
      o.run.max_wall_time = std::max(1e-3, run.max_wall_time - spent.count());
    }
    const double round_start = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Problem nlp = view(full, rows);
    sizes.push_back(nlp.num_constraints());
    RunRecord r = solve(nlp, o);
    for (HistoryPoint h : r.history) total.history.push_back({h.evaluation + used, h.best_feasible_objective, h.wall_time_s + round_start});
    used += r.objective_evaluations;
    total.gradient_evaluations += r.gradient_evaluations;
    total.constraint_evaluations += r.constraint_evaluations;
    total.jacobian_evaluations += r.jacobian_evaluations;
    const std::vector<HistoryPoint> history = total.history;
    const long grads = total.gradient_evaluations, cons = total.constraint_evaluations, jacs = total.jacobian_evaluations;
    total = std::move(r);
    total.history = history;
    total.objective_evaluations = used;
    total.gradient_evaluations = grads;
    total.constraint_evaluations = cons;
    total.jacobian_evaluations = jacs;
    if (total.best_x.size() != static_cast<std::size_t>(full.num_variables())) break;
    x = Eigen::Map<const Eigen::VectorXd>(total.best_x.data(), full.num_variables());
    const Eigen::VectorXd g = full.constraints(x);
    // Every row, screened or not, judges the reported point.
    total.max_violation = full.max_violation(x, g);
    total.feasible = total.max_violation <= run.feasibility_tolerance;
    const int missing = screen(full, g, options.screening.near, run.feasibility_tolerance, rows);
    if (missing == 0 || ends_the_run(total.status) || round >= options.screening.max_rounds) {
      if (missing > 0) {
        // Name the worst row, so the user sees which limit fails and where.
        const Eigen::VectorXd lo = full.constraint_lower_bounds(), up = full.constraint_upper_bounds();
        Eigen::Index worst = 0;
        (lo - g).cwiseMax(g - up).maxCoeff(&worst);
        char buf[96];
        std::snprintf(buf, sizeof buf, " (violation %.3g)", total.max_violation);
        total.message += "; after " + std::to_string(round) + " screening rounds row " +
                         full.constraint_name(static_cast<int>(worst)) + " still fails" + buf;
      }
      if (is_converged(total.status) && !total.feasible) total.status = Status::Infeasible;
      break;
    }
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0;
  total.wall_time_s = elapsed.count();
  total.cpu_time_s = thread_cpu_seconds() - cpu0;
  // The budgets as asked, not the last round's remainder (which depends on timing).
  if (total.options.contains("run")) {
    total.options["run"]["max_evaluations"] = run.max_evaluations;
    total.options["run"]["max_wall_time"] = run.max_wall_time;
  }
  total.options["screening"] = {{"rounds", static_cast<int>(sizes.size())}, {"rows", sizes}, {"of", full.num_constraints()},
                                {"near", options.screening.near}};
  return total;
}

}  // namespace landergait::optim::detail
