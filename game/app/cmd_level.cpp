// `deixis level check [--watch] FILE...`: validates level files, one diagnostic per line, a summary per valid file.
// `level convert` and `level tileset` live in cmd_level_tiled.cpp.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "check_watch.hpp"
#include "cmd_level_tiled.hpp"
#include "command.hpp"
#include "files/files.hpp"
#include "level/level_file.hpp"
#include "sim/run_files.hpp"

namespace deixis::app {
namespace {

namespace fs = std::filesystem;

void printHelp(std::FILE* out) {
    std::fprintf(out,
                 "usage: deixis level check [--watch] FILE...\n"
                 "       deixis level convert IN OUT     (.lvl <-> Tiled .tmx/.tmj/.json; --help for more)\n"
                 "       deixis level tileset OUT_DIR    (writes the Tiled tileset deixis.tsx + deixis.png)\n\n"
                 "Parses each level file (.lvl, or a Tiled map: .tmx, .tmj, .json) and the brains it uses, and\n"
                 "prints every problem as\n"
                 "file:line:col: error|warning: message (JSON maps name the bad value by its JSON path).\n"
                 "Warns (the level still plays) about exits and items the hero cannot reach with the keys on\n"
                 "the map, generators with nowhere to spawn, and no food while health_drain is on.\n"
                 "Prints 'FILE: ok (W x H, N objects)' for each valid file, then the brain file of each monster\n"
                 "kind it uses and where it was found (next to the level, the project's copy, the default).\n"
                 "--watch: then check each file again on every save of it or of a tileset or brain it uses,\n"
                 "until Ctrl-C (exit 0).\n"
                 "Exit code: 0 all valid, 1 a file is invalid (a brain or tileset it names missing, unreadable\n"
                 "or invalid included), 2 bad usage or a FILE unreadable.\n\n"
                 "Map legend (override with 'legend <char> = <name>' header lines):\n%s",
                 game::defaultLegendHelp());
}

/// A path as the user reads it: relative to the working directory when it lies below it.
std::string shownPath(const std::string& path) {
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    const fs::path rel = abs.lexically_normal().lexically_relative(fs::current_path(ec));
    return !rel.empty() && *rel.begin() != ".." ? rel.string() : path;
}

/// Which file each brain the level uses was found as: one line per kind it names or places.
void printBrains(const game::Level& l, const std::vector<game::BrainSource>& sources) {
    std::array<bool, game::kMonsterKindCount> used{};
    for (const game::Placement& p : l.placements)
        if (p.cell == game::Cell::Monster || p.cell == game::Cell::Generator || p.cell == game::Cell::Egg)
            used[static_cast<std::size_t>(p.kind)] = true;
    for (const game::BrainSource& b : sources) {
        const auto k = static_cast<std::size_t>(b.kind);
        const std::string& named = l.brains[k];
        if (named.empty() && !used[k]) continue;
        const std::string kind = game::monsterKindName(b.kind);
        const std::string shown = ai::printable(shownPath(b.path));
        if (named.empty()) {
            std::printf("  %s: %s (the default brain: the level names no brain.%s)\n", kind.c_str(), shown.c_str(), kind.c_str());
            continue;
        }
        const char* origin = b.origin == game::BrainOrigin::BesideLevel ? "next to the level" : "the project's copy";
        const std::string value = ai::printable(named);
        if (shown == value) std::printf("  brain.%s = %s (%s)\n", kind.c_str(), value.c_str(), origin);
        else std::printf("  brain.%s = %s -> %s (%s)\n", kind.c_str(), value.c_str(), shown.c_str(), origin);
    }
}

/// Checks one level file with the design warnings: its problems on stderr, a summary and the brains it
/// uses on stdout. The files its result depends on are the level, its tilesets and its brains.
CheckResult checkLevel(const std::string& path) {
    CheckResult result{kExitOk, {path}};
    std::string why;
    const std::optional<std::string> bytes = game::readFile(path, &why);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read file: %s\n", path.c_str(), why.c_str());
        result.exitCode = kExitUsage;
        return result;
    }
    const game::LevelParse parsed = game::parseLevelFile(*bytes, path, game::LevelChecks::Design);
    for (const ai::Diagnostic& d : parsed.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!parsed.level) {
        result.exitCode = kExitCheckFailed;
        return result;
    }
    const game::Level& l = *parsed.level;
    // The brains it names, as play would load them: a path leading outside, a missing file or a brain
    // that does not compile makes the level unplayable, so check says so at the brain.<kind> value.
    const game::RunFilesLoad brains = game::loadLevelBrains(l);
    for (const std::string& f : brains.watch)
        if (std::find(result.files.begin(), result.files.end(), f) == result.files.end()) result.files.push_back(f);
    for (const ai::Diagnostic& d : brains.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (brains.exitCode != 0) {
        result.exitCode = brains.exitCode;
        return result;
    }
    std::printf("%s: ok (%d x %d, %zu objects)\n", path.c_str(), l.width, l.height, l.placements.size());
    printBrains(l, brains.files->brainSources);
    return result;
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
        const int rc = checkLevel(f).exitCode;
        if (rc == kExitUsage || code == kExitOk) code = std::max(code, rc);
    }
    return code;
}

const CommandRegistration kRegistration({"level", "check, convert (.lvl <-> Tiled) level files; the Tiled tileset", runLevel});

}  // namespace
}  // namespace deixis::app
