// `deixis level check [--watch] FILE...`: validates level files, one diagnostic per line, a summary per valid file.
// `level convert` and `level tileset` live in cmd_level_tiled.cpp.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "app/check_watch.hpp"
#include "app/cmd_level_tiled.hpp"
#include "app/command.hpp"
#include "files/files.hpp"
#include "level/level_file.hpp"
#include "sim/run_files.hpp"

namespace deixis::app {
namespace {

void printHelp(std::FILE* out) {
    std::fprintf(out,
                 "usage: deixis level check [--watch] FILE...\n"
                 "       deixis level convert IN OUT     (.lvl <-> Tiled .tmx/.tmj/.json; --help for more)\n"
                 "       deixis level tileset OUT_DIR    (writes the Tiled tileset deixis.tsx + deixis.png)\n\n"
                 "Parses each level file (.lvl, or a Tiled map: .tmx, .tmj, .json) and the brains it uses, and\n"
                 "prints every problem as\n"
                 "file:line:col: error|warning: message (JSON maps name the bad value by its JSON path).\n"
                 "Prints 'FILE: ok (W x H, N objects)' for each valid file.\n"
                 "--watch: then check each file again on every save, until Ctrl-C (exit 0).\n"
                 "Exit code: 0 all valid, 1 a file is invalid, 2 bad usage or an unreadable file.\n\n"
                 "Map legend (override with 'legend <char> = <name>' header lines):\n%s",
                 game::defaultLegendHelp());
}

/// Checks one level file: its problems on stderr, a summary on stdout. Returns its exit code.
int checkLevel(const std::string& path) {
    std::string why;
    const std::optional<std::string> bytes = game::readFile(path, &why);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read file: %s\n", path.c_str(), why.c_str());
        return kExitUsage;
    }
    const game::LevelParse parsed = game::parseLevelFile(*bytes, path);
    for (const ai::Diagnostic& d : parsed.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!parsed.level) return kExitCheckFailed;
    const game::Level& l = *parsed.level;
    // The brains it names, as play would load them: a path leading outside, a missing file or a brain
    // that does not compile makes the level unplayable, so check says so at the brain.<kind> value.
    const game::RunFilesLoad brains = game::loadLevelBrains(l);
    for (const ai::Diagnostic& d : brains.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (brains.exitCode != 0) return brains.exitCode;
    std::printf("%s: ok (%d x %d, %zu objects)\n", path.c_str(), l.width, l.height, l.placements.size());
    return kExitOk;
}

int runLevel(int argc, char** argv) {
    if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        printHelp(stdout);
        return kExitOk;
    }
    if (argc >= 2 && !std::strcmp(argv[1], "convert")) return runLevelConvert(argc - 1, argv + 1);
    if (argc >= 2 && !std::strcmp(argv[1], "tileset")) return runLevelTileset(argc - 1, argv + 1);
    if (argc < 2 || std::strcmp(argv[1], "check") != 0) {
        std::fprintf(stderr, "deixis level: expected 'check FILE...', 'convert IN OUT' or 'tileset OUT_DIR' (try deixis level --help)\n");
        return kExitUsage;
    }
    if (argc >= 3 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h"))) {
        printHelp(stdout);
        return kExitOk;
    }
    std::vector<std::string> files;
    bool watch = false;
    for (int a = 2; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--watch")) watch = true;
        else files.emplace_back(game::locate(argv[a]));  // the working directory's, else the data's
    }
    if (files.empty()) {
        std::fprintf(stderr, "deixis level check: expected at least one FILE\n");
        return kExitUsage;
    }
    if (watch) return recheckOnSave(files, checkLevel);
    int code = kExitOk;
    for (const std::string& f : files) {
        const int rc = checkLevel(f);
        if (rc == kExitUsage || code == kExitOk) code = std::max(code, rc);
    }
    return code;
}

const CommandRegistration kRegistration({"level", "check, convert (.lvl <-> Tiled) level files; the Tiled tileset", runLevel});

}  // namespace
}  // namespace deixis::app
