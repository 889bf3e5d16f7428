# The build id stamped into replays: a replay records which build (and so which float behaviour) made it.
string(TOLOWER "${CMAKE_BUILD_TYPE}" _bt)
set(_fp "fp-contract=off")
if(DEIXIS_SANITIZE)
  set(_fp "${_fp}+san")
endif()
set(DEIXIS_BUILD_ID
  "deixis ${PROJECT_VERSION} ${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_SYSTEM_PROCESSOR} ${_fp}")
