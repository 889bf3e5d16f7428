// A replay recorded in memory with the autopilot playing the hero: what the seek benchmark and tests scrub.
#pragma once

#include <cstdint>

#include "replay/replay.hpp"
#include "sim/run_files.hpp"

namespace deixis::scrub {

/// Records up to `ticks` ticks of `files.level` with the autopilot (style `seed`). The run ends early only
/// when the level does (the hero dies, wins or the time is up); make the level endless to get them all.
game::Replay recordAutopilot(const game::RunFiles& files, std::uint32_t ticks, std::uint64_t seed = 0);

/// The level made to run for as long as asked: no time limit, a hero that cannot die of its wounds (a
/// billion hit points) and no exit to win by (its tiles are floor), everything else as the file says.
/// What `deixis bench seek` records on.
void makeEndless(game::Level& level);

}  // namespace deixis::scrub
