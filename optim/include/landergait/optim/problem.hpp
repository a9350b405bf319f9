#pragma once
// A nonlinear program assembled from named variable sets, constraint sets and
// cost terms (ifopt/TOWR style):
//   minimise sum_k cost_k(x)  s.t.  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper.
// Problem owns the flat layout; components only ever see sets by name.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/constraint_set.hpp"
#include "landergait/optim/cost_term.hpp"
#include "landergait/optim/finite_difference.hpp"
#include "landergait/optim/sparsity.hpp"
#include "landergait/optim/variable_layout.hpp"
#include "landergait/optim/variable_set.hpp"
#include "landergait/optim/variable_values.hpp"

namespace landergait::optim {

class Problem {
 public:
  explicit Problem(std::string name = "problem", FiniteDifferenceOptions fd = {});
  Problem(Problem&&) = default;
  Problem& operator=(Problem&&) = default;
  Problem(const Problem&) = delete;  // components are polymorphic: use a ProblemFactory
  Problem& operator=(const Problem&) = delete;
  ~Problem() = default;

  // Names must be unique within their kind; duplicates throw std::invalid_argument.
  Problem& add_variable_set(VariableSet set);
  Problem& add_constraint_set(std::unique_ptr<ConstraintSet> set);
  Problem& add_cost_term(std::unique_ptr<CostTerm> term);

  const std::string& name() const { return name_; }
  int num_variables() const { return layout_.total_size(); }
  int num_constraints() const { return num_rows_; }

  const VariableLayout& layout() const { return layout_; }
  const std::vector<VariableSet>& variable_sets() const { return variable_sets_; }
  const VariableSet& variable_set(const std::string& name) const;
  int variable_offset(const std::string& set) const { return layout_.slice(set).offset; }
  int constraint_offset(const std::string& set) const;
  int num_constraint_sets() const { return static_cast<int>(constraints_.size()); }
  int num_cost_terms() const { return static_cast<int>(costs_.size()); }
  const ConstraintSet& constraint_set(int k) const { return *constraints_.at(static_cast<std::size_t>(k)); }
  const CostTerm& cost_term(int k) const { return *costs_.at(static_cast<std::size_t>(k)); }

  // "set.component" for variable i, "set.row" for constraint row i.
  std::string variable_name(int index) const;
  std::string constraint_name(int row) const;

  Eigen::VectorXd start() const;
  Eigen::VectorXd lower_bounds() const;
  Eigen::VectorXd upper_bounds() const;
  Eigen::VectorXd constraint_lower_bounds() const;
  Eigen::VectorXd constraint_upper_bounds() const;

  VariableValues values(const Eigen::VectorXd& x) const { return VariableValues(layout_, x); }

  // Evaluation. All const and free of shared mutable state, so separate
  // Problem instances may be evaluated concurrently. x must have num_variables().
  double objective(const Eigen::VectorXd& x) const;
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const;
  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) const;  // dense, rows x variables

  // Sparse Jacobian: the triplets every set declares (jacobian_pattern, or
  // whole blocks), built once per solve; values are written in that order.
  JacobianStructure jacobian_structure() const;
  void jacobian_values(const Eigen::VectorXd& x, const JacobianStructure& structure,
                       Eigen::Ref<Eigen::VectorXd> values) const;

  // Scaling the solver applies (Ipopt user-scaling): x / variable_scales,
  // g / constraint_scales, f / objective_scale. Every reported number stays
  // in the problem's own units.
  Eigen::VectorXd variable_scales() const;
  Eigen::VectorXd constraint_scales() const;
  double objective_scale() const { return objective_scale_; }
  // Nominal objective magnitude (e.g. J); positive and finite.
  void set_objective_scale(double scale);

  // Largest violation of the variable bounds by x and of the row bounds by g.
  double max_violation(const Eigen::VectorXd& x, const Eigen::VectorXd& g) const;

  const FiniteDifferenceOptions& finite_difference_options() const { return fd_; }
  void set_finite_difference_options(const FiniteDifferenceOptions& fd) { fd_ = fd; }

  // One line per set/term: sizes and offsets. For logs and error messages.
  std::string summary() const;

 private:
  void check_size(const Eigen::VectorXd& x) const;
  // One value per variable / row, read from each component by `get`.
  template <class Get>
  Eigen::VectorXd per_variable(Get get) const;
  template <class Get>
  Eigen::VectorXd per_row(Get get) const;
  // Calls visit(set index, row0, col0, block) with every exact or differenced
  // block d g_k / d x_v the sets depend on.
  template <class Visit>
  void for_each_jacobian_block(const Eigen::VectorXd& x, Visit visit) const;

  std::string name_;
  FiniteDifferenceOptions fd_;
  VariableLayout layout_;
  std::vector<VariableSet> variable_sets_;
  std::vector<std::unique_ptr<ConstraintSet>> constraints_;
  std::vector<int> constraint_offsets_;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  int num_rows_ = 0;
  double objective_scale_ = 1.0;
};

// Builds a fresh, independent Problem. Runners call it once per run/worker so
// no two threads ever share an instance.
using ProblemFactory = std::function<std::unique_ptr<Problem>()>;

}  // namespace landergait::optim
