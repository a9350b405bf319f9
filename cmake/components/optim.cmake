# LanderGait::optim: problem interface and solver adapters. The solvers are
# private, but a static library still needs them on its consumer's link line.
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(nlohmann_json 3.11)
find_dependency(Threads)
if(NOT LanderGait_SHARED_LIBS)
  find_dependency(NLopt)
  find_dependency(PkgConfig)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
