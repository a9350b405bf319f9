#pragma once
// Problem types that studies and benchmarks share. A study (or benchmark)
// file names its problem in 'problem.type'; the type reads its own
// 'problem' section with the strict YAML reader and builds, at each sweep
// point, a StudyProblem: the immutable description that solvers run on,
// that results are compared against (its reference point) and that writes
// its own solution files. Registered types: "swing_via_points" and
// "gait_timing"; users register more from C++ (register_study_problem_type).
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/model/lander_model.hpp"
#include "landergait/optim/problem.hpp"
#include "landergait/problems/swing_point_report.hpp"
#include "landergait/common/yaml_reader.hpp"

namespace landergait::problems {

/// A point in the user's terms (NamedQuantity list, active bounds and rows).
using PointReport = SwingPointReport;

/// A problem at one sweep point. Immutable: shared by parallel runs.
class StudyProblem {
 public:
  virtual ~StudyProblem() = default;

  /// The type's name ('problem.type').
  virtual std::string type() const = 0;
  /// A fresh, independent optim::Problem (one per run or worker process).
  virtual std::unique_ptr<optim::Problem> make_problem() const = 0;
  /// Checks that make the problem meaningless before any solver runs: the
  /// reference point must give a finite objective, smoothing widths must be
  /// small against the reference's own actuator speeds and powers. Throws
  /// InputError, its message prefixed by `context` (file, sweep point).
  virtual void check(const std::string& context) const = 0;

  /// The point solutions are compared with, in make_problem()'s layout:
  /// the paper's via points (swing), the hand-written baseline gait (gait timing).
  virtual Eigen::VectorXd reference_point() const = 0;
  virtual std::string reference_name() const = 0;  ///< "paper", "baseline"
  /// Unit of the objective as reported ("J", "J/m").
  virtual std::string objective_unit() const = 0;
  /// The objective at x without smoothing: what summaries and tables report.
  virtual double exact_objective(const Eigen::VectorXd& x) const = 0;

  /// x in the user's terms: the variables by name and unit (not the
  /// solver's internal parametrisation), derived figures (e.g. the energy
  /// split), and the bounds and constraint rows active at x, each named by
  /// what it limits and where (phase, leg, time).
  virtual PointReport describe(const Eigen::VectorXd& x) const = 0;

  /// The solution's time series at x as CSV, in a form the command line
  /// reads back; returns exact_objective(x). Throws OutputError on a write
  /// failure, InputError when x cannot be evaluated.
  virtual double write_solution(const std::filesystem::path& file, const Eigen::VectorXd& x) const = 0;

  /// One line for the summary's header (e.g. "swing_via_points, leg 1, K = 3 ...").
  virtual std::string summary() const { return type(); }

  /// The smoothing of the optimised objective (exact_objective() has none).
  /// Default: disabled, for types whose objective is smooth already.
  virtual Smoothing smoothing() const {
    Smoothing none;
    none.enabled = false;
    return none;
  }
  /// The same problem with other smoothing widths, for the smoothing
  /// continuation (docs/studies.md): tighten and re-solve from the last
  /// point until the smoothed objective matches the exact one. nullptr
  /// (the default): the type has no continuation.
  virtual std::shared_ptr<const StudyProblem> with_smoothing(const Smoothing& /*smoothing*/) const { return nullptr; }

  /// The type's labelled sweep axes (StudySweepAxis::labels) that this
  /// problem's own options ask to run over every value, e.g. gait_timing's
  /// 'leg_order: all': the study sweeps them as if 'sweeps' named them.
  virtual std::vector<std::string> implied_sweeps() const { return {}; }
  /// Names of describe() quantities the summary's "Best over the sweep"
  /// table shows beside the objective (e.g. "cycle_time").
  virtual std::vector<std::string> headline_quantities() const { return {}; }
};

/// A sweep axis a type offers by name besides key paths (docs/studies.md,
/// "sweeps"), e.g. swing_via_points' "duration", which also scales the
/// start times. Values lie in (lowest, highest].
struct StudySweepAxis {
  std::string name;   ///< the key under 'sweeps'
  std::string unit;   ///< "s", "m"
  double lowest = 0.0, highest = 0.0;
  /// An axis of choices: values are 1..labels.size(), value k labelled labels[k - 1] (e.g. "1-3-2-4").
  std::vector<std::string> labels;
};

/// What every problem type builds from, besides its own section.
struct StudyProblemInputs {
  LanderModel lander;        ///< the study's lander at the sweep point (gravity applied)
  EnergyOptions energy;      ///< the study's 'energy' section
  std::string base_dir;      ///< resolves files the section names (e.g. a gait file)
  std::string context;       ///< "study.yaml: sweep point 2 (gravity=mars)", for messages
  std::string source;        ///< the study (or benchmark) file, for messages
  std::string smoothing_location;  ///< "file:line" of 'energy.smoothing'; empty: the defaults apply
  /// Values of the type's own sweep axes at this point (sweep_axes() names), to apply after reading.
  std::vector<std::pair<std::string, double>> axis_values;
  /// Opens a YAML file that the section names (relative to base_dir) with
  /// this sweep point's key-path values applied: types read their files
  /// through it (open_problem_file), so sweeps reach into them. Valid during build() only.
  std::function<YamlReader(const std::string& path)> open_yaml;
};

/// A YAML file that a 'problem' section names (relative to inputs.base_dir):
/// through inputs.open_yaml when it is set (studies: sweeps reach into the
/// file), else read as it is on disk.
inline YamlReader open_problem_file(const StudyProblemInputs& inputs, const std::string& path) {
  if (inputs.open_yaml) return inputs.open_yaml(path);
  const std::filesystem::path p(path);
  return YamlReader::from_file(p.is_relative() ? (std::filesystem::path(inputs.base_dir) / p).string() : path);
}

class StudyProblemType {
 public:
  virtual ~StudyProblemType() = default;
  /// 'problem.type' in study and benchmark files, e.g. "swing_via_points".
  virtual std::string name() const = 0;
  /// One line for `lander-gait` listings and error messages.
  virtual std::string description() const = 0;
  /// Read the 'problem' section (`section` is at 'problem'; every key is
  /// read or rejected as unknown, 'type' included) and build the problem.
  /// Throws InputError naming the file, line and key path.
  virtual std::shared_ptr<const StudyProblem> build(YamlReader& section, const StudyProblemInputs& inputs) const = 0;
  /// The named sweep axes this type applies itself (inputs.axis_values), in nesting order.
  virtual std::vector<StudySweepAxis> sweep_axes() const { return {}; }
};

/// Add a type. Throws std::invalid_argument when the name is taken.
void register_study_problem_type(std::shared_ptr<const StudyProblemType> type);
/// The registered type of that name. Throws InputError listing the known names.
const StudyProblemType& study_problem_type(const std::string& name);
/// Registered names, sorted.
std::vector<std::string> study_problem_types();

}  // namespace landergait::problems
