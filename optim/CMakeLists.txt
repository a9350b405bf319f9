landergait_library(landergait_optim optim)
# run_record.hpp exposes nlohmann::json; the solvers stay private.
target_link_libraries(landergait_optim PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt PkgConfig::IPOPT)
