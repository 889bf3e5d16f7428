# deixis_sweep: balance sweeps: many seeded autopilot runs per level, summaries, heat maps and plots.
add_library(deixis_sweep STATIC sweep_run.cpp sweep_summary.cpp sweep_pictures.cpp)
target_link_libraries(deixis_sweep PUBLIC deixis_sim deixis_input nlohmann_json::nlohmann_json
                                   PRIVATE deixis_render deixis_warnings)
