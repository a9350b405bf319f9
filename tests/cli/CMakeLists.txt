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
set_tests_properties(cli_error_nan_in_trajectory PROPERTIES PASS_REGULAR_EXPRESSION "nan_sample.csv:3: column 'py' \\(t = 0.5 s\\): not")
add_test(NAME cli_error_bad_leg COMMAND ${LG} forces --leg 7)
set_tests_properties(cli_error_bad_leg PROPERTIES PASS_REGULAR_EXPRESSION "--leg: must be 1..4")
# fit-friction (docs/friction-fit.md): a fit that writes its outputs, and bad data named by line and column.
add_test(NAME cli_fit_friction COMMAND ${LG} fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
         --data ${DATA}/friction_small.csv --model coulomb-viscous -o ${CMAKE_CURRENT_BINARY_DIR}/friction_fit)
set_tests_properties(cli_fit_friction PROPERTIES PASS_REGULAR_EXPRESSION "coulomb = 12 \\+- [^\n]*\n  viscous = 80 \\+-.*wrote .*fitted_lander.yaml")
add_test(NAME cli_error_fit_friction_nan COMMAND ${LG} fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
         --data ${DATA}/friction_nan.csv -o ${CMAKE_CURRENT_BINARY_DIR}/friction_nan)
set_tests_properties(cli_error_fit_friction_nan PROPERTIES PASS_REGULAR_EXPRESSION "error: .*friction_nan.csv:5: column 6 \\(stroke_velocity\\): 'nan' is not finite")
add_test(NAME cli_error_fit_friction_one_sign COMMAND ${LG} fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
         --data ${DATA}/friction_small.csv --holdout back -o ${CMAKE_CURRENT_BINARY_DIR}/friction_one_sign)
set_tests_properties(cli_error_fit_friction_one_sign PROPERTIES PASS_REGULAR_EXPRESSION "actuator 1: the stroke velocity never changes sign")
# The crawl-gait cycle of the default gait, and a bad gait (exit code 2, names the leg).
add_test(NAME cli_gait_default COMMAND ${LG} gait ${CMAKE_CURRENT_SOURCE_DIR}/../../data/gaits/crawl.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/gait)
set_tests_properties(cli_gait_default PROPERTIES PASS_REGULAR_EXPRESSION "wrote 328 samples x [0-9]+ columns")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_gait.yaml "name: bad\nstep_length: 0.1\nswing: {via_points: []}\nsequence:\n  - {leg: middle, shift: [0.1, 0], shift_duration: 1, swing_duration: 1}\n")
add_test(NAME cli_error_bad_gait COMMAND ${LG} gait ${CMAKE_CURRENT_BINARY_DIR}/bad_gait.yaml)
set_tests_properties(cli_error_bad_gait PROPERTIES PASS_REGULAR_EXPRESSION "error: .*bad_gait.yaml.*expected a list of 4 steps")
