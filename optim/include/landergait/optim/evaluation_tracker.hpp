#pragma once
// Sits between a solver backend and the Problem: counts evaluations, enforces
// the budgets and the stop flag, catches exceptions from user code, and keeps
// the best feasible point seen so the run's record never loses it.

#include <chrono>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/problem.hpp"
#include "landergait/optim/run_options.hpp"
#include "landergait/optim/run_record.hpp"

namespace landergait::optim {

enum class StopReason { None, MaxEvaluations, MaxTime, UserStop, Exception };

class EvaluationTracker {
 public:
  EvaluationTracker(const Problem& problem, const RunOptions& options);

  // Each returns false, without evaluating, once the run must stop (budget,
  // time, stop flag, earlier exception), and false when the Problem throws:
  // the exception is caught here and recorded. Never throws.
  bool objective(const Eigen::VectorXd& x, double& f);
  bool gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad);
  bool constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g);
  bool jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac);
  // Sparse form, in the order of `structure` (Problem::jacobian_structure()).
  bool jacobian_values(const Eigen::VectorXd& x, const JacobianStructure& structure, Eigen::VectorXd& values);

  // Polls wall time and the stop flag; true once any stop reason is set.
  bool stop_requested();
  StopReason stop_reason() const { return reason_; }
  const std::string& failure_message() const { return failure_; }
  // Records an exception caught in a backend callback outside the tracker.
  void fail(const std::string& message);

  // Start point clipped into the variable bounds (solvers reject outside starts).
  const Eigen::VectorXd& start() const { return start_; }
  const Problem& problem() const { return problem_; }
  const RunOptions& options() const { return options_; }

  bool has_feasible() const { return have_feasible_; }
  // Fills best point, counts, history, wall and CPU time.
  void fill(RunRecord& record) const;

 private:
  bool admit(bool is_objective);
  void consider(const Eigen::VectorXd& x, double f, const Eigen::VectorXd& g);

  const Problem& problem_;
  RunOptions options_;
  Eigen::VectorXd start_;
  std::chrono::steady_clock::time_point t0_;
  double cpu0_;
  StopReason reason_ = StopReason::None;
  std::string failure_;

  long n_obj_ = 0, n_grad_ = 0, n_con_ = 0, n_jac_ = 0;

  // f and g may arrive in separate callbacks; pair them up by x.
  Eigen::VectorXd f_x_, g_x_, g_val_;
  double f_val_ = 0.0;
  bool f_pending_ = false, g_pending_ = false;

  bool have_feasible_ = false, have_any_ = false;
  Eigen::VectorXd best_x_;
  double best_f_ = kInfinity, best_v_ = kInfinity;
  std::vector<HistoryPoint> history_;
};

}  // namespace landergait::optim
