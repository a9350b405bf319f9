#include "landergait/optim/evaluation_tracker.hpp"

#include <cmath>
#include <exception>

#include "landergait/optim/cpu_time.hpp"

namespace landergait::optim {

EvaluationTracker::EvaluationTracker(const Problem& problem, const RunOptions& options)
    : problem_(problem), options_(options), t0_(std::chrono::steady_clock::now()), cpu0_(thread_cpu_seconds()) {
  start_ = options.start ? *options.start : problem.start();
  if (start_.size() == problem.num_variables())
    start_ = start_.cwiseMax(problem.lower_bounds()).cwiseMin(problem.upper_bounds());
  best_x_ = start_;
}

bool EvaluationTracker::stop_requested() {
  if (reason_ != StopReason::None) return true;
  if (options_.stop && options_.stop->load(std::memory_order_relaxed)) {
    reason_ = StopReason::UserStop;
  } else if (options_.max_wall_time > 0.0) {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0_;
    if (elapsed.count() >= options_.max_wall_time) reason_ = StopReason::MaxTime;
  }
  return reason_ != StopReason::None;
}

bool EvaluationTracker::admit(bool is_objective) {
  if (stop_requested()) return false;
  // Refuse evaluation number max+1 instead of cutting off after max: every
  // evaluation that happened is accounted for and the count never exceeds the budget.
  if (is_objective && options_.max_evaluations > 0 && n_obj_ >= options_.max_evaluations) {
    reason_ = StopReason::MaxEvaluations;
    return false;
  }
  return true;
}

void EvaluationTracker::fail(const std::string& message) {
  if (reason_ == StopReason::Exception) return;  // keep the first cause
  reason_ = StopReason::Exception;
  failure_ = message;
}

namespace {
std::string describe_current_exception(const char* where) {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string("exception in ") + where + ": " + e.what();
  } catch (...) {
    return std::string("unknown exception in ") + where;
  }
}
}  // namespace

bool EvaluationTracker::objective(const Eigen::VectorXd& x, double& f) {
  if (!admit(true)) return false;
  try {
    ++n_obj_;
    f = problem_.objective(x);
    if (problem_.num_constraints() == 0) {
      consider(x, f, Eigen::VectorXd());
    } else if (g_pending_ && g_x_ == x) {
      consider(x, f, g_val_);
      g_pending_ = false;
    } else {
      f_x_ = x;
      f_val_ = f;
      f_pending_ = true;
    }
    return true;
  } catch (...) {
    fail(describe_current_exception("objective"));
    return false;
  }
}

bool EvaluationTracker::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
  if (!admit(false)) return false;
  try {
    ++n_grad_;
    grad = problem_.gradient(x);
    return true;
  } catch (...) {
    fail(describe_current_exception("gradient"));
    return false;
  }
}

bool EvaluationTracker::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  if (!admit(false)) return false;
  try {
    ++n_con_;
    g = problem_.constraints(x);
    if (f_pending_ && f_x_ == x) {
      consider(x, f_val_, g);
      f_pending_ = false;
    } else {
      g_x_ = x;
      g_val_ = g;
      g_pending_ = true;
    }
    return true;
  } catch (...) {
    fail(describe_current_exception("constraints"));
    return false;
  }
}

bool EvaluationTracker::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
  if (!admit(false)) return false;
  try {
    ++n_jac_;
    jac = problem_.jacobian(x);
    return true;
  } catch (...) {
    fail(describe_current_exception("jacobian"));
    return false;
  }
}

bool EvaluationTracker::jacobian_values(const Eigen::VectorXd& x, const JacobianStructure& structure,
                                        Eigen::VectorXd& values) {
  if (!admit(false)) return false;
  try {
    ++n_jac_;
    values.resize(structure.nonzeros());
    problem_.jacobian_values(x, structure, values);
    return true;
  } catch (...) {
    fail(describe_current_exception("jacobian"));
    return false;
  }
}

void EvaluationTracker::consider(const Eigen::VectorXd& x, double f, const Eigen::VectorXd& g) {
  if (std::isnan(f)) return;  // never a "best" point
  const double v = problem_.max_violation(x, g);
  const bool feasible = v <= options_.feasibility_tolerance;
  if (feasible) {
    if (!have_feasible_ || f < best_f_) {
      have_feasible_ = true;
      have_any_ = true;
      best_x_ = x;
      best_f_ = f;
      best_v_ = v;
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0_;
      history_.push_back({n_obj_, f, elapsed.count()});
    }
  } else if (!have_feasible_ && (!have_any_ || v < best_v_ || (v == best_v_ && f < best_f_))) {
    have_any_ = true;  // least-infeasible point, until a feasible one turns up
    best_x_ = x;
    best_f_ = f;
    best_v_ = v;
  }
}

void EvaluationTracker::fill(RunRecord& r) const {
  r.seed = options_.seed;
  r.run_index = options_.run_index;
  r.feasible = have_feasible_;
  r.best_x.assign(best_x_.data(), best_x_.data() + best_x_.size());
  r.best_objective = have_any_ ? best_f_ : kInfinity;
  r.max_violation = have_any_ ? best_v_ : kInfinity;
  r.objective_evaluations = n_obj_;
  r.gradient_evaluations = n_grad_;
  r.constraint_evaluations = n_con_;
  r.jacobian_evaluations = n_jac_;
  r.history = history_;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0_;
  r.wall_time_s = elapsed.count();
  r.cpu_time_s = thread_cpu_seconds() - cpu0_;
}

}  // namespace landergait::optim
