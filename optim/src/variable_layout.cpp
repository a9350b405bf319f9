#include "landergait/optim/variable_layout.hpp"

#include <stdexcept>

namespace landergait::optim {

VariableSlice VariableLayout::add(const std::string& name, int size) {
  if (contains(name)) throw std::invalid_argument("duplicate variable set '" + name + "'");
  const VariableSlice s{total_, size};
  index_.emplace(name, s);
  names_.push_back(name);
  total_ += size;
  return s;
}

VariableSlice VariableLayout::slice(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::out_of_range("unknown variable set '" + name + "'");
  return it->second;
}

}  // namespace landergait::optim
