// `deixis level check FILE...`: validates level files, one diagnostic per line, a summary per valid file.
// `level convert` and `level tileset` live in cmd_level_tiled.cpp.
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "app/cmd_level_tiled.hpp"
#include "app/command.hpp"
#include "files/files.hpp"
#include "level/level_file.hpp"

namespace deixis::app {
namespace {

void printHelp(std::FILE* out) {
    std::fprintf(out,
                 "usage: deixis level check FILE...\n"
                 "       deixis level convert IN OUT     (.lvl <-> Tiled .tmx/.tmj/.json; --help for more)\n"
                 "       deixis level tileset OUT_DIR    (writes the Tiled tileset deixis.tsx + deixis.png)\n\n"
                 "Parses each level file (.lvl, or a Tiled map: .tmx, .tmj, .json) and prints every problem as\n"
                 "file:line:col: error|warning: message (JSON maps name the bad value by its JSON path).\n"
                 "Prints 'FILE: ok (W x H, N objects)' for each valid file.\n"
                 "Exit code: 0 all valid, 1 a file is invalid, 2 bad usage or an unreadable file.\n\n"
                 "Map legend (override with 'legend <char> = <name>' header lines):\n%s",
                 game::defaultLegendHelp());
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
    if (argc < 3) {
        std::fprintf(stderr, "deixis level check: expected at least one FILE\n");
        return kExitUsage;
    }
    int code = kExitOk;
    for (int a = 2; a < argc; ++a) {
        const char* path = argv[a];
        std::string why;
        const std::optional<std::string> bytes = game::readFile(path, &why);
        if (!bytes) {
            std::fprintf(stderr, "%s: error: cannot read file: %s\n", path, why.c_str());
            code = kExitUsage;
            continue;
        }
        const std::string& text = *bytes;
        const game::LevelParse parsed = game::parseLevelFile(text, path);
        for (const ai::Diagnostic& d : parsed.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
        if (!parsed.level) {
            if (code == kExitOk) code = kExitCheckFailed;
            continue;
        }
        const game::Level& l = *parsed.level;
        std::printf("%s: ok (%d x %d, %zu objects)\n", path, l.width, l.height, l.placements.size());
    }
    return code;
}

const CommandRegistration kRegistration({"level", "check, convert (.lvl <-> Tiled) level files; the Tiled tileset", runLevel});

}  // namespace
}  // namespace deixis::app
