// The autopilot: a deterministic goal-directed hero that turns a World into one TickInput per tick.
#pragma once

#include <cstdint>
#include <vector>

#include "core/tick_input.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// What the autopilot remembers between ticks. Start with a default-constructed one per run.
struct AutopilotState {
    std::int32_t goalKind = -1;       // EntityKind it is heading for (-1 none, kExitGoal the exit)
    CellPos goal;                     // its target cell
    CellPos lastCell{-1, -1};         // hero cell at the previous tick
    std::int32_t stuckTicks = 0;      // ticks without changing cell while moving
    std::int32_t unstickTicks = 0;    // ticks left of a sidestep after getting stuck
    std::uint8_t unstickDir = 0;
    std::uint32_t decisions = 0;      // ticks it has run (for a deterministic sidestep choice)
    // Scratch for the BFS from the hero (reused: no allocation per tick).
    std::vector<std::int32_t> dist;
    std::vector<std::int32_t> parent;
    std::vector<std::int32_t> queue;
    std::vector<Neighbor> nearby;
};

/// Goal EntityKind value meaning "the exit" in AutopilotState::goalKind.
inline constexpr std::int32_t kExitGoal = 100;

/// One tick of autopilot input: shoot visible monsters nearby (turning to face them first), eat food
/// when health is low, collect the nearest reachable treasure/key/potion (through doors when it holds
/// a key), push an ice block at an aligned sno-bee, and head for the exit when nothing else is
/// reachable or time runs short. Reads the world only; deterministic.
TickInput autopilot(const World& world, AutopilotState& state);

}  // namespace deixis::game
