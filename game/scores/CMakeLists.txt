# deixis_scores: the high-score tables (top ten per level and campaign) in one JSON file per user.
add_library(deixis_scores STATIC high_scores.cpp)
target_include_directories(deixis_scores PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_scores PUBLIC deixis_files PRIVATE nlohmann_json::nlohmann_json deixis_warnings)
