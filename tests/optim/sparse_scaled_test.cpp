// Sparse Jacobians, scaling, screening and the settled status (issue 9).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "test_problems.hpp"

namespace lo = landergait::optim;

namespace {

// ---- a chain problem whose Jacobian is sparse --------------------------------
// min sum (x_i - 1)^2 + sum y_j^2  s.t.  x_i x_{i+1} <= 0.5  (i = 0..n-2).
// Each row touches two x's and no y: a band the set declares.
class ChainCost : public lo::CostTerm {
 public:
  ChainCost() : CostTerm("distance") {}
  double value(const lo::VariableValues& v) const override {
    return (v.at("x").array() - 1.0).square().sum() + v.at("y").squaredNorm();
  }
  bool fill_gradient_block(const std::string& set, const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    if (set == "x") g = 2.0 * (v.at("x").array() - 1.0).matrix();
    if (set == "y") g = 2.0 * v.at("y");
    return true;
  }
};

class ChainRows : public lo::ConstraintSet {
 public:
  ChainRows(int n, bool exact, bool declare_pattern, bool drop_an_entry = false)
      : ConstraintSet("chain", std::vector<lo::Bounds>(static_cast<std::size_t>(n - 1), lo::Bounds::at_most(0.5))),
        exact_(exact), declare_(declare_pattern), drop_(drop_an_entry) {}
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    for (int i = 0; i < rows(); ++i) g[i] = x[i] * x[i + 1];
  }
  bool fill_jacobian_block(const std::string& set, const lo::VariableValues& v, Eigen::Ref<Eigen::MatrixXd> b) const override {
    if (!exact_ || set != "x") return false;
    const auto x = v.at("x");
    for (int i = 0; i < rows(); ++i) {
      b(i, i) = x[i + 1];
      b(i, i + 1) = x[i];
    }
    return true;
  }
  bool depends_on(const std::string& set) const override { return set == "x"; }
  std::optional<lo::SparsityPattern> jacobian_pattern(const std::string&) const override {
    if (!declare_) return std::nullopt;
    lo::SparsityPattern p;
    for (int i = 0; i < rows(); ++i) {
      p.push_back({i, i});
      if (!(drop_ && i == 3)) p.push_back({i, i + 1});
    }
    return p;
  }

 private:
  bool exact_, declare_, drop_;
};

std::unique_ptr<lo::Problem> make_chain(int n, bool exact = true, bool pattern = true, bool drop = false) {
  auto p = std::make_unique<lo::Problem>("chain");
  Eigen::VectorXd start = Eigen::VectorXd::LinSpaced(n, 0.1, 0.4);
  p->add_variable_set(lo::VariableSet("x", std::vector<std::string>(static_cast<std::size_t>(n), "c"),
                                      std::vector<lo::Bounds>(static_cast<std::size_t>(n), {-3.0, 3.0}), start));
  p->add_variable_set(lo::VariableSet("y", 3, lo::Bounds::between(-1.0, 1.0), 0.5));
  p->add_cost_term(std::make_unique<ChainCost>());
  p->add_constraint_set(std::make_unique<ChainRows>(n, exact, pattern, drop));
  return p;
}

Eigen::MatrixXd scatter(const lo::JacobianStructure& s, const Eigen::VectorXd& values, int rows, int cols) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(rows, cols);
  for (int k = 0; k < s.nonzeros(); ++k) d(s.rows[static_cast<std::size_t>(k)], s.cols[static_cast<std::size_t>(k)]) += values[k];
  return d;
}

}  // namespace

TEST(SparseJacobian, StructureCoversTheFiniteDifferenceJacobian) {
  const int n = 30;
  const auto exact = make_chain(n), fd = make_chain(n, false, true);
  const lo::JacobianStructure s = exact->jacobian_structure();
  EXPECT_EQ(s.nonzeros(), 2 * (n - 1));  // the band only: no y columns, no zeros of x
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n + 3, -0.7, 1.3);
  Eigen::VectorXd values(s.nonzeros());
  exact->jacobian_values(x, s, values);
  const Eigen::MatrixXd sparse = scatter(s, values, exact->num_constraints(), exact->num_variables());
  EXPECT_EQ(sparse, exact->jacobian(x));  // the dense form is the same numbers
  const Eigen::MatrixXd numeric = fd->jacobian(x);
  EXPECT_LT((numeric - sparse).cwiseAbs().maxCoeff(), 1e-8);
  // Every entry the differences see is declared.
  Eigen::MatrixXd declared = Eigen::MatrixXd::Zero(numeric.rows(), numeric.cols());
  for (int k = 0; k < s.nonzeros(); ++k) declared(s.rows[static_cast<std::size_t>(k)], s.cols[static_cast<std::size_t>(k)]) = 1.0;
  for (Eigen::Index r = 0; r < numeric.rows(); ++r)
    for (Eigen::Index c = 0; c < numeric.cols(); ++c)
      if (std::abs(numeric(r, c)) > 1e-9) {
        EXPECT_EQ(declared(r, c), 1.0) << "(" << r << ", " << c << ")";
      }
}

