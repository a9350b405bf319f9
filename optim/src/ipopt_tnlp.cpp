#include "ipopt_tnlp.hpp"

#include <cmath>
#include <exception>

namespace landergait::optim::detail {

namespace {
// Ipopt treats |bound| >= nlp_{lower,upper}_bound_inf (default 1e19) as absent.
constexpr double kIpoptInfinity = 1e20;

double to_ipopt(double b) {
  if (b == -kInfinity) return -kIpoptInfinity;
  if (b == kInfinity) return kIpoptInfinity;
  return b;
}

// Nothing may unwind through Ipopt: record and report an evaluation error.
template <class F>
bool guarded(EvaluationTracker& tracker, const char* where, F&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    tracker.fail(std::string("exception in Ipopt ") + where + ": " + e.what());
  } catch (...) {
    tracker.fail(std::string("unknown exception in Ipopt ") + where);
  }
  return false;
}
}  // namespace

TrackedTnlp::TrackedTnlp(EvaluationTracker& tracker, bool dense_bfgs, const DampedBfgs* warm)
    : tracker_(tracker),
      n_(tracker.problem().num_variables()),
      m_(tracker.problem().num_constraints()),
      x_(n_),
      structure_(tracker.problem().jacobian_structure()) {
  const Eigen::VectorXd scales = tracker.problem().variable_scales();
  if (dense_bfgs && warm && warm->scales() == scales) bfgs_.emplace(*warm, structure_);
  else if (dense_bfgs) bfgs_.emplace(scales, structure_);
}

void TrackedTnlp::load(const Number* x) { x_ = Eigen::Map<const Eigen::VectorXd>(x, n_); }

bool TrackedTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = n_;
  m = m_;
  nnz_jac_g = structure_.nonzeros();
  nnz_h_lag = bfgs_ ? n_ * (n_ + 1) / 2 : 0;  // dense lower triangle
  index_style = C_STYLE;
  return true;
}

bool TrackedTnlp::get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) {
  return guarded(tracker_, "get_bounds_info", [&] {
    const Problem& p = tracker_.problem();
    const Eigen::VectorXd lx = p.lower_bounds(), ux = p.upper_bounds();
    const Eigen::VectorXd lg = p.constraint_lower_bounds(), ug = p.constraint_upper_bounds();
    for (int i = 0; i < n_; ++i) {
      x_l[i] = to_ipopt(lx[i]);
      x_u[i] = to_ipopt(ux[i]);
    }
    for (int r = 0; r < m_; ++r) {
      g_l[r] = to_ipopt(lg[r]);
      g_u[r] = to_ipopt(ug[r]);
    }
    return true;
  });
}

bool TrackedTnlp::get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index, Number* x_scaling,
                                         bool& use_g_scaling, Index, Number* g_scaling) {
  return guarded(tracker_, "get_scaling_parameters", [&] {
    const Problem& p = tracker_.problem();
    obj_scaling = 1.0 / p.objective_scale();
    use_x_scaling = true;
    use_g_scaling = true;
    const Eigen::VectorXd sx = p.variable_scales(), sg = p.constraint_scales();
    for (int i = 0; i < n_; ++i) x_scaling[i] = 1.0 / sx[i];
    for (int r = 0; r < m_; ++r) g_scaling[r] = 1.0 / sg[r];
    return true;
  });
}

bool TrackedTnlp::get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                                     bool init_lambda, Number*) {
  if (init_z || init_lambda) return false;  // no warm start: ask for the default init
  if (init_x)
    for (int i = 0; i < n_; ++i) x[i] = tracker_.start()[i];
  return true;
}

bool TrackedTnlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  return guarded(tracker_, "eval_f", [&] {
    load(x);
    return tracker_.objective(x_, obj_value);
  });
}

bool TrackedTnlp::eval_grad_f(Index, const Number* x, bool, Number* grad_f) {
  return guarded(tracker_, "eval_grad_f", [&] {
    load(x);
    if (!tracker_.gradient(x_, grad_)) return false;
    grad_at_ = x_;
    Eigen::Map<Eigen::VectorXd>(grad_f, n_) = grad_;
    return true;
  });
}

bool TrackedTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  return guarded(tracker_, "eval_g", [&] {
    load(x);
    if (!tracker_.constraints(x_, g_)) return false;
    Eigen::Map<Eigen::VectorXd>(g, m_) = g_;
    return true;
  });
}

bool TrackedTnlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                             Number* values) {
  return guarded(tracker_, "eval_jac_g", [&] {
    if (values == nullptr) {  // structure call
      for (int k = 0; k < structure_.nonzeros(); ++k) {
        iRow[k] = structure_.rows[static_cast<std::size_t>(k)];
        jCol[k] = structure_.cols[static_cast<std::size_t>(k)];
      }
      return true;
    }
    load(x);
    if (!tracker_.jacobian_values(x_, structure_, jac_values_)) return false;
    jac_at_ = x_;
    Eigen::Map<Eigen::VectorXd>(values, structure_.nonzeros()) = jac_values_;
    return true;
  });
}

bool TrackedTnlp::derivatives_at_x() {
  if (grad_at_.size() != n_ || grad_at_ != x_) {
    if (!tracker_.gradient(x_, grad_)) return false;
    grad_at_ = x_;
  }
  if (m_ > 0 && (jac_at_.size() != n_ || jac_at_ != x_)) {
    if (!tracker_.jacobian_values(x_, structure_, jac_values_)) return false;
    jac_at_ = x_;
  }
  return true;
}

bool TrackedTnlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
                         Index, Index* iRow, Index* jCol, Number* values) {
  return guarded(tracker_, "eval_h", [&] {
    if (!bfgs_) return false;
    if (values == nullptr) {  // structure call: the dense lower triangle, row by row
      Index k = 0;
      for (Index i = 0; i < n_; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    load(x);
    if (!derivatives_at_x()) return false;
    // obj_factor = 0 is Ipopt's restoration phase: LagrangianBfgs keeps its
    // pairs apart from the Lagrangian's (damped_bfgs.hpp).
    const Eigen::MatrixXd& h = bfgs_->hessian_at(x_, grad_, jac_values_, obj_factor, lambda);
    Index k = 0;
    for (Index i = 0; i < n_; ++i)
      for (Index j = 0; j <= i; ++j, ++k) values[k] = h(i, j);
    return true;
  });
}

void TrackedTnlp::finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                                    Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  // The best feasible point was kept by the tracker; Ipopt's final iterate
  // was itself evaluated through it, so nothing to copy here.
}

bool TrackedTnlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                                        Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  // Ipopt can only stop here, between iterations: returning false ends the
  // solve with User_Requested_Stop and the tracker's reason decides the status.
  return !tracker_.stop_requested();
}

}  // namespace landergait::optim::detail
