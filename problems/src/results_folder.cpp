#include "results_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "landergait/common/file_output.hpp"
#include "landergait/common/input_error.hpp"

namespace landergait::problems::detail {

namespace fs = std::filesystem;

namespace {

// What a study run writes besides the files it lists: an interrupted or
// killed run may not have listed them yet.
const char* const kOwnFiles[] = {"summary.md", "summary.json", "provenance.json", "runs.csv", "runs.json"};
const char* const kOwnFolders[] = {"trajectories", "plots", "inputs"};

struct Marker {
  bool present = false;
  std::string identity;
  std::vector<std::string> files;
};

Marker read_marker(const fs::path& folder) {
  Marker m;
  std::ifstream in(folder / ResultsFolder::kMarkerFile);
  if (!in) return m;
  m.present = true;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("study: ", 0) == 0) m.identity = line.substr(7);
    if (line.rfind("file: ", 0) == 0) m.files.push_back(line.substr(6));
  }
  return m;
}

bool own_name(const std::string& name) {
  if (name == ResultsFolder::kLockFile || name == ResultsFolder::kMarkerFile) return true;
  for (const char* f : kOwnFiles)
    if (name == f || name.rfind(std::string(f) + ".tmp", 0) == 0) return true;
  for (const char* f : kOwnFolders)
    if (name == f) return true;
  return false;
}

/// A relative path inside the folder (a marker cannot make us delete elsewhere).
bool inside(const std::string& relative) {
  const fs::path p = fs::path(relative).lexically_normal();
  return !relative.empty() && p.is_relative() && *p.begin() != "..";
}

}  // namespace

void ResultsFolder::lock() {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw OutputError(folder_.string() + ": cannot create the results folder: " + ec.message());
  const fs::path lock = folder_ / kLockFile;
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw OutputError(folder_.string() + ": cannot write in the results folder: " + std::strerror(errno));
  // flock: released by the kernel however this process ends.
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (error == EWOULDBLOCK)
      throw OutputError(folder_.string() + ": in use by another study that is running now; wait for it to finish or choose another --output");
    throw OutputError(folder_.string() + ": cannot lock the results folder: " + std::strerror(error));
  }
}

ResultsFolder::ResultsFolder(const fs::path& folder, const std::string& identity, Resume) : folder_(folder), identity_(identity) {
  lock();
  const Marker marker = read_marker(folder_);
  std::error_code ec;
  const bool has_results = marker.present || fs::exists(folder_ / "runs.json", ec);
  if (has_results && !(marker.present && marker.identity == identity_)) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError(folder_.string() + ": --resume: holds the results of " +
                      (marker.present ? "another study (" + marker.identity + ")" : std::string("an unknown study")) +
                      ", not of this one; resume it with its own study file, or choose another --output");
  }
  if (!marker.present) record({});
}

ResultsFolder::ResultsFolder(const fs::path& folder, const std::string& identity, bool force)
    : folder_(folder), identity_(identity) {
  lock();
  std::error_code ec;
  try {
    const Marker marker = read_marker(folder_);
    std::vector<std::string> foreign;
    for (const fs::directory_entry& e : fs::directory_iterator(folder_)) {
      const std::string name = e.path().filename().string();
      if (!own_name(name)) foreign.push_back(name);
    }
    const bool ours = marker.present && marker.identity == identity_;
    const bool has_results = marker.present || fs::exists(folder_ / "runs.csv") || fs::exists(folder_ / "summary.md");
    if (!force && has_results && !ours)
      throw OutputError(folder_.string() + ": holds the results of " +
                        (marker.present ? "another study (" + marker.identity + ")" : std::string("an earlier study")) +
                        "; use --force to replace them, or choose another --output");
    if (!force && !foreign.empty())
      throw OutputError(folder_.string() + ": not empty (" + foreign.front() + (foreign.size() > 1 ? " and " + std::to_string(foreign.size() - 1) + " more" : "") +
                        " not written by lander-gait); use --force to write there anyway, or choose another --output");
    // Clear what a study wrote here before: stale files would pass for this run's.
    for (const std::string& f : marker.files)
      if (inside(f)) fs::remove(folder_ / f, ec);
    for (const char* f : kOwnFiles) fs::remove(folder_ / f, ec);
    for (const char* f : kOwnFolders) fs::remove_all(folder_ / f, ec);
    std::ostringstream m;
    m << "lander-gait results folder\nstudy: " << identity_ << "\n";
    write_file_atomically((folder_ / kMarkerFile).string(), m.str());
  } catch (...) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

ResultsFolder::~ResultsFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void ResultsFolder::record(const std::vector<std::string>& files) const {
  std::ostringstream m;
  m << "lander-gait results folder\nstudy: " << identity_ << "\n";
  for (const std::string& f : files) m << "file: " << f << "\n";
  write_file_atomically((folder_ / kMarkerFile).string(), m.str());
}

}  // namespace landergait::problems::detail
