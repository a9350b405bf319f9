# SLEEF (Debian: libsleef-dev), optional: only the measurement of the private
# vector libm simd_math.hpp against it uses it (benchmarks/bench_simd_math,
# tests/core/simd_math_test.cpp's SleefMath tests; benchmarks/README.md).
# Debian ships a pkg-config file but no CMake config, so it is found by path
# (the header is in the multiarch include directory).
find_path(SLEEF_INCLUDE_DIR sleef.h)
find_library(SLEEF_LIBRARY sleef)
if(SLEEF_INCLUDE_DIR AND SLEEF_LIBRARY AND NOT TARGET Sleef::sleef)
  add_library(Sleef::sleef UNKNOWN IMPORTED)
  set_target_properties(Sleef::sleef PROPERTIES IMPORTED_LOCATION "${SLEEF_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${SLEEF_INCLUDE_DIR}")
  message(STATUS "SLEEF found (${SLEEF_LIBRARY}): measuring simd_math.hpp against it")
endif()
