# deixis_files: reading, writing and watching whole files, and where paths named inside files may lead.
# The only code of the product that opens files, and the one that starts other programs (process.hpp).
add_library(deixis_files STATIC files.cpp dirs.cpp gnuplot.cpp named_path.cpp process.cpp watch.cpp)
target_include_directories(deixis_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deixis_files PUBLIC deixis_sanitizers PRIVATE deixis_warnings)
# Where the data is: this checkout (when run from this build tree) or the install (cmake/InstallDirs.cmake).
# On dirs.cpp alone: nothing else recompiles for them, and they never change for a build directory.
set_source_files_properties(dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "DEIXIS_BUILD_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";DEIXIS_BUILD_BINARY_DIR=\"${PROJECT_BINARY_DIR}\";DEIXIS_INSTALL_DATA_FROM_BINARY=\"${DEIXIS_INSTALL_DATA_FROM_BINARY}\"")
