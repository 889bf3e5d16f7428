# Benchmarks: deixis-bench (the AI kernel against CLIPS and SWI-Prolog, the full frame, the autopilot,
# the soak), and the arena scenarios and soak checks that benchmarks and tests share.

# deixis_scenarios: worlds built in code (N monsters, M objects), for benchmarks and tests; not shipped.
add_library(deixis_scenarios STATIC scenarios/arena.cpp scenarios/big_map.cpp)
target_include_directories(deixis_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_scenarios PUBLIC deixis_level PRIVATE deixis_warnings)

# deixis_soak: the soak benchmark's invariants (finite, inside the map, counts, twins, RSS), which its
# tests feed broken states; not shipped.
add_library(deixis_soak STATIC soak/soak_checks.cpp)
target_include_directories(deixis_soak PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_soak PUBLIC deixis_sim PRIVATE deixis_warnings)

if(DEIXIS_BENCH)
  file(GLOB DEIXIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(deixis-bench ${DEIXIS_BENCH_SOURCES})
  target_link_libraries(deixis-bench PRIVATE deixis_sim deixis_audio deixis_input deixis_scrub deixis_scenarios deixis_soak deixis_cli nlohmann_json::nlohmann_json
                                             deixis_warnings /usr/lib/libclips.a m Threads::Threads ZLIB::ZLIB)
  # CLIPS headers are C and not warning-clean under -Wpedantic: system includes.
  target_include_directories(deixis-bench SYSTEM PRIVATE /usr/include/clips)
  set_target_properties(deixis-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
