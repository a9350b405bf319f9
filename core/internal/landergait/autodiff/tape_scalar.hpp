#pragma once
// A recorded forward pass for reverse-mode derivatives (docs/energy.md,
// "Cycle gradient by a recorded pass"). `Taped` is a scalar like ceres::Jet
// for the templated model code: the value `a`, and the index of the tape
// statement that made it (-1: a constant). Every operation on a Taped value
// appends one statement, its result, with the partial derivatives on each
// operand; the reverse sweep then reads the tape backwards once and gives the
// derivative of one output with respect to every input. The model's own code
// (the same templates as for double and Jet) makes the tape, so the forward
// model and its derivative have one source.
//
// Why not ADOL-C (libadolc-dev, Debian 12): its tapes live in files/buffers
// keyed by tags, every retrace (each evaluation, as the active set and the
// phase's branches change) pays that, and the foot-force distribution needs a
// hand-made adjoint (an implicit-function node, below in
// taped_distribution.hpp), which ADOL-C only offers through its external-
// function interface. The tape here is about 100 lines, allocation-free once warm
// (a thread's tape keeps its capacity) and rewinds to a checkpoint, so each
// sample's part is swept and dropped while the phase's shared part stays.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "landergait/common/scalar_ops.hpp"  // LANDERGAIT_ALWAYS_INLINE

namespace landergait {
namespace autodiff {

/// One thread's tape: statement i made the value with index i; its operands
/// are operations [begin_[i], begin_[i + 1]) (operand index, partial). The
/// buffers only grow (out of line), so recording is a store and a bump: the
/// operators below are always inlined (out of line they were a call per
/// operation, ~35 % of the gradient), push is branch-free (it stores, then
/// counts the operand only if it has a derivative) and each buffer's
/// capacity is a member (no size from the vector's pointers per operation).
class Tape {
 public:
  Tape() : index_(1 << 16), partial_(1 << 16), begin_(1 << 15, 0) {}

