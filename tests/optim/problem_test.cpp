// Problem assembly: layout by name, bounds, Jacobian blocks, finite differences.

#include <gtest/gtest.h>

#include <random>

#include "test_problems.hpp"

namespace lo = landergait::optim;
using lo::Bounds;
using lo::VariableValues;

namespace {

// c1 (2 rows) depends on a and b; exact block for a only, b left to differences.
//   c1_0 = a0 * b2 + 3 a1,  c1_1 = a0^2 + b0 b1
class C1 : public lo::ConstraintSet {
 public:
  explicit C1(int* evaluations) : ConstraintSet("c1", {Bounds::at_most(1.0), Bounds::between(-1.0, 2.0)}), evals_(evaluations) {}
  void evaluate(const VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    ++*evals_;
    const auto a = v.at("a");
    const auto b = v.at("b");
    g << a[0] * b[2] + 3 * a[1], a[0] * a[0] + b[0] * b[1];
  }
  bool fill_jacobian_block(const std::string& set, const VariableValues& v,
                           Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (set != "a") return false;
    j << v.at("b")[2], 3, 2 * v.at("a")[0], 0;
    return true;
  }

 private:
  int* evals_;
};

// c2 (1 row) = b0 + 2 b1 + 3 b2, depends on b only, exact.
class C2 : public lo::ConstraintSet {
 public:
  C2() : ConstraintSet("c2", {Bounds::equal_to(0.0)}) {}
  void evaluate(const VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto b = v.at("b");
    g[0] = b[0] + 2 * b[1] + 3 * b[2];
  }
  bool fill_jacobian_block(const std::string& set, const VariableValues&, Eigen::Ref<Eigen::MatrixXd> j) const override {
    if (set != "b") throw std::logic_error("c2 asked for a block it does not depend on");
    j << 1, 2, 3;
    return true;
  }
  bool depends_on(const std::string& set) const override { return set == "b"; }
};

// cost = a0 * b1^2 (no exact gradient at all)
class Cost : public lo::CostTerm {
 public:
  Cost() : CostTerm("cost") {}
  double value(const VariableValues& v) const override { return v.at("a")[0] * v.at("b")[1] * v.at("b")[1]; }
};

std::unique_ptr<lo::Problem> two_by_two(int* c1_evals) {
  auto p = std::make_unique<lo::Problem>("blocks");
  // Constraint sets first: components only resolve names at evaluation time.
  p->add_constraint_set(std::make_unique<C1>(c1_evals));
  p->add_constraint_set(std::make_unique<C2>());
  p->add_variable_set(lo::VariableSet("a", 2, Bounds::between(-10, 10), 0.5));
  p->add_variable_set(lo::VariableSet("b", {"u", "v", "w"}, std::vector<Bounds>(3), Eigen::Vector3d(1, 2, 3)));
  p->add_cost_term(std::make_unique<Cost>());
  return p;
}

}  // namespace

TEST(Problem, LayoutNamesAndBounds) {
  int evals = 0;
  auto p = two_by_two(&evals);
  EXPECT_EQ(p->num_variables(), 5);
  EXPECT_EQ(p->num_constraints(), 3);
  EXPECT_EQ(p->variable_offset("a"), 0);
  EXPECT_EQ(p->variable_offset("b"), 2);
  EXPECT_EQ(p->constraint_offset("c1"), 0);
  EXPECT_EQ(p->constraint_offset("c2"), 2);
  EXPECT_EQ(p->variable_name(1), "a.1");
  EXPECT_EQ(p->variable_name(4), "b.w");
  EXPECT_EQ(p->constraint_name(2), "c2.0");
  EXPECT_EQ(p->start(), (Eigen::VectorXd(5) << 0.5, 0.5, 1, 2, 3).finished());
  EXPECT_EQ(p->lower_bounds()[0], -10);
  EXPECT_EQ(p->upper_bounds()[4], lo::kInfinity);
  EXPECT_EQ(p->constraint_lower_bounds(), Eigen::Vector3d(-lo::kInfinity, -1, 0));
  EXPECT_EQ(p->constraint_upper_bounds(), Eigen::Vector3d(1, 2, 0));
  EXPECT_THROW(p->add_variable_set(lo::VariableSet("a", 1)), std::invalid_argument);
  EXPECT_THROW(p->add_constraint_set(std::make_unique<C2>()), std::invalid_argument);
  EXPECT_THROW(p->variable_offset("nope"), std::out_of_range);
  EXPECT_THROW(p->objective(Eigen::VectorXd::Zero(4)), std::invalid_argument);
}

TEST(Problem, JacobianBlocksAssembledByName) {
  int evals = 0;
  auto p = two_by_two(&evals);
  Eigen::VectorXd x(5);
  x << 0.7, -1.3, 2.0, -0.5, 1.5;  // a = (0.7, -1.3), b = (2, -0.5, 1.5)
  const Eigen::Vector3d g = p->constraints(x);
  EXPECT_NEAR(g[0], 0.7 * 1.5 - 3 * 1.3, 1e-15);
  EXPECT_NEAR(g[1], 0.49 - 1.0, 1e-15);
  EXPECT_NEAR(g[2], 2 - 1 + 4.5, 1e-15);

  evals = 0;
  const Eigen::MatrixXd j = p->jacobian(x);
  Eigen::MatrixXd expected(3, 5);
  expected << 1.5, 3, 0, 0, 0.7,  //
      1.4, 0, -0.5, 2.0, 0,       //
      0, 0, 1, 2, 3;
  // a-block of c1 and all of c2 are exact; the b-block of c1 is differenced
  // (bilinear in b, so central differences are exact up to round-off).
  EXPECT_EQ(j.block(0, 0, 2, 2), expected.block(0, 0, 2, 2));
  EXPECT_EQ(j.row(2), expected.row(2));
  EXPECT_TRUE(j.block(0, 2, 2, 3).isApprox(expected.block(0, 2, 2, 3), 1e-9)) << j;
  EXPECT_EQ(evals, 2 * 3) << "only c1's b-block (3 columns, central) should be differenced";
}

