// The one place a run is built from its files: the level, the brains it names, compiled once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "level/brain_files.hpp"
#include "level/level.hpp"
#include "npc/npc_brain.hpp"

namespace deixis::game {

/// Everything one run is built from, read from disk once at start-up: the level file's exact bytes and
/// its parse, and the bytes of every brain it uses, compiled. The brains are compiled from exactly these
/// bytes and a replay header stamps their hashes, so what is recorded is what ran. A restart (R) builds
/// a new Simulation from the same RunFiles without reading or compiling anything again.
struct RunFiles {
    std::string levelPath;   // as the user gave it (what a replay header records)
    std::string levelFound;  // where it was found (locate)
    std::string levelBytes;
    Level level;
    std::vector<BrainSource> brainSources;  // one per monster kind, MonsterKind order
    std::shared_ptr<const BrainSet> brains;
};

/// What loading produced: the files, or the exit code of why not (1 an invalid level, including a brain
/// or tileset it names that is missing, unreadable or invalid; 2 the level file itself unreadable), and
/// every diagnostic (warnings too) in the order found.
struct RunFilesLoad {
    std::unique_ptr<RunFiles> files;
    std::vector<ai::Diagnostic> diagnostics;
    /// Every file the load read or tried to read (the level, its tilesets, each brain): what a watch
    /// waits on for a fix when the load failed.
    std::vector<std::string> watch;
    int exitCode = 0;
    bool levelUnreadable = false;  // the level file itself could not be read (exit code 2)
};

/// Reads and parses the level at `levelPath` (found by locate(levelPath, near)), then reads and compiles
/// every brain it uses at the level's working-memory size. 
RunFilesLoad loadRunFiles(const std::string& levelPath, const std::string& near = {});

/// Reads and compiles the brains of an already parsed level (a replay's level, a generated arena).
/// Errors leave `brains` null; `brainSources` keeps what could be read.
RunFilesLoad loadLevelBrains(const Level& level);

}  // namespace deixis::game
