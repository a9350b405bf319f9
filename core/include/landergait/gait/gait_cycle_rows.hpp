#pragma once
// What an optimiser constrains over a crawl cycle, sample by sample, with
// the exact derivatives w.r.t. the gait parameters (gait_parameter_names):
// every support edge's signed distance to the centre of mass (the stability
// margin is their minimum), every stance foot's normal force and
// friction-cone margin, every leg's 24 limit margins (sample_terms.hpp) and
// its conditioning, and the swing foot's clearance. Computed by the same
// templated per-sample code as the cycle's energy (GaitCycleEvaluator::
// evaluate_rows; docs/gait-timing.md).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace landergait {

enum class CycleRowKind {
  SupportEdge,     ///< m, signed distance of the centre of mass from one support edge's line (inside +)
  NormalForce,     ///< N, stance foot: F . n
  FrictionMargin,  ///< N, stance foot: mu F_n - |F_t|
  LegMargin,       ///< a SampleTerms margin (m, N, W, rad): index = margin offset 0..23
  Conditioning,    ///< 1, max_condition_number - cond(db/dp)
  Clearance,       ///< m, swing foot above the ground minus the envelope 4u(1-u) h (interior samples)
};

/// Which rows a cycle has.
struct CycleRowOptions {
  bool support_edges = true;
  bool contact = true;
  std::vector<int> leg_margins = all_leg_margins();  ///< SampleTerms margin offsets (0..23) per leg and sample
  bool conditioning = true;
  bool clearance = true;
  double clearance_height = 0.0;  ///< m, h: the envelope's height at mid-swing (0: above the ground)
  static std::vector<int> all_leg_margins() {
    std::vector<int> v;
    for (int m = 0; m < 24; ++m) v.push_back(m);
    return v;
  }
};

struct CycleRow {
  CycleRowKind kind = CycleRowKind::SupportEdge;
  int phase = 0;
  int sample = 0;  ///< within the phase, 0..samples_per_phase (time = start + sample / N duration)
  int leg = -1;    ///< stance foot, limited leg or swing leg; first foot of a support edge
  int index = 0;   ///< margin offset (LegMargin), second foot of a support edge
};

/// Rows of one phase: contiguous, sample-major; they depend on the phase's
/// own parameters only (its duration, its body places, its swing's via points).
struct CyclePhaseRows {
  int first_row = 0, row_count = 0;
  std::vector<int> parameters;              ///< gait parameter indices, ascending
  std::vector<std::array<int, 2>> edges;    ///< support edges (legs), counter-clockwise
};

/// The rows of a gait's cycle: fixed by its structure (leg order, sample
/// count, via-point counts), the same for every parameter value.
struct CycleRowLayout {
  CycleRowOptions options;
  std::vector<CycleRow> rows;
  std::vector<CyclePhaseRows> phases;
  int parameter_count = 0;
  /// "stability edge rear_left-front_left", "normal_force", "force_f2", ...
  std::string row_what(int row, const std::vector<std::string>& leg_names) const;
};

/// Smoothed energy and row values, with their derivatives when asked.
struct CycleRowsResult {
  double energy = 0.0;               ///< J per cycle, smoothed terms
  Eigen::VectorXd energy_gradient;   ///< dE/dtheta (derivatives only)
  Eigen::VectorXd values;            ///< one per layout row
  Eigen::VectorXd times;             ///< s, the sample time of each row
  /// Per phase: d rows / d theta[phase.parameters] (row_count x parameters), derivatives only.
  std::vector<Eigen::MatrixXd> phase_jacobians;
  Eigen::MatrixXd dense_jacobian() const;  ///< rows x parameter_count (tests)
  int parameter_count = 0;
  const CycleRowLayout* layout = nullptr;
};

}  // namespace landergait
