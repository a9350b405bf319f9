#include "landergait/optim/nlopt_solver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <stdexcept>

#include <nlopt.h>
#include <nlopt.hpp>

#include "json_number.hpp"
#include "nlopt_algorithms.hpp"
#include "record_finish.hpp"

namespace landergait::optim {

nlohmann::json to_json(const NloptOptions& o) {
  using detail::number_to_json;
  return {
      {"ftol_rel", number_to_json(o.ftol_rel)},
      {"ftol_abs", number_to_json(o.ftol_abs)},
      {"xtol_rel", number_to_json(o.xtol_rel)},
      {"xtol_abs", number_to_json(o.xtol_abs)},
      {"constraint_tolerance", number_to_json(o.constraint_tolerance)},
      {"population", o.population},
      {"initial_step", number_to_json(o.initial_step)},
      {"subsidiary_ftol_rel", number_to_json(o.subsidiary_ftol_rel)},
      {"subsidiary_xtol_rel", number_to_json(o.subsidiary_xtol_rel)},
      {"subsidiary_max_evaluations", o.subsidiary_max_evaluations},
  };
}

namespace {

using detail::NloptAlgorithmInfo;
using Chain = std::vector<const NloptAlgorithmInfo*>;

// One NLopt constraint value: sign * (g[row] - bound) (<= 0 or == 0).
struct Row {
  int row;
  double sign;
  double bound;
};

struct Context {
  EvaluationTracker* tracker = nullptr;
  nlopt::opt* top = nullptr;  // force_stop here also stops any subsidiary
  std::vector<Row> ineq, eq;
  Eigen::VectorXd x, grad;
  // The ineq and eq callbacks come separately at the same x: evaluate once.
  Eigen::VectorXd g_at, g, jac_at;
  Eigen::MatrixXd jac;
  bool g_valid = false, jac_valid = false;
};

struct Group {
  Context* context;
  const std::vector<Row>* rows;
};

void stop_after_exception(Context& c, const char* where) {
  try {
    throw;
  } catch (const std::exception& e) {
    c.tracker->fail(std::string("exception in NLopt ") + where + " callback: " + e.what());
  } catch (...) {
    c.tracker->fail(std::string("unknown exception in NLopt ") + where + " callback");
  }
  c.top->force_stop();
}

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  try {
    c.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    double f = 0.0;
    if (!c.tracker->objective(c.x, f) || (grad && !c.tracker->gradient(c.x, c.grad))) {
      c.top->force_stop();
      return HUGE_VAL;
    }
    if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = c.grad;
    return f;
  } catch (...) {  // the C solver must never see an exception
    stop_after_exception(c, "objective");
    return HUGE_VAL;
  }
}

void constraint_callback(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const Group& group = *static_cast<Group*>(data);
  Context& c = *group.context;
  const auto fail_rows = [&] {
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
    c.top->force_stop();
  };
  try {
    c.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (!c.g_valid || c.g_at != c.x) {
      c.g_valid = false;
      if (!c.tracker->constraints(c.x, c.g)) return fail_rows();
      c.g_at = c.x;
      c.g_valid = true;
    }
    const std::vector<Row>& rows = *group.rows;
    for (unsigned i = 0; i < m; ++i) result[i] = rows[i].sign * (c.g[rows[i].row] - rows[i].bound);
    if (grad) {
      if (!c.jac_valid || c.jac_at != c.x) {
        c.jac_valid = false;
        if (!c.tracker->jacobian(c.x, c.jac)) return fail_rows();
        c.jac_at = c.x;
        c.jac_valid = true;
      }
      for (unsigned i = 0; i < m; ++i)  // NLopt wants row-major m x n
        for (unsigned j = 0; j < n; ++j) grad[i * n + j] = rows[i].sign * c.jac(rows[i].row, j);
    }
  } catch (...) {
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
    stop_after_exception(c, "constraint");
  }
}

Status map_status(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return Status::Converged;
    case nlopt::MAXEVAL_REACHED: return Status::MaxEvaluations;
    case nlopt::MAXTIME_REACHED: return Status::MaxTime;
    case nlopt::ROUNDOFF_LIMITED: return Status::RoundoffLimited;
    case nlopt::FORCED_STOP: return Status::Stopped;
    case nlopt::INVALID_ARGS: return Status::InvalidInput;
    default:  // FAILURE, OUT_OF_MEMORY (and the NUM_* sentinels)
      return Status::Failed;
  }
}

