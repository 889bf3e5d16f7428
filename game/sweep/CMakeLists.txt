# deixis_sweep: balance sweeps: many seeded autopilot runs per level, summaries, heat maps and plots.
add_library(deixis_sweep STATIC sweep_run.cpp sweep_summary.cpp sweep_pictures.cpp tune_search.cpp tune_plot.cpp)
# Published headers in include/sweep/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_sweep PUBLIC deixis_sim deixis_input nlohmann_json::nlohmann_json
                                   PRIVATE deixis_render deixis_warnings)
