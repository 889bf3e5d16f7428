// Co-op credit and blame: thieves rob whichever hero carries loot, bolts credit their own shooter.
#include <catch2/catch.hpp>

#include <string>

#include "sim_fixture.hpp"

namespace deixis::game {
namespace {

using testing::levelFrom;
using testing::readSource;

PlayerInputs only(int player, TickInput in) {
    PlayerInputs all{};
    all[static_cast<std::size_t>(player)] = in;
    return all;
}

void runPlayers(Simulation& sim, int ticks, const PlayerInputs& in) {
    for (int t = 0; t < ticks; ++t) sim.tickPlayers(in);
}

EntityId firstMonster(const World& world) {
    const std::uint32_t m = testing::firstOf(world, EntityKind::Monster);
    REQUIRE(m != EntityId::kNone);
    return world.idAt(m);
}

}  // namespace

TEST_CASE("a thief robs a hero of a key first, else of a treasure's worth of score, and drops it where it dies",
          "[coop][thief]") {
    // Player 2 (the lower row) walks east over a key and a treasure; the thief stands (no brains):
    // the theft is the world's rule, called as the NPC system's hands would.
    const Level level = levelFrom("health_drain = 0\nbolt_range = 20\nmap:\n##########\n#@....t..#\n#@k$.....#\n##########\n");
    Simulation sim(level, nullptr, {}, 2);
    World& world = sim.world();
    runPlayers(sim, 40, only(1, {1, 0}));
    REQUIRE(world.hero(1).keys == 1);
    REQUIRE(world.hero(1).score == level.params.treasureScore);
    const EntityId thief = firstMonster(world);
    CHECK_FALSE(world.stealLoot(thief, world.hero(0).id));  // player 1 has nothing on it
    REQUIRE(world.stealLoot(thief, world.hero(1).id));      // the key goes first
    CHECK(world.hero(1).keys == 0);
    CHECK(world.hero(1).score == level.params.treasureScore);
    CHECK((world.flagsAt(thief.index) & kFlagCarrying) != 0);
    CHECK_FALSE(world.stealLoot(thief, world.hero(1).id));  // a thief carries one thing at a time

    // Player 1 (the upper row, facing east) shoots it: the kill is player 1's, the key falls.
    std::uint32_t firstTick = world.tickCount();
    bool dropped = false;
    for (int t = 0; t < 120 && world.alive(thief); ++t) {
        sim.tickPlayers(only(0, {0, TickInput::kFire}));
        for (const WorldEvent& e : world.events())
            if (e.kind == EventKind::Spawned && e.cause == Cause::Dropped && e.subjectKind == EntityKind::Key) dropped = true;
    }
    INFO("from tick " << firstTick);
    REQUIRE_FALSE(world.alive(thief));
    CHECK(dropped);
    CHECK(sim.stats().heroes[0].monstersKilled == 1);
    CHECK(sim.stats().heroes[1].monstersKilled == 0);
    CHECK(world.hero(0).score == level.params.killScore);
}

TEST_CASE("a robber thief goes for the hero with loot on it, not the one without", "[coop][thief][npc]") {
    const std::string path = std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/coop_robber.lvl";
    const Level level = levelFrom(readSource("tests/levels/coop_robber.lvl"), path);
    Simulation sim(level, testing::levelBrains(level), {}, 2);
    // Player 2 steps up into the alcove for the treasure and back down.
    runPlayers(sim, 20, only(1, {3, 0}));
    runPlayers(sim, 20, only(1, {7, 0}));
    REQUIRE(sim.world().hero(1).score == level.params.treasureScore);
    int robbedAt = -1;
    for (int t = 0; t < 1800 && robbedAt < 0; ++t) {
        sim.tickPlayers({});
        if (sim.stats().heroes[1].timesRobbed > 0) robbedAt = static_cast<int>(sim.tickCount());
    }
    REQUIRE(robbedAt > 0);
    const RunStats& s = sim.stats();
    CHECK(s.heroes[1].pointsRobbed == level.params.treasureScore);
    CHECK(s.heroes[1].keysRobbed == 0);
    CHECK(s.heroes[0].timesRobbed == 0);
    CHECK(sim.world().hero(1).score == 0);
    CHECK(s.lootStolen == 1);
}

TEST_CASE("damage, kills and generators are credited to the hero whose bolt did it", "[coop]") {
    // Player 2 (the lower row) shoots east at a grunt (2 hit points) and a generator behind it.
    const Level level = levelFrom(
        "health_drain = 0\nbolt_range = 20\ngenerator_health = 2\ngenerator_interval = 1000\nmap:\n"
        "###########\n#@........#\n#@...g..G.#\n###########\n");
    Simulation sim(level, nullptr, {}, 2);
    for (int t = 0; t < 300 && testing::countOf(sim.world(), EntityKind::Generator) > 0; ++t)
        sim.tickPlayers(only(1, {0, TickInput::kFire}));
    const RunStats& s = sim.stats();
    CHECK(testing::countOf(sim.world(), EntityKind::Monster) == 0);
    CHECK(testing::countOf(sim.world(), EntityKind::Generator) == 0);
    CHECK(s.heroes[1].monstersKilled == 1);
    CHECK(s.heroes[1].generatorsDestroyed == 1);
    CHECK(s.heroes[1].damageDealt == 4);  // 2 on the grunt, 2 on the generator
    CHECK(s.heroes[0].damageDealt == 0);
    CHECK(s.heroes[0].monstersKilled == 0);
    CHECK(sim.world().hero(0).score == 0);
    CHECK(sim.world().hero(1).score == level.params.killScore + level.params.generatorScore);
}

}  // namespace deixis::game
