#include "landergait/optim/problem.hpp"

#include <algorithm>
#include <optional>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace landergait::optim {

Problem::Problem(std::string name, FiniteDifferenceOptions fd) : name_(std::move(name)), fd_(fd) {}

Problem& Problem::add_variable_set(VariableSet set) {
  layout_.add(set.name(), set.size());  // throws on duplicate before we mutate anything else
  variable_sets_.push_back(std::move(set));
  return *this;
}

Problem& Problem::add_constraint_set(std::unique_ptr<ConstraintSet> set) {
  if (!set) throw std::invalid_argument("null constraint set");
  for (const auto& c : constraints_)
    if (c->name() == set->name()) throw std::invalid_argument("duplicate constraint set '" + set->name() + "'");
  constraint_offsets_.push_back(num_rows_);
  num_rows_ += set->rows();
  constraints_.push_back(std::move(set));
  return *this;
}

Problem& Problem::add_cost_term(std::unique_ptr<CostTerm> term) {
  if (!term) throw std::invalid_argument("null cost term");
  for (const auto& c : costs_)
    if (c->name() == term->name()) throw std::invalid_argument("duplicate cost term '" + term->name() + "'");
  costs_.push_back(std::move(term));
  return *this;
}

const VariableSet& Problem::variable_set(const std::string& name) const {
  for (const auto& v : variable_sets_)
    if (v.name() == name) return v;
  throw std::out_of_range("unknown variable set '" + name + "'");
}

int Problem::constraint_offset(const std::string& set) const {
  for (std::size_t k = 0; k < constraints_.size(); ++k)
    if (constraints_[k]->name() == set) return constraint_offsets_[k];
  throw std::out_of_range("unknown constraint set '" + set + "'");
}

std::string Problem::variable_name(int index) const {
  if (index < 0 || index >= num_variables()) throw std::out_of_range("variable index out of range");
  for (const auto& v : variable_sets_) {
    const int off = layout_.slice(v.name()).offset;
    if (index < off + v.size()) return v.name() + "." + v.component_names()[static_cast<std::size_t>(index - off)];
  }
  throw std::logic_error("inconsistent variable layout");
}

std::string Problem::constraint_name(int row) const {
  if (row < 0 || row >= num_rows_) throw std::out_of_range("constraint row out of range");
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const int off = constraint_offsets_[k];
    if (row < off + constraints_[k]->rows())
      return constraints_[k]->name() + "." + constraints_[k]->row_names()[static_cast<std::size_t>(row - off)];
  }
  throw std::logic_error("inconsistent constraint layout");
}

Eigen::VectorXd Problem::start() const {
  Eigen::VectorXd x(num_variables());
  for (const auto& v : variable_sets_) x.segment(layout_.slice(v.name()).offset, v.size()) = v.start();
  return x;
}

template <class Get>
Eigen::VectorXd Problem::per_variable(Get get) const {
  Eigen::VectorXd out(num_variables());
  for (const auto& v : variable_sets_) {
    const int off = layout_.slice(v.name()).offset;
    for (int i = 0; i < v.size(); ++i) out[off + i] = get(v, i);
  }
  return out;
}

template <class Get>
Eigen::VectorXd Problem::per_row(Get get) const {
  Eigen::VectorXd out(num_rows_);
  for (std::size_t k = 0; k < constraints_.size(); ++k)
    for (int r = 0; r < constraints_[k]->rows(); ++r) out[constraint_offsets_[k] + r] = get(*constraints_[k], r);
  return out;
}

namespace {
const Bounds& bound_of(const VariableSet& v, int i) { return v.bounds()[static_cast<std::size_t>(i)]; }
const Bounds& bound_of(const ConstraintSet& c, int r) { return c.bounds()[static_cast<std::size_t>(r)]; }
}  // namespace

Eigen::VectorXd Problem::lower_bounds() const {
  return per_variable([](const VariableSet& v, int i) { return bound_of(v, i).lower; });
}
Eigen::VectorXd Problem::upper_bounds() const {
  return per_variable([](const VariableSet& v, int i) { return bound_of(v, i).upper; });
}
Eigen::VectorXd Problem::constraint_lower_bounds() const {
  return per_row([](const ConstraintSet& c, int r) { return bound_of(c, r).lower; });
}
Eigen::VectorXd Problem::constraint_upper_bounds() const {
  return per_row([](const ConstraintSet& c, int r) { return bound_of(c, r).upper; });
}

