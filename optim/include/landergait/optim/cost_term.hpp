#pragma once
// A named scalar cost term; the objective is the sum of all terms. Each term
// fills its own gradient block per variable set, addressed by name.

#include <string>

#include <Eigen/Core>

#include "landergait/optim/variable_values.hpp"

namespace landergait::optim {

class CostTerm {
 public:
  explicit CostTerm(std::string name);
  virtual ~CostTerm() = default;

  const std::string& name() const { return name_; }

  // Must be safe to call concurrently on separate copies (no shared mutable state).
  virtual double value(const VariableValues& x) const = 0;

  // d value / d x[var_set] into grad (size of var_set, zeroed).
  // Return true when filled exactly; false lets Problem use central differences.
  virtual bool fill_gradient_block(const std::string& var_set, const VariableValues& x,
                                   Eigen::Ref<Eigen::VectorXd> grad) const;

  // Return false for variable sets this term ignores (gradient block stays zero).
  virtual bool depends_on(const std::string& var_set) const;

 private:
  std::string name_;
};

}  // namespace landergait::optim
