# deixis_sim: the Simulation (one run: world, NPCs, brains, stats; it owns the tick) and the loading of a
# run's files.
add_library(deixis_sim STATIC simulation.cpp run_stats.cpp run_files.cpp live_files.cpp)
target_link_libraries(deixis_sim PUBLIC deixis_npc deixis_world deixis_level deixis_files PRIVATE deixis_warnings)