TEST(SparseJacobian, AnEntryOutsideThePatternIsAnError) {
  const auto p = make_chain(8, true, true, /*drop_an_entry=*/true);
  const lo::JacobianStructure s = p->jacobian_structure();
  Eigen::VectorXd values(s.nonzeros());
  try {
    p->jacobian_values(p->start(), s, values);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'chain'"), std::string::npos) << e.what();
  }
}

TEST(SparseJacobian, IpoptOnTheSparseProblemMatchesDenseSlsqp) {
  const auto p = make_chain(40);
  const lo::RunRecord ipopt = lo::solve("ipopt", *p, {});
  const lo::RunRecord slsqp = lo::solve("nlopt:slsqp", *p, {});
  ASSERT_TRUE(lo::is_converged(ipopt.status)) << ipopt.message;
  ASSERT_TRUE(lo::is_converged(slsqp.status)) << slsqp.message;
  EXPECT_NEAR(ipopt.best_objective, slsqp.best_objective, 1e-6 * slsqp.best_objective);
  EXPECT_TRUE(ipopt.feasible);
}

// ---- scaling -----------------------------------------------------------------
namespace {
// HS071 in badly chosen units: x in mm-like magnitude (x' = 1000 x), rows scaled.
class ScaledProduct : public lo::testing::Hs071Product {
 public:
  ScaledProduct() : Hs071Product(true) { set_row_scales({25.0}); }
};

std::unique_ptr<lo::Problem> make_scaled_hs071() {
  auto p = std::make_unique<lo::Problem>("hs071");
  Eigen::VectorXd start(4);
  start << 2, 4, 4, 2;  // inside the box, so Ipopt's bound push leaves it as it is, scaled or not
  lo::VariableSet x("x", {"x0", "x1", "x2", "x3"}, std::vector<lo::Bounds>(4, {1.0, 5.0}), start);
  x.set_scales(Eigen::Vector4d(0.5, 2.0, 3.0, 1.5));
  p->add_variable_set(x);
  p->add_cost_term(std::make_unique<lo::testing::Hs071Cost>(true));
  p->add_constraint_set(std::make_unique<ScaledProduct>());
  p->add_constraint_set(std::make_unique<lo::testing::Hs071Sphere>(true));
  p->set_objective_scale(17.0);
  return p;
}
}  // namespace

TEST(Scaling, DefaultsFollowTheBoundRange) {
  const auto p = lo::testing::make_hs071();
  EXPECT_EQ(p->variable_scales(), Eigen::VectorXd::Constant(4, 4.0));
  EXPECT_EQ(p->constraint_scales(), Eigen::VectorXd::Ones(2));
  EXPECT_EQ(p->objective_scale(), 1.0);
  EXPECT_THROW(p->set_objective_scale(0.0), std::invalid_argument);
  lo::VariableSet free("z", 2, lo::Bounds::free(), -3.0);
  EXPECT_EQ(free.scales(), Eigen::Vector2d(3.0, 3.0));
  EXPECT_THROW(free.set_scales(Eigen::Vector2d(1.0, -1.0)), std::invalid_argument);
}

TEST(Scaling, ReportedValuesAreInTheProblemsUnits) {
  const auto p = make_scaled_hs071();
  lo::SolverOptions scaled, unscaled;
  scaled.ipopt.nlp_scaling_method = "user-scaling";
  unscaled.ipopt.nlp_scaling_method = "none";
  // The same single point: the reports agree exactly.
  scaled.run.max_evaluations = unscaled.run.max_evaluations = 1;
  const lo::RunRecord a = lo::solve("ipopt", *p, scaled), b = lo::solve("ipopt", *p, unscaled);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_objective, b.best_objective);
  EXPECT_EQ(a.max_violation, b.max_violation);
  EXPECT_EQ(a.best_objective, p->objective(p->start()));
  // Full runs: the same optimum, every reported number recomputable from best_x.
  scaled.run.max_evaluations = unscaled.run.max_evaluations = 0;
  for (const lo::SolverOptions& o : {scaled, unscaled}) {
    const lo::RunRecord r = lo::solve("ipopt", *p, o);
    ASSERT_TRUE(lo::is_converged(r.status)) << r.message;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), 4);
    EXPECT_EQ(r.best_objective, p->objective(x));
    EXPECT_EQ(r.max_violation, p->max_violation(x, p->constraints(x)));
    EXPECT_NEAR(r.best_objective, lo::testing::kHs071Optimum, 1e-6);
  }
}

