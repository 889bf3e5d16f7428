# Runs one command and checks its exact exit code and (optionally) a regex on stdout/stderr.
# cmake -DCMD="a;b;c" -DEXIT=1 [-DSTDERR_RE=...] [-DSTDOUT_RE=...] [-DWORKDIR=...] -P expect.cmake
if(NOT DEFINED WORKDIR)
  set(WORKDIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
execute_process(COMMAND ${CMD} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit ${EXIT}, got '${rc}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED STDERR_RE AND NOT err MATCHES "${STDERR_RE}")
  message(FATAL_ERROR "stderr does not match '${STDERR_RE}':\n${err}")
endif()
if(DEFINED STDOUT_RE AND NOT out MATCHES "${STDOUT_RE}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_RE}':\n${out}")
endif()
