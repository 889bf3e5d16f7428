// Where the game finds its data (source tree or installed) and where it writes the files it names itself.
#pragma once

#include <string>
#include <string_view>

namespace deixis::game {

/// Whether this binary runs from the build tree of a source checkout (build/deixis, build/tests/...,
/// build-debug/..., build-fuzz/...) and that checkout still holds its data (levels/, assets/brains/).
/// Then the data is the checkout's and the game's own outputs go to out/ as they always did. A copy
/// installed elsewhere (cmake --install, the .deb, a DESTDIR staging outside the build tree) is not.
bool runningFromSourceTree();

/// The directory that holds levels/ and assets/ (brains, the Tiled tileset), absolute, in this order:
/// $DEIXIS_DATA_DIR when set and not empty (whether it exists or not: an explicit choice wins); the
/// source tree when runningFromSourceTree(); the installed data directory beside the binary
/// (<prefix>/share/games/deixis for <prefix>/games/deixis, found relative to the binary, so a DESTDIR
/// staging or a moved prefix works), even when that does not exist (files then fail naming it).
std::string dataDir();

/// The game's own data of this user (recordings, stats, high scores): $XDG_DATA_HOME/deixis when
/// XDG_DATA_HOME is an absolute path (the XDG spec ignores relative ones), else ~/.local/share/deixis.
std::string userDataDir();

/// Where the game's own screenshots go: $XDG_PICTURES_DIR/deixis when that variable is an absolute
/// path, else XDG_PICTURES_DIR of user-dirs.dirs ($XDG_CONFIG_HOME, default ~/.config; the file
/// xdg-user-dirs writes, "$HOME/..." or absolute), else ~/Pictures/deixis.
std::string picturesDir();

/// What the game writes on its own, when no path was given for it on the command line.
enum class OwnOutput {
    Picture,  // screenshots: out/ in the source tree, picturesDir() installed
    Data,     // recordings, stats, high scores: out/ in the source tree, userDataDir() installed
};

/// The path of a file the game names itself (`name`, e.g. "last.replay"): out/<name> relative to the
/// working directory when runningFromSourceTree() (as before installing existed), else under
/// picturesDir() or userDataDir(). An explicit path on the command line is used instead, never this.
std::string ownOutputPath(OwnOutput kind, std::string_view name);

/// How a hint printed to the user calls this program: "./deixis" (the launcher) in a checkout, "deixis"
/// when installed (on the PATH).
const char* commandName();

}  // namespace deixis::game