// ---- status --------------------------------------------------------------------
TEST(SettledStatus, SolverFailedButBestPointFeasible) {
  using S = lo::Status;
  EXPECT_EQ(lo::settle_status(S::Failed, true), S::FeasibleUnconverged);
  EXPECT_EQ(lo::settle_status(S::Infeasible, true), S::FeasibleUnconverged);
  EXPECT_EQ(lo::settle_status(S::Diverged, true), S::FeasibleUnconverged);
  EXPECT_EQ(lo::settle_status(S::Failed, false), S::Failed);
  EXPECT_EQ(lo::settle_status(S::Infeasible, false), S::Infeasible);
  EXPECT_EQ(lo::settle_status(S::Converged, false), S::Infeasible);
  EXPECT_EQ(lo::settle_status(S::Converged, true), S::Converged);
  EXPECT_EQ(lo::settle_status(S::MaxIterations, true), S::MaxIterations);
  EXPECT_FALSE(lo::is_converged(S::FeasibleUnconverged));
  EXPECT_EQ(lo::status_from_string(lo::to_string(S::FeasibleUnconverged)), S::FeasibleUnconverged);
}

namespace {
// A cost whose gradient is NaN away from the start: after its first step
// Ipopt cannot compute another and fails, while the tracker holds the
// feasible points it evaluated.
class NanGradient : public lo::CostTerm {
 public:
  NanGradient() : CostTerm("nan_gradient") {}
  double value(const lo::VariableValues& v) const override { return v.at("x").squaredNorm(); }
  bool fill_gradient_block(const std::string&, const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const bool at_start = (v.at("x").array() == 0.5).all();
    g = at_start ? Eigen::VectorXd(2.0 * v.at("x")) : Eigen::VectorXd::Constant(2, std::nan(""));
    return true;
  }
};
class FirstAtMostOne : public lo::ConstraintSet {
 public:
  FirstAtMostOne() : ConstraintSet("first", {lo::Bounds::at_most(1.0)}) {}
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override { g[0] = v.at("x")[0]; }
};
}  // namespace

TEST(SettledStatus, IpoptFailureWithAFeasibleBestPointIsReportedAsSuch) {
  lo::Problem p("nan_gradient");
  p.add_variable_set(lo::VariableSet("x", 2, lo::Bounds::between(-1.0, 1.0), 0.5));
  p.add_cost_term(std::make_unique<NanGradient>());
  p.add_constraint_set(std::make_unique<FirstAtMostOne>());
  const lo::RunRecord r = lo::solve("ipopt", p, {});
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.status, lo::Status::FeasibleUnconverged) << r.solver_status << ": " << r.message;
  EXPECT_NE(r.message.find(r.solver_status), std::string::npos) << r.message;
}

// ---- screening -------------------------------------------------------------------
namespace {
// Maximise x0 + x1 on [0, 2]^2 inside a 64-sided polygon of radius 1.5: the
// rows are a sampled path constraint, all far from their bounds at the start
// (0, 0), so the first NLP has none and the limits become active mid-solve.
class Polygon : public lo::ConstraintSet {
 public:
  explicit Polygon(int n) : ConstraintSet("polygon", std::vector<lo::Bounds>(static_cast<std::size_t>(n), lo::Bounds::at_most(1.5))) {}
  bool screenable() const override { return true; }
  double angle(int i) const { return 1.5707963267948966 * i / (rows() - 1); }
  void evaluate(const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    const auto x = v.at("x");
    for (int i = 0; i < rows(); ++i) g[i] = x[0] * std::cos(angle(i)) + x[1] * std::sin(angle(i));
  }
  bool fill_jacobian_block(const std::string&, const lo::VariableValues&, Eigen::Ref<Eigen::MatrixXd> b) const override {
    for (int i = 0; i < rows(); ++i) b.row(i) << std::cos(angle(i)), std::sin(angle(i));
    return true;
  }
};
class Sum : public lo::CostTerm {
 public:
  Sum() : CostTerm("minus_sum") {}
  double value(const lo::VariableValues& v) const override { return -v.at("x").sum(); }
  bool fill_gradient_block(const std::string&, const lo::VariableValues&, Eigen::Ref<Eigen::VectorXd> g) const override {
    g.setConstant(-1.0);
    return true;
  }
};
lo::Problem make_polygon() {
  lo::Problem p("polygon");
  p.add_variable_set(lo::VariableSet("x", 2, lo::Bounds::between(0.0, 2.0), 0.0));
  p.add_cost_term(std::make_unique<Sum>());
  p.add_constraint_set(std::make_unique<Polygon>(64));
  return p;
}
}  // namespace

