// One quintic segment's state at a time on a recorded pass
// (quintic_spline.hpp, quintic_segment_state): one tape node whose forward
// is the template on the values and whose reverse is written out. With
// h = t1 - t0, u = (t - t0) / h and y_d = q^(d)(u) / h^d (d = 0..3):
//   dy_d/da_j = j!/(j-d)! u^(j-d) / h^d,  dy_d/du = q^(d+1)(u) / h^d,
//   dy_d/dh = -d y_d / h (explicit),      du/dt = 1/h, du/dt0 = -1/h, du/dh = -u/h,
// and h's adjoint goes to t1 and, negated, to t0. The node keeps its nine
// inputs' values (a_0..a_5, t0, t1, t) and recomputes the rest.
#include <array>

#include "landergait/autodiff/tape_scalar.hpp"
#include "landergait/trajectory/quintic_spline.hpp"

namespace landergait {
namespace autodiff {
namespace {

constexpr int kInputs = 9;  // a_0..a_5, t0, t1, t
constexpr int kOutputs = 4;  // position, velocity, acceleration, jerk

void reverse(const void* /*context*/, const double* v, const std::int32_t* inputs, const double* y_bar, double* adjoint) {
  const double* a = v;
  const double t0 = v[6], t1 = v[7], t = v[8];
  const double h = t1 - t0;
  const double u = (t - t0) / h;
  // q^(d)(u) for d = 0..4 and the outputs y_d, as the forward makes them.
  std::array<double, 5> q;
  for (int d = 0; d < 5; ++d) q[static_cast<std::size_t>(d)] = trajectory_detail::polynomial_derivative(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(a), u, d);
  std::array<double, kOutputs> inverse_power{};  // 1 / h^d
  inverse_power[0] = 1.0;
  for (int d = 1; d < kOutputs; ++d) inverse_power[static_cast<std::size_t>(d)] = inverse_power[static_cast<std::size_t>(d) - 1] / h;
  std::array<double, 6> a_bar{};
  double u_bar = 0.0, h_bar = 0.0;
  for (int d = 0; d < kOutputs; ++d) {
    const auto du = static_cast<std::size_t>(d);
    const double g = y_bar[d] * inverse_power[du];  // the adjoint of q^(d)(u)
    if (g == 0.0) continue;
    double power = 1.0;  // u^(j - d)
    for (int j = d; j < 6; ++j) {
      a_bar[static_cast<std::size_t>(j)] += g * trajectory_detail::falling_factorial(j, d) * power;
      power *= u;
    }
    u_bar += g * q[du + 1];
    h_bar -= y_bar[d] * d * q[du] * inverse_power[du] / h;
  }
  h_bar -= u_bar * u / h;
  const std::array<double, kInputs> x_bar{{a_bar[0], a_bar[1], a_bar[2], a_bar[3], a_bar[4], a_bar[5],
                                           -u_bar / h - h_bar, h_bar, u_bar / h}};
  for (int i = 0; i < kInputs; ++i)
    if (inputs[i] >= 0) adjoint[inputs[i]] += x_bar[static_cast<std::size_t>(i)];
}

}  // namespace

QuinticState<Taped> quintic_segment_state(const Eigen::Matrix<Taped, 6, Eigen::Dynamic>& coefficients, int k,
                                          const Taped& t_begin, const Taped& t_end, const Taped& t) {
  std::array<double, kInputs> values;
  std::array<std::int32_t, kInputs> inputs;
  bool on_tape = false;
  const auto input = [&](int i, const Taped& x) {
    values[static_cast<std::size_t>(i)] = x.a;
    inputs[static_cast<std::size_t>(i)] = x.index;
    on_tape = on_tape || !x.constant();
  };
  for (int j = 0; j < 6; ++j) input(j, coefficients(j, k));
  input(6, t_begin);
  input(7, t_end);
  input(8, t);
  const QuinticState<double> s =
      quintic_column_state(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(values.data()), values[6], values[7], values[8]);
  const std::array<double, kOutputs> y{{s.position, s.velocity, s.acceleration, s.jerk}};
  std::array<Taped, kOutputs> out;
  if (!on_tape) {
    for (int d = 0; d < kOutputs; ++d) out[static_cast<std::size_t>(d)] = Taped(y[static_cast<std::size_t>(d)]);
  } else {
    const int first = Tape::active()->node(&reverse, nullptr, values.data(), kInputs, inputs.data(), kInputs, kOutputs);
    for (int d = 0; d < kOutputs; ++d) out[static_cast<std::size_t>(d)] = Taped(y[static_cast<std::size_t>(d)], first + d);
  }
  QuinticState<Taped> state;
  state.position = out[0];
  state.velocity = out[1];
  state.acceleration = out[2];
  state.jerk = out[3];
  return state;
}

}  // namespace autodiff
}  // namespace landergait
