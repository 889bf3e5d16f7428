# CLI smoke tests and scripted end-to-end checks (not Catch2). Each room adds its own block below.
#
# deixis_cli_test(NAME EXIT CODE [STDERR_RE re] [STDOUT_RE re] COMMAND args...) checks the exact exit
# code (a crash or abort never passes, unlike WILL_FAIL) and optional regexes on the output.
set(DEIXIS_BIN ${PROJECT_BINARY_DIR}/deixis)
set(DEIXIS_CLI_EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.cmake)

function(deixis_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDERR_RE;STDOUT_RE;WORKDIR" "COMMAND" ${ARGN})
  set(args -DEXIT=${T_EXIT})
  if(DEFINED T_STDERR_RE)
    list(APPEND args "-DSTDERR_RE=${T_STDERR_RE}")
  endif()
  if(DEFINED T_STDOUT_RE)
    list(APPEND args "-DSTDOUT_RE=${T_STDOUT_RE}")
  endif()
  if(NOT DEFINED T_WORKDIR)
    set(T_WORKDIR ${PROJECT_BINARY_DIR})
  endif()
  string(REPLACE ";" "\\;" cmd "${T_COMMAND}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${args} -DWORKDIR=${T_WORKDIR}
                                -P ${DEIXIS_CLI_EXPECT})
endfunction()

# --- app: dispatch ------------------------------------------------------------------------------
deixis_cli_test(cli.help EXIT 0 STDOUT_RE "usage: deixis <command>" COMMAND ${DEIXIS_BIN} --help)
deixis_cli_test(cli.unknown_command EXIT 2 STDERR_RE "unknown command 'frobnicate'"
                COMMAND ${DEIXIS_BIN} frobnicate)
deixis_cli_test(cli.no_command EXIT 2 COMMAND ${DEIXIS_BIN})
