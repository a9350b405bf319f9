# Embed the reference lander so the CLI and library work without data/.
set(LANDERGAIT_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_reference_lander.cpp)
add_custom_command(OUTPUT ${LANDERGAIT_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
          -DOUTPUT=${LANDERGAIT_EMBED_CPP} -DSYMBOL=kReferenceLanderYaml
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding data/reference_lander.yaml")

landergait_library(landergait_core core ${LANDERGAIT_EMBED_CPP})
# Only Eigen and yaml-cpp: the templated model works with ceres::Jet without
# a Ceres header (scalar_ops.hpp), so only code that differentiates with Jet needs Ceres.
target_link_libraries(landergait_core PUBLIC Eigen3::Eigen yaml-cpp)
# The cycle gradient (src/gait_cycle_gradient.cpp) runs ceres::Jet, a header-only
# type: Ceres' include path only, so no Ceres library reaches core's consumers.
target_include_directories(landergait_core PRIVATE $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
# The SIMD kernels and the adjoint (internal/) are not installed: the library
# and the tests and benchmarks (through landergait_core_internal) see them.
target_include_directories(landergait_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_library(landergait_core_internal INTERFACE)
target_include_directories(landergait_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(landergait_core_internal INTERFACE landergait_core)

# The evaluator's block kernel is built a second time for AVX2 + FMA and
# chosen at run time on CPUs that have them (sample_block.hpp). Only in
# optimised builds: there everything it uses is inlined, so it emits no
# AVX2 copy of shared code that the linker could pick for other files
# (ctest isa_kernel_shares_no_code); an unoptimised build emits such copies,
# so Debug builds run the baseline kernel only.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" LANDERGAIT_HAS_AVX2_FLAGS)
set(LANDERGAIT_AVX2_KERNEL OFF CACHE INTERNAL "the AVX2 block kernel is compiled (optimised builds)")
if(LANDERGAIT_HAS_AVX2_FLAGS AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(LANDERGAIT_AVX2_KERNEL ON CACHE INTERNAL "the AVX2 block kernel is compiled (optimised builds)")
  set_source_files_properties(src/simd/sample_block_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-mavx2;-mfma>")
endif()

# A sanitizer build's static library needs the sanitizer runtimes wherever
# it is linked, also in projects that use the installed package, and the
# same compile flag there: Eigen allocates differently under AddressSanitizer
# (its own aligned malloc), so both sides of the API must agree.
if(LANDERGAIT_SANITIZE)
  target_compile_options(landergait_core INTERFACE -fsanitize=address,undefined)
  target_link_options(landergait_core INTERFACE -fsanitize=address,undefined)
endif()