  int size() const { return statements_; }
  std::size_t operation_count() const { return operations_; }
  void clear() {
    statements_ = 0;
    operations_ = 0;
    nodes_.clear();
    node_values_.clear();
    node_inputs_.clear();
  }
  /// A statement whose operands are the operations pushed since the last one.
  LANDERGAIT_ALWAYS_INLINE int close() {
    if (static_cast<std::size_t>(statements_) + 2 > statement_capacity_) grow_statements();
    begin_[static_cast<std::size_t>(statements_) + 1] = static_cast<std::uint32_t>(operations_);
    return statements_++;
  }
  /// An operand of the next statement (none for a constant or a zero partial).
  LANDERGAIT_ALWAYS_INLINE void push(int index, double partial) {
    if (operations_ == operation_capacity_) grow();
    index_[operations_] = index;
    partial_[operations_] = partial;
    operations_ += static_cast<std::size_t>((index >= 0) & (partial != 0.0));
  }
  /// A statement with one / two operands (each dropped if a constant or a
  /// zero partial): close() after push()es in one step, with the counters in
  /// registers (the stores into the int buffers could alias them otherwise).
  LANDERGAIT_ALWAYS_INLINE int record(int index, double partial) {
    if (operations_ + 2 > operation_capacity_ || static_cast<std::size_t>(statements_) + 2 > statement_capacity_) grow_both();
    std::size_t o = operations_;
    const int s = statements_;
    index_.data()[o] = index;
    partial_.data()[o] = partial;
    o += static_cast<std::size_t>((index >= 0) & (partial != 0.0));
    begin_.data()[s + 1] = static_cast<std::uint32_t>(o);
    operations_ = o;
    statements_ = s + 1;
    return s;
  }
  LANDERGAIT_ALWAYS_INLINE int record(int x, double dx, int y, double dy) {
    if (operations_ + 2 > operation_capacity_ || static_cast<std::size_t>(statements_) + 2 > statement_capacity_) grow_both();
    std::size_t o = operations_;
    const int s = statements_;
    std::int32_t* index = index_.data();
    double* partial = partial_.data();
    index[o] = x;
    partial[o] = dx;
    o += static_cast<std::size_t>((x >= 0) & (dx != 0.0));
    index[o] = y;
    partial[o] = dy;
    o += static_cast<std::size_t>((y >= 0) & (dy != 0.0));
    begin_.data()[s + 1] = static_cast<std::uint32_t>(o);
    operations_ = o;
    statements_ = s + 1;
    return s;
  }
  /// Drop every statement from `checkpoint` on. The adjoint buffer keeps its
  /// size (no zero-fill per sample): entries from `checkpoint` on must be
  /// zero for the next recording, and are once sweep_and_clear(to <= checkpoint)
  /// swept them; what a plain sweep left is zeroed here. A seed written into
  /// `adjoint` and never swept is not tracked: clear it, or reset_adjoints().
  void rewind(int checkpoint) {
    while (!nodes_.empty() && nodes_.back().first_output >= checkpoint) {
      node_values_.resize(nodes_.back().values);
      node_inputs_.resize(nodes_.back().inputs);
      nodes_.pop_back();
    }
    statements_ = checkpoint;
    operations_ = begin_[static_cast<std::size_t>(checkpoint)];
    if (zero_from_ > checkpoint && adjoint.size() > static_cast<std::size_t>(checkpoint))
      std::fill(adjoint.begin() + checkpoint, adjoint.end(), 0.0);
    zero_from_ = std::min(zero_from_, checkpoint);
  }
  /// Zero adjoints for every statement now on the tape.
  void reset_adjoints() {
    adjoint.assign(static_cast<std::size_t>(size()), 0.0);
    zero_from_ = 0;
  }
  /// Adjoints for every statement now on the tape: those past the buffer's
  /// end are added as zeros (after a rewind and a longer re-record); the
  /// rewound ones are zero already (rewind).
  void extend_adjoints() {
    if (adjoint.size() < static_cast<std::size_t>(size())) adjoint.resize(static_cast<std::size_t>(size()), 0.0);
  }
  /// Propagate the adjoints of statements [to, end) onto their operands, last first.
  /// Nodes (below) run their reverse when the sweep reaches their outputs;
  /// `to` must not fall inside a node's outputs.
  void sweep(int to) {
    sweep_nodes<false>(to);
    zero_from_ = std::max(zero_from_, size());
  }
  /// The same, zeroing each statement's adjoint once it is read (a node's
  /// outputs' once its reverse has run): the adjoints of [to, end) are left
  /// zero, so a rewind to `to` or later needs no zero-fill.
  void sweep_and_clear(int to) {
    sweep_nodes<true>(to);
    if (zero_from_ <= size()) zero_from_ = to;
  }

  /// A node: `output_count` statements computed together from the values at
  /// tape indices `inputs` (-1: a constant, ignored), with a hand-written
  /// reverse instead of recorded operations. Its reverse adds to `adjoint`
  /// at each input index the vector-Jacobian product of the outputs'
  /// adjoints; it reads the node's `values` (copied here: what the forward
  /// pass kept) and `context` (not owned, must outlive the tape's use).
  /// Returns the first output's index; the outputs are consecutive.
  using NodeReverse = void (*)(const void* context, const double* values, const std::int32_t* inputs,
                               const double* output_adjoint, double* adjoint);
  int node(NodeReverse reverse, const void* context, const double* values, std::size_t value_count,
           const std::int32_t* inputs, std::size_t input_count, int output_count) {
    nodes_.push_back({reverse, context, node_values_.size(), node_inputs_.size(), statements_, output_count});
    node_values_.insert(node_values_.end(), values, values + value_count);
    node_inputs_.insert(node_inputs_.end(), inputs, inputs + input_count);
    // The outputs have no operands: their statements all end where the
    // operations end now, set in one pass (close() per output reloaded the
    // counters each time: a third of a 255-output node's wrapper).
    while (static_cast<std::size_t>(statements_) + static_cast<std::size_t>(output_count) + 1 > statement_capacity_) grow_statements();
    const auto end = static_cast<std::uint32_t>(operations_);
    std::fill_n(begin_.data() + statements_ + 1, output_count, end);
    statements_ += output_count;
    return nodes_.back().first_output;
  }
  std::size_t node_count() const { return nodes_.size(); }
  std::vector<double> adjoint;  ///< per statement (reverse sweep)

