// Big-map scenario builder: walls on a room grid with seeded gaps and doors, then a seeded scatter of entities.
#include "scenarios/big_map.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace deixis::game {

namespace {

/// Walls every `room` cells with one gap (2 cells wide) per wall segment, a door in `doorPercent` of them.
void carveRooms(Level& level, int room, int doorPercent, Rng& rng) {
    const int w = level.width, h = level.height;
    auto at = [&](int x, int y) -> Tile& { return level.tiles[static_cast<std::size_t>(y * w + x)]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1 || x % room == 0 || y % room == 0) at(x, y) = Tile::Wall;
    auto gap = [&](int x, int y, bool vertical) {
        const Tile t = static_cast<int>(rng.below(100)) < doorPercent ? Tile::Door : Tile::Floor;
        at(x, y) = t;
        if (vertical) at(x, y + 1) = t; else at(x + 1, y) = t;
    };
    // Segments between wall crossings; the gap avoids the first and last two cells of a segment.
    for (int x = room; x < w - 1; x += room)
        for (int y0 = 0; y0 + 4 < h - 1; y0 += room) {
            const int len = std::min(room, h - 1 - y0);
            if (len < 6) continue;
            gap(x, y0 + 2 + static_cast<int>(rng.below(static_cast<std::uint32_t>(len - 4))), true);
        }
    for (int y = room; y < h - 1; y += room)
        for (int x0 = 0; x0 + 4 < w - 1; x0 += room) {
            const int len = std::min(room, w - 1 - x0);
            if (len < 6) continue;
            gap(x0 + 2 + static_cast<int>(rng.below(static_cast<std::uint32_t>(len - 4))), y, false);
        }
}

/// Hero in the middle room, a 2 x 2 exit near the corner farthest from it.
void placeHeroAndExit(Level& level, int room) {
    const int w = level.width, h = level.height;
    auto at = [&](int x, int y) -> Tile& { return level.tiles[static_cast<std::size_t>(y * w + x)]; };
    level.heroX = (w / 2 / room) * room + room / 2;
    level.heroY = (h / 2 / room) * room + room / 2;
    if (level.heroX >= w - 1) level.heroX = w / 2;
    if (level.heroY >= h - 1) level.heroY = h / 2;
    at(level.heroX, level.heroY) = Tile::Floor;
    const int ex = level.heroX < w / 2 ? w - 4 : 2, ey = level.heroY < h / 2 ? h - 4 : 2;
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) at(ex + dx, ey + dy) = Tile::Exit;
}

}  // namespace

Level buildBigMap(const BigMapSpec& spec) {
    Level level;
    level.file = "<big map>";
    level.width = std::max(16, spec.width);
    level.height = std::max(16, spec.height);
    level.name = "Big map " + std::to_string(level.width) + "x" + std::to_string(level.height) + ", " +
                 std::to_string(spec.monsters) + " monsters";
    const int w = level.width, h = level.height;
    const int room = std::max(8, spec.roomSize);
    level.tiles.assign(static_cast<std::size_t>(w * h), Tile::Floor);
    Rng rng(spec.seed, 0xb16u);
    carveRooms(level, room, std::clamp(spec.doorPercent, 0, 100), rng);
    placeHeroAndExit(level, room);

    GameParams& P = level.params;
    P.seed = spec.seed;
    P.timeLimit = spec.timeLimit;
    if (spec.immortalHero) {
        P.healthDrain = 0;
        P.heroHealth = 1 << 30;
        P.heroMaxHealth = 1 << 30;
    }

    // Free floor cells in a seeded order, the hero's 5 x 5 kept clear; things are dealt out in turn.
    std::vector<int> cells;
    for (int y = 1; y < h - 1; ++y)
        for (int x = 1; x < w - 1; ++x)
            if (level.tiles[static_cast<std::size_t>(y * w + x)] == Tile::Floor &&
                (std::abs(x - level.heroX) > 2 || std::abs(y - level.heroY) > 2))
                cells.push_back(y * w + x);
    for (std::size_t i = cells.size(); i > 1; --i) std::swap(cells[i - 1], cells[rng.below(static_cast<std::uint32_t>(i))]);
    std::vector<Placement> placed;
    std::size_t next = 0;
    auto deal = [&](int count, Cell cell, auto kindOf) {
        for (int i = 0; i < count && next < cells.size(); ++i, ++next) {
            Placement p;
            p.x = cells[next] % w;
            p.y = cells[next] / w;
            p.cell = cell;
            p.kind = kindOf(i);
            placed.push_back(p);
        }
    };
    const auto mixed = [](int i) {
        const int r = i % 5;
        return r < 2 ? MonsterKind::Grunt : r == 2 ? MonsterKind::Ghost : r == 3 ? MonsterKind::Thief : MonsterKind::SnoBee;
    };
    const auto grunt = [](int) { return MonsterKind::Grunt; };
    deal(spec.monsters, Cell::Monster, mixed);
    deal(spec.generators, Cell::Generator, mixed);
    deal(spec.treasure, Cell::Treasure, grunt);
    deal(spec.food, Cell::Food, grunt);
    deal(spec.potions, Cell::Potion, grunt);
    deal(spec.keys, Cell::Key, grunt);
    deal(spec.blocks, Cell::Block, grunt);
    // Placements are in file order: rows top to bottom (y descending), columns left to right.
    std::sort(placed.begin(), placed.end(), [](const Placement& a, const Placement& b) {
        return a.y != b.y ? a.y > b.y : a.x < b.x;
    });
    level.placements = std::move(placed);
    return level;
}

}  // namespace deixis::game
