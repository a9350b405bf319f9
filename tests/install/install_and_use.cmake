# Install LanderGait into a scratch prefix, then configure, build and run
# outside projects against it with find_package(LanderGait COMPONENTS ...).
#   BUILD_DIR     a built tree to install; or, with SHARED=ON, PROJECT_DIR is
#                 configured and built afresh with BUILD_SHARED_LIBS=ON
#   SOURCE_DIR    the outside project (examples/outside_project, COMPONENTS core)
#   WORK_DIR      scratch folder
# Checks: the COMPONENTS core program's link line names no Ceres, NLopt, Ipopt
# (nor glog, gflags, SuiteSparse), configuring it finds no Ceres, a program
# using COMPONENTS problems builds and runs, and shared builds link the
# shared libraries.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

if(SHARED)
  set(BUILD_DIR ${WORK_DIR}/shared-build)
  set(launcher)
  if(LAUNCHER)
    set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
  endif()
  run("configuring the shared build" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${BUILD_DIR} -DCMAKE_BUILD_TYPE=Release
      -DBUILD_SHARED_LIBS=ON -DLANDERGAIT_BUILD_TESTS=OFF -DLANDERGAIT_BUILD_BENCHMARKS=OFF
      -DLANDERGAIT_BUILD_EXAMPLES=OFF -DLANDERGAIT_BUILD_PYTHON=OFF -DLANDERGAIT_BUILD_FUZZERS=OFF ${launcher})
  run("building the shared libraries" ${CMAKE_COMMAND} --build ${BUILD_DIR} -j2)
endif()
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# Internal headers stay out of the installed API.
foreach(h sample_block.hpp sample_cost_adjoint.hpp simd_batch.hpp simd_math.hpp)
  if(EXISTS ${prefix}/include/landergait/${h})
    message(FATAL_ERROR "internal header installed: include/landergait/${h}")
  endif()
endforeach()

# COMPONENTS core: Eigen and yaml-cpp only.
run("configuring the outside project" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G "Unix Makefiles"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
if(run_output MATCHES "[Cc]eres|METIS|NLopt|[Ii]popt")
  message(FATAL_ERROR "configuring a COMPONENTS core project looked for solver libraries:\n${run_output}")
endif()
run("building the outside project" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
file(READ ${WORK_DIR}/build/CMakeFiles/uses_landergait.dir/link.txt link_line)
string(TOLOWER "${link_line}" link_lower)
if(link_lower MATCHES "(ceres|nlopt|ipopt|glog|gflags|suitesparse|cholmod|landergait_optim)")
  message(FATAL_ERROR "the COMPONENTS core link line names ${CMAKE_MATCH_1}:\n${link_line}")
endif()
if(SHARED AND NOT link_line MATCHES "liblandergait_core\\.so")
  message(FATAL_ERROR "a shared build's program does not link liblandergait_core.so:\n${link_line}")
endif()
message(STATUS "COMPONENTS core link line: ${link_line}")
run("the outside program" ${WORK_DIR}/build/uses_landergait)
message("${run_output}")

# COMPONENTS problems (brings core and optim): the build info through the studies' library.
file(WRITE ${WORK_DIR}/problems/CMakeLists.txt "cmake_minimum_required(VERSION 3.20)
project(uses_problems LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(LanderGait REQUIRED COMPONENTS problems)
add_executable(uses_problems main.cpp)
target_link_libraries(uses_problems PRIVATE LanderGait::problems)
")
file(WRITE ${WORK_DIR}/problems/main.cpp "#include <landergait/build_info.hpp>
#include <landergait/problems/study.hpp>
#include <iostream>
int main() {
  std::cout << landergait::format_build_info(landergait::build_info());
  return landergait::problems::file_safe(\"nlopt:mlsl(slsqp)\") == \"nlopt-mlsl-slsqp\" ? 0 : 1;
}
")
run("configuring the COMPONENTS problems project" ${CMAKE_COMMAND} -S ${WORK_DIR}/problems -B ${WORK_DIR}/problems/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("building the COMPONENTS problems project" ${CMAKE_COMMAND} --build ${WORK_DIR}/problems/build)
run("the COMPONENTS problems program" ${WORK_DIR}/problems/build/uses_problems)
message("${run_output}")

# An unknown component is a clear configure error.
file(WRITE ${WORK_DIR}/bogus/CMakeLists.txt "cmake_minimum_required(VERSION 3.20)
project(bogus LANGUAGES CXX)
find_package(LanderGait REQUIRED COMPONENTS bogus)
")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/bogus -B ${WORK_DIR}/bogus/build -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc OR NOT "${out}${err}" MATCHES "unknown component 'bogus'")
  message(FATAL_ERROR "find_package(LanderGait COMPONENTS bogus) did not fail clearly:\n${out}\n${err}")
endif()
message("install test passed (${prefix})")
