// `level check`'s design warnings: exits and items out of reach with the keys on the map (doors open by
// whole runs, keys are spent), generators with nowhere to spawn, a hero who starves; at their positions.
#include <catch2/catch.hpp>

#include <string>

#include "level/level_checks.hpp"
#include "level/level_file.hpp"
#include "tiled_fixture.hpp"

namespace deixis::game {
namespace {

using ai::Diagnostic;

/// The design warnings of a .lvl text (health_drain = 0 unless the text sets it, so that only what a
/// test is about is warned about).
std::vector<Diagnostic> warningsOf(const std::string& text, const std::string& file = "design.lvl") {
    const LevelParse p = parseLevel(text, file, LevelChecks::Design);
    for (const Diagnostic& d : p.diagnostics) INFO(ai::format(d));
    REQUIRE(p.level.has_value());
    return p.diagnostics;
}

std::string noDrain(const std::vector<std::string>& rows) {
    std::string t = "health_drain = 0\nmap:\n";
    for (const std::string& r : rows) t += r + "\n";
    return t;
}

}  // namespace

TEST_CASE("design: an exit behind a door with no key anywhere is a warning at the exit", "[level][design]") {
    const std::vector<Diagnostic> w = warningsOf(noDrain({"#######", "#@.#..#", "#..D.X#", "#######"}));
    REQUIRE(w.size() == 1);
    CHECK(w[0].severity == ai::Severity::Warning);
    CHECK(w[0].line == 5);  // the X in the map
    CHECK(w[0].col == 6);
    CHECK(w[0].message == "exit at tile 5,2 cannot be reached with the keys on the map: the way there crosses 1 door "
                          "(the first at tile 3,2) and the hero can collect no key");
    // A key on this side opens it; a key behind the door it would open does not.
    CHECK(warningsOf(noDrain({"#######", "#@k#..#", "#..D.X#", "#######"})).empty());
    const std::vector<Diagnostic> behind = warningsOf(noDrain({"#######", "#@.#k.#", "#..D.X#", "#######"}));
    REQUIRE(behind.size() == 2);
    CHECK(behind[0].message == "key at tile 4,1 cannot be reached with the keys on the map: the way there crosses 1 door "
                               "(the first at tile 3,2) and the hero can collect no key");
    CHECK(behind[1].message.starts_with("exit at tile 5,2 cannot be reached with the keys on the map"));
}

TEST_CASE("design: keys are spent, so the order of opening doors matters, and the search tries each order", "[level][design]") {
    // One key, two doors: the left one leads to a dead end, the right one to the exit. Some order works.
    CHECK(warningsOf(noDrain({"#########", "#..#@k#.#", "#..D..D.#", "#######X#"})).empty());
    // Two doors in a row and one key: no order works.
    const std::vector<Diagnostic> two = warningsOf(noDrain({"#########", "#@k.D.D.X", "#########"}));
    REQUIRE(two.size() == 1);
    CHECK(two[0].message == "exit at tile 8,1 cannot be reached with the keys on the map: the way there crosses 2 doors "
                            "(the first at tile 4,1) and the hero can collect only 1 key");
    // Keys collected behind doors open the next ones.
    CHECK(warningsOf(noDrain({"##########", "#@k.Dk.D.X", "##########"})).empty());
    // The key spent on the dead end (left) strands the hero; spent on the right door it finds the next
    // key and the exit: no warning, and the dead end counts as reached too.
    CHECK(warningsOf(noDrain({"############", "#$D@k.D.k.DX", "############"})).empty());
    // Without the second key no order gets there.
    const std::vector<Diagnostic> one = warningsOf(noDrain({"############", "#$D@k.D...DX", "############"}));
    REQUIRE(one.size() == 1);
    CHECK(one[0].message == "exit at tile 11,1 cannot be reached with the keys on the map: the way there crosses 2 doors "
                            "(the first at tile 6,1) and the hero can collect only 1 key");
}

TEST_CASE("design: a key opens a whole run of door tiles, as in the game", "[level][design]") {
    // Three door tiles in a column are one door: one key opens all, and the far side's exit is reached.
    CHECK(warningsOf(noDrain({"#######", "#@.D..#", "#k.D.X#", "#..D..#", "#######"})).empty());
    // Two separate doors need two keys.
    const std::vector<Diagnostic> w = warningsOf(noDrain({"#######", "#@.D..#", "#k.#.X#", "#..D..#", "#######"}));
    CHECK(w.empty());  // either door gets there
    const std::vector<Diagnostic> w2 = warningsOf(noDrain({"#########", "#@kD.D.X#", "#########"}));
    REQUIRE(w2.size() == 1);
    CHECK(w2[0].message.find("crosses 2 doors") != std::string::npos);
}

TEST_CASE("design: items in a sealed room, and one exit reached is enough", "[level][design]") {
    const std::vector<Diagnostic> w = warningsOf(noDrain({"#########", "#@..#$f!#", "#....####", "#......X#", "#########"}));
    REQUIRE(w.size() == 3);
    CHECK(w[0].line == 4);
    CHECK(w[0].col == 6);
    CHECK(w[0].message == "treasure at tile 5,1 cannot be reached: it is walled in (no path leads there, even through every door)");
    CHECK(w[1].message.starts_with("food at tile 6,1 cannot be reached: it is walled in"));
    CHECK(w[2].message.starts_with("potion at tile 7,1 cannot be reached"));
    // Two exits, one walled in: the level can be finished, so no warning about the other.
    CHECK(warningsOf(noDrain({"#######", "#@..#X#", "#...###", "#....X#", "#######"})).empty());
}

TEST_CASE("design: a generator with no open tile around it never spawns", "[level][design]") {
    const std::vector<Diagnostic> w = warningsOf(noDrain({"########", "#@...###", "#....#G#", "#...X###", "########"}));
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 5);
    CHECK(w[0].col == 7);
    CHECK(w[0].message == "generator.grunt at tile 6,2 is walled in: none of the 8 tiles around it is open floor (walls, doors, "
                          "ice blocks, eggs or generators), so it never spawns");
    // Ice blocks and another generator close it in as well; a door only until it opens.
    CHECK(warningsOf(noDrain({"########", "#@...#=#", "#....=O#", "#...X==#", "########"})).size() == 1);
    const std::vector<Diagnostic> door = warningsOf(noDrain({"########", "#@k..###", "#....DT#", "#...X###", "########"}));
    REQUIRE(door.size() == 1);
    CHECK(door[0].message == "generator.thief at tile 6,2 has no open tile around it to spawn into until the door at tile 5,2 opens");
    // Diagonal neighbours count: the game spawns into any of the 8.
    CHECK(warningsOf(noDrain({"########", "#@...#.#", "#....#G#", "#...X###", "########"})).empty());
}

