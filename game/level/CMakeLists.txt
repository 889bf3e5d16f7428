# deixis_level: level files (parser, game parameters) and the brain files a level names.
add_library(deixis_level STATIC level.cpp brain_files.cpp)
target_link_libraries(deixis_level PUBLIC deixis_core deixis_files deixis_ai PRIVATE deixis_warnings)
