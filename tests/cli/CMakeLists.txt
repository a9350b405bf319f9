# The lander-gait executable as a user runs it.
set(LG $<TARGET_FILE:lander-gait>)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/../data)
add_test(NAME cli_forces_seed_step COMMAND ${LG} forces --output ${CMAKE_CURRENT_BINARY_DIR}/seed.csv)
set_tests_properties(cli_forces_seed_step PROPERTIES PASS_REGULAR_EXPRESSION "wrote 400 samples x 94 columns")
add_test(NAME cli_forces_csv_trajectory COMMAND ${LG} forces --trajectory ${DATA}/three_samples.csv --leg 2
         --output ${CMAKE_CURRENT_BINARY_DIR}/three.csv)
set_tests_properties(cli_forces_csv_trajectory PROPERTIES PASS_REGULAR_EXPRESSION "wrote 3 samples")
add_test(NAME cli_forces_numerical_differentiation COMMAND ${LG} forces --differentiation numerical
         --output ${CMAKE_CURRENT_BINARY_DIR}/numerical.csv)
set_tests_properties(cli_forces_numerical_differentiation PROPERTIES PASS_REGULAR_EXPRESSION "wrote 400 samples")
# Bad input: a clear error naming the file and what is wrong, exit code 2.
add_test(NAME cli_error_malformed_lander COMMAND ${LG} forces --lander ${DATA}/malformed.yaml)
set_tests_properties(cli_error_malformed_lander PROPERTIES PASS_REGULAR_EXPRESSION "error: .*malformed.yaml:[0-9]+:[0-9]+: malformed YAML")
add_test(NAME cli_error_missing_lander COMMAND ${LG} forces --lander /nonexistent.yaml)
set_tests_properties(cli_error_missing_lander PROPERTIES PASS_REGULAR_EXPRESSION "error: /nonexistent.yaml: cannot open file")
add_test(NAME cli_error_nan_in_trajectory COMMAND ${LG} forces --trajectory ${DATA}/nan_sample.csv)
set_tests_properties(cli_error_nan_in_trajectory PROPERTIES PASS_REGULAR_EXPRESSION "nan_sample.csv:3: column 'py' \\(t = 0.5 s\\): must be a finite number")
add_test(NAME cli_error_bad_leg COMMAND ${LG} forces --leg 7)
set_tests_properties(cli_error_bad_leg PROPERTIES PASS_REGULAR_EXPRESSION "--leg: must be 1..4")
