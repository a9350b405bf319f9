#include "landergait/problems/smoothing_continuation.hpp"

#include <algorithm>
#include <cmath>

#include "landergait/common/format.hpp"

namespace landergait::problems {

namespace {

double relative_gap(double smoothed, double exact) { return std::abs(smoothed - exact) / std::max(std::abs(exact), 1e-300); }

Smoothing tightened(Smoothing s, double factor) {
  s.velocity *= factor;
  s.power *= factor;
  s.force *= factor;
  s.brake *= factor;
  return s;
}

}  // namespace

ContinuationSummary continue_smoothing(const StudyProblem& problem, const std::string& solver, const optim::SolverOptions& options,
                                       const Eigen::VectorXd& x, double smoothed, const ContinuationOptions& c) {
  ContinuationSummary out;
  ContinuationRound round;
  round.smoothing = problem.smoothing();
  round.smoothed = smoothed;
  round.exact = problem.exact_objective(x);
  round.gap = relative_gap(round.smoothed, round.exact);
  round.status = "-";
  out.rounds.push_back(round);
  out.x = x;
  ContinuationRound accepted = round;
  for (int k = 1; k <= c.max_rounds && accepted.gap > c.tolerance && accepted.smoothing.enabled; ++k) {
    const Smoothing next = tightened(accepted.smoothing, c.factor);
    const std::shared_ptr<const StudyProblem> tighter = problem.with_smoothing(next);
    if (!tighter) break;
    optim::SolverOptions o = options;
    o.run.start = out.x;
    const optim::RunRecord r = optim::solve(solver, *tighter->make_problem(), o);
    ContinuationRound now;
    now.smoothing = next;
    now.evaluations = r.objective_evaluations;
    now.status = std::string(optim::to_string(r.status));
    now.feasible = r.feasible;
    out.evaluations += r.objective_evaluations;
    if (!optim::has_point(r) || !r.feasible) {
      now.smoothed = r.best_objective;
      now.exact = now.gap = std::nan("");
      out.rounds.push_back(now);
      break;
    }
    const Eigen::VectorXd point = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
    now.smoothed = r.best_objective;
    now.exact = tighter->exact_objective(point);
    now.gap = relative_gap(now.smoothed, now.exact);
    out.rounds.push_back(now);
    out.x = point;
    accepted = now;
    if (o.run.stop && o.run.stop->load()) break;  // interrupted: keep what we have
  }
  out.smoothing = accepted.smoothing;
  out.smoothed = accepted.smoothed;
  out.exact = accepted.exact;
  out.gap = accepted.gap;
  out.converged = out.gap <= c.tolerance;
  if (!out.converged)
    out.warning = "smoothed objective " + format_number(out.smoothed, 6) + " and exact " + format_number(out.exact, 6) + " differ by " +
                  format_number(100.0 * out.gap, 3) + " % (more than " + format_number(100.0 * c.tolerance, 3) + " %) after " +
                  std::to_string(out.rounds.size() - 1) + " continuation round(s), smoothing velocity " +
                  format_number(accepted.smoothing.velocity, 3) + " m/s, power " + format_number(accepted.smoothing.power, 3) + " W, brake " +
                  format_number(accepted.smoothing.brake, 3) + " m/s";
  return out;
}

}  // namespace landergait::problems