TEST(Screening, RowsJoinMidSolveAndEverySampleEndsFeasible) {
  const lo::Problem p = make_polygon();
  lo::SolverOptions unscreened;
  unscreened.screening.enabled = false;
  const lo::RunRecord reference = lo::solve("nlopt:slsqp", p, unscreened);
  ASSERT_TRUE(lo::is_converged(reference.status)) << reference.message;
  lo::SolverOptions screened;
  screened.screening.near = 0.005;  // a row joins within 0.005 of its bound
  for (const std::string solver : {"ipopt", "nlopt:slsqp"}) {
    const lo::RunRecord r = lo::solve(solver, p, screened);
    ASSERT_TRUE(lo::is_converged(r.status)) << solver << ": " << r.message;
    const nlohmann::json& s = r.options.at("screening");
    const std::vector<int> rows = s.at("rows").get<std::vector<int>>();
    ASSERT_GE(rows.size(), 2u) << solver;
    EXPECT_EQ(rows.front(), 0) << solver;      // nothing is near the bounds at the start
    EXPECT_GT(rows.back(), rows.front()) << solver;
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.best_x.data(), 2);
    EXPECT_LE(p.max_violation(x, p.constraints(x)), 1e-6) << solver;  // every sample
    EXPECT_TRUE(r.feasible);
    EXPECT_NEAR(r.best_objective, reference.best_objective, 1e-6) << solver;
  }
}

namespace {
// (x0 - 2)^2 + (x1 - 2)^2: its unconstrained optimum (2, 2) lies outside the
// polygon, so round 1 (no rows) ends there with a BFGS matrix built from
// its iterates, and round 2 starts from it.
class DistanceToTwoTwo : public lo::CostTerm {
 public:
  DistanceToTwoTwo() : CostTerm("distance") {}
  double value(const lo::VariableValues& v) const override { return (v.at("x").array() - 2.0).square().sum(); }
  bool fill_gradient_block(const std::string&, const lo::VariableValues& v, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = 2.0 * (v.at("x").array() - 2.0).matrix();
    return true;
  }
};
}  // namespace

TEST(Screening, WarmRoundsStartFromTheLastRoundsBfgsMatrixAndReachTheSameOptimum) {
  lo::Problem p("polygon_distance");
  p.add_variable_set(lo::VariableSet("x", 2, lo::Bounds::between(0.0, 2.0), 0.0));
  p.add_cost_term(std::make_unique<DistanceToTwoTwo>());
  p.add_constraint_set(std::make_unique<Polygon>(64));
  lo::SolverOptions cold;
  cold.screening.near = 0.005;
  EXPECT_FALSE(cold.screening.warm_start);  // the default
  lo::SolverOptions warm = cold;
  warm.screening.warm_start = true;
  const lo::RunRecord w = lo::solve("ipopt", p, warm), c = lo::solve("ipopt", p, cold);
  ASSERT_TRUE(lo::is_converged(w.status)) << w.message;
  ASSERT_TRUE(lo::is_converged(c.status)) << c.message;
  EXPECT_GE(w.options.at("screening").at("rounds").get<int>(), 2);
  EXPECT_NE(w.message.find("warm from the last round"), std::string::npos) << w.message;
  EXPECT_EQ(c.message.find("warm from the last round"), std::string::npos) << c.message;
  // The closest point of the polygon's edge to (2, 2) (every sample feasible).
  for (const lo::RunRecord* r : {&w, &c}) {
    EXPECT_TRUE(r->feasible);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r->best_x.data(), 2);
    EXPECT_LE(p.max_violation(x, p.constraints(x)), 1e-7);
  }
  EXPECT_NEAR(w.best_objective, c.best_objective, 1e-7);
  EXPECT_NEAR(w.best_x[0], c.best_x[0], 1e-6);
  EXPECT_NEAR(w.best_x[1], c.best_x[1], 1e-6);
}
