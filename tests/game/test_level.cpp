// Level parser tests: valid files, legend overrides, every error kind at its exact line:col, shipped levels.
#include <catch2/catch.hpp>

#include "level/level_schema.hpp"
#include "sim/run_files.hpp"
#include "sim_fixture.hpp"

using namespace deixis::game;
using deixis::ai::Diagnostic;
using deixis::ai::Severity;

namespace {

/// The single error of a parse, which must fail.
Diagnostic onlyError(const std::string& text) {
    LevelParse p = parseLevel(text, "bad.lvl");
    REQUIRE_FALSE(p.level.has_value());
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : p.diagnostics)
        if (d.severity == Severity::Error) errors.push_back(d);
    REQUIRE(errors.size() == 1);
    return errors[0];
}

}  // namespace

TEST_CASE("a valid level parses with header values, tiles and placements in file order", "[level]") {
    const std::string text =
        "# a comment line\n"
        "name = Small Room   # trailing comment\n"
        "time_limit = 90.5\n"
        "hero_speed = 4\n"
        "wm_slots = 12\n"
        "seed = 42\n"
        "brain.grunt = assets/brains/grunt.pl\n"
        "\n"
        "map:\n"
        "######\n"
        "#@.$g#\n"
        "#D.kX#\n"
        "######\n";
    LevelParse p = parseLevel(text, "room.lvl");
    REQUIRE(p.level.has_value());
    CHECK(p.diagnostics.empty());
    const Level& l = *p.level;
    CHECK(l.file == "room.lvl");
    CHECK(l.name == "Small Room");
    CHECK(l.params.timeLimit == 90.5f);
    CHECK(l.params.heroSpeed == 4.0f);
    CHECK(l.params.wmSlots == 12);
    CHECK(l.params.seed == 42u);
    CHECK(l.brains[static_cast<int>(MonsterKind::Grunt)] == "assets/brains/grunt.pl");
    CHECK(l.width == 6);
    CHECK(l.height == 4);
    // The top text row is y = height - 1.
    CHECK(l.heroX == 1);
    CHECK(l.heroY == 2);
    CHECK(l.tile(0, 0) == Tile::Wall);
    CHECK(l.tile(1, 1) == Tile::Door);
    CHECK(l.tile(4, 1) == Tile::Exit);
    CHECK(l.tile(-1, 0) == Tile::Wall);  // outside is wall
    REQUIRE(l.placements.size() == 3);
    CHECK(l.placements[0].cell == Cell::Treasure);
    CHECK(l.placements[1].cell == Cell::Monster);
    CHECK(l.placements[1].kind == MonsterKind::Grunt);
    CHECK(l.placements[2].cell == Cell::Key);
    CHECK(l.placements[2].y == 1);
}

TEST_CASE("legend lines override characters and unknown legend names are reported", "[level]") {
    Level l = testing::levelFrom(
        "legend * = treasure\nlegend Z = generator.ghost\nmap:\n#####\n#@*Z#\n#####\n");
    REQUIRE(l.placements.size() == 2);
    CHECK(l.placements[0].cell == Cell::Treasure);
    CHECK(l.placements[1].cell == Cell::Generator);
    CHECK(l.placements[1].kind == MonsterKind::Ghost);

    const Diagnostic d = onlyError("legend * = gold\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 12);
    CHECK_THAT(d.message, Catch::Contains("unknown legend name 'gold'"));
}

TEST_CASE("an unknown map character is an error at its line and column", "[level]") {
    const Diagnostic d = onlyError("name = x\nmap:\n#####\n#@.?#\n#####\n");
    CHECK(d.file == "bad.lvl");
    CHECK(d.line == 4);
    CHECK(d.col == 4);
    CHECK_THAT(d.message, Catch::Contains("unknown map character '?'"));
    CHECK(deixis::ai::format(d).rfind("bad.lvl:4:4: error: unknown map character", 0) == 0);
}

TEST_CASE("ragged map rows are an error, not padded", "[level]") {
    const Diagnostic d = onlyError("map:\n#####\n#@.#\n#####\n");
    CHECK(d.line == 3);
    CHECK(d.col == 5);
    CHECK_THAT(d.message, Catch::Contains("ragged map row: 4 columns, expected 5"));
}

TEST_CASE("a map without a hero start is an error at the map line", "[level]") {
    const Diagnostic d = onlyError("name = x\n\nmap:\n####\n#..#\n####\n");
    CHECK(d.line == 3);
    CHECK(d.col == 1);
    CHECK_THAT(d.message, Catch::Contains("missing hero start"));
}

TEST_CASE("up to four hero starts in reading order, a fifth is an error at the fifth '@'", "[level][coop]") {
    const LevelParse four = parseLevel("map:\n#######\n#@.@..#\n#..@.@#\n#######\n", "four.lvl");
    REQUIRE(four.level);
    CHECK(four.level->heroX == 1);
    CHECK(four.level->heroY == 2);
    CHECK(four.level->moreHeroStarts == std::vector<std::array<int, 2>>{{3, 2}, {3, 1}, {5, 1}});
    const Diagnostic d = onlyError("map:\n#######\n#@.@.@#\n#@...@#\n#######\n");
    CHECK(d.line == 4);
    CHECK(d.col == 6);
    CHECK(d.message == "fifth hero start '@' (at most 4: one per player)");
}

TEST_CASE("an unreachable exit is a warning of level check and the level still loads", "[level]") {
    const std::string walled = "health_drain = 0\nmap:\n#######\n#@.#X.#\n#######\n";
    CHECK(parseLevel(walled, "walled.lvl").diagnostics.empty());  // play does not nag: a design check
    LevelParse p = parseLevel(walled, "walled.lvl", LevelChecks::Design);
    REQUIRE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].severity == Severity::Warning);
    CHECK(p.diagnostics[0].line == 4);
    CHECK(p.diagnostics[0].col == 5);
    CHECK(p.diagnostics[0].message == "exit at tile 4,1 cannot be reached: it is walled in (no path leads there, even through every door)");
    // A door with a key on this side: reachable.
    CHECK(parseLevel("health_drain = 0\nmap:\n#######\n#@kDX.#\n#######\n", "door.lvl", LevelChecks::Design).diagnostics.empty());
}

