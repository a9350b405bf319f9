#pragma once
// A named block of constraint rows lower <= g(x) <= upper. Each set fills
// its own Jacobian block per variable set, addressed by name.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/bounds.hpp"
#include "landergait/optim/sparsity.hpp"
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

  // d g[rows] / d x[var_set] into block (rows.size() x size of var_set,
  // zeroed; rows ascending): what a screened NLP (screening, solver.hpp)
  // asks for. The default fills the whole block and keeps those rows;
  // override when a few rows cost less than all of them.
  virtual bool fill_jacobian_rows(const std::string& var_set, const VariableValues& x, const std::vector<int>& rows,
                                  Eigen::Ref<Eigen::MatrixXd> block) const;

  // Return false for variable sets this constraint ignores: the block stays
  // zero and is never differenced.
  virtual bool depends_on(const std::string& var_set) const;

  // Nonzero entries of the block d g / d x[var_set] (block-local indices),
  // asked once per solve for each set depends_on() accepts. nullopt (the
  // default): the whole block. Entries written outside the pattern are an
  // error (Problem throws std::logic_error naming the set), so a wrong
  // pattern never silently drops a derivative.
  virtual std::optional<SparsityPattern> jacobian_pattern(const std::string& var_set) const;

  // Nominal magnitude of each row in its own units (N, W, m, rad): the
  // solver sees g / scale. Empty (the default) means 1 for every row.
  const std::vector<double>& row_scales() const { return row_scales_; }

  // True for sampled path constraints (a limit at every sample): the solver
  // may keep only the rows near their bounds in the NLP (screening.hpp).
  virtual bool screenable() const { return false; }

 protected:
  // One positive, finite value per row; throws std::invalid_argument otherwise.
  void set_row_scales(std::vector<double> scales);

 private:
  std::string name_;
  std::vector<Bounds> bounds_;
  std::vector<std::string> row_names_;
  std::vector<double> row_scales_;
};

}  // namespace landergait::optim