// Splits each constraint row into NLopt rows: lower == upper -> one equality;
// otherwise one inequality per finite side (two-sided rows give two).
void split_rows(const Problem& p, std::vector<Row>& ineq, std::vector<Row>& eq) {
  const Eigen::VectorXd lo = p.constraint_lower_bounds(), up = p.constraint_upper_bounds();
  for (int r = 0; r < p.num_constraints(); ++r) {
    if (lo[r] == up[r] && std::isfinite(lo[r])) {
      eq.push_back({r, 1.0, lo[r]});
      continue;
    }
    if (std::isfinite(lo[r])) ineq.push_back({r, -1.0, lo[r]});
    if (std::isfinite(up[r])) ineq.push_back({r, 1.0, up[r]});
  }
}

nlopt::opt build(const Chain& chain, std::size_t i, unsigned n, const Problem& p, const NloptOptions& o,
                 const RunOptions& run) {
  const NloptAlgorithmInfo& a = *chain[i];
  nlopt::opt opt(a.algorithm, n);
  const Eigen::VectorXd lower = p.lower_bounds(), upper = p.upper_bounds();
  opt.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + n));
  opt.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + n));
  if (i == 0) {
    opt.set_ftol_rel(o.ftol_rel);
    opt.set_ftol_abs(o.ftol_abs);
    opt.set_xtol_rel(o.xtol_rel);
    opt.set_xtol_abs(o.xtol_abs);
    if (run.max_evaluations > 0) opt.set_maxeval(static_cast<int>(run.max_evaluations));
    if (run.max_wall_time > 0) opt.set_maxtime(run.max_wall_time);
  } else {
    opt.set_ftol_rel(o.subsidiary_ftol_rel);
    opt.set_xtol_rel(o.subsidiary_xtol_rel);
    if (a.global) {  // else one subproblem would eat the whole budget
      long cap = o.subsidiary_max_evaluations;
      if (cap <= 0) cap = std::max(100L, run.max_evaluations / 10);
      opt.set_maxeval(static_cast<int>(cap));
    }
  }
  if (a.population && o.population > 0) opt.set_population(o.population);
  if (!a.uses_gradient && !a.subsidiary && o.initial_step > 0) opt.set_initial_step(o.initial_step);
  if (i + 1 < chain.size()) opt.set_local_optimizer(build(chain, i + 1, n, p, o, run));
  return opt;
}

}  // namespace

