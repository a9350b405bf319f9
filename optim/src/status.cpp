#include "landergait/optim/status.hpp"

#include <array>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace landergait::optim {

namespace {
constexpr std::array<std::pair<Status, std::string_view>, 12> kNames{{
    {Status::Converged, "Converged"},
    {Status::AcceptableConverged, "AcceptableConverged"},
    {Status::MaxEvaluations, "MaxEvaluations"},
    {Status::MaxIterations, "MaxIterations"},
    {Status::MaxTime, "MaxTime"},
    {Status::Infeasible, "Infeasible"},
    {Status::Diverged, "Diverged"},
    {Status::RoundoffLimited, "RoundoffLimited"},
    {Status::Stopped, "Stopped"},
    {Status::Failed, "Failed"},
    {Status::FeasibleUnconverged, "FeasibleUnconverged"},
    {Status::InvalidInput, "InvalidInput"},
}};
}  // namespace

std::string_view to_string(Status status) {
  for (const auto& [s, name] : kNames)
    if (s == status) return name;
  return "Unknown";
}

Status status_from_string(std::string_view text) {
  for (const auto& [s, name] : kNames)
    if (name == text) return s;
  throw std::invalid_argument("unknown status '" + std::string(text) + "'");
}

std::ostream& operator<<(std::ostream& out, Status status) { return out << to_string(status); }

bool is_converged(Status status) {
  return status == Status::Converged || status == Status::AcceptableConverged;
}

Status settle_status(Status backend, bool feasible) {
  if (is_converged(backend) && !feasible) return Status::Infeasible;
  // A failed solve that still holds a feasible point is neither a
  // convergence nor an infeasible problem.
  const bool gave_up = backend == Status::Infeasible || backend == Status::Failed || backend == Status::Diverged;
  if (gave_up && feasible) return Status::FeasibleUnconverged;
  return backend;
}

}  // namespace landergait::optim
