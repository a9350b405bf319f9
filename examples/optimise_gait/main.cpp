// The gait timing problem from C++: the reference lander's crawl on the
// Moon, its phase durations and body shifts (optionally every leg's via
// points) optimised for the least electrical energy per metre with Ipopt
// and NLopt's SLSQP, against the baseline gait (equal phases, the gait
// file's shifts). Prints the variables, which of them lie on a bound, the
// energy split, and for a failed solve the most violated requirement; with
// --bound-scan also the split with each duration at its bounds (and the
// step length, with --step-length-bounds, at its bounds and around its
// optimum), and with --point all of it at a given point instead of a solve
// (docs/gait-timing.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"
#include "landergait/optim/solver.hpp"
#include "landergait/problems/gait_timing_problem.hpp"

int main(int argc, char** argv) {
  using namespace landergait;
  CLI::App app("Optimise the crawl gait's timing of the reference lander");
  std::string gait_file = std::string(LANDERGAIT_DATA_DIR) + "/gaits/crawl.yaml";
  std::vector<std::string> solvers{"ipopt", "nlopt:slsqp"};
  problems::GaitTimingOptions o;
  o.samples_per_phase = 20;
  app.add_option("--gait", gait_file, "gait file");
  app.add_option("--solvers", solvers, "solvers");
  app.add_option("--samples", o.samples_per_phase, "samples per phase");
  app.add_option("--max-cycle-time", o.max_cycle_time, "s, 0: none");
  app.add_option("--baseline-duration", o.baseline_phase_duration, "s, every phase of the baseline");
  app.add_option("--clearance", o.clearance, "m, swing foot above the ground at mid-swing");
  int print_level = 0, max_iter = 3000;
  app.add_option("--print-level", print_level, "Ipopt's print level");
  app.add_option("--max-iter", max_iter, "Ipopt's iteration limit");
  bool all_orders = false;
  app.add_flag("--all-orders", all_orders, "solve every distinct crawl order (first solver) and print the table");
  app.add_flag("--via", o.optimise_via_points, "optimise every leg's via points too");
  bool bound_scan = false;
  app.add_flag("--bound-scan", bound_scan, "after each solve, the energy split with each duration moved to its bounds (the others at the optimum)");
  app.add_option("--shift-duration-min", o.shift_duration_min, "s, lower bound of every shift duration");
  std::vector<double> point;
  app.add_option("--point", point, "evaluate this point (the variables in order, e.g. a study's best_x) instead of solving")->delimiter(',');
  app.add_option("--shift-forward-range", o.shift_forward_range, "m, half-width of the forward shift bounds");
  std::vector<double> step_bounds;
  app.add_option("--step-length-bounds", step_bounds, "m, MIN,MAX: the step length a variable too")->delimiter(',')->expected(2);
  CLI11_PARSE(app, argc, argv);
  if (!step_bounds.empty()) {
    o.optimise_step_length = true;
    o.step_length_min = step_bounds[0];
    o.step_length_max = step_bounds[1];
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress line by line, also into a file
  try {
    const LanderModel lander = default_lander();
    if (all_orders) {
      // Every crawl order distinct up to the cycle's rotation, each from its own baseline.
      const GaitSpec gait = load_gait(gait_file, lander);
      std::printf("%-24s %14s %14s %-14s\n", "order", "baseline J/m", "optimum J/m", "status");
      for (const auto& order : problems::distinct_crawl_orders(gait.steps[0].leg)) {
        std::string name;
        for (const LegNumber l : order) name += (name.empty() ? "" : ",") + lander.legs[static_cast<std::size_t>(l.index())].name;
        try {
          const auto setup = std::make_shared<const problems::GaitTimingSetup>(lander, problems::with_leg_order(gait, lander, order), o);
          const auto problem = problems::make_gait_timing_problem(setup);
          optim::SolverOptions so;
          so.ipopt.max_iter = max_iter;
          const optim::RunRecord r = optim::solve(solvers.front(), *problem, so);
          const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
          const auto exact = [&](const Eigen::VectorXd& at) {
            return GaitCycleEvaluator(setup->lander(), setup->decode(at)).evaluate().energy_of(o.energy.metric).total / setup->distance(at);
          };
          std::printf("%-24s %14.2f %14.2f %s%s\n", name.c_str(), exact(setup->baseline()), exact(x), std::string(to_string(r.status)).c_str(),
                      r.feasible ? "" : " (infeasible)");
        } catch (const InputError& e) {
          std::printf("%-24s %s\n", name.c_str(), e.what());
        }
      }
      return 0;
    }
    const GaitSpec gait = load_gait(gait_file, lander);
    o = problems::with_scaled_smoothing(problems::GaitTimingSetup(lander, gait, o));  // the study's default widths
    const auto setup = std::make_shared<const problems::GaitTimingSetup>(lander, gait, o);
    const auto problem = problems::make_gait_timing_problem(setup);
    const Eigen::VectorXd x0 = setup->baseline();
    const auto report = [&](const char* name, const Eigen::VectorXd& x) {
      const GaitCycleResult r = GaitCycleEvaluator(setup->lander(), setup->decode(x)).evaluate();
      const problems::GaitEnergySplit s = problems::gait_energy_split(r, setup->lander(), o.energy.metric);
      std::printf("%-22s %9.2f J/m  cycle %7.2f s  %8.2f J = holding %8.2f + friction %7.2f + motion %7.2f; min stability %.4f m\n", name,
                  s.total / r.distance, r.duration, s.total, s.holding, s.friction, s.motion, r.min_stability_margin);
    };
    std::printf("%d variables, %d rows (%s)\n", problem->num_variables(), problem->num_constraints(), problem->summary().c_str());
    report("baseline", x0);
    const problems::GaitViolation v0 = problems::most_violated(*setup, x0);
    if (v0.any) std::printf("  the baseline violates: %s\n", v0.what.c_str());
    const auto lo = problem->lower_bounds(), hi = problem->upper_bounds();
    const auto show = [&](const std::string& name, const Eigen::VectorXd& x) {
      report(name.c_str(), x);
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double span = hi(i) - lo(i);
        const char* at = x(i) - lo(i) < 1e-4 * span ? "  (at lower bound)" : hi(i) - x(i) < 1e-4 * span ? "  (at upper bound)" : "";
        std::printf("  %-28s %10.5f %s%s\n", setup->variable_name(static_cast<int>(i)).c_str(), x(i), setup->variable_unit(static_cast<int>(i)).c_str(), at);
      }
      const problems::GaitViolation v = problems::most_violated(*setup, x);
      if (v.any) std::printf("  most violated: %s\n", v.what.c_str());
      // Why the optimum is interior: what each duration's bounds cost, split by term.
      if (bound_scan)
        for (Eigen::Index i = 0; i < 8; ++i)  // the shift and swing durations come first
          for (const double at : {lo(i), hi(i)}) {
            Eigen::VectorXd moved = x;
            moved(i) = at;
            char moved_name[64];
            std::snprintf(moved_name, sizeof moved_name, "%s=%g", setup->variable_name(static_cast<int>(i)).c_str(), at);
            report(moved_name, moved);
            const problems::GaitViolation mv = problems::most_violated(*setup, moved);
            if (mv.any && mv.scaled > 1e-6) std::printf("    violates: %s\n", mv.what.c_str());  // not the solver's round-off
          }
      // The step length at its bounds and around the optimum (the closing shift takes the change).
      const int L = setup->step_length_variable();
      if (bound_scan && L >= 0)
        for (const double at : {lo(L), 0.5 * x(L), 0.75 * x(L), 0.9 * x(L), 1.1 * x(L), 1.25 * x(L), 1.5 * x(L), hi(L)}) {
          if (at < lo(L) || at > hi(L)) continue;
          Eigen::VectorXd moved = x;
          moved(L) = at;
          char moved_name[64];
          std::snprintf(moved_name, sizeof moved_name, "step_length=%.4g", at);
          try {
            report(moved_name, moved);
            const problems::GaitViolation mv = problems::most_violated(*setup, moved);
            if (mv.any && mv.scaled > 1e-6) std::printf("    violates: %s\n", mv.what.c_str());
          } catch (const InputError& e) {  // a step the legs cannot make
            std::printf("%-22s %s\n", moved_name, e.what());
          }
        }
    };
    if (!point.empty()) {  // a point from elsewhere (a study's best point), no solve
      if (static_cast<int>(point.size()) != problem->num_variables())
        throw InputError("--point: " + std::to_string(point.size()) + " values for " + std::to_string(problem->num_variables()) + " variables");
      show("point", Eigen::Map<const Eigen::VectorXd>(point.data(), static_cast<Eigen::Index>(point.size())));
      return 0;
    }
    for (const std::string& solver : solvers) {
      optim::SolverOptions so;
      so.ipopt.print_level = print_level;
      so.ipopt.max_iter = max_iter;
      const optim::RunRecord r = optim::solve(solver, *problem, so);
      const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), static_cast<Eigen::Index>(r.best_x.size()));
      std::printf("%s: %s (%s), %.6g %s, feasible %d, %ld f / %ld grad evaluations, %.1f s\n", solver.c_str(), std::string(to_string(r.status)).c_str(),
                  r.solver_status.c_str(), r.best_objective, setup->objective_unit().c_str(), r.feasible, r.objective_evaluations, r.gradient_evaluations,
                  r.wall_time_s);
      show(solver, x);
    }
  } catch (const std::exception& e) {  // bad input, an unknown solver name
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
