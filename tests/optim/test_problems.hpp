#pragma once
// Reference problems shared by the optim tests.

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "landergait/optim/optim.hpp"

namespace landergait::optim::testing {

// ---- HS071 (Hock & Schittkowski 71), the Ipopt tutorial problem ----------
// min x0 x3 (x0 + x1 + x2) + x2  s.t. x0 x1 x2 x3 >= 25, sum x_i^2 = 40, 1 <= x <= 5.
inline constexpr double kHs071Optimum = 17.0140173;

class Hs071Cost : public CostTerm {
 public:
  explicit Hs071Cost(bool exact) : CostTerm("hs071"), exact_(exact) {}
  double value(const VariableValues& v) const override {
    const auto x = v.at("x");
    return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
  bool fill_gradient_block(const std::string& set, const VariableValues& v,
                           Eigen::Ref<Eigen::VectorXd> g) const override {
    if (!exact_ || set != "x") return false;
    const auto x = v.at("x");
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
    return true;
  }

 private:
  bool exact_;
};

class Hs071Product : public ConstraintSet {
 public:
  explicit Hs071Product(bool exact) : ConstraintSet("product", {Bounds::at_least(25.0)}), exact_(exact) {}
  void evaluate(const VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    g[0] = x[0] * x[1] * x[2] * x[3];
  }
  bool fill_jacobian_block(const std::string& set, const VariableValues& v,
                           Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (!exact_ || set != "x") return false;
    const auto x = v.at("x");
    j(0, 0) = x[1] * x[2] * x[3];
    j(0, 1) = x[0] * x[2] * x[3];
    j(0, 2) = x[0] * x[1] * x[3];
    j(0, 3) = x[0] * x[1] * x[2];
    return true;
  }

 private:
  bool exact_;
};

class Hs071Sphere : public ConstraintSet {
 public:
  explicit Hs071Sphere(bool exact) : ConstraintSet("sphere", {Bounds::equal_to(40.0)}), exact_(exact) {}
  void evaluate(const VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = v.at("x").squaredNorm();
  }
  bool fill_jacobian_block(const std::string& set, const VariableValues& v,
                           Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (!exact_ || set != "x") return false;
    j.row(0) = 2.0 * v.at("x").transpose();
    return true;
  }

