# Runs the lander-gait command line and checks its exit code, its message and
# the files it leaves. Arguments (-D):
#   COMMAND   the command and its arguments, ';'-separated
#   CODE      the expected exit code
#   REGEX     a regular expression the output (stdout + stderr) must match
#   ABSENT    paths that must not exist afterwards (';'-separated; globs)
#   PRESENT   paths that must exist afterwards
#   CLEAN     paths removed before the run
#   SETUP     a command run before (';' or '|'-separated), e.g. to make a folder
# Lists may also be '|'-separated (ctest passes them through one argument).
foreach(v COMMAND ABSENT PRESENT CLEAN SETUP)
  string(REPLACE "|" ";" ${v} "${${v}}")
endforeach()
foreach(p IN LISTS CLEAN)
  file(REMOVE_RECURSE ${p})
endforeach()
if(SETUP)
  execute_process(COMMAND ${SETUP} RESULT_VARIABLE setup_result)
  if(NOT setup_result EQUAL 0)
    message(FATAL_ERROR "setup failed (${setup_result}): ${SETUP}")
  endif()
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT "${result}" STREQUAL "${CODE}")
  message(FATAL_ERROR "exit code ${result}, expected ${CODE}\n${all}")
endif()
if(DEFINED REGEX AND NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}':\n${all}")
endif()
foreach(p IN LISTS ABSENT)
  file(GLOB found ${p})
  if(found OR EXISTS ${p})
    message(FATAL_ERROR "${p} exists, expected none:\n${all}")
  endif()
endforeach()
foreach(p IN LISTS PRESENT)
  if(NOT EXISTS ${p})
    message(FATAL_ERROR "${p} is missing:\n${all}")
  endif()
endforeach()
