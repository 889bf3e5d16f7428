// Tile grid passability and the BFS distance fields that chase, flee and the autopilot share.
#include "world/grid.hpp"

#include <functional>

namespace deixis::game {

Grid::Grid(const Level& level)
    : width_(level.width), height_(level.height), tiles_(level.tiles),
      occupancy_(static_cast<std::size_t>(level.width * level.height), 0) {}

void Grid::setTile(int x, int y, Tile t) {
    if (!inside(x, y)) return;
    tiles_[static_cast<std::size_t>(index(x, y))] = t;
    ++version_;
}

void Grid::occupy(int x, int y) {
    if (!inside(x, y)) return;
    ++occupancy_[static_cast<std::size_t>(index(x, y))];
    ++version_;
}

void Grid::vacate(int x, int y) {
    if (!inside(x, y)) return;
    auto& o = occupancy_[static_cast<std::size_t>(index(x, y))];
    if (o > 0) --o;
    ++version_;
}

bool Grid::walkable(int x, int y) const {
    if (!inside(x, y)) return false;
    const std::size_t i = static_cast<std::size_t>(index(x, y));
    const Tile t = tiles_[i];
    return t != Tile::Wall && t != Tile::Door && occupancy_[i] == 0;
}

bool Grid::walkableThroughDoors(int x, int y) const {
    if (!inside(x, y)) return false;
    const std::size_t i = static_cast<std::size_t>(index(x, y));
    return tiles_[i] != Tile::Wall && occupancy_[i] == 0;
}

void DistanceField::build(const Grid& grid, const std::vector<CellPos>& sources, bool throughDoors) {
    width_ = grid.width();
    height_ = grid.height();
    stride_ = width_ + 2;
    throughDoors_ = throughDoors;
    const std::size_t padded = static_cast<std::size_t>(stride_ * (height_ + 2));
    dist_.assign(padded, kUnreachable);
    walk_.assign(padded, 0);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
            walk_[static_cast<std::size_t>((y + 1) * stride_ + x + 1)] =
                throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y);
    queue_.clear();
    for (const CellPos& s : sources) {
        if (!grid.inside(s.x, s.y)) continue;
        const int i = (s.y + 1) * stride_ + s.x + 1;
        if (dist_[static_cast<std::size_t>(i)] == 0) continue;
        dist_[static_cast<std::size_t>(i)] = 0;
        queue_.push_back(i);
    }
    // Offsets in the fixed neighbour order E, N, W, S, NE, NW, SW, SE; a diagonal step needs both
    // orthogonal cells open (the same rule as stepAllowed, and symmetric, so the field is exact).
    const int S = stride_;
    const int off[8] = {1, S, -1, -S, S + 1, S - 1, -S - 1, -S + 1};
    const std::uint8_t* walk = walk_.data();
    std::uint16_t* dist = dist_.data();
    for (std::size_t head = 0; head < queue_.size(); ++head) {
        const int i = queue_[head];
        const std::uint16_t d = dist[i];
        if (d >= kUnreachable - 1) continue;
        const std::uint16_t nd = static_cast<std::uint16_t>(d + 1);
        const bool e = walk[i + 1], n = walk[i + S], w = walk[i - 1], s = walk[i - S];
        const bool open[8] = {e, n, w, s, walk[i + S + 1] && n && e, walk[i + S - 1] && n && w,
                              walk[i - S - 1] && s && w, walk[i - S + 1] && s && e};
        for (int k = 0; k < 8; ++k) {
            const int j = i + off[k];
            if (!open[k] || dist[j] != kUnreachable) continue;
            dist[j] = nd;
            queue_.push_back(j);
        }
    }
}

bool DistanceField::open(const Grid& grid, int x, int y) const {
    return at(x, y) != kUnreachable && (throughDoors_ ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y));
}

CellPos DistanceField::downhill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable || here == 0) return {x, y};
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return open(grid, cx, cy); }, std::less<std::uint16_t>());
}

CellPos DistanceField::uphill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable) return {x, y};
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return open(grid, cx, cy); }, std::greater<std::uint16_t>());
}

}  // namespace deixis::game
