# ctest's short fuzz run of one target: a fresh copy of its seed corpus,
# SECONDS of fuzzing; any crash, sanitizer report, uncaught exception
# (anything but InputError), timeout or memory blow-up fails the test and
# leaves the input in WORK/ (crash-*, leak-*, timeout-*, oom-*).
file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus)
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                        -artifact_prefix=${WORK}/ ${WORK}/corpus
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER}: finding (exit ${result}); the input is in ${WORK}/")
endif()
