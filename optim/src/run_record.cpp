#include "landergait/optim/run_record.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "json_number.hpp"

namespace landergait::optim {

using detail::number_from_json;
using detail::number_to_json;

bool has_point(const RunRecord& r) {
  return !r.best_x.empty() && !std::isnan(r.best_objective) && std::isfinite(r.max_violation);
}

bool better_run(const RunRecord& a, const RunRecord& b) {
  if (has_point(a) != has_point(b)) return has_point(a);
  if (a.feasible != b.feasible) return a.feasible;
  const double ka = a.feasible ? a.best_objective : a.max_violation;
  const double kb = b.feasible ? b.best_objective : b.max_violation;
  return ka < kb || (ka == kb && a.run_index < b.run_index);
}

void to_json(nlohmann::json& j, const RunRecord& r) {
  nlohmann::json x = nlohmann::json::array();
  for (double v : r.best_x) x.push_back(number_to_json(v));
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : r.history) history.push_back({h.evaluation, number_to_json(h.best_feasible_objective), number_to_json(h.wall_time_s)});
  j = nlohmann::json{
      {"solver", r.solver},
      {"algorithm", r.algorithm},
      {"constraint_handling", r.constraint_handling},
      {"options", r.options},
      {"seed", r.seed},
      {"run_index", r.run_index},
      {"status", std::string(to_string(r.status))},
      {"solver_status", r.solver_status},
      {"message", r.message},
      {"feasible", r.feasible},
      {"best_objective", number_to_json(r.best_objective)},
      {"max_violation", number_to_json(r.max_violation)},
      {"best_x", x},
      {"objective_evaluations", r.objective_evaluations},
      {"gradient_evaluations", r.gradient_evaluations},
      {"constraint_evaluations", r.constraint_evaluations},
      {"jacobian_evaluations", r.jacobian_evaluations},
      {"wall_time_s", number_to_json(r.wall_time_s)},
      {"cpu_time_s", number_to_json(r.cpu_time_s)},
      {"history", history},
  };
}

void from_json(const nlohmann::json& j, RunRecord& r) {
  r.solver = j.at("solver").get<std::string>();
  r.algorithm = j.at("algorithm").get<std::string>();
  r.constraint_handling = j.at("constraint_handling").get<std::string>();
  r.options = j.at("options");
  r.seed = j.at("seed").get<std::uint64_t>();
  r.run_index = j.at("run_index").get<int>();
  r.status = status_from_string(j.at("status").get<std::string>());
  r.solver_status = j.at("solver_status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.feasible = j.at("feasible").get<bool>();
  r.best_objective = number_from_json(j.at("best_objective"));
  r.max_violation = number_from_json(j.at("max_violation"));
  r.best_x.clear();
  for (const auto& v : j.at("best_x")) r.best_x.push_back(number_from_json(v));
  r.objective_evaluations = j.at("objective_evaluations").get<long>();
  r.gradient_evaluations = j.at("gradient_evaluations").get<long>();
  r.constraint_evaluations = j.at("constraint_evaluations").get<long>();
  r.jacobian_evaluations = j.at("jacobian_evaluations").get<long>();
  r.wall_time_s = number_from_json(j.at("wall_time_s"));
  r.cpu_time_s = number_from_json(j.at("cpu_time_s"));
  r.history.clear();
  for (const auto& h : j.at("history"))
    r.history.push_back({h.at(0).get<long>(), number_from_json(h.at(1)), h.size() > 2 ? number_from_json(h.at(2)) : 0.0});
}

nlohmann::json to_json(const RunRecord& record) {
  nlohmann::json j;
  to_json(j, record);
  return j;
}

namespace {

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// %.17g round-trips a double; inf/nan spelled like the JSON strings.
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string csv_header() {
  return "solver,algorithm,constraint_handling,run_index,seed,status,solver_status,feasible,"
         "best_objective,max_violation,objective_evaluations,gradient_evaluations,"
         "constraint_evaluations,jacobian_evaluations,wall_time_s,cpu_time_s,message,best_x";
}

std::string csv_row(const RunRecord& r) {
  std::string x;
  for (std::size_t i = 0; i < r.best_x.size(); ++i) x += (i ? ";" : "") + number(r.best_x[i]);
  std::ostringstream out;
  out << quote(r.solver) << ',' << quote(r.algorithm) << ',' << quote(r.constraint_handling) << ','
      << r.run_index << ',' << r.seed << ',' << to_string(r.status) << ',' << quote(r.solver_status) << ','
      << (r.feasible ? "true" : "false") << ',' << number(r.best_objective) << ','
      << number(r.max_violation) << ',' << r.objective_evaluations << ',' << r.gradient_evaluations << ','
      << r.constraint_evaluations << ',' << r.jacobian_evaluations << ',' << number(r.wall_time_s) << ','
      << number(r.cpu_time_s) << ','
      << quote(r.message) << ',' << quote(x);
  return out.str();
}

void write_csv(std::ostream& out, const std::vector<RunRecord>& records) {
  out << csv_header() << '\n';
  for (const auto& r : records) out << csv_row(r) << '\n';
}

}  // namespace landergait::optim
