# Strips a copy of PROGRAM (into COPY, with STRIP) and fails when it is larger than
# MAX_BYTES: a footprint budget of a small board (tests/rescue.cmake, docs/embedded.md).
#   cmake -DPROGRAM=... -DSTRIP=... -DMAX_BYTES=N -DCOPY=... -P check_stripped_size.cmake
file(COPY_FILE "${PROGRAM}" "${COPY}")
execute_process(COMMAND "${STRIP}" --strip-all "${COPY}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${STRIP} failed on ${COPY}: ${err}")
endif()
file(SIZE "${COPY}" bytes)
message(STATUS "stripped ${PROGRAM}: ${bytes} bytes (budget ${MAX_BYTES})")
if(bytes GREATER MAX_BYTES)
  message(FATAL_ERROR "the stripped program is ${bytes} bytes, over its budget of ${MAX_BYTES}")
endif()
