# libFuzzer targets of the readers (docs/development.md, "Fuzzing"). Built in
# the clang sub-build that cmake/Fuzzing.cmake configures (LANDERGAIT_FUZZ=ON),
# where every library is instrumented with fuzzer-no-link,address,undefined.
#
# A new reader's target is one file NAME_fuzzer.cpp defining
# LLVMFuzzerTestOneInput (see fuzz_support.hpp) and one line here:
#   landergait_fuzz_target(NAME LIBRARY SEED_FILE_OR_FOLDER...)
# the seeds (files, or folders whose files are copied) start its corpus.
set(LANDERGAIT_FUZZ_TARGETS "" CACHE INTERNAL "")
function(landergait_fuzz_target name library)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${library})
  target_compile_definitions(${name}_fuzzer PRIVATE LANDERGAIT_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  landergait_warnings(${name}_fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(MAKE_DIRECTORY ${corpus})
  foreach(seed IN LISTS ARGN)
    if(IS_DIRECTORY ${seed})
      file(GLOB seed_files ${seed}/*)
      file(COPY ${seed_files} DESTINATION ${corpus})
    else()
      file(COPY ${seed} DESTINATION ${corpus})
    endif()
  endforeach()
  set(LANDERGAIT_FUZZ_TARGETS ${LANDERGAIT_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
  add_dependencies(fuzzers ${name}_fuzzer)
endfunction()

add_custom_target(fuzzers)
set(D ${PROJECT_SOURCE_DIR}/data)
set(T ${PROJECT_SOURCE_DIR}/tests/data)
landergait_fuzz_target(lander landergait_core ${D}/reference_lander.yaml ${T}/malformed.yaml)
landergait_fuzz_target(study landergait_problems ${D}/studies ${T}/study)
landergait_fuzz_target(trajectory landergait_core ${T}/three_samples.csv ${T}/nan_sample.csv ${T}/trajectory)
landergait_fuzz_target(gait landergait_core ${D}/gaits ${T}/gait)
