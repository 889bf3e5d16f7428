# deixis_scrub: seeking in a replay by fork-based checkpoints (the indexer, its paused children, the runners
# that stream frames and minds), and the frame/mind data the replay window shows.
add_library(deixis_scrub STATIC scrub_frame.cpp seek_server.cpp seek_processes.cpp autopilot_replay.cpp)
# Published headers in include/scrub/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_scrub PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_scrub PUBLIC deixis_replay deixis_render deixis_npc deixis_input deixis_audio PRIVATE deixis_warnings)
