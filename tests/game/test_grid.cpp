// The one BFS (DistanceField) against a plain relaxation: whole map, windows, doors, exits, paths, and the NPCs' HeroField.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "npc/npc_navigation.hpp"
#include "sim_fixture.hpp"
#include "world/grid.hpp"

using namespace deixis::game;

namespace {

/// A random map: walls, doors, exits and resting blocks scattered over a walled room.
Grid randomGrid(std::uint64_t seed, int w, int h) {
    Rng rng(seed, 77);
    Level level;
    level.width = w;
    level.height = h;
    level.tiles.assign(static_cast<std::size_t>(w * h), Tile::Floor);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint32_t r = rng.below(100);
            Tile& t = level.tiles[static_cast<std::size_t>(y * w + x)];
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1 || r < 22) t = Tile::Wall;
            else if (r < 27) t = Tile::Door;
            else if (r < 30) t = Tile::Exit;
        }
    Grid grid(level);
    for (int i = 0; i < w * h / 20; ++i) {
        const int x = static_cast<int>(rng.below(static_cast<std::uint32_t>(w)));
        const int y = static_cast<int>(rng.below(static_cast<std::uint32_t>(h)));
        grid.occupy(x, y);
    }
    return grid;
}

/// The definition, computed the slow way: relax every cell until nothing changes. A cell's distance is
/// one more than its best neighbour's when the step from there is allowed and that neighbour may be
/// passed through (a source, or not a stop cell).
std::vector<int> reference(const Grid& grid, const std::vector<CellPos>& sources, const FieldSpec& spec) {
    const CellRect win = spec.window.empty() ? CellRect{0, 0, grid.width(), grid.height()} : spec.window;
    auto inWin = [&](int x, int y) { return win.contains(x, y); };
    auto walk = [&](int x, int y) {
        return inWin(x, y) && (spec.throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y));
    };
    auto idx = [&](int x, int y) { return (y - win.y0) * win.width + (x - win.x0); };
    std::vector<int> d(static_cast<std::size_t>(win.width * win.height), -1);
    for (const CellPos& s : sources)
        if (inWin(s.x, s.y)) d[static_cast<std::size_t>(idx(s.x, s.y))] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int y = win.y0; y < win.y0 + win.height; ++y)
            for (int x = win.x0; x < win.x0 + win.width; ++x) {
                const int here = d[static_cast<std::size_t>(idx(x, y))];
                if (here < 0) continue;
                if (here > 0 && spec.stopAtExits && grid.tile(x, y) == Tile::Exit) continue;
                for (int k = 0; k < 8; ++k) {
                    if (!stepAllowed(walk, x, y, k)) continue;
                    int& there = d[static_cast<std::size_t>(idx(x + kNeighbourDx[k], y + kNeighbourDy[k]))];
                    if (there < 0 || there > here + 1) {
                        there = here + 1;
                        changed = true;
                    }
                }
            }
    }
    return d;
}

void checkAgainstReference(const Grid& grid, const std::vector<CellPos>& sources, const FieldSpec& spec) {
    DistanceField field;
    field.build(grid, sources, spec);
    const std::vector<int> ref = reference(grid, sources, spec);
    const CellRect win = spec.window.empty() ? CellRect{0, 0, grid.width(), grid.height()} : spec.window;
    int mismatches = 0;
    for (int y = -2; y < grid.height() + 2; ++y)
        for (int x = -2; x < grid.width() + 2; ++x) {
            const int want = win.contains(x, y) ? ref[static_cast<std::size_t>((y - win.y0) * win.width + (x - win.x0))] : -1;
            const int got = field.at(x, y) == DistanceField::kUnreachable ? -1 : field.at(x, y);
            if (want != got) ++mismatches;
        }
    CHECK(mismatches == 0);
}

std::vector<CellPos> randomSources(Rng& rng, const Grid& grid, int n) {
    std::vector<CellPos> s;
    for (int i = 0; i < n; ++i)
        s.push_back({static_cast<int>(rng.below(static_cast<std::uint32_t>(grid.width()))),
                     static_cast<int>(rng.below(static_cast<std::uint32_t>(grid.height())))});
    return s;
}

}  // namespace

