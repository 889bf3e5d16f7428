# deixis_cli: what the deixis binary and deixis-bench share on the command line: CLI11 parsing with one
# usage rule, the --threads option, the exit codes. Headers only.
add_library(deixis_cli INTERFACE)
target_include_directories(deixis_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deixis_cli INTERFACE CLI11::CLI11)
