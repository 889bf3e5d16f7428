# The test suite: Catch2 unit/scenario tests per source room, plus CLI smoke tests. All run by ./deixis test.
set(DEIXIS_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(DEIXIS_SOURCE_DIR ${PROJECT_SOURCE_DIR})

function(deixis_test_suite name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${name} ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} Catch2::Catch2 deixis_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_spawn.hpp, shared by all suites
  target_compile_definitions(${name} PRIVATE
    DEIXIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DEIXIS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DEIXIS_EXE="${PROJECT_BINARY_DIR}/deixis")
  add_dependencies(${name} deixis)  # tests that drive the command line need it built
  catch_discover_tests(${name} TEST_PREFIX "${dir}." WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       PROPERTIES TIMEOUT 600)
endfunction()

deixis_test_suite(deixis_ai_tests     ai     deixis_ai)
deixis_test_suite(deixis_game_tests   game   deixis_replay deixis_scrub deixis_input deixis_scenarios deixis_soak deixis_scores deixis_shell
                  nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::ZSTD)
deixis_test_suite(deixis_render_tests render deixis_render deixis_input deixis_shell)
# The `deixis` binary driven as a player would: live editing, keys in a real window (Xvfb + xdotool).
deixis_test_suite(deixis_app_tests    app    nlohmann_json::nlohmann_json PkgConfig::STB)
deixis_test_suite(deixis_sweep_tests  sweep  deixis_sweep)
# Sound: the synth and mixer, the events' cues, and the PCM of a run through SDL's disk driver.
deixis_test_suite(deixis_audio_tests  audio  deixis_audio deixis_input deixis_sim deixis_files)
deixis_test_suite(deixis_fuzz_tests   fuzz   deixis_replay deixis_input)  # fuzz seeds + regressions

# CLI smoke tests and scripted end-to-end checks live in cli/.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)

# The AI library installed as a package, with its example built against the install (package/).
include(${CMAKE_CURRENT_SOURCE_DIR}/package/package_tests.cmake)
