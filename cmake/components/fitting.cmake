# LanderGait::fitting: friction identification with Ceres (needs core).
landergait_component(core)
if(NOT LanderGait_SHARED_LIBS)
  find_dependency(Ceres)
  find_dependency(yaml-cpp)
endif()
