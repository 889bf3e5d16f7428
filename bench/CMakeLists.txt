# deixis-bench: the kernel benchmark (AI executors vs CLIPS and SWI-Prolog) and the frame benchmark.
file(GLOB DEIXIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEIXIS_BENCH_SOURCES AND TARGET deixis_game)
  add_executable(deixis-bench ${DEIXIS_BENCH_SOURCES})
  target_link_libraries(deixis-bench PRIVATE deixis_game nlohmann_json::nlohmann_json deixis_warnings
                                             /usr/lib/libclips.a m Threads::Threads)
  target_include_directories(deixis-bench PRIVATE /usr/include/clips)
  set_target_properties(deixis-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
