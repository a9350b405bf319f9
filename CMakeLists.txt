cmake_minimum_required(VERSION 3.20)
project(LanderGait VERSION 0.1.0 LANGUAGES CXX)

# C++17, not 20: Debian's Simbody 3.7 headers fail as C++20 (ambiguous operator==).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LANDERGAIT_BUILD_TESTS "Build the test suite" ON)
option(LANDERGAIT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LANDERGAIT_BUILD_EXAMPLES "Build the examples" ON)
option(LANDERGAIT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
include(cmake/Fuzzing.cmake)
option(BUILD_SHARED_LIBS "Build the LanderGait libraries as shared libraries" OFF)

include(GNUInstallDirs)
include(cmake/LanderGaitTargets.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of a results folder's inputs
include(cmake/Sleef.cmake)

if(LANDERGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(fitting)
add_subdirectory(problems)
if(LANDERGAIT_FUZZ)
  add_subdirectory(fuzz)
endif()

# Python bindings (docs/python.md): on when Debian's pybind11 and NumPy are
# found for /usr/bin/python3 (not whichever python is first on PATH).
option(LANDERGAIT_BUILD_PYTHON "Build the Python module when pybind11 and NumPy are found" ON)
if(LANDERGAIT_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND Python_NumPy_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "Python module skipped: needs pybind11-dev, python3-pybind11, python3-numpy, python3-dev")
  endif()
endif()

if(LANDERGAIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LANDERGAIT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LANDERGAIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- install and export: find_package(LanderGait) from outside ----
# (each library's component is exported by landergait_library)
include(CMakePackageConfigHelpers)
get_property(LANDERGAIT_COMPONENTS GLOBAL PROPERTY LANDERGAIT_COMPONENTS)
configure_package_config_file(cmake/LanderGaitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/LanderGaitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LanderGait)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LanderGaitConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LanderGaitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/LanderGaitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LanderGait)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/landergait)
