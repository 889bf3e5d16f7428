# Where `cmake --install` puts the game, relative to the prefix: the Debian games layout (FHS). The
# binary in games/ (Debian puts games' binaries in /usr/games, on every user's PATH), its data in
# share/games/deixis (levels/, assets/brains/, assets/tiled/, the same layout as the source tree), the
# man page in section 6 (games). The AI library keeps GNUInstallDirs' lib/ and include/ (ai/).
set(DEIXIS_INSTALL_GAMESDIR "games" CACHE STRING "Where the deixis binary installs, relative to the prefix")
set(DEIXIS_INSTALL_DATADIR "share/games/deixis" CACHE STRING "Where levels/ and assets/ install, relative to the prefix")
foreach(_dir DEIXIS_INSTALL_GAMESDIR DEIXIS_INSTALL_DATADIR)
  if(IS_ABSOLUTE "${${_dir}}")
    message(FATAL_ERROR "${_dir} must be relative to the install prefix, not '${${_dir}}'")
  endif()
endforeach()
# The installed binary finds its data relative to its own directory (game/files/dirs.cpp), so a DESTDIR
# staging, `--prefix` at install time or a moved prefix all work: e.g. "../share/games/deixis".
file(RELATIVE_PATH DEIXIS_INSTALL_DATA_FROM_BINARY /prefix/${DEIXIS_INSTALL_GAMESDIR} /prefix/${DEIXIS_INSTALL_DATADIR})
