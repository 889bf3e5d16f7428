// Arena scenario builder: a square room sized for its contents, pillars, and a seeded scatter of entities.
#include "scenarios/arena.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"

namespace deixis::game {

namespace {

// The room itself: side x side cells, walled, with 2x2 pillars every pillarSpacing cells, the hero in
// the middle, and the parameters a benchmark wants (no time limit, no drain, an immortal hero unless asked).
Level arenaRoom(const ArenaSpec& spec, int side) {
    Level level;
    level.file = "<arena>";
    level.name = "Arena " + std::to_string(spec.npcs) + " NPCs / " + std::to_string(spec.worldObjects) + " objects";
    level.width = side;
    level.height = side;
    level.tiles.assign(static_cast<std::size_t>(side * side), Tile::Floor);
    auto at = [&](int x, int y) -> Tile& { return level.tiles[static_cast<std::size_t>(y * side + x)]; };
    for (int i = 0; i < side; ++i) {
        at(i, 0) = at(i, side - 1) = Tile::Wall;
        at(0, i) = at(side - 1, i) = Tile::Wall;
    }
    const int step = std::max(4, spec.pillarSpacing);
    for (int y = step / 2; y + 1 < side - 1; y += step)
        for (int x = step / 2; x + 1 < side - 1; x += step)
            at(x, y) = at(x + 1, y) = at(x, y + 1) = at(x + 1, y + 1) = Tile::Wall;
    level.heroX = side / 2;
    level.heroY = side / 2;
    if (at(level.heroX, level.heroY) == Tile::Wall) ++level.heroX;

    GameParams& P = level.params;
    P.timeLimit = 0;
    P.healthDrain = 0;
    if (!spec.mortalHero) {
        P.heroHealth = 1 << 30;
        P.heroMaxHealth = 1 << 30;
    }
    P.seed = spec.seed;
    return level;
}

}  // namespace

Level buildArena(const ArenaSpec& spec) {
    const int entities = std::max(1, spec.npcs) + std::max(0, spec.worldObjects);
    const int side = std::max(24, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(entities) * spec.cellsPerEntity))) + 2);
    Level level = arenaRoom(spec, side);
    auto at = [&](int x, int y) -> Tile& { return level.tiles[static_cast<std::size_t>(y * side + x)]; };

    // Free cells in a seeded order; keep the hero's 3x3 clear so nothing spawns on it.
    std::vector<int> cells;
    for (int y = 1; y < side - 1; ++y)
        for (int x = 1; x < side - 1; ++x)
            if (at(x, y) == Tile::Floor && (std::abs(x - level.heroX) > 1 || std::abs(y - level.heroY) > 1))
                cells.push_back(y * side + x);
    Rng rng(spec.seed, 0x5eedu);
    for (std::size_t i = cells.size(); i > 1; --i) std::swap(cells[i - 1], cells[rng.below(static_cast<std::uint32_t>(i))]);
    // Monsters start in a zone around the hero whose size depends on their number only; objects spread
    // over the whole arena. So the neighbourhood an NPC perceives looks the same whatever the world size.
    const int half = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(std::max(1, spec.npcs)) * spec.cellsPerEntity) / 2.0f));
    const auto kindOf = [](int i) {
        const int r = i % 5;
        return r < 2 ? MonsterKind::Grunt : r == 2 ? MonsterKind::Ghost : r == 3 ? MonsterKind::Thief : MonsterKind::SnoBee;
    };
    std::vector<std::uint8_t> taken(static_cast<std::size_t>(side * side), 0);
    std::vector<Placement> placed;
    placed.reserve(static_cast<std::size_t>(entities + std::max(0, spec.generators)));
    // Deals `count` things onto the free cells in the shuffled order (only inside the monsters' zone
    // when `zoned`); thing(i) is the i-th of them.
    auto deal = [&](int count, bool zoned, auto thing) {
        int dealt = 0;
        for (int c : cells) {
            if (dealt >= count) break;
            if (taken[static_cast<std::size_t>(c)]) continue;
            if (zoned && (std::abs(c % side - level.heroX) > half || std::abs(c / side - level.heroY) > half)) continue;
            Placement p = thing(dealt++);
            p.x = c % side;
            p.y = c / side;
            taken[static_cast<std::size_t>(c)] = 1;
            placed.push_back(p);
        }
    };
    const auto thing = [](Cell cell, MonsterKind kind) {
        Placement p;
        p.cell = cell;
        p.kind = kind;
        return p;
    };
    deal(spec.npcs, true, [&](int i) { return thing(Cell::Monster, kindOf(i)); });
    // Generators after the monsters, in the same zone: adding them leaves every monster where it was.
    deal(spec.generators, true, [&](int i) { return thing(Cell::Generator, kindOf(i)); });
    deal(spec.worldObjects, false, [&](int i) { return thing(i % 4 == 3 ? Cell::Block : Cell::Treasure, MonsterKind::Grunt); });
    // Placements are in file order: rows top to bottom (y descending), columns left to right.
    std::sort(placed.begin(), placed.end(), [](const Placement& a, const Placement& b) {
        return a.y != b.y ? a.y > b.y : a.x < b.x;
    });
    level.placements = std::move(placed);
    return level;
}

}  // namespace deixis::game
