#pragma once
// A named block of decision variables: per-component names, bounds and start.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "landergait/optim/bounds.hpp"

namespace landergait::optim {

class VariableSet {
 public:
  // `size` components named "0", "1", ... sharing one bound and start value.
  VariableSet(std::string name, int size, Bounds bounds = {}, double start = 0.0);
  // Fully specified set; all vectors must have the same length.
  VariableSet(std::string name, std::vector<std::string> component_names,
              std::vector<Bounds> bounds, Eigen::VectorXd start);

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(bounds_.size()); }
  const std::vector<std::string>& component_names() const { return component_names_; }
  const std::vector<Bounds>& bounds() const { return bounds_; }
  const Eigen::VectorXd& start() const { return start_; }

  VariableSet& set_start(Eigen::VectorXd start);
  VariableSet& set_bounds(int component, Bounds bounds);

  // Typical magnitude of each component in its own units (s, m, ...): the
  // solver sees x / scale. Default: the bound range where both bounds are
  // finite, else max(|start|, 1). set_scales overrides it (positive, finite).
  Eigen::VectorXd scales() const;
  VariableSet& set_scales(Eigen::VectorXd scales);

 private:
  void validate() const;

  std::string name_;
  std::vector<std::string> component_names_;
  std::vector<Bounds> bounds_;
  Eigen::VectorXd start_;
  Eigen::VectorXd scales_;  // empty: the default rule above
};

}  // namespace landergait::optim
