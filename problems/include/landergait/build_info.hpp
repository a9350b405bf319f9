#pragma once
// What this build of LanderGait is: its version and commit, the libraries it
// was built against and the sample kernel it runs, for `lander-gait
// --version` and for records that must say how they were produced.
#include <string>
#include <vector>

namespace landergait {

struct BuildInfo {
  std::string version;                     ///< project version, e.g. "0.1.0"
  std::string git_commit;                  ///< abbreviated commit, "-dirty" if modified; "unknown" outside a checkout
  std::string build_type;                  ///< CMake build type, e.g. "Release"
  std::string compiler;                    ///< e.g. "GNU 12.2.0"
  bool shared_libraries = false;           ///< built with BUILD_SHARED_LIBS
  std::string ipopt, nlopt, ceres, eigen;  ///< library versions the build was configured with
  std::string yaml_cpp;                    ///< likewise
  std::string kernel;                      ///< the sample kernel that runs on this CPU ("avx2", "baseline")
  std::vector<std::string> kernels_built;  ///< every kernel compiled in
};

BuildInfo build_info();

/// Multi-line text, one "name: value" a line (what `lander-gait --version` prints).
std::string format_build_info(const BuildInfo& info);

}  // namespace landergait
