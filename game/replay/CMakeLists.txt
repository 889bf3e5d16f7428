# deixis_replay: the *.replay format, recording a run and re-simulating one with hash checks.
add_library(deixis_replay STATIC replay.cpp replay_run.cpp)
target_link_libraries(deixis_replay PUBLIC deixis_sim PRIVATE deixis_warnings)