  static Tape*& active() {
    thread_local Tape* t = nullptr;
    return t;
  }

 private:
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void grow() {
    index_.resize(2 * index_.size());
    partial_.resize(2 * partial_.size());
    operation_capacity_ = index_.size();
  }
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void grow_statements() {
    begin_.resize(2 * begin_.size());
    statement_capacity_ = begin_.size();
  }
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void grow_both() {
    if (operations_ + 2 > operation_capacity_) grow();
    if (static_cast<std::size_t>(statements_) + 2 > statement_capacity_) grow_statements();
  }
  template <bool Clear> void sweep_nodes(int to) {
    int end = size();
    for (std::size_t n = nodes_.size(); n > 0 && nodes_[n - 1].first_output >= to; --n) {
      const Node& node = nodes_[n - 1];
      sweep_statements<Clear>(node.first_output + node.output_count, end);
      double* out = adjoint.data() + node.first_output;
      node.reverse(node.context, node_values_.data() + node.values, node_inputs_.data() + node.inputs, out, adjoint.data());
      if (Clear) std::fill(out, out + node.output_count, 0.0);
      end = node.first_output;
    }
    sweep_statements<Clear>(to, end);
  }
  /// Propagate statements [from, end) onto their operands, last first.
  template <bool Clear> void sweep_statements(int from, int end) {
    double* a = adjoint.data();
    const std::int32_t* index = index_.data();
    const double* partial = partial_.data();
    const std::uint32_t* begin = begin_.data();
    std::uint32_t last = begin[end];  // statement i's operations end where i + 1's begin
    for (int i = end - 1; i >= from; --i) {
      const std::uint32_t first = begin[i];
      const double g = a[i];
      if (Clear) a[i] = 0.0;  // its operands come before it: nothing adds to it again
      if (g != 0.0)
        for (std::uint32_t o = first; o < last; ++o) a[index[o]] += partial[o] * g;
      last = first;
    }
  }
  struct Node {
    NodeReverse reverse;
    const void* context;
    std::size_t values, inputs;  ///< offsets into node_values_, node_inputs_
    int first_output, output_count;
  };
  std::vector<Node> nodes_;  ///< in recording order (first_output increasing)
  std::vector<double> node_values_;
  std::vector<std::int32_t> node_inputs_;
  std::vector<std::int32_t> index_;
  std::vector<double> partial_;
  std::vector<std::uint32_t> begin_;  ///< begin_[0] = 0; size >= statements + 1
  std::size_t operation_capacity_ = index_.size();
  std::size_t statement_capacity_ = begin_.size();
  int statements_ = 0;
  std::size_t operations_ = 0;
  /// Every adjoint from this index on is zero (as far as sweeps and rewinds
  /// know: a seed written into `adjoint` counts until it is swept).
  int zero_from_ = 0;
};

/// A value on the active tape. Comparisons compare values (as for a Jet).
struct Taped {
  double a = 0.0;
  std::int32_t index = -1;  ///< statement on Tape::active(), -1: a constant

  Taped() = default;
  LANDERGAIT_ALWAYS_INLINE Taped(double v) : a(v) {}  // NOLINT: implicit like ceres::Jet's constants
  LANDERGAIT_ALWAYS_INLINE Taped(double v, std::int32_t i) : a(v), index(i) {}
  bool constant() const { return index < 0; }

