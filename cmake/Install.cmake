# What `cmake --install` puts where, for the game (component deixis; the layout is cmake/InstallDirs.cmake):
# the binary, its data, a desktop entry, hicolor icons drawn by the game's renderer, AppStream metainfo,
# bash completion, the man page deixis(6) made from --help, and the Debian copyright and changelog. The
# AI library (component deixis_ai) installs from ai/CMakeLists.txt, as before.
include(GNUInstallDirs)
find_program(DEIXIS_HELP2MAN help2man REQUIRED)  # Debian package help2man (./deixis installs it)
find_program(DEIXIS_GZIP gzip REQUIRED)

# The application id of the desktop entry and the AppStream metainfo (reverse DNS, lower case).
set(DEIXIS_APP_ID "io.github.deixis.deixis" CACHE STRING "AppStream id and desktop entry name of the game")
set(_pkg ${PROJECT_SOURCE_DIR}/assets/package)
set(_gen ${PROJECT_BINARY_DIR}/package)  # generated files waiting to be installed
set(_doc ${CMAKE_INSTALL_DATADIR}/doc/deixis)

# The changelog's newest entry is the release: its version must be the project's, its date dates the
# metainfo's release, its signature names the package's maintainer (cmake/Package.cmake).
file(STRINGS ${_pkg}/changelog _top LIMIT_COUNT 1)
if(NOT _top MATCHES "^deixis \\(([^)]+)\\) ")
  message(FATAL_ERROR "assets/package/changelog: the first line must read 'deixis (VERSION) ...', not '${_top}'")
endif()
set(DEIXIS_RELEASE_VERSION ${CMAKE_MATCH_1})
if(NOT DEIXIS_RELEASE_VERSION STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "assets/package/changelog: the newest entry is version ${DEIXIS_RELEASE_VERSION}, the project "
                      "is ${PROJECT_VERSION}: add an entry for ${PROJECT_VERSION} at the top")
endif()
file(STRINGS ${_pkg}/changelog _sig REGEX "^ -- " LIMIT_COUNT 1)
if(NOT _sig MATCHES "^ -- (.+ <[^>]+>)  [A-Z][a-z][a-z], ([0-9]+) ([A-Z][a-z][a-z]) ([0-9][0-9][0-9][0-9]) ")
  message(FATAL_ERROR "assets/package/changelog: the first entry's signature line is not ' -- NAME <EMAIL>  DAY, DD MON YYYY ...'")
endif()
set(DEIXIS_PACKAGE_MAINTAINER "${CMAKE_MATCH_1}")
set(_day ${CMAKE_MATCH_2})
set(_year ${CMAKE_MATCH_4})
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${CMAKE_MATCH_3} _month)
if(_month EQUAL -1)
  message(FATAL_ERROR "assets/package/changelog: '${CMAKE_MATCH_3}' in the first signature line is not a month")
endif()
math(EXPR _month "${_month} + 1")
string(REGEX REPLACE "^([0-9])$" "0\\1" _day "${_day}")  # (resets CMAKE_MATCH_n, hence the copies above)
string(REGEX REPLACE "^([0-9])$" "0\\1" _month "${_month}")
set(DEIXIS_RELEASE_DATE "${_year}-${_month}-${_day}")

# --- The binary and its data ----------------------------------------------------------------------
install(TARGETS deixis RUNTIME DESTINATION ${DEIXIS_INSTALL_GAMESDIR} COMPONENT deixis)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/levels DESTINATION ${DEIXIS_INSTALL_DATADIR} COMPONENT deixis)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/brains ${PROJECT_SOURCE_DIR}/assets/tiled
        DESTINATION ${DEIXIS_INSTALL_DATADIR}/assets COMPONENT deixis)

# --- Generated at build time by the game itself: icons and the man page ------------------------------
# Run from a sanitized (Debug) build, Mesa's process-lifetime allocations would read as leaks.
set(_run ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:deixis>)
set(_generated "")
foreach(_size 64 128 256)
  set(_icon ${_gen}/icons/${_size}/deixis.png)
  add_custom_command(OUTPUT ${_icon} COMMAND ${_run} icon ${_size} ${_icon} DEPENDS deixis
                     COMMENT "Drawing the ${_size} px icon" VERBATIM)
  install(FILES ${_icon} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${_size}x${_size}/apps COMPONENT deixis)
  list(APPEND _generated ${_icon})
endforeach()
add_custom_command(OUTPUT ${_gen}/deixis.6 ${_gen}/deixis.6.gz
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          ${CMAKE_COMMAND} -DDEIXIS=$<TARGET_FILE:deixis> -DHELP2MAN=${DEIXIS_HELP2MAN} -DINCLUDE=${_pkg}/deixis.h2m
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DOUT=${_gen}/deixis.6 -P ${PROJECT_SOURCE_DIR}/cmake/man_page_run.cmake
  COMMAND ${DEIXIS_GZIP} -9nkf ${_gen}/deixis.6
  DEPENDS deixis ${_pkg}/deixis.h2m ${PROJECT_SOURCE_DIR}/cmake/man_page_run.cmake
  COMMENT "Writing the man page deixis(6) from --help" VERBATIM)
install(FILES ${_gen}/deixis.6.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man6 COMPONENT deixis)
# Debian wants the changelog gzipped without a timestamp (gzip -n), so the same commit packs the same bytes.
add_custom_command(OUTPUT ${_gen}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E copy ${_pkg}/changelog ${_gen}/changelog
  COMMAND ${DEIXIS_GZIP} -9nf ${_gen}/changelog
  DEPENDS ${_pkg}/changelog COMMENT "Compressing the changelog" VERBATIM)
install(FILES ${_gen}/changelog.gz ${_pkg}/copyright DESTINATION ${_doc} COMPONENT deixis)
add_custom_target(deixis_install_files ALL DEPENDS ${_generated} ${_gen}/deixis.6.gz ${_gen}/changelog.gz)

# --- Desktop integration --------------------------------------------------------------------------
configure_file(${_pkg}/deixis.metainfo.xml.in ${_gen}/${DEIXIS_APP_ID}.metainfo.xml @ONLY)
install(FILES ${_gen}/${DEIXIS_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT deixis)
install(FILES ${_pkg}/deixis.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME deixis COMPONENT deixis)
# The desktop entry runs the binary by its absolute path under the prefix of this install, known only
# when installing (`cmake --install --prefix`, CPack's /usr), so it is written then.
install(CODE "
  set(DEIXIS_EXEC \"\${CMAKE_INSTALL_PREFIX}/${DEIXIS_INSTALL_GAMESDIR}/deixis\")
  configure_file(\"${_pkg}/deixis.desktop.in\" \"${_gen}/desktop/${DEIXIS_APP_ID}.desktop\" @ONLY)
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/applications\" TYPE FILE
       FILES \"${_gen}/desktop/${DEIXIS_APP_ID}.desktop\")
" COMPONENT deixis)
