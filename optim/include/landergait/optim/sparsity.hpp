#pragma once
// Nonzero structure of the constraint Jacobian. Each constraint set declares
// the entries of its own block per variable set (block-local indices); the
// Problem turns them into global triplets for sparse solvers (Ipopt) and a
// dense matrix for the others (NLopt).

#include <vector>

namespace landergait::optim {

struct JacobianEntry {
  int row = 0;  // within the constraint set
  int col = 0;  // within the variable set
};
using SparsityPattern = std::vector<JacobianEntry>;

// Global triplets in a fixed order: values are always written in this order.
struct JacobianStructure {
  std::vector<int> rows, cols;
  int nonzeros() const { return static_cast<int>(rows.size()); }
};

}  // namespace landergait::optim
