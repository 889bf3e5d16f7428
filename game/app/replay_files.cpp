// File-side helpers of the replay commands: the only place replays touch the filesystem.
#include "app/replay_files.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "level/brain_files.hpp"
#include "level/level_file.hpp"
#include "npc/npc_system.hpp"

namespace deixis::app {

namespace fs = std::filesystem;

std::vector<game::FileStamp> brainStamps(const game::BrainFiles& files) {
    std::vector<game::FileStamp> stamps;
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(game::repoRoot(), ec);
    for (const game::BrainSource& b : files.brains) {
        // Stored relative to the repository so a replay names the same file on another checkout.
        std::string path = b.path;
        const fs::path full = fs::weakly_canonical(b.path, ec);
        if (!ec && !root.empty()) {
            const fs::path rel = full.lexically_relative(root);
            if (!rel.empty() && *rel.begin() != "..") path = rel.generic_string();
        }
        stamps.push_back({path, b.hash});
    }
    return stamps;
}

std::optional<std::vector<game::FileStamp>> stampBrains(const game::Level& level, const std::string& levelPath,
                                                        std::string* error) {
    (void)levelPath;  // the level remembers its own file name; brain paths resolve from it
    // A replay header lists the brains the world *uses*: none while monsters run SimpleMonsters.
    if (!kWorldsUseBrains) return std::vector<game::FileStamp>{};
    const game::BrainFiles files = game::loadBrainFiles(level);
    if (!files.ok()) {
        for (const ai::Diagnostic& d : files.diagnostics)
            if (d.severity == ai::Severity::Error) {
                if (error) *error = ai::format(d);
                break;
            }
        return std::nullopt;
    }
    return brainStamps(files);
}

namespace {
int npcThreads = 1;  // --threads; set once from the command line before any world exists
}  // namespace

void setNpcThreads(int threads) { npcThreads = threads; }

void setupWorld(game::World& world) {
    if (kWorldsUseBrains) {
        // Diagnostics were already reported when the brains were stamped (same files, same resolution).
        game::NpcOptions options;
        options.threads = npcThreads;  // any count gives the same hashes: recordings do not store it
        const std::vector<ai::Diagnostic> diagnostics = game::installLevelBrains(world, options);
        (void)diagnostics;
    }
}

int checkLevelBrains(const game::Level& level) {
    if (!kWorldsUseBrains) return 0;
    // A throwaway world: the brains are compiled against the same level, options and slot count.
    game::World scratch(level);
    bool failed = false;
    for (const ai::Diagnostic& d : game::installLevelBrains(scratch)) {
        std::fprintf(stderr, "%s\n", ai::format(d).c_str());
        failed = failed || d.severity == ai::Severity::Error;
    }
    return failed ? 1 : 0;
}

int loadLevel(const std::string& path, const std::string& near, bool warnings, LoadedLevel& out) {
    out.path = path;
    out.found = game::locate(path, near);
    std::optional<std::string> bytes = game::readFile(out.found);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read level file\n", path.c_str());
        return 2;
    }
    out.bytes = std::move(*bytes);
    game::LevelParse parsed = game::parseLevelFile(out.bytes, out.found);  // brains, tilesets resolve next to it
    for (const ai::Diagnostic& d : parsed.diagnostics)
        if (warnings || d.severity == ai::Severity::Error) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!parsed.level) return 1;
    out.level = std::move(*parsed.level);
    return 0;
}

}  // namespace deixis::app