TEST(Problem, ObjectiveGradientByFiniteDifferences) {
  int evals = 0;
  auto p = two_by_two(&evals);
  Eigen::VectorXd x(5);
  x << 0.7, -1.3, 2.0, -0.5, 1.5;
  EXPECT_DOUBLE_EQ(p->objective(x), 0.7 * 0.25);
  const Eigen::VectorXd grad = p->gradient(x);
  Eigen::VectorXd expected(5);
  expected << 0.25, 0, 0, 2 * 0.7 * -0.5, 0;
  EXPECT_LT((grad - expected).lpNorm<Eigen::Infinity>(), 1e-9) << grad.transpose();
}

TEST(FiniteDifferences, StepRule) {
  const lo::FiniteDifferenceOptions fd;
  EXPECT_NEAR(lo::finite_difference_step(0.0, fd), fd.relative_step, 1e-20);
  EXPECT_NEAR(lo::finite_difference_step(0.5, fd), fd.relative_step, 1e-16);  // floor at minimum_scale
  EXPECT_NEAR(lo::finite_difference_step(-1000.0, fd), 1000 * fd.relative_step, 1e-12);
  const double x = 3.3, h = lo::finite_difference_step(x, fd);
  EXPECT_EQ((x + h) - x, h) << "step must be exactly representable";
}

TEST(FiniteDifferences, MatchExactOnHs071) {
  auto exact = lo::testing::make_hs071(true);
  auto fd = lo::testing::make_hs071(false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(4);
    for (int i = 0; i < 4; ++i) x[i] = u(rng);
    const Eigen::VectorXd ge = exact->gradient(x), gf = fd->gradient(x);
    const Eigen::MatrixXd je = exact->jacobian(x), jf = fd->jacobian(x);
    // Central differences with h ~ 6e-6 |x|: truncation ~h^2 f''' and
    // round-off ~eps |f| / h, both far below 1e-7 relative for values ~1e2.
    EXPECT_LT((ge - gf).lpNorm<Eigen::Infinity>(), 1e-7 * (1 + ge.lpNorm<Eigen::Infinity>()));
    EXPECT_LT((je - jf).lpNorm<Eigen::Infinity>(), 1e-7 * (1 + je.lpNorm<Eigen::Infinity>()));
  }
  // On the bounds the differences go one-sided (first order): still close.
  Eigen::VectorXd corner(4);
  corner << 1, 5, 5, 1;
  EXPECT_LT((exact->gradient(corner) - fd->gradient(corner)).lpNorm<Eigen::Infinity>(), 1e-3);
  EXPECT_LT((exact->jacobian(corner) - fd->jacobian(corner)).lpNorm<Eigen::Infinity>(), 1e-2);
}

namespace {
// sqrt(1 - x): undefined beyond its bound x <= 1; remembers the largest x seen.
class SqrtCost : public lo::CostTerm {
 public:
  explicit SqrtCost(double* max_seen) : CostTerm("sqrt"), max_seen_(max_seen) {}
  double value(const VariableValues& v) const override {
    const double x = v.at("x")[0];
    *max_seen_ = std::max(*max_seen_, x);
    return std::sqrt(1 - x);
  }

 private:
  double* max_seen_;
};
}  // namespace

TEST(FiniteDifferences, StayInsideBounds) {
  double max_seen = -1;
  lo::Problem p("sqrt");
  p.add_variable_set(lo::VariableSet("x", 1, Bounds::between(0.0, 1.0), 0.5));
  p.add_cost_term(std::make_unique<SqrtCost>(&max_seen));
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0 - 2e-6);  // closer than one step to the bound
  const double g = p.gradient(x)[0];
  EXPECT_TRUE(std::isfinite(g));
  EXPECT_LT(g, 0.0);
  EXPECT_LE(max_seen, 1.0);

  lo::FiniteDifferenceOptions loose = p.finite_difference_options();
  loose.respect_bounds = false;
  p.set_finite_difference_options(loose);
  EXPECT_TRUE(std::isnan(p.gradient(x)[0])) << "central difference steps past the bound";
}

TEST(Problem, ViolationCoversBoundsAndRows) {
  auto p = lo::testing::make_hs071();
  Eigen::VectorXd x(4);
  x << 1, 5, 5, 1;
  EXPECT_NEAR(p->max_violation(x, p->constraints(x)), 12.0, 1e-12);  // 52 vs 40
  x << 0.5, 4.74299963, 3.82114998, 1.37940829;
  EXPECT_GE(p->max_violation(x, p->constraints(x)), 0.5);  // x0 below its bound
}
