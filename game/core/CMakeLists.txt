# deixis_core: what every part of the simulation shares: the tick input, the hash, the RNG, the task pool.
add_library(deixis_core STATIC task_pool.cpp tick_input.cpp)
target_include_directories(deixis_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deixis_core PUBLIC Threads::Threads deixis_sanitizers PRIVATE deixis_warnings)
target_compile_definitions(deixis_core PUBLIC DEIXIS_BUILD_ID="${DEIXIS_BUILD_ID}")
