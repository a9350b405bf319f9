// One quintic segment's state at a time on a recorded pass
// (quintic_spline.hpp, quintic_segment_state): one tape node whose forward
// is the template on the values and whose reverse is written out. With
// h = t1 - t0, u = (t - t0) / h and y_d = q^(d)(u) / h^d (d = 0..3):
//   dy_d/da_j = j!/(j-d)! u^(j-d) / h^d,  dy_d/du = q^(d+1)(u) / h^d,
//   dy_d/dh = -d y_d / h (explicit),      du/dt = 1/h, du/dt0 = -1/h, du/dh = -u/h,
// and h's adjoint goes to t1 and, negated, to t0. The node keeps its nine
// inputs' values (a_0..a_5, t0, t1, t) and recomputes the rest. Its layout
// (the walks over inputs and outputs) is trajectory/spline_sample_node.hpp.
#include "landergait/trajectory/spline_sample_node.hpp"

#include <array>

#include "landergait/autodiff/tape_scalar.hpp"

namespace landergait {
namespace autodiff {
namespace {

using spline_sample_node_detail::kInputCount;
using spline_sample_node_detail::kOutputCount;

/// A segment's inputs in double (the members for_each_input_of walks): their
/// values for the forward and the reverse, or their adjoints.
struct Primal {
  Eigen::Matrix<double, 6, 1> coefficients;
  double t_begin, t_end, t;
};

void reverse(const void* /*context*/, const double* values, const std::int32_t* inputs, const double* y_bar,
             double* adjoint) {
  Primal p, bar;
  spline_sample_node_detail::for_each_input_of(node_layout::PrimalReader{values}, p, bar);  // bar zeroed
  const double h = p.t_end - p.t_begin;
  const double u = (p.t - p.t_begin) / h;
  // q^(d)(u) for d = 0..4 and the outputs y_d, as the forward makes them
  // (y_bar[d]: the d-th output's adjoint, in for_each_output's order).
  std::array<double, 5> q;
  for (int d = 0; d < 5; ++d) q[static_cast<std::size_t>(d)] = trajectory_detail::polynomial_derivative(p.coefficients, u, d);
  std::array<double, kOutputCount> inverse_power{};  // 1 / h^d
  inverse_power[0] = 1.0;
  for (int d = 1; d < kOutputCount; ++d) inverse_power[static_cast<std::size_t>(d)] = inverse_power[static_cast<std::size_t>(d) - 1] / h;
  double u_bar = 0.0, h_bar = 0.0;
  for (int d = 0; d < kOutputCount; ++d) {
    const auto du = static_cast<std::size_t>(d);
    const double g = y_bar[d] * inverse_power[du];  // the adjoint of q^(d)(u)
    if (g == 0.0) continue;
    double power = 1.0;  // u^(j - d)
    for (int j = d; j < 6; ++j) {
      bar.coefficients(j) += g * trajectory_detail::falling_factorial(j, d) * power;
      power *= u;
    }
    u_bar += g * q[du + 1];
    h_bar -= y_bar[d] * d * q[du] * inverse_power[du] / h;
  }
  h_bar -= u_bar * u / h;
  bar.t_begin = -u_bar / h - h_bar;
  bar.t_end = h_bar;
  bar.t = u_bar / h;
  spline_sample_node_detail::for_each_input_of(node_layout::AdjointAdder{inputs, adjoint}, bar);
}

}  // namespace

QuinticState<Taped> quintic_segment_state(const Eigen::Matrix<Taped, 6, Eigen::Dynamic>& coefficients, int k,
                                          const Taped& t_begin, const Taped& t_end, const Taped& t) {
  const auto column = coefficients.col(k);
  const spline_sample_node_detail::InputRefs<const decltype(column), const Taped> taped{column, t_begin, t_end, t};
  node_layout::NodeInputs<kInputCount> in;
  Primal p;
  spline_sample_node_detail::for_each_input_of(in.recorder(), taped, p);
  const QuinticState<double> s = quintic_column_state(p.coefficients, p.t_begin, p.t_end, p.t);
  QuinticState<Taped> state;
  spline_sample_node_detail::for_each_output_of(node_layout::OutputWriter{in.make(&reverse, nullptr, kOutputCount)}, s,
                                                state);
  return state;
}

}  // namespace autodiff
}  // namespace landergait
