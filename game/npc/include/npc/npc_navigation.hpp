// A bounded distance field around the hero, shared by every chasing or fleeing NPC in a tick.
#pragma once

#include <cstdint>
#include <vector>

#include "world/grid.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// BFS steps to the hero's cell over a square window of the grid centred on the hero (half side
/// `radius` cells), with the same rules as DistanceField (8-connected, no corner cutting). Rebuilt only
/// when the hero changes cell or the grid changes, and shared by all NPCs: the NPCs that route on it are the ones that
/// perceive the hero, i.e. within perception radius, so a window a few cells wider than that radius
/// serves them all while its cost stays the same on a 100 x 100 or a 1000 x 1000 map (the World's
/// full-map field would cost O(map) per tick). Cells outside the window read as unreachable. The
/// search itself is the shared DistanceField BFS over that window.
class HeroField {
public:
    static constexpr std::uint16_t kUnreachable = 0xffff;

    /// Rebuild unless the hero's cell, its being alive, the grid version and the window are unchanged.
    void update(const World& world, int radius);
    std::uint16_t at(int x, int y) const;
    /// Neighbour one step closer to the hero, or (x, y) itself (at the hero, outside, unreachable).
    CellPos downhill(const Grid& grid, int x, int y) const;
    /// Walkable neighbour farthest from the hero (fleeing), or (x, y) itself.
    CellPos uphill(const Grid& grid, int x, int y) const;

private:
    int side_ = 0;
    bool alive_ = false;
    std::uint64_t version_ = ~std::uint64_t{0};
    CellPos source_{-1, -1};
    DistanceField field_;
    std::vector<CellPos> sources_;  // the hero's cell, or none while it is dead (reused)
};

}  // namespace deixis::game
