# lander-gait bench (docs/benchmarks.md): a tiny campaign, resume, bad input
# (exit code 2, nothing written), and with Open MPI the same campaign split
# over 2 ranks, whose records must equal the single-process ones.
set(BENCH ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_tiny)
set(BENCH_OUT ${CMAKE_CURRENT_BINARY_DIR}/bench)
cli_run(cli_bench_tiny 0 "4 runs, jobs 2.*ran 4 runs, resumed 0; 4 records"
        ARGS bench ${BENCH} --jobs 2 -o ${BENCH_OUT}/one CLEAN ${BENCH_OUT}/one
        PRESENT ${BENCH_OUT}/one/summary.md ${BENCH_OUT}/one/runs.csv ${BENCH_OUT}/one/runs/step_k2.nlopt-cobyla.b10.s01.json)
cli_run(cli_bench_resume 0 "ran 0 runs, resumed 4; 4 records" ARGS bench ${BENCH} -o ${BENCH_OUT}/one --resume --no-plots)
set_tests_properties(cli_bench_resume PROPERTIES DEPENDS cli_bench_tiny)
cli_run(cli_bench_error_unknown_solver 2 "unknown solver 'snopt' \\(known: ipopt, "
        ARGS bench ${BENCH} --solvers nlopt:slsqp,snopt -o ${BENCH_OUT}/bad CLEAN ${BENCH_OUT}/bad ABSENT ${BENCH_OUT}/bad)
cli_run(cli_bench_error_unknown_problem 2 "unknown problem 'step_k9' \\(suite 'tiny' has: step_k2\\)"
        ARGS bench ${BENCH} --problems step_k9 -o ${BENCH_OUT}/bad CLEAN ${BENCH_OUT}/bad ABSENT ${BENCH_OUT}/bad)
cli_run(cli_bench_error_zero_budget 2 "--budget: each budget is a positive multiple of n \\+ 1 evaluations, got 0"
        ARGS bench ${BENCH} --budget 10,0 -o ${BENCH_OUT}/bad CLEAN ${BENCH_OUT}/bad ABSENT ${BENCH_OUT}/bad)
file(WRITE ${BENCH_OUT}/bad_option/suite.yaml "name: tiny\nproblems: [${BENCH}/step.yaml]\nsolvers:\n  - {name: nlopt:slsqp, options: {population: 8}}\n")
cli_run(cli_bench_error_rejected_option 2 "suite.yaml:4: 'solvers\\[0\\]': solver 'nlopt:slsqp' does not accept the option 'population'"
        ARGS bench ${BENCH_OUT}/bad_option -o ${BENCH_OUT}/bad CLEAN ${BENCH_OUT}/bad ABSENT ${BENCH_OUT}/bad)
file(WRITE ${BENCH_OUT}/other_version/suite.yaml "name: tiny\nversion: 2\nproblems: [${BENCH}/step.yaml]\nsolvers: [nlopt:slsqp]\nruns: 1\nbudgets: [10]\n")
cli_run(cli_bench_error_other_version 2 "--resume: the folder holds suite 'tiny' version 1, not 'tiny' version 2"
        ARGS bench ${BENCH_OUT}/other_version -o ${BENCH_OUT}/one --resume)
set_tests_properties(cli_bench_error_other_version PROPERTIES DEPENDS cli_bench_tiny)
find_program(MPIRUN NAMES mpirun)
if(MPIRUN AND MPI_mpi_LIBRARY)  # the bench command loads Open MPI (problems/CMakeLists.txt)
  # As root, Open MPI's mpirun needs --allow-run-as-root; --oversubscribe lets 2 ranks share fewer cores.
  cli_run(cli_bench_mpi 0 "jobs 1 on each of 2 ranks.*rank 1 \\[2/2\\].*ran 2 runs on rank 0, resumed 0; 4 records"
          PREFIX ${MPIRUN} --allow-run-as-root --oversubscribe -np 2 ARGS bench ${BENCH} --no-plots -o ${BENCH_OUT}/mpi
          CLEAN ${BENCH_OUT}/mpi PRESENT ${BENCH_OUT}/mpi/runs.json)
  add_test(NAME cli_bench_mpi_same_records COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_bench_records.py
           ${BENCH_OUT}/one ${BENCH_OUT}/mpi)
  set_tests_properties(cli_bench_mpi_same_records PROPERTIES DEPENDS "cli_bench_tiny;cli_bench_mpi" PASS_REGULAR_EXPRESSION "identical: 4 records")
endif()
