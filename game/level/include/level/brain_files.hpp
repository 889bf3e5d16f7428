// Brain files of a level: which rule file each monster kind uses, read once at load time, with content hashes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "level/level.hpp"

namespace deixis::game {

/// Where a kind's brain file was found: `level check` says so.
enum class BrainOrigin : std::uint8_t {
    Default,      // the level names none: the project's assets/brains/<kind>.pl
    BesideLevel,  // brain.<kind> found in the level's own directory tree
    Project,      // brain.<kind> found from the project root (assets/ or levels/)
};

/// One monster kind's brain, read from disk at level start (never during a tick).
struct BrainSource {
    MonsterKind kind = MonsterKind::Grunt;
    BrainOrigin origin = BrainOrigin::Default;
    std::string path;        // as resolved (diagnostics name the file by this)
    std::string text;        // the whole file
    std::uint64_t hash = 0;  // hashBytes(text): goes into replay headers
};

/// What loadBrainFiles produced: one source per monster kind (in MonsterKind order) when there are no
/// errors, and a diagnostic per file that could not be read.
struct BrainFiles {
    std::vector<BrainSource> brains;
    std::vector<ai::Diagnostic> diagnostics;
    std::vector<std::string> tried;  // every brain path resolved, read or not (a watch waits on these)
    bool refused = false;  // a brain path leads outside where it may (an invalid level, not a missing file)
    bool ok() const { return !ai::hasErrors(diagnostics); }
};

/// The root the default brains live under (`<root>/assets/brains/<kind>.pl`), and the project whose
/// assets/ and levels/ named paths may reach: the data directory (dataDir(): $DEIXIS_DATA_DIR, the source
/// tree this binary runs from, or the installed share/games/deixis).
std::string repoRoot();

/// `<repoRoot>/assets/brains/<kind>.pl`.
std::string defaultBrainPath(MonsterKind kind);

/// Resolves the brain of every monster kind: the level's `brain.<kind>` path when set (relative to the
/// level file's directory, else to the repo root, and only into the level's own directory tree or the
/// repo's assets/ and levels/: resolveNamedPath), or the default. Reads each file once. A refused path or
/// an unreadable file is an error at the level's `brain.<kind>` value (level.brainPos).
BrainFiles loadBrainFiles(const Level& level);

}  // namespace deixis::game
