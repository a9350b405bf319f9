# Example programs.

# paper_section4: the paper's section-4 comparison (model vs the Simbody virtual
# prototype, Figs. 7-9). The prototype library is defined with the tests
# (tests/virtual_prototype), so this example needs LANDERGAIT_BUILD_TESTS=ON.
if(TARGET landergait_virtual_prototype)
  add_executable(paper_section4 paper_section4/main.cpp)
  target_link_libraries(paper_section4 PRIVATE landergait_virtual_prototype landergait_core CLI11::CLI11)
  landergait_warnings(paper_section4)
else()
  message(STATUS "examples: paper_section4 skipped (needs the virtual prototype: LANDERGAIT_BUILD_TESTS=ON)")
endif()

# optimise_swing: the swing via-point problem from C++ (Ipopt and SLSQP).
add_executable(optimise_swing optimise_swing/main.cpp)
target_link_libraries(optimise_swing PRIVATE landergait_problems CLI11::CLI11)
landergait_warnings(optimise_swing)

# fit_friction: friction identification from C++ (docs/friction-fit.md).
add_executable(fit_friction fit_friction/main.cpp)
target_link_libraries(fit_friction PRIVATE landergait_fitting CLI11::CLI11)
landergait_warnings(fit_friction)

# friction_rig: the friction test rig, reference data from the virtual prototype.
if(TARGET landergait_virtual_prototype)
  add_executable(friction_rig friction_rig/main.cpp)
  target_link_libraries(friction_rig PRIVATE landergait_virtual_prototype CLI11::CLI11)
  landergait_warnings(friction_rig)
endif()
# walk_cycle: one crawl-gait cycle of the reference lander from C++.
add_executable(walk_cycle walk_cycle/main.cpp)
target_link_libraries(walk_cycle PRIVATE landergait_core CLI11::CLI11)
target_compile_definitions(walk_cycle PRIVATE LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
landergait_warnings(walk_cycle)

# optimise_gait: the gait timing problem from C++ (docs/gait-timing.md).
add_executable(optimise_gait optimise_gait/main.cpp)
target_link_libraries(optimise_gait PRIVATE landergait_problems CLI11::CLI11)
target_compile_definitions(optimise_gait PRIVATE LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
landergait_warnings(optimise_gait)

# Every example prints its usage for --help and exits 0 at once (label docs;
# optimise_swing once ignored the flag and ran its job).
if(LANDERGAIT_BUILD_TESTS)
  foreach(example optimise_swing optimise_gait walk_cycle fit_friction friction_rig paper_section4)
    if(TARGET ${example})
      add_test(NAME docs_example_help_${example}
        COMMAND sh -c "usage=$(\"$0\" --help) && printf '%s\\n' \"$usage\" | grep -q '^Usage:'" $<TARGET_FILE:${example}>)
      set_tests_properties(docs_example_help_${example} PROPERTIES LABELS docs TIMEOUT 20)
    endif()
  endforeach()
endif()
