# One place for the project's warning flags and library targets.
function(landergait_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# A project library from <dir>/src/*.cpp with public headers in <dir>/include,
# aliased LanderGait::<export_name>, installed and exported as the package
# component <export_name> (its targets file; its dependencies are listed in
# cmake/components/<export_name>.cmake). Static or shared per BUILD_SHARED_LIBS.
function(landergait_library target export_name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(${target} ${sources} ${ARGN})
  add_library(LanderGait::${export_name} ALIAS ${target})
  # No <target>_EXPORTS define: static and shared objects compile alike (ccache
  # reuses them), and symbols are visible by default. Installed shared
  # libraries find each other next to themselves.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} DEFINE_SYMBOL "" INSTALL_RPATH "$ORIGIN")
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  landergait_warnings(${target})
  install(TARGETS ${target} EXPORT LanderGait-${export_name}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT LanderGait-${export_name}Targets NAMESPACE LanderGait::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LanderGait)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/components/${export_name}.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LanderGait/components)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY LANDERGAIT_COMPONENTS ${export_name})
endfunction()
