# The build id stamped into replays: a replay records which build (and so which float behaviour) made it.
string(TOLOWER "${CMAKE_BUILD_TYPE}" _bt)
set(_fp "fp-contract=off")
if(DEIXIS_SANITIZE OR DEIXIS_TSAN)  # sanitizers change no arithmetic: replays cross (comparableBuildId)
  set(_fp "${_fp}+san")
endif()
set(DEIXIS_BUILD_ID
  "deixis ${PROJECT_VERSION} ${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_SYSTEM_PROCESSOR} ${_fp}")

# The git commit `deixis --version` names beside the build id. NOT part of DEIXIS_BUILD_ID: replays
# record that one, and the golden replays must verify on every commit. It lives in one generated source
# file, rewritten at every build but only when its text changes (ninja then sees it unchanged: restat),
# so a new commit recompiles that one file and relinks the deixis binary, nothing else.
set(_deixis_commit_cpp ${PROJECT_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(deixis_build_commit_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_deixis_commit_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_LIST_DIR}/build_commit_run.cmake
  BYPRODUCTS ${_deixis_commit_cpp} COMMENT "Stamping the git commit for --version" VERBATIM)
add_library(deixis_build_commit STATIC ${_deixis_commit_cpp})
target_link_libraries(deixis_build_commit PRIVATE deixis_warnings)
add_dependencies(deixis_build_commit deixis_build_commit_file)
