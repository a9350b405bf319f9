# The docs check (docs/development.md, "The docs check"): every command shown
# in README.md, docs/*.md, benchmarks/README.md and examples/*/README.md
# parses and every repository file they name exists (check_docs.py); the
# checker reports a fixture doc's missing file and unknown option
# (test_check_docs.py). Every example's --help: examples/CMakeLists.txt.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(docs_python ${Python3_EXECUTABLE})
if(DEFINED Python_EXECUTABLE)
  set(docs_python ${Python_EXECUTABLE})  # the interpreter the Python module is built for (the docs run its example)
endif()
add_test(NAME docs_check
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --root ${PROJECT_SOURCE_DIR}
          --build ${PROJECT_BINARY_DIR} --python ${docs_python})
add_test(NAME docs_checker_fixtures
  COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py" -v)
set_tests_properties(docs_checker_fixtures PROPERTIES ENVIRONMENT "LANDERGAIT_BUILD_DIR=${PROJECT_BINARY_DIR}")
set_tests_properties(docs_check docs_checker_fixtures PROPERTIES LABELS docs TIMEOUT ${LANDERGAIT_TEST_TIMEOUT})
