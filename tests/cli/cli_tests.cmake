# CLI smoke tests and scripted end-to-end checks (not Catch2). Each room adds its own block below.
set(DEIXIS_BIN ${PROJECT_BINARY_DIR}/deixis)

# --- app: dispatch ------------------------------------------------------------------------------
add_test(NAME cli.help COMMAND ${DEIXIS_BIN} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: deixis <command>")
add_test(NAME cli.unknown_command COMMAND ${DEIXIS_BIN} frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.no_command COMMAND ${DEIXIS_BIN})
set_tests_properties(cli.no_command PROPERTIES WILL_FAIL TRUE)
