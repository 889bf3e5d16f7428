// Arena scenarios built in code (frame benchmark, tests, demos): N monsters and M world objects in one room.
#pragma once

#include <cstdint>

#include "level/level.hpp"

namespace deixis::game {

/// What to put in the arena. The room grows with the number of things in it (about one entity per
/// `cellsPerEntity` floor cells), so density, and with it what one NPC perceives, stays the same from
/// 1,000 to 100,000 objects: that is the "cost does not grow with the world" claim being measured.
struct ArenaSpec {
    int npcs = 1000;            // monsters: 40% grunts, 20% ghosts, 20% thieves, 20% sno-bees
    int worldObjects = 1000;    // 75% treasure, 25% ice blocks
    float cellsPerEntity = 4.0f;
    int pillarSpacing = 12;     // a 2x2 wall pillar every this many cells (routing has something to do)
    int generators = 0;         // placed among the monsters, kinds mixed as theirs (the soak's respawning)
    bool mortalHero = false;    // true: the hero has the level defaults' health and can die (no drain still)
    std::uint64_t seed = 1;
};

/// The arena as a Level (no file behind it): border walls, pillars, hero in the middle (immortal unless
/// `mortalHero`, no time limit, no drain, so every tick of the benchmark is a playing tick), monsters,
/// generators and objects scattered over free cells by a seeded shuffle. Without generators the level
/// is the same as before they existed (the frame benchmark's worlds do not change).
Level buildArena(const ArenaSpec& spec);

}  // namespace deixis::game