RunRecord solve_nlopt(const Problem& problem, const std::string& algorithm, const NloptOptions& o,
                      const RunOptions& run) {
  Chain chain = detail::parse_nlopt_chain(algorithm);  // throws on a bad name: a configuration error

  EvaluationTracker tracker(problem, run);
  RunRecord r;
  r.solver = "nlopt:" + algorithm;
  r.options = {{"run", to_json(run)}, {"nlopt", to_json(o)}};

  Context c;
  c.tracker = &tracker;
  split_rows(problem, c.ineq, c.eq);
  const bool has_ineq = !c.ineq.empty(), has_eq = !c.eq.empty();

  // Route what the algorithm cannot take natively through an augmented Lagrangian.
  const NloptAlgorithmInfo& head = *chain.front();
  if (head.algorithm == nlopt::AUGLAG || head.algorithm == nlopt::AUGLAG_EQ) {
    r.constraint_handling = std::string(head.key);
    if (head.algorithm == nlopt::AUGLAG_EQ && has_ineq && !chain[1]->inequality)
      return detail::invalid_input_record(tracker, r,
                                          "auglag_eq passes inequality rows to its subsidiary, and " +
                                              std::string(chain[1]->key) + " cannot take them: use auglag(...)");
  } else if (!has_ineq && !has_eq) {
    r.constraint_handling = "none";
  } else if (has_ineq && !head.inequality) {
    chain.insert(chain.begin(), detail::find_nlopt_algorithm("auglag"));
    r.constraint_handling = "auglag";
  } else if (has_eq && !head.equality) {
    chain.insert(chain.begin(), detail::find_nlopt_algorithm("auglag_eq"));
    r.constraint_handling = "auglag_eq";
  } else {
    r.constraint_handling = "native";
  }
  r.algorithm = detail::describe_chain(chain);

  const int n = problem.num_variables();
  if (run.start && run.start->size() != n) return detail::invalid_input_record(tracker, r, "start point has the wrong size");

  bool any_global = false;
  for (const auto* a : chain) any_global = any_global || a->global;
  if (any_global) {
    const Eigen::VectorXd lo = problem.lower_bounds(), up = problem.upper_bounds();
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(lo[i]) || !std::isfinite(up[i]))
        return detail::invalid_input_record(
            tracker, r,
            r.solver + " needs finite bounds on every variable, but '" + problem.variable_name(i) + "' has " +
                (std::isfinite(lo[i]) ? "upper" : "lower") + " bound " + std::to_string(std::isfinite(lo[i]) ? up[i] : lo[i]));
    if (run.max_evaluations <= 0 && run.max_wall_time <= 0)
      return detail::invalid_input_record(tracker, r,
                                          r.solver + " is global and never converges by itself: set "
                                                     "RunOptions::max_evaluations or max_wall_time");
  }

  nlopt::result result = nlopt::FAILURE;
  std::string nlopt_error;
  try {
    nlopt::opt top = build(chain, 0, static_cast<unsigned>(n), problem, o, run);
    c.top = &top;
    top.set_min_objective(objective_callback, &c);
    Group ineq_group{&c, &c.ineq}, eq_group{&c, &c.eq};
    if (has_ineq)
      top.add_inequality_mconstraint(constraint_callback, &ineq_group,
                                     std::vector<double>(c.ineq.size(), o.constraint_tolerance));
    if (has_eq)
      top.add_equality_mconstraint(constraint_callback, &eq_group,
                                   std::vector<double>(c.eq.size(), o.constraint_tolerance));

    std::vector<double> x(tracker.start().data(), tracker.start().data() + n);
    double f = 0.0;
    // NLopt's RNG is thread-local in this build (see docs): seed it in the
    // thread that optimises, from the run's seed only. Its Mersenne twister
    // keeps 32 bits of the seed, so fold both halves in.
    nlopt::srand(static_cast<unsigned long>((run.seed ^ (run.seed >> 32)) & 0xffffffffULL));
    try {
      result = top.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      result = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      result = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::invalid_argument& e) {
      result = nlopt::INVALID_ARGS;
      nlopt_error = e.what();
    } catch (const std::bad_alloc&) {
      result = nlopt::OUT_OF_MEMORY;
      nlopt_error = "out of memory";
    } catch (const std::runtime_error& e) {
      result = nlopt::FAILURE;
      nlopt_error = e.what();
    }
  } catch (const std::exception& e) {  // building the optimiser failed
    result = nlopt::INVALID_ARGS;
    nlopt_error = e.what();
  }
  r.solver_status = nlopt_result_to_string(static_cast<nlopt_result>(result));
  detail::finish_record(tracker, map_status(result), r);
  if (r.message.empty()) r.message = nlopt_error.empty() ? "NLopt: " + r.solver_status : "NLopt: " + nlopt_error;
  return r;
}

}  // namespace landergait::optim
