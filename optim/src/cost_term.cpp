#include "landergait/optim/cost_term.hpp"

#include <stdexcept>
#include <utility>

namespace landergait::optim {

CostTerm::CostTerm(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw std::invalid_argument("cost term needs a name");
}

bool CostTerm::fill_gradient_block(const std::string&, const VariableValues&,
                                   Eigen::Ref<Eigen::VectorXd>) const {
  return false;
}

bool CostTerm::depends_on(const std::string&) const { return true; }

}  // namespace landergait::optim
