#pragma once
// Ipopt::TNLP over an EvaluationTracker: sparse Jacobian (the problem's
// declared structure), the problem's scaling, every callback exception-safe.
// Hessian: none (Ipopt's limited-memory approximation), or with
// `dense_bfgs` a damped BFGS matrix of the Lagrangian through eval_h.

#include <optional>

#include <coin/IpTNLP.hpp>

#include "landergait/optim/damped_bfgs.hpp"
#include "landergait/optim/evaluation_tracker.hpp"

namespace landergait::optim::detail {

class TrackedTnlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  // `warm` (dense BFGS only, may be null): the Lagrangian's matrix to start from.
  TrackedTnlp(EvaluationTracker& tracker, bool dense_bfgs, const DampedBfgs* warm = nullptr);

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override;
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda,
              bool new_lambda, Index nele_hess, Index* iRow, Index* jCol, Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  int iterations() const { return iterations_; }
  // Dense BFGS only: its matrices (the Lagrangian's, the restoration phase's), else null.
  const LagrangianBfgs* bfgs() const { return bfgs_ ? &*bfgs_ : nullptr; }

 private:
  void load(const Number* x);
  // Gradient and Jacobian values at x_, reusing the last ones computed there.
  bool derivatives_at_x();

  EvaluationTracker& tracker_;
  const int n_, m_;
  Eigen::VectorXd x_, grad_, g_;
  JacobianStructure structure_;
  Eigen::VectorXd jac_values_;
  int iterations_ = 0;
  // Dense BFGS: the matrices, and the points the cached derivatives belong to.
  std::optional<LagrangianBfgs> bfgs_;
  Eigen::VectorXd grad_at_, jac_at_;
};

}  // namespace landergait::optim::detail
