#pragma once
// A study's results folder: locked for the run (a second study into the
// same folder is refused, not mixed in), and marked with the study that
// wrote it, so a rerun clears its own earlier files and a folder written by
// another study (or holding other files) is refused unless forced.
// docs/studies.md, "The results folder".
#include <filesystem>
#include <string>
#include <vector>

namespace landergait::problems::detail {

class ResultsFolder {
 public:
  /// Creates the folder, takes its lock and clears the files an earlier run
  /// of a lander-gait study wrote there. Throws OutputError when another
  /// process holds the lock, or when the folder holds another study's
  /// results or other files and `force` is false.
  ResultsFolder(const std::filesystem::path& folder, const std::string& study_identity, bool force);
  /// Resume: the same lock, nothing cleared; a folder that holds another
  /// study's results is refused (OutputError), an absent or empty one accepted.
  struct Resume {};
  ResultsFolder(const std::filesystem::path& folder, const std::string& study_identity, Resume);
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  /// Records the files this run wrote (relative to the folder) in the marker.
  void record(const std::vector<std::string>& files) const;

  static constexpr const char* kLockFile = ".lander-gait.lock";
  static constexpr const char* kMarkerFile = ".lander-gait-study";

 private:
  void lock();
  std::filesystem::path folder_;
  std::string identity_;
  int lock_fd_ = -1;
};

}  // namespace landergait::problems::detail
