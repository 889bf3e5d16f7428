// The NPCs' shared hero field: one BFS per tick over a window around the hero.
#include "npc/npc_navigation.hpp"

#include <functional>

#include <algorithm>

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
    x0_ = src.x - radius;
    y0_ = src.y - radius;
    dist_.assign(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_), kUnreachable);
    queue_.resize(dist_.size());
    if (!hero.alive) return;
    const Grid& grid = world.grid();
    auto walk = [&](int x, int y) {
        return x >= x0_ && y >= y0_ && x < x0_ + side_ && y < y0_ + side_ && grid.walkable(x, y);
    };
    std::size_t head = 0, tail = 0;
    dist_[static_cast<std::size_t>((src.y - y0_) * side_ + (src.x - x0_))] = 0;
    queue_[tail++] = (src.y - y0_) * side_ + (src.x - x0_);
    while (head < tail) {
        const int i = queue_[head++];
        const int x = x0_ + i % side_, y = y0_ + i / side_;
        const std::uint16_t d = dist_[static_cast<std::size_t>(i)];
        for (int k = 0; k < 8; ++k) {
            if (!stepAllowed(walk, x, y, k)) continue;
            const int j = (y + kNeighbourDy[k] - y0_) * side_ + (x + kNeighbourDx[k] - x0_);
            if (dist_[static_cast<std::size_t>(j)] != kUnreachable) continue;
            dist_[static_cast<std::size_t>(j)] = static_cast<std::uint16_t>(d + 1);
            queue_[tail++] = j;
        }
    }
}

std::uint16_t HeroField::at(int x, int y) const {
    if (x < x0_ || y < y0_ || x >= x0_ + side_ || y >= y0_ + side_) return kUnreachable;
    return dist_[static_cast<std::size_t>((y - y0_) * side_ + (x - x0_))];
}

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
