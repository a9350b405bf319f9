#pragma once
// A named block of constraint rows lower <= g(x) <= upper. Each set fills
// its own Jacobian block per variable set, addressed by name.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/bounds.hpp"
#include "landergait/optim/variable_values.hpp"

namespace landergait::optim {

class ConstraintSet {
 public:
  // One Bounds per row; row names default to "0", "1", ...
  ConstraintSet(std::string name, std::vector<Bounds> row_bounds,
                std::vector<std::string> row_names = {});
  virtual ~ConstraintSet() = default;

  const std::string& name() const { return name_; }
  int rows() const { return static_cast<int>(bounds_.size()); }
  const std::vector<Bounds>& bounds() const { return bounds_; }
  const std::vector<std::string>& row_names() const { return row_names_; }

  // Writes this set's rows() values into g (pre-sized, zeroed).
  // Must be safe to call concurrently on separate copies (no shared mutable state).
  virtual void evaluate(const VariableValues& x, Eigen::Ref<Eigen::VectorXd> g) const = 0;

  // d g / d x[var_set] into block (rows() x size of var_set, zeroed).
  // Return true when filled exactly; false lets Problem use central differences.
  virtual bool fill_jacobian_block(const std::string& var_set, const VariableValues& x,
                                   Eigen::Ref<Eigen::MatrixXd> block) const;

  // Return false for variable sets this constraint ignores: the block stays
  // zero and is never differenced.
  virtual bool depends_on(const std::string& var_set) const;

 private:
  std::string name_;
  std::vector<Bounds> bounds_;
  std::vector<std::string> row_names_;
};

}  // namespace landergait::optim
