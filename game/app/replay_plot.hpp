// `deixis replay FILE --npc ID --plot OUT.png`: one monster's replay at a glance (behaviours, goals, memory).
#pragma once

#include <cstdint>
#include <string>

#include "replay/replay.hpp"
#include "sim/run_files.hpp"

namespace deixis::app {

/// Re-simulates the replay, reading monster `npc`'s mind after every tick, and draws with gnuplot: one row
/// per behaviour (the ticks it held the legs, gaze or hands), each goal's strength over time (its best
/// slot), and what each working-memory slot held (a colour per object; a change of colour is a change
/// of mind). Returns the exit code: 0 written, 1 desync or gnuplot failed, 2 the monster never lived.
int plotMonster(const std::string& file, const game::Replay& replay, const game::RunFiles& files, std::uint32_t npc,
                const std::string& out);

}  // namespace deixis::app
