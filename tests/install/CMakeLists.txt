# Install the build into a scratch prefix, then configure, build and run
# outside projects against it with find_package(LanderGait COMPONENTS ...):
# this (static or shared) build, and a fresh shared build of the libraries.
add_test(NAME install_and_use_from_outside_project
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/outside_project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/outside
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_use.cmake)
set_tests_properties(install_and_use_from_outside_project PROPERTIES TIMEOUT 900
  PASS_REGULAR_EXPRESSION "gait cycle: [0-9.]+ J per cycle, [0-9.]+ J/m, stability margin >= 0[.][0-9]+ m\npeak actuator force along the paper step: [-0-9.]+ N.*install test passed")
if(NOT BUILD_SHARED_LIBS)
  add_test(NAME install_and_use_shared_libraries
    COMMAND ${CMAKE_COMMAND}
      -DSHARED=ON -DPROJECT_DIR=${PROJECT_SOURCE_DIR} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/outside_project
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/outside-shared
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_use.cmake)
  set_tests_properties(install_and_use_shared_libraries PROPERTIES TIMEOUT 2400 RUN_SERIAL ON
    PASS_REGULAR_EXPRESSION "gait cycle: [0-9.]+ J per cycle, [0-9.]+ J/m, stability margin >= 0[.][0-9]+ m\npeak actuator force along the paper step: [-0-9.]+ N.*install test passed")
endif()
