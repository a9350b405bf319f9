find_package(GTest REQUIRED)
include(GoogleTest)

# Seconds per test. A sanitizer build (Debug, instrumented) runs the longest
# optimisation tests about 50 times slower than Release.
if(LANDERGAIT_SANITIZE)
  set(LANDERGAIT_TEST_TIMEOUT 3600)
else()
  set(LANDERGAIT_TEST_TIMEOUT 600)
endif()

# One GoogleTest executable per folder; a new *_test.cpp in a folder joins it.
function(landergait_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    LANDERGAIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  landergait_warnings(${name})
  # Tests run Batch<4> and Batch<8> on the baseline target too; GCC's note
  # that passing such vectors by value has another ABI with AVX is moot for
  # code that never crosses instruction sets (simd_math.hpp).
  target_compile_options(${name} PRIVATE -Wno-psabi)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${LANDERGAIT_TEST_TIMEOUT})
endfunction()

# test_core checks the model with ceres::Jet and the internal kernels too.
landergait_test_suite(test_core core landergait_core_internal Ceres::ceres)
if(TARGET Sleef::sleef)  # simd_math_test.cpp measures SLEEF on its arguments too (cmake/Sleef.cmake)
  target_sources(test_core PRIVATE core/sleef_avx2.cpp)
  set_source_files_properties(core/sleef_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_link_libraries(test_core PRIVATE Sleef::sleef)
  target_compile_definitions(test_core PRIVATE LANDERGAIT_HAVE_SLEEF)
endif()
landergait_test_suite(test_allocations allocations landergait_core)
landergait_test_suite(test_optim optim landergait_optim landergait_core)
landergait_test_suite(test_problems problems landergait_problems)
landergait_test_suite(test_fitting fitting landergait_fitting)
add_subdirectory(virtual_prototype)
add_subdirectory(install)
add_subdirectory(cli)
add_subdirectory(docs)
if(TARGET _landergait)  # the Python module (python/)
  add_subdirectory(python)
endif()

# The AVX2 kernel shares no code with the rest of the library (tests/isa).
if(CMAKE_NM)
  add_test(NAME isa_kernel_shares_no_code
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} "-DOBJECTS=$<TARGET_OBJECTS:landergait_core>"
            "-DAVX2=$<AND:$<BOOL:${LANDERGAIT_AVX2_KERNEL}>,$<CONFIG:Release,RelWithDebInfo,MinSizeRel>>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/isa/check_kernel_symbols.cmake)
endif()

# A short libFuzzer run of every reader target (fuzz/) when clang with
# libFuzzer was found (cmake/Fuzzing.cmake builds them in build/fuzz).
if(LANDERGAIT_FUZZERS_FOUND)
  file(STRINGS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt fuzz_lines REGEX "^landergait_fuzz_target\\(")
  foreach(line IN LISTS fuzz_lines)
    string(REGEX REPLACE "^landergait_fuzz_target\\(([a-z_0-9]+) .*" "\\1" fuzz_name "${line}")
    add_test(NAME fuzz_smoke_${fuzz_name}
      COMMAND ${CMAKE_COMMAND} -DFUZZER=${LANDERGAIT_FUZZ_BINARY_DIR}/fuzz/${fuzz_name}_fuzzer
              -DSEEDS=${LANDERGAIT_FUZZ_BINARY_DIR}/fuzz/seeds/${fuzz_name} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz/${fuzz_name}
              -DSECONDS=${LANDERGAIT_FUZZ_SMOKE_SECONDS} -P ${PROJECT_SOURCE_DIR}/fuzz/smoke.cmake)
    set_tests_properties(fuzz_smoke_${fuzz_name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endforeach()
endif()
