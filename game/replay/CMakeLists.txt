# deixis_replay: the *.replay format, recording a run and re-simulating one with hash checks.
add_library(deixis_replay STATIC replay.cpp replay_run.cpp)
# Published headers in include/replay/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_replay PUBLIC deixis_sim PRIVATE deixis_warnings)
