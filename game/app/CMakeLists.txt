# deixis: the command line (play, record, replay, level, brain). Subcommands register themselves.
file(GLOB DEIXIS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(deixis ${DEIXIS_APP_SOURCES})
target_include_directories(deixis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # every header of the app is its own
target_link_libraries(deixis PRIVATE deixis_cli deixis_render deixis_audio deixis_replay deixis_scrub deixis_input deixis_sweep deixis_scores deixis_shell deixis_files deixis_build_commit
                                     nlohmann_json::nlohmann_json deixis_warnings)
set_target_properties(deixis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