TEST_CASE("misspelt keys, kinds and legend names suggest the nearest name", "[level]") {
    CHECK(onlyError("time_limt = 90\nmap:\n###\n#@#\n###\n").message == "unknown key 'time_limt' (did you mean time_limit?)");
    CHECK(onlyError("Hero_Speed = 4\nmap:\n###\n#@#\n###\n").message == "unknown key 'Hero_Speed' (did you mean hero_speed?)");
    CHECK(onlyError("brain.grunts = g.pl\nmap:\n###\n#@#\n###\n").message == "unknown monster kind 'grunts' (did you mean grunt?)");
    CHECK(onlyError("legend z = Wall\nmap:\n###\n#@#\n###\n").message == "unknown legend name 'Wall' (did you mean wall?)");
    // Nothing near: the list, as before.
    CHECK_THAT(onlyError("frobnicate = 1\nmap:\n###\n#@#\n###\n").message,
               Catch::StartsWith("unknown key 'frobnicate' (expected name, seed, time_limit,"));
}

TEST_CASE("a token a message echoes is cut at 40 columns: a binary file's keys do not fill the terminal", "[level][text]") {
    const std::string longKey(200, 'x');
    CHECK(onlyError(longKey + " = 1\nmap:\n###\n#@#\n###\n").message ==
          "unknown key '" + std::string(40, 'x') + "...' (expected name, seed, time_limit, hero_speed, monster_speed, "
                                                   "perception_radius, wm_slots, brain.<kind>, ... see README)");
    CHECK_THAT(onlyError("hero_speed = " + std::string(200, '9') + "x\nmap:\n###\n#@#\n###\n").message,
               Catch::StartsWith("bad number '" + std::string(40, '9') + "...' for hero_speed"));
    CHECK(onlyError("legend z = " + std::string(100, 'w') + "\nmap:\n###\n#@#\n###\n").message.size() < 300);
    // Control bytes print as \xNN, four columns each: ten of them fill the 40.
    const std::string shown = deixis::ai::format(onlyError(std::string(100, '\x01') + " = 1\nmap:\n###\n#@#\n###\n"));
    std::string tenEscapes;
    for (int i = 0; i < 10; ++i) tenEscapes += "\\x01";
    CHECK_THAT(shown, Catch::Contains("unknown key '" + tenEscapes + "...'"));
    CHECK(shown.size() < 200);
    // A multi-byte character is never split.
    CHECK(quoteToken(std::string(39, 'a') + "\xc3\xa9\xc3\xa9") == "'" + std::string(39, 'a') + "\xc3\xa9...'");
}