  /// An independent variable: a statement without operands.
  LANDERGAIT_ALWAYS_INLINE static Taped variable(double v) { return Taped(v, Tape::active()->close()); }
  /// The result of an operation with one / two operands.
  LANDERGAIT_ALWAYS_INLINE static Taped unary(double v, const Taped& x, double dx) {
    if (x.constant()) return Taped(v);
    return Taped(v, Tape::active()->record(x.index, dx));
  }
  LANDERGAIT_ALWAYS_INLINE static Taped binary(double v, const Taped& x, double dx, const Taped& y, double dy) {
    if (x.constant() && y.constant()) return Taped(v);
    return Taped(v, Tape::active()->record(x.index, dx, y.index, dy));
  }

  LANDERGAIT_ALWAYS_INLINE Taped& operator+=(const Taped& y) { return *this = *this + y; }
  LANDERGAIT_ALWAYS_INLINE Taped& operator-=(const Taped& y) { return *this = *this - y; }
  LANDERGAIT_ALWAYS_INLINE Taped& operator*=(const Taped& y) { return *this = *this * y; }
  LANDERGAIT_ALWAYS_INLINE Taped& operator/=(const Taped& y) { return *this = *this / y; }

  LANDERGAIT_ALWAYS_INLINE friend Taped operator+(const Taped& x) { return x; }
  LANDERGAIT_ALWAYS_INLINE friend Taped operator-(const Taped& x) { return unary(-x.a, x, -1.0); }
  LANDERGAIT_ALWAYS_INLINE friend Taped operator+(const Taped& x, const Taped& y) { return binary(x.a + y.a, x, 1.0, y, 1.0); }
  LANDERGAIT_ALWAYS_INLINE friend Taped operator-(const Taped& x, const Taped& y) { return binary(x.a - y.a, x, 1.0, y, -1.0); }
  LANDERGAIT_ALWAYS_INLINE friend Taped operator*(const Taped& x, const Taped& y) { return binary(x.a * y.a, x, y.a, y, x.a); }
  LANDERGAIT_ALWAYS_INLINE friend Taped operator/(const Taped& x, const Taped& y) {
    const double q = x.a / y.a;
    return binary(q, x, 1.0 / y.a, y, -q / y.a);
  }
  friend bool operator<(const Taped& x, const Taped& y) { return x.a < y.a; }
  friend bool operator>(const Taped& x, const Taped& y) { return x.a > y.a; }
  friend bool operator<=(const Taped& x, const Taped& y) { return x.a <= y.a; }
  friend bool operator>=(const Taped& x, const Taped& y) { return x.a >= y.a; }
  friend bool operator==(const Taped& x, const Taped& y) { return x.a == y.a; }
  friend bool operator!=(const Taped& x, const Taped& y) { return x.a != y.a; }
};

LANDERGAIT_ALWAYS_INLINE Taped sqrt(const Taped& x) {
  const double r = std::sqrt(x.a);
  return Taped::unary(r, x, 0.5 / r);
}
LANDERGAIT_ALWAYS_INLINE Taped exp(const Taped& x) {
  const double e = std::exp(x.a);
  return Taped::unary(e, x, e);
}
LANDERGAIT_ALWAYS_INLINE Taped log(const Taped& x) { return Taped::unary(std::log(x.a), x, 1.0 / x.a); }
LANDERGAIT_ALWAYS_INLINE Taped sin(const Taped& x) { return Taped::unary(std::sin(x.a), x, std::cos(x.a)); }
LANDERGAIT_ALWAYS_INLINE Taped cos(const Taped& x) { return Taped::unary(std::cos(x.a), x, -std::sin(x.a)); }
LANDERGAIT_ALWAYS_INLINE Taped tan(const Taped& x) {
  const double t = std::tan(x.a);
  return Taped::unary(t, x, 1.0 + t * t);
}
LANDERGAIT_ALWAYS_INLINE Taped tanh(const Taped& x) {
  const double t = std::tanh(x.a);
  return Taped::unary(t, x, 1.0 - t * t);
}
LANDERGAIT_ALWAYS_INLINE Taped asin(const Taped& x) { return Taped::unary(std::asin(x.a), x, 1.0 / std::sqrt(1.0 - x.a * x.a)); }
LANDERGAIT_ALWAYS_INLINE Taped acos(const Taped& x) { return Taped::unary(std::acos(x.a), x, -1.0 / std::sqrt(1.0 - x.a * x.a)); }
LANDERGAIT_ALWAYS_INLINE Taped atan2(const Taped& y, const Taped& x) {
  const double r2 = x.a * x.a + y.a * y.a;
  return Taped::binary(std::atan2(y.a, x.a), y, x.a / r2, x, -y.a / r2);
}
// As ceres::abs: the slope is copysign(1, x), so -0 takes -1 (x.a < 0 would
// take +1 there and disagree with the Jets at a rate of exactly zero).
LANDERGAIT_ALWAYS_INLINE Taped abs(const Taped& x) { return std::signbit(x.a) ? -x : x; }
LANDERGAIT_ALWAYS_INLINE Taped fabs(const Taped& x) { return abs(x); }
LANDERGAIT_ALWAYS_INLINE Taped pow(const Taped& x, double p) { return Taped::unary(std::pow(x.a, p), x, p * std::pow(x.a, p - 1.0)); }
LANDERGAIT_ALWAYS_INLINE Taped pow(const Taped& x, const Taped& p) {
  const double v = std::pow(x.a, p.a);
  return Taped::binary(v, x, p.a * std::pow(x.a, p.a - 1.0), p, x.a > 0.0 ? v * std::log(x.a) : 0.0);
}
LANDERGAIT_ALWAYS_INLINE Taped hypot(const Taped& x, const Taped& y) { return sqrt(x * x + y * y); }
inline bool isfinite(const Taped& x) { return std::isfinite(x.a); }
inline bool isnan(const Taped& x) { return std::isnan(x.a); }
inline bool isinf(const Taped& x) { return std::isinf(x.a); }

/// The model's scalar hooks (scalar_ops.hpp, leg_dynamics.hpp), found by ADL.
LANDERGAIT_ALWAYS_INLINE Taped select(bool m, const Taped& x, const Taped& y) { return m ? x : y; }
/// Zero with no derivative: only a constant (a value on the tape may depend on an input).
inline bool exactly_zero(const Taped& x) { return x.constant() && x.a == 0.0; }

/// Makes `tape` the thread's active tape while in scope.
class ActiveTape {
 public:
  explicit ActiveTape(Tape& tape) : previous_(Tape::active()) { Tape::active() = &tape; }
  ~ActiveTape() { Tape::active() = previous_; }
  ActiveTape(const ActiveTape&) = delete;
  ActiveTape& operator=(const ActiveTape&) = delete;

 private:
  Tape* previous_;
};

}  // namespace autodiff
}  // namespace landergait

namespace Eigen {
template <> struct NumTraits<landergait::autodiff::Taped> : NumTraits<double> {
  using Real = landergait::autodiff::Taped;
  using NonInteger = landergait::autodiff::Taped;
  using Nested = landergait::autodiff::Taped;
  using Literal = landergait::autodiff::Taped;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 2, AddCost = 4, MulCost = 4 };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
};
template <typename BinaryOp> struct ScalarBinaryOpTraits<landergait::autodiff::Taped, double, BinaryOp> {
  using ReturnType = landergait::autodiff::Taped;
};
template <typename BinaryOp> struct ScalarBinaryOpTraits<double, landergait::autodiff::Taped, BinaryOp> {
  using ReturnType = landergait::autodiff::Taped;
};
}  // namespace Eigen