TEST_CASE("design: no food with the drain on says how long the hero lives, at the health_drain value", "[level][design]") {
    const std::string level = "time_limit = 180\nhero_health = 50\nhealth_drain = 2\nmap:\n######\n#@..X#\n######\n";
    const std::vector<Diagnostic> w = warningsOf(level);
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 3);
    CHECK(w[0].col == 16);
    CHECK(w[0].message == "no food on the map and health_drain = 2 per second: the hero lives at most 25 s (hero_health 50 / "
                          "health_drain 2), less than the time_limit of 180 s");
    // Food the hero cannot reach does not count; food it can reach, or no drain, is no warning.
    const std::vector<Diagnostic> sealed = warningsOf("map:\n########\n#@..X#f#\n########\n");
    REQUIRE(sealed.size() == 2);
    CHECK(sealed[0].line == 1);  // no drain key: at the map line, first in file order
    CHECK(sealed[0].message == "no food the hero can reach and health_drain = 1 per second: the hero lives at most 100 s "
                               "(hero_health 100 / health_drain 1), less than the time_limit of 180 s");
    CHECK(sealed[1].message.starts_with("food at tile 6,1 cannot be reached"));
    CHECK(warningsOf("map:\n######\n#@f.X#\n######\n").empty());
}

TEST_CASE("design: the shipped levels pass without a warning", "[level][design]") {
    for (const char* name : {"levels/tutorial.lvl", "levels/dungeon.lvl", "levels/icefield.lvl"}) {
        INFO(name);
        const std::string path = std::string(DEIXIS_SOURCE_DIR) + "/" + name;
        const LevelParse p = parseLevelFile(testing::readSource(name), path, LevelChecks::Design);
        REQUIRE(p.level.has_value());
        for (const Diagnostic& d : p.diagnostics) FAIL_CHECK(ai::format(d));
        const LevelReach reach = searchReach(*p.level);
        CHECK(reach.complete);
    }
}

