#include "landergait/optim/constraint_set.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace landergait::optim {

ConstraintSet::ConstraintSet(std::string name, std::vector<Bounds> row_bounds,
                             std::vector<std::string> row_names)
    : name_(std::move(name)), bounds_(std::move(row_bounds)), row_names_(std::move(row_names)) {
  if (name_.empty()) throw std::invalid_argument("constraint set needs a name");
  if (row_names_.empty())
    for (std::size_t i = 0; i < bounds_.size(); ++i) row_names_.push_back(std::to_string(i));
  if (row_names_.size() != bounds_.size())
    throw std::invalid_argument("constraint set '" + name_ + "': row names and bounds differ in length");
  for (std::size_t i = 0; i < bounds_.size(); ++i)
    if (std::isnan(bounds_[i].lower) || std::isnan(bounds_[i].upper) || bounds_[i].lower > bounds_[i].upper)
      throw std::invalid_argument("constraint '" + name_ + "." + row_names_[i] +
                                  "': lower bound exceeds upper bound (or is NaN)");
}

bool ConstraintSet::fill_jacobian_block(const std::string&, const VariableValues&,
                                        Eigen::Ref<Eigen::MatrixXd>) const {
  return false;
}

bool ConstraintSet::fill_jacobian_rows(const std::string& var_set, const VariableValues& x, const std::vector<int>& rows,
                                       Eigen::Ref<Eigen::MatrixXd> block) const {
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(this->rows(), block.cols());
  if (!fill_jacobian_block(var_set, x, all)) return false;
  for (std::size_t i = 0; i < rows.size(); ++i) block.row(static_cast<Eigen::Index>(i)) = all.row(rows[i]);
  return true;
}

bool ConstraintSet::depends_on(const std::string&) const { return true; }

std::optional<SparsityPattern> ConstraintSet::jacobian_pattern(const std::string&) const { return std::nullopt; }

void ConstraintSet::set_row_scales(std::vector<double> scales) {
  if (scales.size() != bounds_.size())
    throw std::invalid_argument("constraint set '" + name_ + "': " + std::to_string(scales.size()) +
                                " row scales for " + std::to_string(bounds_.size()) + " rows");
  for (std::size_t i = 0; i < scales.size(); ++i)
    if (!(scales[i] > 0.0) || !std::isfinite(scales[i]))
      throw std::invalid_argument("constraint '" + name_ + "." + row_names_[i] + "': scale must be positive and finite");
  row_scales_ = std::move(scales);
}

}  // namespace landergait::optim
