# Issue 15: the paper's step under its own name (old names get an error
# naming the new one), per-run provenance of bench records with the
# problems' own files copied, --quiet on forces and energy, and --check on
# gait, bench and fit-friction (validate, print the plan, write nothing).
# Included by tests/cli/CMakeLists.txt after cli_run and bench_tests.cmake.

# ---- "paper", not "seed" ----
cli_run(cli_forces_paper_by_name 0 "fast paper swing step.*wrote 400 samples" ARGS forces --trajectory fast-paper -o ${OUT}/fast_paper.csv)
cli_run(cli_forces_old_name_seed 2 "error: --trajectory: 'seed' is now called 'paper': use --trajectory paper"  # old spelling
        ARGS forces --trajectory seed -o ${OUT}/old_seed.csv CLEAN ${OUT}/old_seed.csv ABSENT ${OUT}/old_seed.csv)  # old spelling
cli_run(cli_forces_old_name_fast_seed 2 "error: --trajectory: 'fast-seed' is now called 'fast-paper': use --trajectory fast-paper"  # old spelling
        ARGS forces --trajectory fast-seed -o ${OUT}/old_seed.csv CLEAN ${OUT}/old_seed.csv ABSENT ${OUT}/old_seed.csv)  # old spelling
cli_run(cli_fit_friction_old_holdout_name 2 "holdout motion 'seed' is not in the data \\(the paper's steps are now called 'paper' and 'fast-paper'\\)"  # old spelling
        ARGS fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml --data ${DATA}/friction_small.csv --holdout seed  # old spelling
        --check -o ${OUT}/old_holdout CLEAN ${OUT}/old_holdout ABSENT ${OUT}/old_holdout)

# ---- --quiet on forces and energy: nothing on stdout, the files still written ----
add_test(NAME cli_quiet_forces COMMAND sh -c "rm -f ${OUT}/quiet_forces.csv && out=$('$<TARGET_FILE:lander-gait>' forces -o ${OUT}/quiet_forces.csv --quiet) && test -z \"$out\" && test -s ${OUT}/quiet_forces.csv && echo ok-quiet")
set_tests_properties(cli_quiet_forces PROPERTIES PASS_REGULAR_EXPRESSION "^ok-quiet\n$")
add_test(NAME cli_quiet_energy COMMAND sh -c "rm -f ${OUT}/quiet_energy.json && out=$('$<TARGET_FILE:lander-gait>' energy --via t=20,forward=0.005792,height=0.02 --via t=40,forward=0.031744,height=0.05 --via t=80,forward=0.094208,height=0.02 --json ${OUT}/quiet_energy.json -q) && test -z \"$out\" && grep -q positive_work ${OUT}/quiet_energy.json && echo ok-quiet")
set_tests_properties(cli_quiet_energy PROPERTIES PASS_REGULAR_EXPRESSION "^ok-quiet\n$")

# ---- --check: exit 0 with the plan and nothing written, or exit 2 with the error and nothing written ----
cli_run(cli_gait_check 0 "gait 'reference crawl' \\(.*crawl.yaml\\) on .* is valid: 4 steps, 40 intervals per phase.*Nothing was evaluated or written"
        ARGS gait ${PROJECT_SOURCE_DIR}/data/gaits/crawl.yaml --check -o ${OUT}/check_gait CLEAN ${OUT}/check_gait ABSENT ${OUT}/check_gait)
cli_run(cli_gait_check_error 2 "error: .*bad_gait.yaml.*expected a list of 4 steps"
        ARGS gait ${OUT}/bad_gait.yaml --check -o ${OUT}/check_gait_bad CLEAN ${OUT}/check_gait_bad ABSENT ${OUT}/check_gait_bad)
cli_run(cli_bench_check 0 "bench tiny v1 \\(.*bench_tiny.*\\) is valid: 1 problems x 2 solvers x 1 budgets x 2 runs = 4 runs; results would go to .*check_bench/. No solver ran and nothing was written"
        ARGS bench ${BENCH} --check -o ${OUT}/check_bench CLEAN ${OUT}/check_bench ABSENT ${OUT}/check_bench)
cli_run(cli_bench_check_error 2 "unknown solver 'snopt' \\(known: ipopt, "
        ARGS bench ${BENCH} --solvers snopt --check -o ${OUT}/check_bench_bad CLEAN ${OUT}/check_bench_bad ABSENT ${OUT}/check_bench_bad)
cli_run(cli_fit_friction_check 0 "fit-friction: [0-9]+ samples of [0-9]+ motions in .*friction_small.csv are valid for the coulomb-viscous model.*Nothing was fitted or written"
        ARGS fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml --data ${DATA}/friction_small.csv --model coulomb-viscous
        --check -o ${OUT}/check_fit CLEAN ${OUT}/check_fit ABSENT ${OUT}/check_fit)
cli_run(cli_fit_friction_check_error 2 "friction_nan.csv:5: column 6 \\(stroke_velocity\\): 'nan' is not finite"
        ARGS fit-friction --lander ${PROJECT_SOURCE_DIR}/data/reference_lander.yaml --data ${DATA}/friction_nan.csv
        --check -o ${OUT}/check_fit_bad CLEAN ${OUT}/check_fit_bad ABSENT ${OUT}/check_fit_bad)

# ---- bench: every run record says what produced it; the problems' own lander and gait files are copied ----
cli_run(cli_bench_problem_files 0 "ran 2 runs, resumed 0; 2 records"
        ARGS bench ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_files --no-plots -o ${OUT}/bench_files CLEAN ${OUT}/bench_files
        PRESENT ${OUT}/bench_files/inputs/reference_lander.yaml ${OUT}/bench_files/inputs/crawl.yaml)
add_test(NAME cli_bench_problem_files_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.py ${OUT}/bench_files
         suite problem lander problem "problem file")
set_tests_properties(cli_bench_problem_files_check PROPERTIES DEPENDS cli_bench_problem_files
                     PASS_REGULAR_EXPRESSION "ok: 2 bench records name the program, kernel and problem hash.*ok: provenance")
