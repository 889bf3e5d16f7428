# The AI library as an installed package: install deixis_ai, build ai/examples outside the tree, run it.
# The scratch directory is this test's own (ctest runs tests in parallel; Release and Debug builds each
# have their own test-out/).
add_test(NAME package.sit_npc COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK=${PROJECT_BINARY_DIR}/test-out/package.sit_npc
  -DCXX=${CMAKE_CXX_COMPILER} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
  -DEXPECTED=${CMAKE_CURRENT_LIST_DIR}/sit_npc.expected
  -P ${CMAKE_CURRENT_LIST_DIR}/example_against_install.cmake)
set_tests_properties(package.sit_npc PROPERTIES TIMEOUT 300)
