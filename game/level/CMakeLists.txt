# deixis_level: level files (.lvl parser, Tiled TMX/JSON readers and writers, game parameters) and brain files.
add_library(deixis_level STATIC level.cpp level_schema.cpp level_file.cpp level_write.cpp
                                tiled_tmx.cpp tiled_json.cpp tiled_data.cpp tiled_build.cpp tiled_write.cpp
                                level_checks.cpp brain_files.cpp level_edit.cpp)
# Published headers in include/level/ (what other folders may use); the rest of this folder is private.
target_include_directories(deixis_level PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deixis_level PUBLIC deixis_core deixis_files deixis_ai
                                   PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::ZSTD
                                           deixis_warnings)
