// Tile grid passability and the one BFS: distance fields over the whole map or a window.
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
    FieldSpec spec;
    spec.throughDoors = throughDoors;
    build(grid, sources, spec);
}

void DistanceField::build(const Grid& grid, const std::vector<CellPos>& sources, const FieldSpec& spec) {
    prepare(grid, spec);
    spread(sources);
}

void DistanceField::prepare(const Grid& grid, const FieldSpec& spec) {
    width_ = grid.width();
    height_ = grid.height();
    window_ = spec.window.empty() ? CellRect{0, 0, width_, height_} : spec.window;
    stride_ = window_.width + 2;
    throughDoors_ = spec.throughDoors;
    const std::size_t padded = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(window_.height + 2);
    dist_.assign(padded, kUnreachable);
    walk_.assign(padded, kBlocked);
    for (int y = window_.y0; y < window_.y0 + window_.height; ++y)
        for (int x = window_.x0; x < window_.x0 + window_.width; ++x) {
            const bool walkable = spec.throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y);
            walk_[slot(x, y)] = !walkable ? kBlocked : spec.stopAtExits && grid.tile(x, y) == Tile::Exit ? kStop : kOpen;
        }
}

void DistanceField::block(int x, int y) {
    if (window_.contains(x, y)) walk_[slot(x, y)] = kBlocked;
}

void DistanceField::spread(const std::vector<CellPos>& sources) {
    queue_.clear();
    for (const CellPos& s : sources) {
        if (!window_.contains(s.x, s.y)) continue;
        const std::size_t i = slot(s.x, s.y);
        if (dist_[i] == 0) continue;
        dist_[i] = 0;
        queue_.push_back(static_cast<int>(i));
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
        if (d >= kUnreachable - 1 || (walk[i] == kStop && d != 0)) continue;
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

void DistanceField::pathFrom(int x, int y, std::vector<CellPos>& out) const {
    out.clear();
    if (at(x, y) == kUnreachable) return;
    auto passable = [&](int cx, int cy) { return window_.contains(cx, cy) && walk_[slot(cx, cy)] != kBlocked; };
    CellPos c{x, y};
    out.push_back(c);
    // Each step goes to a neighbour one closer whose reverse step the BFS took: the same corner rule,
    // and never through a stop cell (only a source may be one, or a blocked one).
    for (std::uint16_t d = at(x, y); d > 0; --d) {
        bool found = false;
        for (int k = 0; k < 8 && !found; ++k) {
            const int nx = c.x + kNeighbourDx[k], ny = c.y + kNeighbourDy[k];
            if (at(nx, ny) != d - 1) continue;
            if (d - 1 > 0 && walk_[slot(nx, ny)] != kOpen) continue;
            if (k >= 4 && !(passable(nx, c.y) && passable(c.x, ny))) continue;
            c = {nx, ny};
            found = true;
        }
        if (!found) break;
        out.push_back(c);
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