Eigen::VectorXd Problem::variable_scales() const {
  Eigen::VectorXd out(num_variables());
  for (const auto& v : variable_sets_) out.segment(layout_.slice(v.name()).offset, v.size()) = v.scales();
  return out;
}

Eigen::VectorXd Problem::constraint_scales() const {
  return per_row([](const ConstraintSet& c, int r) {
    return c.row_scales().empty() ? 1.0 : c.row_scales()[static_cast<std::size_t>(r)];
  });
}

void Problem::set_objective_scale(double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("problem '" + name_ + "': objective scale must be positive and finite");
  objective_scale_ = scale;
}

void Problem::check_size(const Eigen::VectorXd& x) const {
  if (x.size() != num_variables())
    throw std::invalid_argument("problem '" + name_ + "': x has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(num_variables()));
}

double Problem::objective(const Eigen::VectorXd& x) const {
  check_size(x);
  const VariableValues values(layout_, x);
  double f = 0.0;
  for (const auto& c : costs_) f += c->value(values);
  return f;
}

Eigen::VectorXd Problem::gradient(const Eigen::VectorXd& x) const {
  check_size(x);
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(num_variables());
  const VariableValues values(layout_, x);
  Eigen::VectorXd lower, upper;  // only built if some block needs differencing
  Eigen::VectorXd block;
  for (const auto& term : costs_) {
    for (const auto& v : variable_sets_) {
      if (!term->depends_on(v.name())) continue;
      const VariableSlice s = layout_.slice(v.name());
      block = Eigen::VectorXd::Zero(s.size);
      if (!term->fill_gradient_block(v.name(), values, block)) {
        if (lower.size() == 0) {
          lower = lower_bounds();
          upper = upper_bounds();
        }
        const CostTerm& t = *term;
        const VariableLayout& layout = layout_;
        const VectorFunction f = [&t, &layout](const Eigen::VectorXd& xp, Eigen::Ref<Eigen::VectorXd> out) {
          out[0] = t.value(VariableValues(layout, xp));
        };
        Eigen::MatrixXd jac(1, s.size);
        finite_difference_jacobian(f, x, s.offset, lower, upper, fd_, jac);
        block = jac.row(0).transpose();
      }
      grad.segment(s.offset, s.size) += block;
    }
  }
  return grad;
}

Eigen::VectorXd Problem::constraints(const Eigen::VectorXd& x) const {
  check_size(x);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(num_rows_);
  const VariableValues values(layout_, x);
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const int rows = constraints_[k]->rows();
    constraints_[k]->evaluate(values, g.segment(constraint_offsets_[k], rows));
  }
  return g;
}

template <class Visit>
void Problem::for_each_jacobian_block(const Eigen::VectorXd& x, Visit visit) const {
  check_size(x);
  const VariableValues values(layout_, x);
  Eigen::VectorXd lower, upper;  // only built if some block needs differencing
  Eigen::MatrixXd block;
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const ConstraintSet& c = *constraints_[k];
    for (const auto& v : variable_sets_) {
      if (!c.depends_on(v.name())) continue;
      const VariableSlice s = layout_.slice(v.name());
      block.setZero(c.rows(), s.size);
      if (!c.fill_jacobian_block(v.name(), values, block)) {
        block.setZero();  // discard anything a declining component wrote
        if (lower.size() == 0) {
          lower = lower_bounds();
          upper = upper_bounds();
        }
        const VariableLayout& layout = layout_;
        const VectorFunction f = [&c, &layout](const Eigen::VectorXd& xp, Eigen::Ref<Eigen::VectorXd> out) {
          c.evaluate(VariableValues(layout, xp), out);
        };
        finite_difference_jacobian(f, x, s.offset, lower, upper, fd_, block);
      }
      visit(k, v.name(), constraint_offsets_[k], s.offset, block);
    }
  }
}

Eigen::MatrixXd Problem::jacobian(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(num_rows_, num_variables());
  for_each_jacobian_block(x, [&](std::size_t, const std::string&, int row0, int col0, const Eigen::MatrixXd& block) {
    jac.block(row0, col0, block.rows(), block.cols()) = block;
  });
  return jac;
}

