# deixis_sim: the Simulation (one run: world, NPCs, brains, stats; it owns the tick) and the loading of a
# run's files.
add_library(deixis_sim STATIC simulation.cpp run_stats.cpp run_files.cpp live_files.cpp)
# Published headers in include/sim/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_sim PUBLIC deixis_npc deixis_world deixis_level deixis_files PRIVATE deixis_warnings)
