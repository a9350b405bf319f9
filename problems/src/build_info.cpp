#include "landergait/build_info.hpp"

#include <sstream>

#include "landergait/energy/energy_evaluator.hpp"

// Defined in the source generated at build time from the checkout (cmake/GitCommit.cmake).
namespace landergait::detail {
extern const char* const kGitCommit;
}

namespace landergait {

BuildInfo build_info() {
  BuildInfo info;
  info.version = LANDERGAIT_VERSION;
  info.git_commit = detail::kGitCommit;
  info.build_type = LANDERGAIT_BUILD_TYPE;
  info.compiler = LANDERGAIT_COMPILER;
  info.shared_libraries = LANDERGAIT_SHARED_LIBS;
  info.ipopt = LANDERGAIT_IPOPT_VERSION;
  info.nlopt = LANDERGAIT_NLOPT_VERSION;
  info.ceres = LANDERGAIT_CERES_VERSION;
  info.eigen = LANDERGAIT_EIGEN_VERSION;
  info.yaml_cpp = LANDERGAIT_YAMLCPP_VERSION;
  info.kernel = sample_kernel_in_use();
  info.kernels_built = sample_kernels_built();
  return info;
}

std::string format_build_info(const BuildInfo& info) {
  std::ostringstream out;
  out << "lander-gait " << info.version << " (commit " << info.git_commit << ")\n"
      << "build: " << info.build_type << ", " << info.compiler << ", "
      << (info.shared_libraries ? "shared" : "static") << " libraries\n"
      << "sample kernel: " << info.kernel << " (built:";
  for (const std::string& k : info.kernels_built) out << " " << k;
  out << ")\n"
      << "Ipopt: " << info.ipopt << "\n"
      << "NLopt: " << info.nlopt << "\n"
      << "Ceres: " << info.ceres << "\n"
      << "Eigen: " << info.eigen << "\n"
      << "yaml-cpp: " << info.yaml_cpp << "\n";
  return out.str();
}

}  // namespace landergait
