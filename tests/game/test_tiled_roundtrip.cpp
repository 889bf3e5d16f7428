// Level conversion: every shipped level to Tiled and back plays identically; a map richer than .lvl; the shipped tileset.
#include <catch2/catch.hpp>

#include "input/autopilot.hpp"
#include "level/tiled_map.hpp"
#include "tiled_fixture.hpp"

using namespace deixis::game;
using namespace deixis::game::testing;

namespace {

const char* const kShipped[] = {"levels/tutorial.lvl", "levels/dungeon.lvl", "levels/icefield.lvl"};

/// Final state hash after `ticks` of autopilot play with the level's brains, as `deixis play` runs it.
std::uint64_t autopilotHash(const Level& level, int ticks) {
    auto sim = thinking(level);
    AutopilotState state;
    std::uint64_t hash = 0;
    for (int t = 0; t < ticks && sim->outcome() == Outcome::Running; ++t) hash = sim->tick(autopilot(sim->world(), state));
    return hash;
}

/// `text` parsed as a file next to the shipped level (so ../assets/tiled/deixis.tsx is the tileset).
Level besideShipped(const std::string& text, const std::string& name) {
    const LevelParse p = parseLevelFile(text, std::string(DEIXIS_SOURCE_DIR) + "/levels/" + name);
    INFO(formatted(p));
    REQUIRE(p.level.has_value());
    return *p.level;
}

int monstersOf(const World& world, MonsterKind kind) {
    int n = 0;
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i) && world.kindAt(i) == EntityKind::Monster && world.entity(i).monsterKind == kind) ++n;
    return n;
}

}  // namespace

TEST_CASE("every shipped level converts to TMX, JSON and .lvl text and reads back equal", "[tiled][convert]") {
    for (const char* name : kShipped) {
        INFO(name);
        const Level lvl = levelFrom(readSource(name), name);
        CHECK(levelTextLosses(lvl).empty());
        CHECK(playable(besideShipped(writeTmx(lvl, "../assets/tiled/deixis.tsx"), "x.tmx")) == playable(lvl));
        CHECK(playable(besideShipped(writeTmj(lvl, "../assets/tiled/deixis.tsx"), "x.tmj")) == playable(lvl));
        CHECK(playable(levelFrom(writeLevelText(lvl), name)) == playable(lvl));
    }
}

TEST_CASE("a shipped level converted to Tiled plays identically: same final hash after 1200 autopilot ticks", "[tiled][convert]") {
    for (const char* name : kShipped) {
        INFO(name);
        Level lvl = levelFrom(readSource(name), std::string(DEIXIS_SOURCE_DIR) + "/" + name);
        Level tmx = besideShipped(writeTmx(lvl, "../assets/tiled/deixis.tsx"), "x.tmx");
        Level tmj = besideShipped(writeTmj(lvl, "../assets/tiled/deixis.tsx"), "x.tmj");
        const std::uint64_t expected = autopilotHash(lvl, 1200);
        CHECK(autopilotHash(tmx, 1200) == expected);
        CHECK(autopilotHash(tmj, 1200) == expected);
    }
}

TEST_CASE("a map beyond .lvl loads: tile layers in three encodings, grouped object layer, per-object properties", "[tiled][convert]") {
    const std::string path = "tests/levels/tiled_rich.tmx";
    const Level l = tiledLevel(readSource(path), "tiled_rich.tmx");
    CHECK(l.name == "Tiled Rich # Test");
    CHECK(l.params.seed == 4242u);
    CHECK(l.params.heroHealth == 100000);
    CHECK(l.heroX == 1);
    CHECK(l.heroY == 6);
    std::string order;
    for (const Placement& p : l.placements) order += legendNameOf(p.cell, p.kind).symbol;
    CHECK(order == "O$gGotkf!");  // north to south, west to east, whatever layer or object they came from
    const Placement& fast = l.placements[3];
    CHECK(fast.cell == Cell::Generator);
    CHECK(fast.generatorInterval == 0.5f);
    CHECK(fast.generatorCap == 2);
    CHECK(l.placements[0].generatorCap == 1);
    // A .lvl file cannot say what the generators' own properties say (nor the name's '#').
    const std::vector<std::string> losses = levelTextLosses(l);
    REQUIRE(losses.size() == 3);
    CHECK(losses[0] == "name 'Tiled Rich # Test' contains '#' (a comment in .lvl files)");
    CHECK(losses[1] == "generator.ghost at tile 2,1 has its own cap = 1 (a .lvl file has only the level-wide "
                       "generator_interval and generator_cap)");
    // Tiled writers keep them: the objects layer.
    CHECK(playable(tiledLevel(writeTmx(l, "../../assets/tiled/deixis.tsx"), "rich2.tmx")) == playable(l));
    CHECK(playable(tiledLevel(writeTmj(l, "../../assets/tiled/deixis.tsx"), "rich2.json")) == playable(l));
}

TEST_CASE("a generator's own interval and cap drive its spawns, unset ones follow the level", "[tiled][world]") {
    const std::vector<std::string> room = {"##########", "#........#", "#.G....G.#", "#........#", "#@......X#", "##########"};
    std::string t = tmxMap({room}, "  <property name=\"hero_health\" type=\"int\" value=\"100000\"/>\n");
    // Replace the first generator tile by an object with its own interval (0.5 s) and cap (2).
    t = replaceFirst(t, ",16,", ",0,");
    t = replaceFirst(t, "</map>",
              " <objectgroup id=\"5\" name=\"o\">\n  <object id=\"1\" gid=\"16\" x=\"64\" y=\"96\" width=\"32\" height=\"32\">\n"
              "   <properties><property name=\"interval\" type=\"float\" value=\"0.5\"/><property name=\"cap\" type=\"int\" value=\"2\"/>"
              "</properties>\n  </object>\n </objectgroup>\n</map>");
    auto sim = mindless(tiledLevel(t, "spawn.tmx"));  // spawns alone count: the grunts may stand still
    run(*sim, 100);  // the fast one spawns at ticks 30 and 60, then is at its cap; the other waits 4 s
    CHECK(sim->stats().monstersSpawned == 2);
    run(*sim, 500);  // the level-wide one spawns at 240 and 480
    CHECK(sim->stats().monstersSpawned == 4);
    CHECK(monstersOf(sim->world(), MonsterKind::Grunt) == 4);
}

TEST_CASE("the shipped tileset is the legend: the committed .tsx is what the writer makes, read back in order", "[tiled][tileset]") {
    const std::string committed = readSource("assets/tiled/deixis.tsx");
    CHECK(committed == writeTsx("deixis.png", 32, 8));
    tiled::Reading reading;
    const int doc = reading.addDocument(std::string(DEIXIS_SOURCE_DIR) + "/assets/tiled/deixis.tsx", committed, false);
    tiled::Tileset set;
    REQUIRE(tiled::readTsxTileset(reading, doc, set));
    REQUIRE(set.tiles.size() == legendNames().size());
    for (std::size_t i = 0; i < set.tiles.size(); ++i) {
        CHECK(set.tiles[i].id == static_cast<int>(i));
        CHECK(set.tiles[i].cls == legendNames()[i].name);
    }
    CHECK(set.images.size() == 1);
    CHECK(set.images[0].first == "deixis.png");
}
