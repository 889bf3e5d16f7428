# deixis_files: reading, writing and watching whole files, and where paths named inside files may lead.
# The only code of the product that opens files, and the one that starts other programs (process.hpp).
add_library(deixis_files STATIC files.cpp named_path.cpp process.cpp watch.cpp)
target_include_directories(deixis_files PUBLIC ${PROJECT_SOURCE_DIR}/game)
target_link_libraries(deixis_files PUBLIC deixis_sanitizers PRIVATE deixis_warnings)
