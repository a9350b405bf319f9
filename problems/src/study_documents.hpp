#pragma once
// Internal: the YAML documents one sweep point reads (the study file, and the
// lander or problem files it names), with the point's key-path values
// applied before the strict read, so every range check of the readers holds
// for swept values too (docs/studies.md, "Key-path sweeps").
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "landergait/problems/study.hpp"
#include "landergait/common/yaml_reader.hpp"

namespace landergait::problems::detail {

/// The key-path roots a sweep may change: the rest of a study (solvers,
/// seeds, jobs) is the same at every point.
extern const char* const kKeyPathRoots;

class PointDocuments {
 public:
  /// Parses the study text (`source` names it, `base_dir` resolves files).
  PointDocuments(const std::string& text, const std::string& source, const std::string& base_dir);

  /// The study document's root, for the study reader.
  YamlReader study();
  const std::string& base_dir() const { return base_dir_; }

  /// Sets the number at `path` ("lander.body.mass_properties.mass",
  /// "problem.start[1].time"). A scalar on the way that names a file (a path
  /// relative to the study's folder, or `embedded` for the lander) is
  /// followed into that file; a missing last key is added (the strict read
  /// then accepts or rejects it). Throws InputError (without location) when
  /// the path does not parse, leaves the study's sections, runs into a list
  /// index or a value that is not a map, or ends at a value that is not a number.
  void apply(const std::string& path, double value);

  /// A file the study names (relative to its folder), as the readers open it:
  /// with the values applied when a key path reached it. `embedded` names
  /// the reference lander.
  YamlReader open(const std::string& name);

  /// Files that values were applied to but that no reader opened.
  std::vector<std::string> unread() const;
  /// The files on disk that a reader opened (resolved paths; not `embedded`).
  std::vector<std::string> read_files() const;

 private:
  struct File {
    YAML::Node root;
    std::string shown;   ///< the name messages use
    bool changed = false, read = false;
  };
  File& file(const std::string& name);
  std::string key(const std::string& name) const;

  YAML::Node study_;
  std::string source_, base_dir_;
  std::map<std::string, File> files_;  ///< by resolved path
};

/// What a sweep point reads from its documents.
struct PointModel {
  LanderModel lander;
  std::string lander_source;
  EnergyOptions energy;
  std::string smoothing_location;
  std::string problem_type;
  std::shared_ptr<const StudyProblem> problem;
};

/// The lander, energy and problem sections of `docs` (study_reader.cpp);
/// `point` (null: the file as it is) gives the gravity and the problem
/// type's own axis values. `context` prefixes the problem type's messages.
PointModel read_point(PointDocuments& docs, const std::string& source, const std::string& context, const SweepPoint* point);

/// The study at a sweep point (study_sweep.cpp): the file as it is when
/// nothing is swept, else re-read with the point's values. Throws InputError
/// prefixed by "file: sweep point N (label)".
PointModel model_at(const Study& study, const SweepPoint& point);

}  // namespace landergait::problems::detail
