# The lander-gait executable as a user runs it.
set(LG $<TARGET_FILE:lander-gait>)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/../data)
add_test(NAME cli_forces_paper_step COMMAND ${LG} forces --output ${CMAKE_CURRENT_BINARY_DIR}/paper.csv)
set_tests_properties(cli_forces_paper_step PROPERTIES PASS_REGULAR_EXPRESSION "wrote 400 samples x 100 columns")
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
# --asymmetric: separate extension and retraction parameters; the lander copy gets a retraction block and loads.
add_test(NAME cli_fit_friction_asymmetric COMMAND ${LG} fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
         --data ${DATA}/friction_asymmetric.csv --model coulomb-viscous --asymmetric -o ${CMAKE_CURRENT_BINARY_DIR}/friction_asymmetric)
set_tests_properties(cli_fit_friction_asymmetric PROPERTIES PASS_REGULAR_EXPRESSION
  "  coulomb = 12 \\+- [^\n]*\n  viscous = 80 \\+- [^\n]*\n  retraction.coulomb = 6 \\+- [^\n]*\n  retraction.viscous = 40 \\+-.*wrote .*fitted_lander.yaml")
add_test(NAME cli_fit_friction_asymmetric_lander_loads COMMAND sh -c
         "grep -q 'retraction: {coulomb: ' '${CMAKE_CURRENT_BINARY_DIR}/friction_asymmetric/fitted_lander.yaml' && '$<TARGET_FILE:lander-gait>' forces --lander '${CMAKE_CURRENT_BINARY_DIR}/friction_asymmetric/fitted_lander.yaml' -o '${CMAKE_CURRENT_BINARY_DIR}/friction_asymmetric/forces.csv'")
set_tests_properties(cli_fit_friction_asymmetric_lander_loads PROPERTIES DEPENDS cli_fit_friction_asymmetric PASS_REGULAR_EXPRESSION "wrote 400 samples")
# The crawl-gait cycle of the default gait, and a bad gait (exit code 2, names the leg).
add_test(NAME cli_gait_default COMMAND ${LG} gait ${CMAKE_CURRENT_SOURCE_DIR}/../../data/gaits/crawl.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/gait)
set_tests_properties(cli_gait_default PROPERTIES PASS_REGULAR_EXPRESSION "wrote 328 samples x [0-9]+ columns")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_gait.yaml "name: bad\nstep_length: 0.1\nswing: {via_points: []}\nsequence:\n  - {leg: middle, shift: [0.1, 0], shift_duration: 1, swing_duration: 1}\n")
add_test(NAME cli_error_bad_gait COMMAND ${LG} gait ${CMAKE_CURRENT_BINARY_DIR}/bad_gait.yaml)
set_tests_properties(cli_error_bad_gait PROPERTIES PASS_REGULAR_EXPRESSION "error: .*bad_gait.yaml.*expected a list of 4 steps")

