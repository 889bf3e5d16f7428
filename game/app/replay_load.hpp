// What `replay` and `why` share: reading a replay file and the level and brains it names, each refusal one line.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "replay/replay.hpp"
#include "sim/run_files.hpp"

namespace deixis::app {

/// Reads and parses a replay file. nullopt with *exitCode 2 (unreadable) or 1 (not a valid replay), the
/// reason printed as one line.
std::optional<game::Replay> readReplayFile(const std::string& file, int* exitCode);

/// The level and brains a replay names (or `levelOverride`), checked against what it recorded: a changed
/// level, brain or build is refused unless `force` (then a warning). Null with *exitCode set when the
/// replay cannot run; the reason printed as one line naming `file`.
std::unique_ptr<game::RunFiles> loadReplayRun(const std::string& file, const std::string& levelOverride, bool force,
                                              const game::Replay& replay, int* exitCode);

}  // namespace deixis::app
