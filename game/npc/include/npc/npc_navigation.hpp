// A bounded distance field around the hero, shared by every chasing or fleeing NPC in a tick.
#pragma once

#include <cstdint>
#include <vector>

#include "world/grid.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// BFS steps to the nearest living hero's cell: one multi-source search from every hero at once, over
/// a window of the grid around them (the heroes' bounding box grown by `radius` cells), with the same
/// rules as DistanceField (8-connected, no corner cutting). Rebuilt only when a hero changes cell or
/// dies, or the grid changes, and shared by all NPCs: the NPCs that route on it are the ones that
/// perceive a hero, i.e. within perception radius, so a window a few cells wider than that radius
/// serves them all while its cost stays the same on a 100 x 100 or a 1000 x 1000 map (the World's
/// full-map field would cost O(map) per tick) and does not grow with the number of heroes standing
/// together. Heroes far apart make the window their bounding box. Cells outside it read as
/// unreachable. With several heroes each cell also knows which hero it leads to (`leadsTo`), so an
/// NPC after one hero does not follow the field to another.
class HeroField {
public:
    static constexpr std::uint16_t kUnreachable = 0xffff;
    static constexpr std::uint8_t kNoHero = 0xff;

    /// Rebuild unless the living heroes' cells, the grid version and the window are unchanged.
    void update(const World& world, int radius);
    std::uint16_t at(int x, int y) const;
    /// Neighbour one step closer to the nearest hero, or (x, y) itself (at a hero, outside, unreachable).
    CellPos downhill(const Grid& grid, int x, int y) const;
    /// Walkable neighbour farthest from the heroes (fleeing), or (x, y) itself.
    CellPos uphill(const Grid& grid, int x, int y) const;
    /// The player (0-based) whose hero downhill steps from (x, y) end at; kNoHero where unreachable.
    /// Ties between heroes at the same distance go to the first in the BFS's neighbour order.
    std::uint8_t leadsTo(int x, int y) const;

private:
    void label(const Grid& grid);

    bool alive_ = false;
    std::uint64_t version_ = ~std::uint64_t{0};
    CellRect window_;
    DistanceField field_;
    std::vector<CellPos> sources_;  // the living heroes' cells (reused)
    std::vector<std::uint8_t> players_;  // the player of each source
    std::vector<CellPos> built_;    // the sources the field was built from
    std::vector<std::uint8_t> labels_;  // per window cell, with two heroes or more: leadsTo
    std::vector<int> order_, buckets_, sorted_;  // label's scratch (a counting sort by distance), reused
};

}  // namespace deixis::game