# ---- exit codes, hostile input and hard stops (docs/conventions.md, "Errors and exit codes") ----
# cli_run(NAME CODE REGEX [PREFIX cmd...] ARGS... [ABSENT paths] [PRESENT paths] [CLEAN paths] [SETUP cmd...]):
# runs [PREFIX] lander-gait ARGS, checks the exit code, the message and the files left.
set(CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})
function(cli_run name code regex)
  cmake_parse_arguments(PARSE_ARGV 3 A "" "" "PREFIX;ARGS;ABSENT;PRESENT;CLEAN;SETUP")
  string(REPLACE ";" "|" prefix "${A_PREFIX}")
  if(prefix)
    set(prefix "${prefix}|")
  endif()
  string(REPLACE ";" "|" args "${A_ARGS}")
  string(REPLACE ";" "|" absent "${A_ABSENT}")
  string(REPLACE ";" "|" present "${A_PRESENT}")
  string(REPLACE ";" "|" clean "${A_CLEAN}")
  string(REPLACE ";" "|" setup "${A_SETUP}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${prefix}$<TARGET_FILE:lander-gait>|${args}" -DCODE=${code} "-DREGEX=${regex}"
           "-DABSENT=${absent}" "-DPRESENT=${present}" "-DCLEAN=${clean}" "-DSETUP=${setup}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endfunction()

# One test per exit code (3, internal, has no input that reaches it by design).
cli_run(cli_exit_0_ok 0 "wrote 400 samples" ARGS forces -o ${OUT}/exit0.csv PRESENT ${OUT}/exit0.csv)
cli_run(cli_exit_2_unknown_subcommand 2 "error: unknown subcommand 'frobnicate' \\(known: forces, study" ARGS frobnicate)
cli_run(cli_exit_2_unknown_option 2 "error: .*--bogus" ARGS study ${CLI_DATA}/quick.yaml --bogus)
cli_run(cli_exit_2_bad_leg_value 2 "error: .*--leg" ARGS forces --leg abc)
cli_run(cli_exit_2_bad_jobs_value 2 "error: .*--jobs" ARGS study ${CLI_DATA}/quick.yaml --jobs abc)
cli_run(cli_exit_2_no_subcommand 2 "error: A subcommand is required" ARGS "")
cli_run(cli_exit_0_help 0 "Subcommands:" ARGS --help)
cli_run(cli_exit_4_write_error 4 "error: /dev/full: write failed" ARGS forces -o /dev/full)
cli_run(cli_exit_5_not_finite 5 "through_hooke_centre.csv: sample 1 \\(t = 0 s\\): .* is not finite.*no file written"
        ARGS forces --trajectory ${CLI_DATA}/through_hooke_centre.csv -o ${OUT}/hooke.csv CLEAN ${OUT}/hooke.csv ABSENT ${OUT}/hooke.csv ${OUT}/hooke.csv.tmp*)
cli_run(cli_exit_5_strict 5 "limits violated \\(--strict\\).*no file written"
        ARGS forces --trajectory ${CLI_DATA}/beyond_stroke.csv --strict -o ${OUT}/strict.csv CLEAN ${OUT}/strict.csv ABSENT ${OUT}/strict.csv ${OUT}/strict.csv.tmp*)

# Bad values of the forces command and its files (issue 16: 1, 11).
cli_run(cli_forces_duration_zero 2 "error: --duration: must lie in \\[0.1, 3600\\] s, got 0" ARGS forces --trajectory fast-paper --duration 0)
cli_run(cli_forces_duration_tiny 2 "error: --duration: must lie in" ARGS forces --trajectory fast-paper --duration 1e-300 -o ${OUT}/tiny.csv
        CLEAN ${OUT}/tiny.csv ABSENT ${OUT}/tiny.csv)
cli_run(cli_forces_numerical_tiny_steps 2 "numerical differentiation: sample 1 \\(t = 0 s\\): the finite difference is not finite"
        ARGS forces --trajectory ${CLI_DATA}/tiny_steps.csv --differentiation numerical --strict -o ${OUT}/tiny_steps.csv CLEAN ${OUT}/tiny_steps.csv ABSENT ${OUT}/tiny_steps.csv)
cli_run(cli_forces_lander_is_folder 2 "error: /tmp: is a folder, expected a YAML file" ARGS forces --lander /tmp)
cli_run(cli_forces_trajectory_with_bom 0 "wrote 2 samples" ARGS forces --trajectory ${CLI_DATA}/with_bom.csv -o ${OUT}/bom.csv)

# Write errors of the gait and fit-friction commands (issue 16: 2): a full disk
# gives exit 4 naming the file, and leaves neither a partial nor a temporary file.
set(FULL_DISK sh ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh)
cli_run(cli_gait_full_disk 4 "error: .*full_gait/series.csv: write failed"
        PREFIX ${FULL_DISK} ARGS gait ${PROJECT_SOURCE_DIR}/data/gaits/crawl.yaml -o ${OUT}/full_gait CLEAN ${OUT}/full_gait
        ABSENT ${OUT}/full_gait/series.csv ${OUT}/full_gait/summary.md ${OUT}/full_gait/*.tmp* ${OUT}/full_gait/plots/*)
cli_run(cli_fit_friction_full_disk 4 "error: .*full_fit/friction_report.md: write failed"
        PREFIX ${FULL_DISK} ARGS fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml --data ${DATA}/friction_small.csv
        --model coulomb-viscous -o ${OUT}/full_fit CLEAN ${OUT}/full_fit ABSENT ${OUT}/full_fit/*)
cli_run(cli_study_full_disk 4 "error: .*full_study/.lander-gait-study: write failed"
        PREFIX ${FULL_DISK} ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/full_study CLEAN ${OUT}/full_study
        ABSENT ${OUT}/full_study/*.tmp* ${OUT}/full_study/.*.tmp* ${OUT}/full_study/runs.csv ${OUT}/full_study/summary.md)
cli_run(cli_gait_output_not_a_folder 4 "error: .*not_a_folder.*cannot create folder"
        ARGS gait ${PROJECT_SOURCE_DIR}/data/gaits/crawl.yaml -o ${OUT}/not_a_folder/gait CLEAN ${OUT}/not_a_folder
        SETUP ${CMAKE_COMMAND} -E touch ${OUT}/not_a_folder)

# Studies: the folder (issue 16: 5-7, issue 15: 4).
cli_run(cli_study_validation_before_folder 2 "huge_step.yaml:17: 'problem.step_length': 1000 m is out of range"
        ARGS study ${CLI_DATA}/huge_step.yaml -o ${OUT}/huge_step CLEAN ${OUT}/huge_step ABSENT ${OUT}/huge_step)
# Problem types and key-path sweeps (issue 12): errors before the folder exists, the sweep plot.
cli_run(cli_study_unknown_problem_type 2 "unknown_problem_type.yaml:4: 'problem.type': unknown problem type 'walking' \\(known: .*swing_via_points"
        ARGS study ${CLI_DATA}/unknown_problem_type.yaml -o ${OUT}/unknown_type CLEAN ${OUT}/unknown_type ABSENT ${OUT}/unknown_type)
cli_run(cli_study_bad_key_path_value 2 "bad_key_path.yaml: sweep point 2 \\(problem.samples=2\\): .*'problem.samples': must be at least 3"
        ARGS study ${CLI_DATA}/bad_key_path.yaml -o ${OUT}/bad_key_path CLEAN ${OUT}/bad_key_path ABSENT ${OUT}/bad_key_path)
cli_run(cli_study_key_path_sweep 0 "point 2 \\(lander.legs.leg.main.sliding_part.mass=4\\) nlopt:slsqp"
        ARGS study ${CLI_DATA}/quick_sweep.yaml -o ${OUT}/quick_sweep CLEAN ${OUT}/quick_sweep
        PRESENT ${OUT}/quick_sweep/plots/sweep.gp ${OUT}/quick_sweep/plots/data/sweep.csv ${OUT}/quick_sweep/trajectories/p2_paper.csv)
cli_run(cli_study_first_run 0 "wrote" ARGS study ${CLI_DATA}/quick_other.yaml -o ${OUT}/stale CLEAN ${OUT}/stale
        PRESENT ${OUT}/stale/trajectories/p1_other_label.csv)
cli_run(cli_study_refuses_other_study 4 "holds the results of another study \\(quick_other.*use --force"
        ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/stale PRESENT ${OUT}/stale/trajectories/p1_other_label.csv)
cli_run(cli_study_force_clears_stale_files 0 "wrote" ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/stale --force
        ABSENT ${OUT}/stale/trajectories/p1_other_label.csv PRESENT ${OUT}/stale/trajectories/p1_nlopt-slsqp.csv)
cli_run(cli_study_rerun_same_study 0 "wrote" ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/stale)
set_tests_properties(cli_study_refuses_other_study PROPERTIES DEPENDS cli_study_first_run)
set_tests_properties(cli_study_force_clears_stale_files PROPERTIES DEPENDS cli_study_refuses_other_study)
set_tests_properties(cli_study_rerun_same_study PROPERTIES DEPENDS cli_study_force_clears_stale_files)
set_tests_properties(cli_study_first_run cli_study_refuses_other_study cli_study_force_clears_stale_files cli_study_rerun_same_study
                     PROPERTIES RESOURCE_LOCK stale_folder)
cli_run(cli_study_refuses_foreign_files 4 "not empty \\(notes.txt not written by lander-gait\\); use --force"
        ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/foreign CLEAN ${OUT}/foreign
        SETUP sh -c "mkdir -p ${OUT}/foreign && touch ${OUT}/foreign/notes.txt")
# A second study into a folder in use is refused: flock(1) holds the lock as a running study would.
cli_run(cli_study_folder_locked 4 "in use by another study that is running now"
        PREFIX flock ${OUT}/locked/.lander-gait.lock ARGS study ${CLI_DATA}/quick.yaml -o ${OUT}/locked CLEAN ${OUT}/locked
        SETUP ${CMAKE_COMMAND} -E make_directory ${OUT}/locked)

# Signals: SIGTERM stops like SIGINT (143), a double Ctrl-C exits at once (130),
# SIGKILL of the study; no forked Ipopt worker survives any of them.
foreach(case "TERM;143" "INT INT;130" "KILL;137")
  list(GET case 0 signals)
  list(GET case 1 code)
  string(REPLACE " " "_" tag "${signals}")
  add_test(NAME cli_signal_${tag}_no_worker_survives
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signal_test.sh $<TARGET_FILE:lander-gait> ${CLI_DATA}/long_ipopt.yaml
                   ${OUT}/signal_${tag} "${signals}" ${code})
  set_tests_properties(cli_signal_${tag}_no_worker_survives PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "ok: SIG")
endforeach()
# A long trajectory is streamed: peak memory far below the 100-column result held in memory.
add_test(NAME cli_forces_long_trajectory_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_test.sh $<TARGET_FILE:lander-gait>
         ${OUT}/memory 60000 120)
# --version: program version and commit, build, sample kernel, library versions (docs/packaging.md).
add_test(NAME cli_version COMMAND ${LG} --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION
  "^lander-gait ${PROJECT_VERSION} \\(commit [0-9a-z-]+\\)\nbuild: [A-Za-z]+, [^\n]+, (static|shared) libraries\nsample kernel: (avx2|baseline) \\(built: baseline( avx2)?\\)\nIpopt: [0-9]+\\.[0-9]+[^\n]*\nNLopt: [0-9]+\\.[0-9]+[^\n]*\nCeres: [0-9]+\\.[0-9]+[^\n]*\nEigen: [0-9]+\\.[0-9]+")
# Outside a git checkout (an unpacked tarball) the commit is "unknown", not an error.
add_test(NAME cli_version_commit_without_git
  COMMAND sh -c "\"${CMAKE_COMMAND}\" -DSOURCE_DIR=/ -DOUTPUT=\"${CMAKE_CURRENT_BINARY_DIR}/no_git_commit.cpp\" -P \"${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake\" && cat \"${CMAKE_CURRENT_BINARY_DIR}/no_git_commit.cpp\"")
set_tests_properties(cli_version_commit_without_git PROPERTIES PASS_REGULAR_EXPRESSION "kGitCommit = \"unknown\";")
# The gait CSV holds every leg's Hooke reactions, named with frame and unit, finite.
add_test(NAME cli_gait_hooke_reaction_columns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gait_hooke_columns_test.sh
         $<TARGET_FILE:lander-gait> ${CMAKE_CURRENT_SOURCE_DIR}/../../data/gaits/crawl.yaml ${OUT}/gait_hooke)
set_tests_properties(cli_gait_hooke_reaction_columns PROPERTIES PASS_REGULAR_EXPRESSION "ok: 144 Hooke reaction columns")
# energy (docs/energy.md, "The energy command"): every input form gives the same step's numbers, the trajectory
# files the program writes read back, the study's exact energy equals the command's; bad input is named.
add_test(NAME cli_energy_input_forms_and_round_trips COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/energy_test.sh
         $<TARGET_FILE:lander-gait> ${CLI_DATA}/quick.yaml ${OUT}/energy_forms)
set_tests_properties(cli_energy_input_forms_and_round_trips PROPERTIES PASS_REGULAR_EXPRESSION "every input form and round trip agrees")
cli_run(cli_energy_needs_one_input 2 "error: energy: give exactly one of --via \\(repeated\\), --via-file, --study or --trajectory, got 0" ARGS energy)
cli_run(cli_energy_via_unknown_key 2 "error: --via 't=40,x=0.1,height=0.02': unknown key 'x' \\(keys: t, forward, height, lateral\\)"
        ARGS energy --via t=40,x=0.1,height=0.02)
cli_run(cli_energy_via_outside_step 2 "error: FootPath: via point 1 time = 140 lies outside \\(0, 100\\)"
        ARGS energy --via t=140,forward=0.1,height=0.02)
cli_run(cli_energy_study_not_results 2 "error: .*/runs.json: cannot open file \\(is .* a study's results folder\\?\\)"
        ARGS energy --study ${CLI_DATA})
cli_run(cli_energy_study_owns_the_leg 2 "error: energy --study: --leg is the study's" ARGS energy --study ${OUT}/energy_forms/study --leg 2)
cli_run(cli_energy_json_prints_friction 0 "friction included: b1: Coulomb \\+ Stribeck \\+ viscous \\+ load-dependent.*energy \\(electrical, exact\\).*wrote .*energy.json"
        ARGS energy --via t=1,forward=0.05,height=0.03 --duration 2 --json ${OUT}/energy.json PRESENT ${OUT}/energy.json)
cli_run(cli_forces_friction_labels 0 "drive force only, no friction.*drive \\+ friction \\(friction included: b1: Coulomb"
        ARGS forces -o ${OUT}/forces_labels.csv)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench_tests.cmake)  # lander-gait bench
include(${CMAKE_CURRENT_SOURCE_DIR}/paper_tests.cmake)  # issue 15: paper names, bench record provenance, --quiet, --check

# Provenance, study --check, solvers, --quiet (issue 15: 1, 6; docs/studies.md).
# The folder's provenance is checked by an independent script (hashlib re-hashes the copied inputs).
file(WRITE ${OUT}/provenance/with_lander.yaml "name: with_lander\nlander: ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml\n\
problem: {type: swing_via_points, samples: 60, limit_samples: 20}\nenergy: {metric: positive_work}\n\
solvers:\n  - {name: nlopt:slsqp, starts: 2, max_evaluations: 20}\n  - {name: ipopt, max_evaluations: 20}\nplots: false\n")
cli_run(cli_study_provenance 0 "friction included: b1: Coulomb \\+ Stribeck.*wrote .*summary.json, provenance.json" ARGS study ${OUT}/provenance/with_lander.yaml -o ${OUT}/provenance/out
        CLEAN ${OUT}/provenance/out PRESENT ${OUT}/provenance/out/inputs/with_lander.yaml ${OUT}/provenance/out/inputs/reference_lander.yaml)
add_test(NAME cli_study_provenance_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.py ${OUT}/provenance/out study lander)
set_tests_properties(cli_study_provenance_check PROPERTIES DEPENDS cli_study_provenance PASS_REGULAR_EXPRESSION "ok: provenance")
cli_run(cli_gait_provenance 0 "friction included: b1: Coulomb \\+ Stribeck.*wrote 328 samples" ARGS gait ${PROJECT_SOURCE_DIR}/data/gaits/crawl.yaml --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml
        -o ${OUT}/provenance/gait CLEAN ${OUT}/provenance/gait)
add_test(NAME cli_gait_provenance_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.py ${OUT}/provenance/gait gait lander)
set_tests_properties(cli_gait_provenance_check PROPERTIES DEPENDS cli_gait_provenance PASS_REGULAR_EXPRESSION "ok: provenance")
add_test(NAME cli_fit_friction_provenance_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.py ${CMAKE_CURRENT_BINARY_DIR}/friction_fit lander data)
set_tests_properties(cli_fit_friction_provenance_check PROPERTIES DEPENDS cli_fit_friction PASS_REGULAR_EXPRESSION "ok: provenance")
add_test(NAME cli_bench_provenance_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.py ${CMAKE_CURRENT_BINARY_DIR}/bench/one suite problem)
set_tests_properties(cli_bench_provenance_check PROPERTIES DEPENDS cli_bench_resume PASS_REGULAR_EXPRESSION "ok: provenance")
# --check: a one-paragraph description and nothing written, or exit 2 with the error.
cli_run(cli_study_check 0 "study quick \\(.*quick.yaml\\) is valid: .*1 sweep point x 1 start = 1 runs.*nlopt:slsqp x 1, seed 0, max_evaluations 20.*no solver ran and nothing was written"
        ARGS study ${CLI_DATA}/quick.yaml --check -o ${OUT}/check CLEAN ${OUT}/check ABSENT ${OUT}/check)
cli_run(cli_study_check_error 2 "huge_step.yaml:17: 'problem.step_length': 1000 m is out of range"
        ARGS study ${CLI_DATA}/huge_step.yaml --check -o ${OUT}/check_bad CLEAN ${OUT}/check_bad ABSENT ${OUT}/check_bad)
# solvers: from the registry (tests/optim/solver_listing_test.cpp checks the listing against it).
cli_run(cli_solvers 0 "ipopt: Ipopt[^\n]*\n  kind: gradient-based, local[^\n]*\n  constraints: inequality and equality rows, native[^\n]*\n  options \\(defaults\\): [^\n]*max_iter = 3000[^\n]*, tol = 1e-08\n.*nlopt:mlsl\\(SUB\\), e.g. nlopt:mlsl\\(slsqp\\).*every solver also takes: .*feasibility_tolerance = 1e-06"
        ARGS solvers)
cli_run(cli_solvers_json 0 "\"solvers\": \\[.*\"key\": \"nlopt:cobyla\".*\"kind\": \"derivative-free, local\"" ARGS solvers --json)
# --quiet: nothing on stdout (the study still writes its folder).
foreach(case "study;study ${CLI_DATA}/quick.yaml -o ${OUT}/quiet/study" "gait;gait ${PROJECT_SOURCE_DIR}/data/gaits/crawl.yaml -o ${OUT}/quiet/gait"
        "bench;bench ${BENCH} -o ${OUT}/quiet/bench --no-plots"
        "fit_friction;fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml --data ${DATA}/friction_small.csv --model coulomb-viscous -o ${OUT}/quiet/fit_friction")
  list(GET case 0 tag)
  list(GET case 1 args)
  add_test(NAME cli_quiet_${tag} COMMAND sh -c "rm -rf ${OUT}/quiet/${tag} && out=$('$<TARGET_FILE:lander-gait>' ${args} --quiet) && test -z \"$out\" && test -f ${OUT}/quiet/${tag}/provenance.json && echo ok-quiet")
  set_tests_properties(cli_quiet_${tag} PROPERTIES PASS_REGULAR_EXPRESSION "^ok-quiet\n$")
endforeach()
# --check --resume agrees with provenance: the folder written above resumes with its own inputs, not with edited ones.
cli_run(cli_study_check_resume 0 "is valid: .*provenance/out can be resumed: its recorded inputs are these"
        ARGS study ${OUT}/provenance/with_lander.yaml -o ${OUT}/provenance/out --check --resume)
set_tests_properties(cli_study_check_resume PROPERTIES DEPENDS cli_study_provenance)
cli_run(cli_study_check_resume_changed 2 "provenance/out: --resume: the inputs differ from those of the runs there \\(provenance.json\\): study .*edited/with_lander.yaml: SHA-256 .*use --force"
        SETUP sh -c "mkdir -p ${OUT}/provenance/edited && { echo '# edited'; cat ${OUT}/provenance/with_lander.yaml; } > ${OUT}/provenance/edited/with_lander.yaml"
        ARGS study ${OUT}/provenance/edited/with_lander.yaml -o ${OUT}/provenance/out --check --resume)
set_tests_properties(cli_study_check_resume_changed PROPERTIES DEPENDS cli_study_provenance)
