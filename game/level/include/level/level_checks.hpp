// Design checks of a parsed level: what `level check` warns about beyond the file's syntax (reachability
// with the keys on the map, generators with nowhere to spawn, a hero who starves).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "level/level.hpp"

namespace deixis::game {

/// One design problem, at a map cell or (Starvation, Undecided) at the level as a whole.
struct LevelFinding {
    enum class Kind : std::uint8_t { UnreachableExit, UnreachableItem, WalledInGenerator, Starvation, Undecided };
    Kind kind = Kind::UnreachableExit;
    int x = -1, y = -1;  // level coordinates (y = 0 is the bottom row); -1, -1 for the level as a whole
    std::string message;  // cells named as Tiled shows them: "tile 5,3" (column, row from the top-left)
};

/// What the hero can reach, searched as it plays: walking over everything but walls and closed doors
/// (ice blocks can be pushed or broken, generators shot, eggs hatch), collecting keys, and spending one
/// key to open a whole 4-connected run of door tiles it stands next to (World::openDoor). Keys are used
/// up, so which doors to open matters: the search tries every order of opening the doors it can reach
/// (each set of open door runs once), up to kMaxDoorStates sets, and stops early once it has reached
/// every tile that is reachable with every door open.
struct LevelReach {
    static constexpr std::size_t kMaxDoorStates = 4096;
    std::vector<std::uint8_t> reached;    // per tile (y * width + x): reached with some order of doors
    std::vector<std::uint8_t> throughAll; // per tile: reached if every door stood open (no keys needed)
    bool complete = true;                 // false: gave up after kMaxDoorStates sets of open doors
    int keys = 0;                         // keys the hero can collect (at most, in one order of doors)
    int keysOnMap = 0;                    // keys in reach if every door stood open
    int doorRuns = 0;                     // runs of door tiles on the map
};

/// The search above from the hero's start.
LevelReach searchReach(const Level& level);

/// Warnings a designer wants before playing, in map order (north to south, west to east): exits no order
/// of opening doors reaches with the keys on the map, items (keys, treasure, food, potions) no path
/// reaches, generators with no open cell of the 8 around them to spawn into, and, while health_drain is
/// on, no food the hero can reach (with how many seconds it lives: hero_health / health_drain).
std::vector<LevelFinding> designFindings(const Level& level);

}  // namespace deixis::game
