# The Debian package (`./deixis package`: cpack -G DEB in build/): the game's install component as
# deixis_<version>_amd64.deb, its Depends computed by dpkg-shlibdeps from the libraries the binary links.
# The AI library (component deixis_ai: a static archive and headers) is not in it: that would be a -dev
# package of its own.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME deixis)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "top-down arcade game whose monsters think with role passing")
# Only the game's component, installed the way `cmake --install` does, under /usr. CPACK_SET_DESTDIR
# makes the install see CMAKE_INSTALL_PREFIX=/usr (so the desktop entry names /usr/games/deixis) and
# stage through DESTDIR.
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};deixis;/")
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR})
set(CPACK_OUTPUT_FILE_PREFIX "")

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # deixis_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${DEIXIS_PACKAGE_MAINTAINER}")  # the changelog's (cmake/Install.cmake)
set(CPACK_DEBIAN_PACKAGE_SECTION games)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# SDL opens libGL at run time (no DT_NEEDED for dpkg-shlibdeps to see); the window needs it and a Mesa
# driver. `deixis sweep` draws its outcome plots with gnuplot.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "gnuplot-nox | gnuplot, tiled")
# The control file's long Description, after the summary: CPack indents each line and turns an empty
# one into the " ." paragraph break.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Deixis is a top-down arcade game in the spirit of Gauntlet and Pengo:
collect the treasure, open doors with keys, push ice blocks onto sno-bees
and find the exit, while grunts chase you, ghosts drain you and thieves
steal your loot.

Every monster thinks with role passing: a small deictic working memory of
the things it pays attention to, and a brain of Prolog-style rules compiled
to bitwise code. Levels and brains are text files that reload while the
game runs; levels also open in the Tiled map editor.")
include(CPack)
