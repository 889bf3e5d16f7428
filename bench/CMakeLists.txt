# deixis-bench: the kernel benchmark (AI executors vs CLIPS and SWI-Prolog) and the frame benchmark.
file(GLOB DEIXIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET deixis_game)
  list(FILTER DEIXIS_BENCH_SOURCES EXCLUDE REGEX "/frame\\.cpp$")
endif()
if(DEIXIS_BENCH_SOURCES AND TARGET deixis_ai)
  add_executable(deixis-bench ${DEIXIS_BENCH_SOURCES})
  target_link_libraries(deixis-bench PRIVATE deixis_ai nlohmann_json::nlohmann_json CLI11::CLI11 deixis_warnings
                                             /usr/lib/libclips.a m Threads::Threads)
  # CLIPS headers are C and not warning-clean under -Wpedantic: system includes.
  target_include_directories(deixis-bench SYSTEM PRIVATE /usr/include/clips)
  # The kernel benchmark needs only deixis_ai; the frame benchmark (frame.cpp) runs the whole game.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/frame.cpp AND TARGET deixis_game)
    target_link_libraries(deixis-bench PRIVATE deixis_game)
    target_compile_definitions(deixis-bench PRIVATE DEIXIS_HAVE_FRAME_BENCH=1)
  endif()
  set_target_properties(deixis-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
