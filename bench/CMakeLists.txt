# deixis-bench: the kernel benchmark (AI executors vs CLIPS and SWI-Prolog) and the frame benchmark.
file(GLOB DEIXIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(deixis-bench ${DEIXIS_BENCH_SOURCES})
target_link_libraries(deixis-bench PRIVATE deixis_game nlohmann_json::nlohmann_json CLI11::CLI11 deixis_warnings
                                           /usr/lib/libclips.a m Threads::Threads)
# CLIPS headers are C and not warning-clean under -Wpedantic: system includes.
target_include_directories(deixis-bench SYSTEM PRIVATE /usr/include/clips)
set_target_properties(deixis-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
