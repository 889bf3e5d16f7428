// Co-op: heroes 1..4 in the world, monsters choosing which hero, per-player replays and scripts, threads.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "input/autopilot.hpp"
#include "input/input_script.hpp"
#include "level/level_file.hpp"
#include "npc/npc_navigation.hpp"
#include "replay/replay.hpp"
#include "replay/replay_run.hpp"
#include "sim_fixture.hpp"
#include "tiled_fixture.hpp"

namespace deixis::game {
namespace {

using testing::levelFrom;
using testing::readSource;
using testing::tiledLevel;

Level sourceLevel(const std::string& relative) {
    return levelFrom(readSource(relative), std::string(DEIXIS_SOURCE_DIR) + "/" + relative);
}

std::unique_ptr<Simulation> coop(const Level& level, int players, NpcOptions options = {}) {
    return std::make_unique<Simulation>(level, testing::levelBrains(level), options, players);
}

float distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// The hero a monster is after: the one its legs chase, or (in melee, its goal met, no behavior
/// moving it) the hero it has in mind. Invalid when neither.
EntityId heroAfter(const Simulation& sim, std::uint32_t monster) {
    const World& world = sim.world();
    if (const EntityId t = sim.npcs().legsTarget(world, monster); t.valid() && world.kindAt(t.index) == EntityKind::Hero) return t;
    for (const EntityId e : sim.npcs().memoryOf(world, monster))
        if (world.kindAt(e.index) == EntityKind::Hero) return e;
    return {};
}

/// Player 1 moves `move` for `ticks` ticks while the others stand (or do `other`).
PlayerInputs inputs(TickInput one, TickInput two = {}) {
    PlayerInputs in{};
    in[0] = one;
    in[1] = two;
    return in;
}

}  // namespace

TEST_CASE("extra players take the level's extra starts, then free floor next to player 1", "[coop]") {
    const Level level = levelFrom("health_drain = 0\nmap:\n#######\n#@.$..#\n#..@.X#\n#######\n");
    REQUIRE(level.moreHeroStarts.size() == 1);
    // Two starts on the map: player 2 takes the second, players 3 and 4 the nearest free floor to
    // player 1 (E of it holds nothing, the treasure's cell is not free, S of it is).
    const std::vector<CellPos> starts = heroStarts(level, 4);
    REQUIRE(starts.size() == 4);
    CHECK(starts[0] == CellPos{1, 2});
    CHECK(starts[1] == CellPos{3, 1});
    CHECK(starts[2] == CellPos{2, 2});
    CHECK(starts[3] == CellPos{1, 1});
    World one(level), four(level, 4);
    CHECK(one.players() == 1);  // a one-player run ignores the second start
    REQUIRE(four.players() == 4);
    for (int p = 0; p < 4; ++p) {
        CHECK(four.hero(p).alive);
        CHECK(four.hero(p).health == level.params.heroHealth);
        CHECK(World::cellOf(four.hero(p).position) == starts[static_cast<std::size_t>(p)]);
        CHECK(four.playerAt(four.hero(p).id.index) == p);
    }
}

TEST_CASE("each hero has its own input, score and keys, the run ends when all are dead or one leaves", "[coop]") {
    // Player 1 walks east onto the treasure; player 2 stands. Their scores are their own.
    const Level level = levelFrom("health_drain = 0\nmap:\n#######\n#@.$..#\n#..@.X#\n#######\n");
    auto sim = testing::mindless(level);
    Simulation two(level, nullptr, {}, 2);
    for (int t = 0; t < 40; ++t) two.tickPlayers(inputs({static_cast<std::uint8_t>(Direction::E), 0}));
    CHECK(two.world().hero(0).score == level.params.treasureScore);
    CHECK(two.world().hero(1).score == 0);
    CHECK(two.world().hero(1).position.x == Approx(3.5f));  // player 2 never moved
    // Player 2 walks east to the exit: the level is complete for everyone.
    for (int t = 0; t < 60 && two.outcome() == Outcome::Running; ++t)
        two.tickPlayers(inputs({}, {static_cast<std::uint8_t>(Direction::E), 0}));
    CHECK(two.outcome() == Outcome::Completed);
}

TEST_CASE("the hero field is one search from every hero, and each cell knows the hero it leads to", "[coop][npc]") {
    const Level level = sourceLevel("tests/levels/coop_room.lvl");
    const World one(level), two(level, 2);
    HeroField single, both;
    single.update(one, 16);
    both.update(two, 16);
    // West of the middle the nearest hero is player 1, east of it player 2; one hero: player 1 everywhere.
    CHECK(both.at(3, 3) == 2);
    CHECK(both.at(26, 3) == 2);
    CHECK(single.at(15, 3) == 14);
    CHECK(both.leadsTo(3, 3) == 0);
    CHECK(both.leadsTo(26, 3) == 1);
    CHECK(single.leadsTo(15, 3) == 0);
    CHECK(single.leadsTo(26, 3) == HeroField::kNoHero);  // outside its window
    CHECK(both.leadsTo(0, 0) == HeroField::kNoHero);  // a wall
    // Downhill from the east side ends at player 2.
    CellPos c{20, 2};
    for (int step = 0; step < 40 && both.at(c.x, c.y) > 0; ++step) c = both.downhill(two.grid(), c.x, c.y);
    CHECK(c == World::cellOf(two.hero(1).position));
}

TEST_CASE("with two heroes, at least 80% of the monsters chase the hero nearer to them", "[coop][npc]") {
    const Level level = sourceLevel("tests/levels/coop_room.lvl");
    auto sim = coop(level, 2);
    testing::run(*sim, 60);
    const World& world = sim->world();
    const EntityId west = world.hero(0).id, east = world.hero(1).id;
    int chasing = 0, nearer = 0;
    for (const EntityId m : world.monsters()) {
        const EntityId target = heroAfter(*sim, m.index);
        if (target != west && target != east) continue;
        ++chasing;
        const Vec2 p = world.positionAt(m.index);
        const EntityId closest = distance(p, world.hero(0).position) < distance(p, world.hero(1).position) ? west : east;
        nearer += target == closest;
    }
    INFO(nearer << " of " << chasing << " chasing monsters (of " << world.monsters().size() << ") chase the nearer hero");
    REQUIRE(chasing == static_cast<int>(world.monsters().size()));
    CHECK(nearer * 5 >= chasing * 4);
}

TEST_CASE("when the hero they chase dies, the monsters turn to the other within 2 s", "[coop][npc]") {
    const Level level = sourceLevel("tests/levels/coop_switch.lvl");
    auto sim = coop(level, 2);
    const World& world = sim->world();
    const EntityId other = world.hero(1).id;
    const EntityId first = world.hero(0).id;
    int died = -1, onFirst = 0;
    for (int t = 0; t < 600 && died < 0; ++t) {
        onFirst = 0;
        for (const EntityId m : world.monsters()) onFirst += heroAfter(*sim, m.index) == first;
        sim->tick({});
        if (!world.hero(0).alive) died = t;
    }
    INFO(onFirst << " of " << world.monsters().size() << " grunts were after player 1 the tick before it died");
    CHECK(onFirst == static_cast<int>(world.monsters().size()));
    REQUIRE(died >= 0);  // the grunts round player 1 killed it
    REQUIRE(world.hero(1).alive);
    REQUIRE(sim->outcome() == Outcome::Running);  // one hero left: the run goes on
    int switched = -1;
    for (int t = 0; t <= 120 && switched < 0; ++t) {
        bool all = true;
        for (const EntityId m : world.monsters()) all = all && heroAfter(*sim, m.index) == other;
        if (all) switched = t;
        else sim->tick({});
    }
    INFO("switched " << switched << " ticks after player 1 died at tick " << died);
    CHECK(switched >= 0);
    CHECK(world.hero(1).alive);
}

namespace {

/// Runs the avenger scenario: the grunt chases player 1, player 2 shoots it in the back; returns whom
/// the grunt chases a dozen ticks after the hit.
EntityId afterTheHit(const Level& level) {
    auto sim = coop(level, 2);
    const World& world = sim->world();
    const EntityId one = world.hero(0).id, two = world.hero(1).id;
    const std::uint32_t grunt = world.monsters().front().index;
    testing::run(*sim, 10);
    REQUIRE(sim->npcs().legsTarget(world, grunt) == one);  // the nearer hero first
    // Player 2 turns west and fires one bolt into the grunt's back.
    sim->tickPlayers(inputs({}, {static_cast<std::uint8_t>(Direction::W), 0}));
    sim->tickPlayers(inputs({}, {0, TickInput::kFire}));
    int hit = -1;
    for (int t = 0; t < 120 && hit < 0; ++t) {
        sim->tick({});
        for (const WorldEvent& e : world.events())
            if (e.kind == EventKind::DamageDealt && e.subject.index == grunt && e.by == two) hit = t;
    }
    REQUIRE(hit >= 0);
    REQUIRE(world.alive(world.idAt(grunt)));
    testing::run(*sim, 12);  // a sense or so
    return sim->npcs().legsTarget(world, grunt);
}

}  // namespace

TEST_CASE("a monster hit by hero 2 while chasing hero 1 turns to hero 2 when its brain says so", "[coop][npc]") {
    const Level level = sourceLevel("tests/levels/coop_avenger.lvl");
    World fresh(level, 2);
    CHECK(afterTheHit(level) == fresh.hero(1).id);  // coop_avenger.pl: hurt_by/1 adds strength
    // The shipped grunt brain, written for one hero, holds one: the one appraisal ranks first, and the
    // hero who hurt it last gets +0.5, more than the two metres between the heroes' distances.
    std::string text = readSource("tests/levels/coop_avenger.lvl");
    text.erase(text.find("brain.grunt"), std::string("brain.grunt = coop_avenger.pl\n").size());
    const Level shipped = levelFrom(text, std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/coop_shipped.lvl");
    CHECK(afterTheHit(shipped) == fresh.hero(1).id);
}

TEST_CASE("a 4-hero run is the same on 1 and 2 threads, tick for tick", "[coop][threads]") {
    const Level level = sourceLevel("tests/replays/crowd.lvl");
    std::vector<std::uint64_t> hashes[2];
    for (int threads = 1; threads <= 2; ++threads) {
        NpcOptions options;
        options.threads = threads;
        options.minParallelNpcs = 0;  // the workers run even on a small level
        auto sim = coop(level, 4, options);
        std::vector<AutopilotState> pilots;
        for (int p = 0; p < 4; ++p) pilots.push_back(AutopilotState::forPlayer(std::nullopt, p));
        for (int t = 0; t < 600 && sim->outcome() == Outcome::Running; ++t) {
            PlayerInputs in{};
            for (int p = 0; p < 4; ++p) in[static_cast<std::size_t>(p)] = autopilot(sim->world(), pilots[static_cast<std::size_t>(p)], p);
            hashes[threads - 1].push_back(sim->tickPlayers(in));
        }
        if (threads == 2) CHECK(sim->npcs().workerParts() > 0);
    }
    REQUIRE(hashes[0].size() == hashes[1].size());
    for (std::size_t t = 0; t < hashes[0].size(); ++t) {
        INFO("tick " << t);
        REQUIRE(hashes[0][t] == hashes[1][t]);
    }
}

TEST_CASE("input scripts address players, a replay holds one input stream per player", "[coop][replay]") {
    const InputScript s = parseInputScript("30 E\np2 10 W fire\n5 N\nP2 -\n", "s.txt");
    REQUIRE(s.errors.empty());
    CHECK(s.players() == 2);
    CHECK(s.runs == std::vector<InputRun>{{{1, 0}, 30}, {{3, 0}, 5}});
    CHECK(s.runsOf(1) == std::vector<InputRun>{{{5, TickInput::kFire}, 10}, {{0, 0}, 1}});
    CHECK(s.firstLine[1] == 2);
    const InputScript bad = parseInputScript("p5 10 E\n", "bad.txt");
    REQUIRE(bad.errors.size() == 1);
    CHECK(bad.errors[0].col == 1);
    CHECK(bad.errors[0].message == "unknown player 'p5', expected p1 to p4");

    Replay r;
    r.finalTick = 4;
    r.inputs = {{{1, 0}, 4}};
    r.moreInputs = {{{{5, 1}, 4}}, {{{0, 0}, 4}}};
    const std::vector<std::uint8_t> bytes = encodeReplay(r);
    ReplayParse p = parseReplay(bytes, "three.replay");
    REQUIRE(p.replay);
    CHECK(p.replay->players() == 3);
    CHECK(*p.replay == r);
}

TEST_CASE("a replay declaring 9 players is refused as corrupt", "[coop][replay]") {
    Replay r;
    r.finalTick = 1;
    r.inputs = {{{0, 0}, 1}};
    std::vector<std::uint8_t> bytes = encodeReplay(r);
    // The player count follows the final tick: find it by encoding a 2-player replay and comparing.
    Replay r2 = r;
    r2.moreInputs = {{{{0, 0}, 1}}};
    const std::vector<std::uint8_t> two = encodeReplay(r2);
    std::size_t at = 16;
    while (at < bytes.size() && bytes[at] == two[at]) ++at;
    REQUIRE(bytes[at] == 1);
    bytes[at] = 9;
    // Reseal: the checksum covers everything before it.
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i + 8 < bytes.size(); ++i) {
        h ^= bytes[i];
        h *= 1099511628211ull;
    }
    for (int i = 0; i < 8; ++i) bytes[bytes.size() - 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h >> (8 * i));
    const ReplayParse p = parseReplay(bytes, "nine.replay");
    REQUIRE(!p.replay);
    CHECK(p.kind == ReplayError::Corrupt);
    CHECK_THAT(p.error.message, Catch::Contains("declares 9 players, expected 1 to 4"));
}

TEST_CASE("a version 1 replay still reads, as one player's", "[coop][replay]") {
    const std::string bytes = readSource("tests/replays/tutorial.replay");
    REQUIRE(bytes.size() > 16);
    CHECK(bytes[8] == 1);  // the goldens were written before co-op
    const ReplayParse p = parseReplay(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), "tutorial.replay");
    REQUIRE(p.replay);
    CHECK(p.replay->players() == 1);
}

TEST_CASE("level convert keeps every hero start, both ways", "[coop][level]") {
    const Level level = levelFrom("health_drain = 0\nmap:\n########\n#@.@.@.#\n#.@...X#\n########\n");
    REQUIRE(level.moreHeroStarts.size() == 3);
    const LevelParse back = parseLevel(writeLevelText(level), "back.lvl");
    REQUIRE(back.level);
    CHECK(back.level->heroX == level.heroX);
    CHECK(back.level->moreHeroStarts == level.moreHeroStarts);
    const Level tmx = tiledLevel(writeTmx(level, "../../assets/tiled/deixis.tsx"), "coop.tmx");
    CHECK(tmx.heroX == level.heroX);
    CHECK(tmx.moreHeroStarts == level.moreHeroStarts);
}

}  // namespace deixis::game
