// File-side helpers shared by `record`, `replay` and `play --record`: read/write bytes, find levels, stamp brains.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "files/files.hpp"
#include "level/brain_files.hpp"
#include "level/level.hpp"
#include "replay/replay.hpp"
#include "world/world.hpp"

namespace deixis::app {

/// Replay-header stamps of loaded brain files: path (relative to the repository when inside it) and hash.
std::vector<game::FileStamp> brainStamps(const game::BrainFiles& files);

/// Content stamps of every brain the level uses (game::loadBrainFiles resolves and reads them).
/// On a missing/unreadable brain returns nullopt and the one-line reason in *error.
std::optional<std::vector<game::FileStamp>> stampBrains(const game::Level& level, const std::string& levelPath,
                                                        std::string* error);

/// The one switch of issue 4: whether the worlds of record/replay (and play, through stampBrains and
/// setupWorld) think with the NPC brains. Off, monsters run World's default SimpleMonsters and replay
/// headers list no brains; on, setupWorld installs the level's brains and headers stamp every brain
/// file, so editing one makes old replays refuse by name. Flip it together with cmd_play, then
/// re-record the golden replays (tests/replays/rerecord.sh).
inline constexpr bool kWorldsUseBrains = true;

/// Builds what a world needs beyond World(level) before its first tick, the same way for record and
/// replay (and so the same recorded hashes): the NPC brains when kWorldsUseBrains.
void setupWorld(game::World& world);
/// Threads for the NPC phases of the worlds setupWorld builds (`--threads`, 1..16; default 1).
void setNpcThreads(int threads);

/// Compiles the brains `level` uses exactly as setupWorld will install them, printing their diagnostics
/// (file:line:col) to stderr. Returns 0, or 1 when a brain has errors. Call once before the first world.
int checkLevelBrains(const game::Level& level);

/// A level as read from disk: the path as the user gave it, the exact bytes, and the parsed level.
struct LoadedLevel {
    std::string path;   // as given (what a replay header records)
    std::string found;  // where it was found (locate)
    std::string bytes;
    game::Level level;
};
/// Reads and parses a level, printing its diagnostics to stderr one per line (warnings only when
/// `warnings`). Returns 0, 1 when the level is invalid, 2 when it cannot be read.
int loadLevel(const std::string& path, const std::string& near, bool warnings, LoadedLevel& out);

}  // namespace deixis::app
