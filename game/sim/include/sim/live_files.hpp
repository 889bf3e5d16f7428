// Live editing: a run's files kept in step with the disk, each save checked before it may touch the game.
#pragma once

#include <map>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "sim/run_files.hpp"

namespace deixis::game {

/// What one save means for the running game.
enum class EditKind : std::uint8_t {
    Unchanged,      // same bytes as what runs now (a touch, an editor's backup dance, an undo): nothing to do
    BrainReloaded,  // a brain file compiled: swap `brains` in at the next tick boundary
    LevelReloaded,  // the level (or a file it is built from) parsed and its brains compiled: restart
    Invalid,        // it does not parse or compile: keep running the last good version
};

struct Edit {
    EditKind kind = EditKind::Unchanged;
    std::string file;                             // the saved file, as watched
    std::shared_ptr<const BrainSet> brains;       // BrainReloaded: the whole set, the saved kinds replaced
    std::vector<ai::Diagnostic> diagnostics;      // Invalid: why (errors first); otherwise any warnings
    bool wasBroken = false;                       // the file's last save before this one was Invalid
};

/// The last good version of a run's files, and what is wrong with the files saved since: the errors of
/// each file saved broken, and the warnings of the versions that run. Nothing here touches a Simulation:
/// the app applies an Edit between two ticks.
class LiveFiles {
public:
    /// `seed`, when set, replaces the level's seed now and in every level reloaded later (--seed).
    /// `warnings` are the start-up load's: they stand until the file they are about is saved again.
    explicit LiveFiles(std::unique_ptr<RunFiles> files, std::optional<std::uint64_t> seed = std::nullopt,
                       const std::vector<ai::Diagnostic>& warnings = {});

    /// The last good files (what the running game was built from, swapped brains included).
    const RunFiles& files() const { return *files_; }
    /// The files to watch: the level, every brain it uses (and, for Tiled maps, their tilesets).
    std::vector<std::string> watched() const;
    /// Re-reads a watched file after a save and checks it. Only Invalid leaves an error behind; a file
    /// that is good again (or back to what runs) clears its errors, and its warnings become the new
    /// version's.
    Edit reload(const std::string& path);
    /// Every problem to show: the errors of each file broken right now (in the order they were saved),
    /// then the warnings of what runs (files not broken now).
    std::vector<ai::Diagnostic> problems() const;

private:
    using Problems = std::vector<std::pair<std::string, std::vector<ai::Diagnostic>>>;  // by file, save order
    Edit reloadLevel(const std::string& path);
    Edit reloadBrain(const std::string& path, const std::string& bytes);
    Edit invalid(const std::string& path, std::vector<ai::Diagnostic> diagnostics);
    Edit good(Edit edit);
    bool broken(const std::string& path) const;

    std::unique_ptr<RunFiles> files_;
    std::optional<std::uint64_t> seed_;
    Problems broken_;    // the diagnostics of each file whose last save was Invalid
    Problems warnings_;  // the warnings of the versions that run, by the file saved (or the start-up load)
};

/// Groups diagnostics by their file, in the order the files first appear.
std::vector<std::pair<std::string, std::vector<ai::Diagnostic>>> byFile(const std::vector<ai::Diagnostic>& diagnostics);

}  // namespace deixis::game
