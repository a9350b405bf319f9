#include "landergait/optim/status.hpp"

#include <array>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace landergait::optim {

namespace {
constexpr std::array<std::pair<Status, std::string_view>, 11> kNames{{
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

}  // namespace landergait::optim
