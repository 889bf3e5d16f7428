// The NPCs' shared hero field: the shared BFS over a window around the hero, rebuilt when the hero changes cell.
#include "npc/npc_navigation.hpp"

#include <functional>

namespace deixis::game {

void HeroField::update(const World& world, int radius) {
    const HeroView hero = world.hero();
    const CellPos src = World::cellOf(hero.position);
    // Same walls, same hero cell, same window: the same field (it used to be rebuilt every tick).
    if (version_ == world.grid().version() && src == source_ && alive_ == hero.alive && side_ == 2 * radius + 1) return;
    alive_ = hero.alive;
    version_ = world.grid().version();
    source_ = src;
    side_ = 2 * radius + 1;
    FieldSpec spec;
    spec.window = {src.x - radius, src.y - radius, side_, side_};
    sources_.clear();
    if (hero.alive) sources_.push_back(src);
    field_.build(world.grid(), sources_, spec);
}

std::uint16_t HeroField::at(int x, int y) const { return field_.at(x, y); }

CellPos HeroField::downhill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable || here == 0) return {x, y};
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return grid.walkable(cx, cy); }, std::less<std::uint16_t>());
}

CellPos HeroField::uphill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable) return {x, y};
    // Outside the window reads as unreachable: no information there, not "far".
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return grid.walkable(cx, cy); },
                         [](std::uint16_t d, std::uint16_t best) { return d != kUnreachable && d > best; });
}

}  // namespace deixis::game
