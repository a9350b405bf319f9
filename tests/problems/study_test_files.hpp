#pragma once
// Files for the study tests: a fresh temporary path per test process, and
// reading a written file back.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace study_test {

/// /tmp/landergait_<name>_<pid>, removed (not created).
inline std::filesystem::path temp_path(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("landergait_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace study_test
