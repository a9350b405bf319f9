#pragma once
// Read-only view of a flat x that components query by variable-set name,
// so no component ever handles global indices.

#include <string>

#include <Eigen/Core>

#include "landergait/optim/variable_layout.hpp"

namespace landergait::optim {

class VariableValues {
 public:
  VariableValues(const VariableLayout& layout, const Eigen::VectorXd& x) : layout_(&layout), x_(&x) {}

  // Values of one set; throws std::out_of_range for an unknown name.
  Eigen::VectorBlock<const Eigen::VectorXd> at(const std::string& set) const {
    const VariableSlice s = layout_->slice(set);
    return x_->segment(s.offset, s.size);
  }
  const Eigen::VectorXd& flat() const { return *x_; }
  const VariableLayout& layout() const { return *layout_; }

 private:
  const VariableLayout* layout_;
  const Eigen::VectorXd* x_;
};

}  // namespace landergait::optim
