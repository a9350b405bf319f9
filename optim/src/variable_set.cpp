#include "landergait/optim/variable_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace landergait::optim {

namespace {
std::vector<std::string> index_names(int size) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) names.push_back(std::to_string(i));
  return names;
}
}  // namespace

VariableSet::VariableSet(std::string name, int size, Bounds bounds, double start)
    : VariableSet(std::move(name), index_names(size < 0 ? 0 : size),
                  std::vector<Bounds>(static_cast<std::size_t>(size < 0 ? 0 : size), bounds),
                  Eigen::VectorXd::Constant(size < 0 ? 0 : size, start)) {
  if (size <= 0) throw std::invalid_argument("variable set '" + name_ + "': size must be positive");
}

VariableSet::VariableSet(std::string name, std::vector<std::string> component_names,
                         std::vector<Bounds> bounds, Eigen::VectorXd start)
    : name_(std::move(name)),
      component_names_(std::move(component_names)),
      bounds_(std::move(bounds)),
      start_(std::move(start)) {
  validate();
}

VariableSet& VariableSet::set_start(Eigen::VectorXd start) {
  start_ = std::move(start);
  validate();
  return *this;
}

VariableSet& VariableSet::set_bounds(int component, Bounds bounds) {
  if (component < 0 || component >= size())
    throw std::out_of_range("variable set '" + name_ + "': component " + std::to_string(component) +
                            " out of range");
  bounds_[static_cast<std::size_t>(component)] = bounds;
  validate();
  return *this;
}

Eigen::VectorXd VariableSet::scales() const {
  if (scales_.size() == size()) return scales_;
  Eigen::VectorXd s(size());
  for (int i = 0; i < size(); ++i) {
    const Bounds& b = bounds_[static_cast<std::size_t>(i)];
    s[i] = b.is_finite() && b.upper > b.lower ? b.upper - b.lower : std::max(std::abs(start_[i]), 1.0);
  }
  return s;
}

VariableSet& VariableSet::set_scales(Eigen::VectorXd scales) {
  if (scales.size() != size())
    throw std::invalid_argument("variable set '" + name_ + "': " + std::to_string(scales.size()) + " scales for " +
                                std::to_string(size()) + " components");
  for (int i = 0; i < size(); ++i)
    if (!(scales[i] > 0.0) || !std::isfinite(scales[i]))
      throw std::invalid_argument("variable '" + name_ + "." + component_names_[static_cast<std::size_t>(i)] +
                                  "': scale must be positive and finite");
  scales_ = std::move(scales);
  return *this;
}

void VariableSet::validate() const {
  if (name_.empty()) throw std::invalid_argument("variable set needs a name");
  const auto n = bounds_.size();
  if (component_names_.size() != n || static_cast<std::size_t>(start_.size()) != n)
    throw std::invalid_argument("variable set '" + name_ +
                                "': names, bounds and start must have the same length");
  for (std::size_t i = 0; i < n; ++i) {
    const Bounds& b = bounds_[i];
    if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper)
      throw std::invalid_argument("variable '" + name_ + "." + component_names_[i] +
                                  "': lower bound exceeds upper bound (or is NaN)");
    if (!std::isfinite(start_[static_cast<Eigen::Index>(i)]))
      throw std::invalid_argument("variable '" + name_ + "." + component_names_[i] +
                                  "': start value is not finite");
  }
}

}  // namespace landergait::optim
