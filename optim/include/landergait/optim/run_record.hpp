#pragma once
// What a run did: the same record for every backend, serialisable to JSON and CSV.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "landergait/optim/bounds.hpp"
#include "landergait/optim/status.hpp"

namespace landergait::optim {

struct HistoryPoint {
  long evaluation = 0;  // objective evaluations so far
  double best_feasible_objective = kInfinity;
  double wall_time_s = 0.0;  // since the run started (benchmarks: time to target)
};

struct RunRecord {
  std::string solver;               // name as requested, e.g. "nlopt:mlsl(slsqp)"
  std::string algorithm;            // what actually ran, e.g. "NLOPT_AUGLAG(NLOPT_LD_LBFGS)"
  std::string constraint_handling;  // "none", "native", "auglag", "auglag_eq", "ipopt"
  nlohmann::json options;           // run + backend options as used
  std::uint64_t seed = 0;
  int run_index = 0;

  Status status = Status::Failed;
  std::string solver_status;  // raw backend code, e.g. "Solve_Succeeded", "XTOL_REACHED"
  std::string message;        // exception text, input error, or explanation of the status

  bool feasible = false;                // best_x satisfies the feasibility tolerance
  double best_objective = kInfinity;    // objective at best_x
  double max_violation = kInfinity;     // at best_x
  std::vector<double> best_x;           // best feasible point, else least infeasible, else start

  long objective_evaluations = 0;
  long gradient_evaluations = 0;
  long constraint_evaluations = 0;
  long jacobian_evaluations = 0;
  double wall_time_s = 0.0;
  // CPU seconds of the thread that ran the solve (solver, evaluations,
  // screening rounds): with parallel jobs, the run's own share.
  double cpu_time_s = 0.0;

  // One point per improvement of the best feasible objective.
  std::vector<HistoryPoint> history;
};

// The best-run rule, written once (multi-start and studies use it): a run
// with a point beats one without; feasible beats infeasible; then the lower
// objective (feasible) or violation (infeasible); ties go to the lower run_index.
bool has_point(const RunRecord& record);
bool better_run(const RunRecord& a, const RunRecord& b);

// ADL hooks so `nlohmann::json j = record;` and `j.get<RunRecord>()` work.
// Non-finite doubles are written as the strings "inf", "-inf", "nan".
// A history point is [evaluation, best feasible objective, wall time].
void to_json(nlohmann::json& j, const RunRecord& record);
void from_json(const nlohmann::json& j, RunRecord& record);
nlohmann::json to_json(const RunRecord& record);

// CSV: one header line, one row per record (RFC 4180 quoting; best_x joined by ';').
std::string csv_header();
std::string csv_row(const RunRecord& record);
void write_csv(std::ostream& out, const std::vector<RunRecord>& records);

}  // namespace landergait::optim
