// The registry of study problem types. Built-in types are registered on
// first use, so a user's register_study_problem_type never races static
// initialisation.
#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "landergait/common/input_error.hpp"
#include "landergait/problems/study_problem.hpp"
#include "landergait/problems/swing_study_problem.hpp"
#include "gait_timing_study_problem.hpp"

namespace landergait::problems {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const StudyProblemType>> types;
};

/// The built-in types (one line each as they land).
void register_builtin(Registry& r) {
  const auto add = [&r](std::shared_ptr<const StudyProblemType> t) { r.types.emplace(t->name(), std::move(t)); };
  add(swing_study_problem_type());
  add(gait_timing_study_problem_type());
}

Registry& registry() {
  static Registry* r = [] {
    auto* made = new Registry;  // never destroyed: types may be looked up during static destruction
    register_builtin(*made);
    return made;
  }();
  return *r;
}

}  // namespace

void register_study_problem_type(std::shared_ptr<const StudyProblemType> type) {
  if (!type) throw std::invalid_argument("register_study_problem_type: null type");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const std::string name = type->name();
  if (!r.types.emplace(name, std::move(type)).second)
    throw std::invalid_argument("register_study_problem_type: the problem type '" + name + "' is already registered");
}

const StudyProblemType& study_problem_type(const std::string& name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.types.find(name);
  if (it != r.types.end()) return *it->second;
  std::string known;
  for (const auto& [n, t] : r.types) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown problem type '" + name + "' (known: " + (known.empty() ? std::string("none") : known) + ")");
}

std::vector<std::string> study_problem_types() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [n, t] : r.types) names.push_back(n);
  return names;
}

}  // namespace landergait::problems
