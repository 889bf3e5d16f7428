// The tile grid shared by everyone: passability and the one BFS (distance fields, whole map or a window).
#pragma once

#include <cstdint>
#include <vector>

#include "level/level.hpp"

namespace deixis::game {

/// A cell coordinate. Out-of-map cells count as wall.
struct CellPos {
    int x = 0, y = 0;
    friend bool operator==(const CellPos&, const CellPos&) = default;
};

/// Walkability of every cell: terrain (walls, closed doors) plus resting ice blocks and generators,
/// which the world marks and unmarks as they appear, move and vanish.
class Grid {
public:
    Grid() = default;
    explicit Grid(const Level& level);

    int width() const { return width_; }
    int height() const { return height_; }
    bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
    int index(int x, int y) const { return y * width_ + x; }

    Tile tile(int x, int y) const { return inside(x, y) ? tiles_[static_cast<std::size_t>(index(x, y))] : Tile::Wall; }
    void setTile(int x, int y, Tile t);
    /// Resting ice blocks, generators and eggs occupy their cell (count, so overlaps stay correct).
    bool occupied(int x, int y) const { return inside(x, y) && occupancy_[static_cast<std::size_t>(index(x, y))] > 0; }
    void occupy(int x, int y);
    void vacate(int x, int y);

    /// A walker (hero or monster) may stand here: inside, not wall, not a closed door, not occupied.
    bool walkable(int x, int y) const;
    /// Like walkable, but closed doors count as open (the hero with a key plans through them).
    bool walkableThroughDoors(int x, int y) const;
    /// Terrain-only opacity for line of sight: walls and closed doors block, blocks are checked by the world.
    bool opaque(int x, int y) const {
        const Tile t = tile(x, y);
        return t == Tile::Wall || t == Tile::Door;
    }

    /// Bumped on every change; distance fields remember the version they were built for.
    std::uint64_t version() const { return version_; }

private:
    int width_ = 0, height_ = 0;
    std::vector<Tile> tiles_;
    std::vector<std::uint16_t> occupancy_;
    std::uint64_t version_ = 0;
};

/// A rectangle of cells, [x0, x0 + width) x [y0, y0 + height). It may stick out of the map: cells
/// outside the map are walls.
struct CellRect {
    int x0 = 0, y0 = 0, width = 0, height = 0;
    bool contains(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + width && y < y0 + height; }
    bool empty() const { return width <= 0 || height <= 0; }
};

/// What a DistanceField searches. The default is the whole map over Grid::walkable.
struct FieldSpec {
    CellRect window;            // the cells searched; empty = the whole map. Outside it reads as unreachable
    bool throughDoors = false;  // closed doors count as open (the hero with a key plans through them)
    bool stopAtExits = false;   // exits are reached but never walked through (the autopilot leaves on purpose only)
};

/// BFS steps from the nearest source cell, 8-connected without cutting corners (a diagonal step needs
/// both orthogonal neighbours walkable). kUnreachable where no source can be reached. The one BFS of
/// the game: the World's shared full-map fields, the NPCs' windowed HeroField and the autopilot's
/// planner all build one of these.
class DistanceField {
public:
    static constexpr std::uint16_t kUnreachable = 0xffff;

    /// Rebuilds the field from the given sources over grid.walkable (sources themselves always count).
    void build(const Grid& grid, const std::vector<CellPos>& sources, bool throughDoors = false);
    /// The same over `spec`: a window, doors, exits. Sources outside the window are ignored.
    void build(const Grid& grid, const std::vector<CellPos>& sources, const FieldSpec& spec);

    /// build in three steps, for a caller that closes cells of its own for one search (the autopilot
    /// keeps its distance from monsters): prepare the walk mask, block cells, then spread from sources.
    void prepare(const Grid& grid, const FieldSpec& spec);
    /// Closes a cell of the window for the next spread (no effect outside the window).
    void block(int x, int y);
    /// The BFS from `sources` (those inside the window; a source counts even on a closed cell).
    void spread(const std::vector<CellPos>& sources);

    /// Steps from (x, y) to the nearest source; kUnreachable outside the window or where none reaches.
    std::uint16_t at(int x, int y) const {
        return window_.contains(x, y) ? dist_[slot(x, y)] : kUnreachable;
    }
    /// The neighbour of (x, y) one step closer to a source, or (x, y) itself when none is (at a source
    /// or unreachable). Ties go to the first in the fixed order E, N, W, S, NE, NW, SW, SE.
    CellPos downhill(const Grid& grid, int x, int y) const;
    /// The walkable neighbour that increases the distance most (fleeing), or (x, y) itself.
    CellPos uphill(const Grid& grid, int x, int y) const;
    /// The cells from (x, y) down to its nearest source, both included, under the walk mask the field
    /// was built with (so never through a blocked cell or an exit); ties in the fixed neighbour order.
    /// Empty when (x, y) is unreachable.
    void pathFrom(int x, int y, std::vector<CellPos>& out) const;

    /// The cells searched (the whole map unless built over a window).
    const CellRect& window() const { return window_; }
    /// The grid's size when the field was built.
    int width() const { return width_; }
    int height() const { return height_; }

private:
    // Mask values: a stop cell may be entered but is never expanded.
    static constexpr std::uint8_t kBlocked = 0, kOpen = 1, kStop = 2;
    std::size_t slot(int x, int y) const {
        return static_cast<std::size_t>((y - window_.y0 + 1) * stride_ + (x - window_.x0 + 1));
    }
    // The window padded by one cell on every side (the border is never walkable), so the BFS inner loop
    // needs no bounds checks: it runs for every target kind every tick the sources move.
    CellRect window_;
    int width_ = 0, height_ = 0, stride_ = 0;
    bool throughDoors_ = false;
    bool open(const Grid& grid, int x, int y) const;  // reachable and walkable (doors per throughDoors_)
    std::vector<std::uint16_t> dist_;
    std::vector<std::uint8_t> walk_;
    std::vector<int> queue_;  // reused between builds: no allocation per tick
};

/// The eight neighbour offsets in the fixed order used everywhere: E, N, W, S, NE, NW, SW, SE.
inline constexpr int kNeighbourDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr int kNeighbourDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

/// Whether a step from (x, y) by neighbour k is allowed under `walk` (no corner cutting).
template <class Walk>
bool stepAllowed(const Walk& walk, int x, int y, int k) {
    const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
    if (!walk(nx, ny)) return false;
    if (k >= 4) return walk(nx, y) && walk(x, ny);
    return true;
}

/// The allowed neighbour (stepAllowed under `walk`, fixed neighbour order) whose distance at(nx, ny)
/// `better(d, best)` prefers over the best so far, starting from (x, y)'s own distance `here`; (x, y)
/// itself when none is. Downhill (better = less) follows a field to its source, uphill away from it;
/// shared by the full-map fields and the NPCs' windowed HeroField.
template <class At, class Walk, class Better>
CellPos bestNeighbour(int x, int y, std::uint16_t here, const At& at, const Walk& walk, const Better& better) {
    CellPos best{x, y};
    std::uint16_t bestD = here;
    for (int k = 0; k < 8; ++k) {
        if (!stepAllowed(walk, x, y, k)) continue;
        const std::uint16_t d = at(x + kNeighbourDx[k], y + kNeighbourDy[k]);
        if (better(d, bestD)) {
            bestD = d;
            best = {x + kNeighbourDx[k], y + kNeighbourDy[k]};
        }
    }
    return best;
}

}  // namespace deixis::game
