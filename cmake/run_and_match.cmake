# Runs COMMAND (a ;-list) and fails unless it exits with EXPECTED_RC (default 0), its
# stdout matches EXPECTED_REGEX and, when given, its stderr EXPECTED_STDERR_REGEX. CTest's
# PASS_REGULAR_EXPRESSION alone ignores the exit status. Usage:
#   cmake -DCOMMAND=... -DEXPECTED_REGEX=... [-DEXPECTED_RC=N] [-DEXPECTED_STDERR_REGEX=...] -P run_and_match.cmake
if(NOT DEFINED EXPECTED_RC)
  set(EXPECTED_RC 0)
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXPECTED_RC}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECTED_RC}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT out MATCHES "${EXPECTED_REGEX}")
  message(FATAL_ERROR "stdout does not match '${EXPECTED_REGEX}':\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECTED_STDERR_REGEX AND NOT err MATCHES "${EXPECTED_STDERR_REGEX}")
  message(FATAL_ERROR "stderr does not match '${EXPECTED_STDERR_REGEX}':\n${err}\nstdout:\n${out}")
endif()