TEST_CASE("the distance field is the shortest 8-connected walk without cutting corners", "[grid]") {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Grid grid = randomGrid(seed, 37, 23);
        Rng rng(seed, 5);
        const std::vector<CellPos> sources = randomSources(rng, grid, 1 + static_cast<int>(seed % 4));
        FieldSpec spec;
        checkAgainstReference(grid, sources, spec);
        spec.throughDoors = true;
        checkAgainstReference(grid, sources, spec);
        spec.stopAtExits = true;
        checkAgainstReference(grid, sources, spec);
    }
}

TEST_CASE("a windowed field searches only its window, even where it leaves the map", "[grid]") {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Grid grid = randomGrid(seed, 40, 30);
        Rng rng(seed, 9);
        const CellPos c = randomSources(rng, grid, 1).front();
        const int r = 3 + static_cast<int>(seed % 9);
        FieldSpec spec;
        spec.window = {c.x - r, c.y - r, 2 * r + 1, 2 * r + 1};
        spec.stopAtExits = seed % 2 == 0;
        checkAgainstReference(grid, {c}, spec);
    }
}

TEST_CASE("a path from the field steps one cell at a time to a source, around blocks, never through an exit", "[grid]") {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Grid grid = randomGrid(seed, 37, 23);
        Rng rng(seed, 11);
        const CellPos src = randomSources(rng, grid, 1).front();
        FieldSpec spec;
        spec.throughDoors = seed % 2 == 1;
        spec.stopAtExits = true;
        DistanceField field;
        field.prepare(grid, spec);
        const CellPos closed{src.x + 1, src.y};  // closed for this search only
        field.block(closed.x, closed.y);
        field.spread({src});
        auto open = [&](int x, int y) {
            return CellPos{x, y} != closed && (spec.throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y));
        };
        std::vector<CellPos> path;
        int checked = 0;
        for (int y = 0; y < grid.height(); ++y)
            for (int x = 0; x < grid.width(); ++x) {
                field.pathFrom(x, y, path);
                if (field.at(x, y) == DistanceField::kUnreachable) {
                    CHECK(path.empty());
                    continue;
                }
                ++checked;
                REQUIRE(path.size() == static_cast<std::size_t>(field.at(x, y)) + 1);
                CHECK(path.front() == CellPos{x, y});
                CHECK(path.back() == src);
                for (std::size_t i = 1; i < path.size(); ++i) {
                    const CellPos a = path[i - 1], b = path[i];
                    REQUIRE(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)) == 1);
                    if (i + 1 < path.size()) CHECK((open(b.x, b.y) && grid.tile(b.x, b.y) != Tile::Exit));
                    if (a.x != b.x && a.y != b.y) CHECK((open(b.x, a.y) && open(a.x, b.y)));
                }
            }
        CHECK(checked > 0);
    }
}

TEST_CASE("the NPCs' hero field is the shortest walk to the hero within its window", "[grid]") {
    const Level level = testing::levelFrom("map:\n"
                                           "################\n"
                                           "#......#.......#\n"
                                           "#.####.#.#####.#\n"
                                           "#.#..........#.#\n"
                                           "#.#.##=##.##.#.#\n"
                                           "#...#..@...#...#\n"
                                           "#.#.#######.#..#\n"
                                           "#.#.........#..#\n"
                                           "################\n");
    World world(level);
    for (int radius : {2, 4, 7, 20}) {
        HeroField hero;
        hero.update(world, radius);
        const CellPos h = World::cellOf(world.hero().position);
        FieldSpec spec;
        spec.window = {h.x - radius, h.y - radius, 2 * radius + 1, 2 * radius + 1};
        const std::vector<int> ref = reference(world.grid(), {h}, spec);
        int mismatches = 0, reachable = 0;
        for (int y = -1; y <= world.height(); ++y)
            for (int x = -1; x <= world.width(); ++x) {
                const int want = spec.window.contains(x, y)
                                     ? ref[static_cast<std::size_t>((y - spec.window.y0) * spec.window.width + (x - spec.window.x0))]
                                     : -1;
                const int got = hero.at(x, y) == HeroField::kUnreachable ? -1 : hero.at(x, y);
                if (want != got) ++mismatches;
                if (got >= 0) ++reachable;
            }
        CHECK(mismatches == 0);
        CHECK(reachable > 1);
    }
}