TEST_CASE("design: Tiled maps get the same warnings at the thing's tile or object", "[tiled][design]") {
    using testing::positionOf;
    const std::string objects = " <objectgroup id=\"9\" name=\"objects\">\n"
                                "  <object id=\"3\" type=\"generator.ghost\" x=\"240\" y=\"48\"><point/></object>\n </objectgroup>\n";
    const std::string map = testing::tmxMap({{"#########", "#@.#$X#.#", "#..D..###", "#########"}},
                                            "  <property name=\"health_drain\" type=\"float\" value=\"0\"/>\n", objects);
    const LevelParse p = parseLevelFile(map, testing::fixturePath("design.tmx"), LevelChecks::Design);
    REQUIRE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 3);
    CHECK(p.diagnostics[0].message.starts_with("treasure at tile 4,1 cannot be reached with the keys on the map"));
    CHECK(positionOf(p.diagnostics[0]) == positionOf(map, "7,4,2,1"));  // the treasure's cell in the CSV
    CHECK(p.diagnostics[1].message.starts_with("exit at tile 5,1 cannot be reached with the keys on the map"));
    CHECK(positionOf(p.diagnostics[1]) == positionOf(map, "4,2,1,2"));
    CHECK(p.diagnostics[2].message.starts_with("generator.ghost at tile 7,1 is walled in"));
    CHECK(positionOf(p.diagnostics[2]) == positionOf(map, "object id=\"3\""));
}

}  // namespace deixis::game

namespace deixis::game {

TEST_CASE("design: a 400 x 300 map of 300 rooms and 565 doors, a key in each room, is searched to the end", "[level][design]") {
    // Rooms of 19 x 19 tiles in a grid, a door to the right and one below each, a key in each room: any
    // order of doors that each lead somewhere new reaches every room. Opening a door between two rooms
    // already reached only wastes a key, so the search does not try those orders.
    const int w = 401, h = 301, room = 20;
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(static_cast<std::size_t>(w), '#'));
    for (int ry = 0; ry < h / room; ++ry)
        for (int rx = 0; rx < w / room; ++rx) {
            for (int y = ry * room + 1; y < ry * room + room; ++y)
                for (int x = rx * room + 1; x < rx * room + room; ++x) rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '.';
            if (rx * room + room < w - 1) rows[static_cast<std::size_t>(ry * room + 10)][static_cast<std::size_t>(rx * room + room)] = 'D';
            if (ry * room + room < h - 1) rows[static_cast<std::size_t>(ry * room + room)][static_cast<std::size_t>(rx * room + 10)] = 'D';
            rows[static_cast<std::size_t>(ry * room + 5)][static_cast<std::size_t>(rx * room + 5)] = 'k';
        }
    rows[3][3] = '@';
    rows[static_cast<std::size_t>(h - 5)][static_cast<std::size_t>(w - 5)] = 'X';
    std::string text = "health_drain = 0\nmap:\n";
    for (const std::string& r : rows) text += r + "\n";
    const LevelParse p = parseLevel(text, "rooms.lvl", LevelChecks::Design);
    REQUIRE(p.level.has_value());
    CHECK(p.diagnostics.empty());
    const LevelReach reach = searchReach(*p.level);
    CHECK(reach.complete);
    CHECK(reach.doorRuns == 565);
    // With the keys gone but the start room's, only the room behind one door is reached.
    for (std::string& r : rows)
        for (char& c : r)
            if (c == 'k') c = '.';
    rows[5][5] = 'k';
    text = "health_drain = 0\nmap:\n";
    for (const std::string& r : rows) text += r + "\n";
    const LevelParse few = parseLevel(text, "rooms.lvl", LevelChecks::Design);
    REQUIRE(few.diagnostics.size() == 1);
    CHECK(few.diagnostics[0].message == "exit at tile 396,296 cannot be reached with the keys on the map: the way there crosses 33 "
                                        "doors (the first at tile 10,20) and the hero can collect only 1 key");
}

}  // namespace deixis::game
