# Example programs.

# seed_section4: the seed's section-4 comparison (model vs the Simbody virtual
# prototype, Figs. 7-9). The prototype library is defined with the tests
# (tests/virtual_prototype), so this example needs LANDERGAIT_BUILD_TESTS=ON.
if(TARGET landergait_virtual_prototype)
  add_executable(seed_section4 seed_section4/main.cpp)
  target_link_libraries(seed_section4 PRIVATE landergait_virtual_prototype landergait_core CLI11::CLI11)
  landergait_warnings(seed_section4)
else()
  message(STATUS "examples: seed_section4 skipped (needs the virtual prototype: LANDERGAIT_BUILD_TESTS=ON)")
endif()

# optimise_swing: the swing via-point problem from C++ (Ipopt and SLSQP).
add_executable(optimise_swing optimise_swing/main.cpp)
target_link_libraries(optimise_swing PRIVATE landergait_problems)
landergait_warnings(optimise_swing)

# fit_friction: friction identification from C++ (docs/friction-fit.md).
add_executable(fit_friction fit_friction/main.cpp)
target_link_libraries(fit_friction PRIVATE landergait_fitting)
landergait_warnings(fit_friction)

# friction_rig: the friction test rig, reference data from the virtual prototype.
if(TARGET landergait_virtual_prototype)
  add_executable(friction_rig friction_rig/main.cpp)
  target_link_libraries(friction_rig PRIVATE landergait_virtual_prototype CLI11::CLI11)
  landergait_warnings(friction_rig)
endif()
# walk_cycle: one crawl-gait cycle of the reference lander from C++.
add_executable(walk_cycle walk_cycle/main.cpp)
target_link_libraries(walk_cycle PRIVATE landergait_core)
target_compile_definitions(walk_cycle PRIVATE LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
landergait_warnings(walk_cycle)

# optimise_gait: the gait timing problem from C++ (docs/gait-timing.md).
add_executable(optimise_gait optimise_gait/main.cpp)
target_link_libraries(optimise_gait PRIVATE landergait_problems CLI11::CLI11)
target_compile_definitions(optimise_gait PRIVATE LANDERGAIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
landergait_warnings(optimise_gait)
