# The Python bindings' tests (Python's unittest), against the C++ results of
# reference_values and against physics/numerics (finite differences, path ends).
add_executable(python_reference_values reference_values.cpp)
target_link_libraries(python_reference_values PRIVATE landergait_core nlohmann_json::nlohmann_json)
landergait_warnings(python_reference_values)
add_test(NAME python_bindings
  COMMAND ${Python_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py" -v)
set_tests_properties(python_bindings PROPERTIES TIMEOUT ${LANDERGAIT_TEST_TIMEOUT}
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LANDERGAIT_REFERENCE_VALUES=$<TARGET_FILE:python_reference_values>;LANDERGAIT_DATA_DIR=${PROJECT_SOURCE_DIR}/data;LANDERGAIT_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../data;LANDERGAIT_TEST_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}")
# The example script runs too (it skips plotting without matplotlib or gnuplot).
add_test(NAME python_example_plot_optimised_step
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plot_optimised_step.py
          --output ${CMAKE_CURRENT_BINARY_DIR}/example --quick)
set_tests_properties(python_example_plot_optimised_step PROPERTIES TIMEOUT ${LANDERGAIT_TEST_TIMEOUT}
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  PASS_REGULAR_EXPRESSION "optimised step: [0-9.]+ J")
