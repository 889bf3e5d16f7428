# deixis_files: reading, writing and watching whole files, and where paths named inside files may lead.
# The only code of the product that opens files.
add_library(deixis_files STATIC files.cpp watch.cpp named_path.cpp)
target_include_directories(deixis_files PUBLIC ${PROJECT_SOURCE_DIR}/game)
target_link_libraries(deixis_files PUBLIC deixis_sanitizers PRIVATE deixis_warnings)