TEST_CASE("unknown keys, bad numbers, duplicates and out-of-range values are errors at the token", "[level]") {
    Diagnostic d = onlyError("name = x\n  speeed = 3\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 2);
    CHECK(d.col == 3);
    CHECK_THAT(d.message, Catch::Contains("unknown key 'speeed'"));

    d = onlyError("hero_speed = fast\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 14);
    CHECK_THAT(d.message, Catch::Contains("bad number 'fast' for hero_speed"));

    d = onlyError("wm_slots = 8.5\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 12);
    CHECK_THAT(d.message, Catch::Contains("expected an integer"));

    d = onlyError("seed = 1\nseed = 2\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 2);
    CHECK(d.col == 1);
    CHECK_THAT(d.message, Catch::Contains("duplicate key 'seed' (first set on line 1)"));

    d = onlyError("wm_slots = 65\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 12);
    CHECK_THAT(d.message, Catch::Contains("out of range"));

    d = onlyError("brain.dragon = x.pl\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 7);
    CHECK_THAT(d.message, Catch::Contains("unknown monster kind 'dragon'"));

    d = onlyError("just words\nmap:\n###\n#@#\n###\n");
    CHECK(d.line == 1);
    CHECK(d.col == 1);
    CHECK_THAT(d.message, Catch::Contains("expected 'key = value'"));
}

TEST_CASE("a file without a map line is an error", "[level]") {
    const Diagnostic d = onlyError("name = nothing\ntime_limit = 5\n");
    CHECK(d.line == 2);
    CHECK_THAT(d.message, Catch::Contains("missing map"));
    CHECK(onlyError("").message.find("missing map") != std::string::npos);
}

TEST_CASE("several errors are all reported in file order", "[level]") {
    LevelParse p = parseLevel("bogus = 1\nmap:\n####\n#@?#\n#?.#\n##\n", "many.lvl");
    REQUIRE_FALSE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 4);
    CHECK(p.diagnostics[0].line == 1);
    CHECK(p.diagnostics[1].line == 4);
    CHECK(p.diagnostics[2].line == 5);
    CHECK(p.diagnostics[3].line == 6);
    CHECK_THAT(p.diagnostics[3].message, Catch::Contains("ragged"));
}

TEST_CASE("CRLF line endings parse like LF", "[level]") {
    Level l = testing::levelFrom("name = dos\r\nmap:\r\n####\r\n#@$#\r\n####\r\n");
    CHECK(l.width == 4);
    CHECK(l.name == "dos");
    CHECK(l.placements.size() == 1);
}

TEST_CASE("every shipped level parses clean and has what its genre needs", "[level]") {
    for (const char* name : {"levels/tutorial.lvl", "levels/dungeon.lvl", "levels/icefield.lvl"}) {
        INFO(name);
        const std::string text = testing::readSource(name);
        REQUIRE_FALSE(text.empty());
        LevelParse p = parseLevel(text, name);
        for (const Diagnostic& d : p.diagnostics) INFO(deixis::ai::format(d));
        REQUIRE(p.level.has_value());
        CHECK(p.diagnostics.empty());
        int treasure = 0, monsters = 0, generators = 0, blocks = 0, eggs = 0;
        for (const Placement& pl : p.level->placements) {
            treasure += pl.cell == Cell::Treasure;
            monsters += pl.cell == Cell::Monster;
            generators += pl.cell == Cell::Generator;
            blocks += pl.cell == Cell::Block;
            eggs += pl.cell == Cell::Egg;
        }
        CHECK(treasure >= 4);
        CHECK(monsters >= 2);
        if (std::string(name) == "levels/dungeon.lvl") {
            CHECK(generators * p.level->params.generatorCap >= 90);  // the ~100-monster timedemo
        }
        if (std::string(name) == "levels/icefield.lvl") {
            CHECK(blocks >= 100);
            CHECK(eggs >= 4);
        }
    }
}

TEST_CASE("mutated level files never crash the parser or the world built from them", "[level]") {
    // Byte flips, deletions and insertions in a shipped level (own seeded RNG): each result either
    // parses into a world that runs, or yields positioned errors. Never an abort or a throw.
    const std::string base = testing::readSource("levels/tutorial.lvl");
    REQUIRE_FALSE(base.empty());
    Rng r(2024);
    const char alphabet[] = "#.@DkX$f!gotsGOTS=e \n=:x9-#";
    int valid = 0, invalid = 0;
    for (int n = 0; n < 150; ++n) {
        std::string text = base;
        const std::uint32_t edits = 1 + r.below(4);
        for (std::uint32_t e = 0; e < edits; ++e) {
            const std::size_t at = r.below(static_cast<std::uint32_t>(text.size()));
            const std::uint32_t op = r.below(3);
            const char c = alphabet[r.below(sizeof alphabet - 1)];
            if (op == 0) text[at] = c;
            else if (op == 1) text.erase(at, 1);
            else text.insert(at, 1, c);
        }
        LevelParse p = parseLevel(text, "mutant.lvl");
        if (!p.level) {
            ++invalid;
            REQUIRE_FALSE(p.diagnostics.empty());
            for (const Diagnostic& d : p.diagnostics) CHECK(d.file == "mutant.lvl");
            continue;
        }
        ++valid;
        // It plays, thinking with its brains where they compile (a mutated brain path may name nothing).
        const RunFilesLoad brains = loadLevelBrains(*p.level);
        Simulation sim(*p.level, brains.files ? brains.files->brains : nullptr);
        for (int t = 0; t < 20; ++t) sim.tick(TickInput{static_cast<std::uint8_t>(t % 9), TickInput::kFire});
        CHECK(sim.tickCount() > 0);
    }
    CHECK(valid > 10);
    CHECK(invalid > 10);
}
