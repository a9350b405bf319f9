# Fuzzing: when clang++ with libFuzzer is on the machine, the libFuzzer
# targets of fuzz/ are built in a second, clang-instrumented build of this
# source tree (build/fuzz), and ctest runs each for a short smoke run.
# LANDERGAIT_FUZZ=ON is that inner build; never set it by hand in a GCC build.
option(LANDERGAIT_FUZZ "This build is the clang libFuzzer build (fuzz/)" OFF)
option(LANDERGAIT_BUILD_FUZZERS "Build the libFuzzer targets when clang with libFuzzer is found" ON)
set(LANDERGAIT_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds of each fuzz target's smoke run in ctest")

if(LANDERGAIT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  return()
endif()

set(LANDERGAIT_FUZZERS_FOUND OFF)
if(LANDERGAIT_BUILD_FUZZERS)
  find_program(LANDERGAIT_CLANGXX NAMES clang++ clang++-14)
  if(LANDERGAIT_CLANGXX)
    # libFuzzer is a separate runtime (libclang-rt-14-dev on Debian): try it.
    set(probe_dir ${CMAKE_BINARY_DIR}/fuzz-probe)
    file(WRITE ${probe_dir}/probe.cpp
      "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
    execute_process(COMMAND ${LANDERGAIT_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp -o ${probe_dir}/probe
                    RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
    if(probe_result EQUAL 0)
      set(LANDERGAIT_FUZZERS_FOUND ON)
    endif()
  endif()
endif()
if(NOT LANDERGAIT_FUZZERS_FOUND)
  message(STATUS "LanderGait: no clang++ with libFuzzer: fuzz targets not built")
  return()
endif()
message(STATUS "LanderGait: fuzz targets in ${CMAKE_BINARY_DIR}/fuzz (clang: ${LANDERGAIT_CLANGXX})")

include(ExternalProject)
set(LANDERGAIT_FUZZ_BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz)
set(fuzz_launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(fuzz_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
# With Makefiles, $(MAKE) shares the outer build's job slots (-j2 stays -j2).
if(CMAKE_GENERATOR MATCHES "Makefiles")
  set(fuzz_build $(MAKE) fuzzers)
else()
  set(fuzz_build ${CMAKE_COMMAND} --build <BINARY_DIR> --target fuzzers)
endif()
ExternalProject_Add(landergait_fuzzers
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${LANDERGAIT_FUZZ_BINARY_DIR}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${LANDERGAIT_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLANDERGAIT_FUZZ=ON
             -DLANDERGAIT_BUILD_TESTS=OFF -DLANDERGAIT_BUILD_BENCHMARKS=OFF -DLANDERGAIT_BUILD_EXAMPLES=OFF ${fuzz_launcher}
  BUILD_COMMAND ${fuzz_build}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD ON)
