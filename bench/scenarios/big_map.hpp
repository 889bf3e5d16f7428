// A large generated level built in code (autopilot benchmark, tests): rooms, doors, items, a few hundred monsters.
#pragma once

#include <cstdint>

#include "level/level.hpp"

namespace deixis::game {

/// What a new user's first big map looks like: a grid of rooms joined by gaps in their walls (some of
/// them doors), things scattered over the whole map, monsters spread everywhere rather than packed
/// around the hero, generators adding more, and an exit in the far corner.
struct BigMapSpec {
    int width = 400, height = 300;  // cells
    int roomSize = 25;              // a wall every this many cells, in both directions
    int monsters = 400;             // 40% grunts, 20% ghosts, 20% thieves, 20% sno-bees
    int generators = 8;
    int treasure = 600;
    int food = 120;
    int potions = 30;
    int keys = 40;
    int blocks = 300;
    int doorPercent = 25;           // share of the wall gaps that are doors
    float timeLimit = 600;          // s (the autopilot watches the clock on the way)
    bool immortalHero = true;       // no death, no drain: every timed tick is a playing tick
    std::uint64_t seed = 1;
};

/// The map as a Level (no file behind it). The hero starts in the middle room, the exit is a 2 x 2 in
/// the room farthest from it; the same spec always gives the same level.
Level buildBigMap(const BigMapSpec& spec);

}  // namespace deixis::game
