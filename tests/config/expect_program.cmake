# Run a program and check its exit status and output (stdout + stderr).
#
#   cmake "-DCOMMAND=exe;arg;..." -DEXPECT_STATUS=<n> [-DEXPECT_OUTPUT=<regex>]
#         [-DEXPECT_FILE=<path that must exist afterwards>] -P expect_program.cmake
execute_process(COMMAND ${COMMAND} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
set(all "${out}${err}")
if(NOT status STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}; output:\n${all}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}':\n${all}")
endif()
if(DEFINED EXPECT_FILE AND NOT EXISTS "${EXPECT_FILE}")
  message(FATAL_ERROR "${EXPECT_FILE} was not written; output:\n${all}")
endif()