 private:
  bool exact_;
};

inline std::unique_ptr<Problem> make_hs071(bool exact = true) {
  auto p = std::make_unique<Problem>("hs071");
  Eigen::VectorXd start(4);
  start << 1, 5, 5, 1;
  p->add_variable_set(VariableSet("x", {"x0", "x1", "x2", "x3"}, std::vector<Bounds>(4, {1.0, 5.0}), start));
  p->add_cost_term(std::make_unique<Hs071Cost>(exact));
  p->add_constraint_set(std::make_unique<Hs071Product>(exact));
  p->add_constraint_set(std::make_unique<Hs071Sphere>(exact));
  return p;
}

// ---- Rosenbrock, optionally n-dimensional --------------------------------
class RosenbrockCost : public CostTerm {
 public:
  RosenbrockCost() : CostTerm("rosenbrock") {}
  double value(const VariableValues& v) const override {
    const auto x = v.at("x");
    double f = 0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
      f += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return f;
  }
  bool fill_gradient_block(const std::string&, const VariableValues& v,
                           Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
      const double r = x[i + 1] - x[i] * x[i];
      g[i] += -400 * x[i] * r - 2 * (1 - x[i]);
      g[i + 1] += 200 * r;
    }
    return true;
  }
};

inline std::unique_ptr<Problem> make_rosenbrock(Bounds bounds = {}, int n = 2) {
  auto p = std::make_unique<Problem>("rosenbrock");
  VariableSet x("x", n, bounds, 0.0);
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = (i % 2 == 0) ? -1.2 : 1.0;
  x.set_start(s);
  p->add_variable_set(x);
  p->add_cost_term(std::make_unique<RosenbrockCost>());
  return p;
}

// ---- Bracken-McCormick: one equality and one inequality ------------------
// min (x-2)^2 + (y-1)^2  s.t. x - 2y + 1 = 0,  x^2/4 + y^2 <= 1.
// Optimum (0.8228757, 0.9114378), f = 1.3934650. Start (0.5, 0.75) is feasible.
inline constexpr double kBrackenOptimum = 1.3934649806878;

class BrackenCost : public CostTerm {
 public:
  BrackenCost() : CostTerm("distance") {}
  double value(const VariableValues& v) const override {
    const auto p = v.at("p");
    return std::pow(p[0] - 2, 2) + std::pow(p[1] - 1, 2);
  }
  bool fill_gradient_block(const std::string&, const VariableValues& v,
                           Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto p = v.at("p");
    g << 2 * (p[0] - 2), 2 * (p[1] - 1);
    return true;
  }
};

class BrackenConstraints : public ConstraintSet {
 public:
  BrackenConstraints() : ConstraintSet("bracken", {Bounds::equal_to(0.0), Bounds::at_most(1.0)}, {"line", "ellipse"}) {}
  void evaluate(const VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto p = v.at("p");
    g << p[0] - 2 * p[1] + 1, p[0] * p[0] / 4 + p[1] * p[1];
  }
  bool fill_jacobian_block(const std::string&, const VariableValues& v,
                           Eigen::Ref<Eigen::MatrixXd> j) const override {
    const auto p = v.at("p");
    j << 1, -2, p[0] / 2, 2 * p[1];
    return true;
  }
};

inline std::unique_ptr<Problem> make_bracken(Bounds bounds = {}) {
  auto p = std::make_unique<Problem>("bracken");
  Eigen::VectorXd s(2);
  s << 0.5, 0.75;
  p->add_variable_set(VariableSet("p", {"x", "y"}, {bounds, bounds}, s));
  p->add_cost_term(std::make_unique<BrackenCost>());
  p->add_constraint_set(std::make_unique<BrackenConstraints>());
  return p;
}

// ---- Six-hump camel: bound-constrained, multimodal ------------------------
// Global minimum -1.0316284535 at (0.0898, -0.7126) and (-0.0898, 0.7126).
inline constexpr double kCamelOptimum = -1.0316284534898774;

class CamelCost : public CostTerm {
 public:
  CamelCost() : CostTerm("camel") {}
  double value(const VariableValues& v) const override {
    const auto p = v.at("p");
    const double x = p[0], y = p[1];
    return (4 - 2.1 * x * x + x * x * x * x / 3) * x * x + x * y + (-4 + 4 * y * y) * y * y;
  }
  bool fill_gradient_block(const std::string&, const VariableValues& v,
                           Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto p = v.at("p");
    const double x = p[0], y = p[1];
    g << 8 * x - 8.4 * x * x * x + 2 * std::pow(x, 5) + y, x - 8 * y + 16 * y * y * y;
    return true;
  }
};

inline std::unique_ptr<Problem> make_camel(Bounds bx = {-3, 3}, Bounds by = {-2, 2}) {
  auto p = std::make_unique<Problem>("camel");
  Eigen::VectorXd s(2);
  s << 1.5, 1.0;
  p->add_variable_set(VariableSet("p", {"x", "y"}, {bx, by}, s));
  p->add_cost_term(std::make_unique<CamelCost>());
  return p;
}

// ---- Wrappers that misbehave on purpose ----------------------------------

// Adds a cost of 0 that runs `hook(count)` on every evaluation of the objective.
template <class Hook>
class HookCost : public CostTerm {
 public:
  explicit HookCost(Hook hook) : CostTerm("hook"), hook_(std::move(hook)) {}
  double value(const VariableValues&) const override {
    hook_(++count_);
    return 0.0;
  }
  bool fill_gradient_block(const std::string&, const VariableValues&, Eigen::Ref<Eigen::VectorXd>) const override {
    return true;  // zero
  }

 private:
  Hook hook_;
  mutable long count_ = 0;  // per instance: each run owns its problem
};

template <class Hook>
std::unique_ptr<CostTerm> make_hook_cost(Hook hook) {
  return std::make_unique<HookCost<Hook>>(std::move(hook));
}

}  // namespace landergait::optim::testing
