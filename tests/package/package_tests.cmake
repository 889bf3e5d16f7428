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

# The whole project installed into a DESTDIR staging outside the trees; the installed game then plays,
# records, verifies, checks a Tiled map and writes to the XDG places from an unrelated directory, its
# desktop entry, metainfo, man page and bash completion validated (staged_install.sh says how).
add_test(NAME package.staged_install
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/staged_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.staged_install PROPERTIES TIMEOUT 300)

# What the binary says about itself: the version with its commit beside the (unchanged) build id, and
# where it finds data and writes files (run from the build tree: the source tree and out/).
string(REGEX REPLACE "([][.+*?()^$|\\])" "\\\\\\1" _build_id_re "${DEIXIS_BUILD_ID}")  # "off+san" in Debug
deixis_cli_test(package.version EXIT 0
  STDOUT_RE "^deixis ${PROJECT_VERSION} \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)\nbuild id: ${_build_id_re}\n$"
  COMMAND ${DEIXIS_BIN} --version)
deixis_cli_test(package.paths_in_source_tree EXIT 0
  STDOUT_RE "^data       ${PROJECT_SOURCE_DIR}  \\(the source tree this binary was built in\\)\npictures   out/  \\(in the working directory\\)\nuser data  out/  \\(in the working directory\\)\n$"
  COMMAND ${DEIXIS_BIN} paths)
deixis_cli_test(package.icon_bad_size EXIT 2 STDERR_RE "^deixis icon: SIZE: Value 8 not in range 16 to 1024 \\(try deixis icon --help\\)\n$"
  COMMAND ${DEIXIS_BIN} icon 8 ${PROJECT_BINARY_DIR}/test-out/icon8.png)
