// `deixis paths`: where this binary finds its data and where it writes the files it names itself.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "files/dirs.hpp"

namespace deixis::app {
namespace {

/// Why dataDir() chose what it did, in the words of its documentation (game/files/include/files/dirs.hpp).
const char* dataOrigin() {
    if (const char* set = std::getenv("DEIXIS_DATA_DIR"); set && *set) return "DEIXIS_DATA_DIR";
    return game::runningFromSourceTree() ? "the source tree this binary was built in" : "installed beside the binary";
}

int runPaths(int argc, char** argv) {
    CLI::App cli{"Prints where this binary finds its levels, brains and tileset (data), and where it writes the\n"
                 "files it names itself: screenshots (pictures: F12, and the picture of a headless play with no\n"
                 "display) and recordings (user data: the replay of that play). In a source checkout both are\n"
                 "out/ in the working directory; installed, the XDG places. A path given on the command line\n"
                 "(--screenshot, --record, --stats) always wins.",
                 "deixis paths"};
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "paths")) return *rc;
    const std::string data = game::dataDir();
    std::error_code ec;
    const bool found = std::filesystem::is_directory(std::filesystem::path(data) / "levels", ec);
    std::printf("data       %s  (%s%s)\n", data.c_str(), dataOrigin(), found ? "" : "; it holds no levels/");
    // In a checkout both are out/ of the working directory, whatever it is at the time.
    const char* relative = game::runningFromSourceTree() ? "/  (in the working directory)" : "";
    std::printf("pictures   %s%s\n",
                std::filesystem::path(game::ownOutputPath(game::OwnOutput::Picture, "x")).parent_path().c_str(), relative);
    std::printf("user data  %s%s\n",
                std::filesystem::path(game::ownOutputPath(game::OwnOutput::Data, "x")).parent_path().c_str(), relative);
    return kExitOk;
}

const CommandRegistration kRegistration{{"paths", "where the data is found and where the game writes its files", runPaths}};

}  // namespace
}  // namespace deixis::app