JacobianStructure Problem::jacobian_structure() const {
  JacobianStructure s;
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const ConstraintSet& c = *constraints_[k];
    for (const auto& v : variable_sets_) {
      if (!c.depends_on(v.name())) continue;
      const VariableSlice slice = layout_.slice(v.name());
      const int row0 = constraint_offsets_[k];
      const std::optional<SparsityPattern> pattern = c.jacobian_pattern(v.name());
      if (!pattern) {
        for (int r = 0; r < c.rows(); ++r)
          for (int j = 0; j < slice.size; ++j) {
            s.rows.push_back(row0 + r);
            s.cols.push_back(slice.offset + j);
          }
        continue;
      }
      for (const JacobianEntry& e : *pattern) {
        if (e.row < 0 || e.row >= c.rows() || e.col < 0 || e.col >= slice.size)
          throw std::logic_error("constraint set '" + c.name() + "': pattern entry (" + std::to_string(e.row) + ", " +
                                 std::to_string(e.col) + ") lies outside its block of '" + v.name() + "'");
        s.rows.push_back(row0 + e.row);
        s.cols.push_back(slice.offset + e.col);
      }
    }
  }
  return s;
}

void Problem::jacobian_values(const Eigen::VectorXd& x, const JacobianStructure& structure,
                              Eigen::Ref<Eigen::VectorXd> values) const {
  if (values.size() != structure.nonzeros())
    throw std::invalid_argument("problem '" + name_ + "': Jacobian values need " +
                                std::to_string(structure.nonzeros()) + " entries");
  // The structure lists each block's entries contiguously, in the order the
  // blocks are visited: walk it alongside, then check nothing fell outside.
  int k = 0;
  Eigen::MatrixXd left;
  for_each_jacobian_block(x, [&](std::size_t set, const std::string& var_set, int row0, int col0,
                                 const Eigen::MatrixXd& block) {
    left = block;
    while (k < structure.nonzeros() && structure.rows[k] >= row0 && structure.rows[k] < row0 + block.rows() &&
           structure.cols[k] >= col0 && structure.cols[k] < col0 + block.cols()) {
      const int r = structure.rows[k] - row0, c = structure.cols[k] - col0;
      values[k++] = block(r, c);
      left(r, c) = 0.0;
    }
    Eigen::Index r, c;
    if (left.size() > 0 && left.cwiseAbs().maxCoeff(&r, &c) > 0.0)
      throw std::logic_error("constraint set '" + constraints_[set]->name() + "' has a nonzero d(row " +
                             std::to_string(r) + ")/d(" + var_set + "." + std::to_string(c) +
                             ") outside its declared Jacobian pattern");
  });
  if (k != structure.nonzeros())
    throw std::logic_error("problem '" + name_ + "': Jacobian structure does not match the problem");
}

double Problem::max_violation(const Eigen::VectorXd& x, const Eigen::VectorXd& g) const {
  double v = 0.0;
  const Eigen::VectorXd lx = lower_bounds(), ux = upper_bounds();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (std::isnan(x[i])) return kInfinity;
    v = std::max({v, lx[i] - x[i], x[i] - ux[i]});
  }
  const Eigen::VectorXd lg = constraint_lower_bounds(), ug = constraint_upper_bounds();
  for (Eigen::Index r = 0; r < g.size(); ++r) {
    if (std::isnan(g[r])) return kInfinity;
    v = std::max({v, lg[r] - g[r], g[r] - ug[r]});
  }
  return v;
}

std::string Problem::summary() const {
  std::ostringstream out;
  out << "problem '" << name_ << "': " << num_variables() << " variables, " << num_rows_
      << " constraint rows, " << costs_.size() << " cost terms\n";
  for (const auto& v : variable_sets_)
    out << "  variables   " << v.name() << " [" << layout_.slice(v.name()).offset << ", +" << v.size() << ")\n";
  for (std::size_t k = 0; k < constraints_.size(); ++k)
    out << "  constraints " << constraints_[k]->name() << " [" << constraint_offsets_[k] << ", +"
        << constraints_[k]->rows() << ")\n";
  for (const auto& c : costs_) out << "  cost        " << c->name() << "\n";
  return out.str();
}

}  // namespace landergait::optim
