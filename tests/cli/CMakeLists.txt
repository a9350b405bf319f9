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
# --version: program version and commit, build, sample kernel, library versions (docs/packaging.md).
add_test(NAME cli_version COMMAND ${LG} --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION
  "^lander-gait ${PROJECT_VERSION} \\(commit [0-9a-z-]+\\)\nbuild: [A-Za-z]+, [^\n]+, (static|shared) libraries\nsample kernel: (avx2|baseline) \\(built: baseline( avx2)?\\)\nIpopt: [0-9]+\\.[0-9]+[^\n]*\nNLopt: [0-9]+\\.[0-9]+[^\n]*\nCeres: [0-9]+\\.[0-9]+[^\n]*\nEigen: [0-9]+\\.[0-9]+")
# Outside a git checkout (an unpacked tarball) the commit is "unknown", not an error.
add_test(NAME cli_version_commit_without_git
  COMMAND sh -c "\"${CMAKE_COMMAND}\" -DSOURCE_DIR=/ -DOUTPUT=\"${CMAKE_CURRENT_BINARY_DIR}/no_git_commit.cpp\" -P \"${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake\" && cat \"${CMAKE_CURRENT_BINARY_DIR}/no_git_commit.cpp\"")
set_tests_properties(cli_version_commit_without_git PROPERTIES PASS_REGULAR_EXPRESSION "kGitCommit = \"unknown\";")
