# deixis: the command line (play, record, replay, level, brain). Subcommands register themselves.
file(GLOB DEIXIS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(deixis ${DEIXIS_APP_SOURCES})
target_link_libraries(deixis PRIVATE deixis_render deixis_replay deixis_input deixis_sweep deixis_files deixis_build_commit
                                     nlohmann_json::nlohmann_json CLI11::CLI11 deixis_warnings)
set_target_properties(deixis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
