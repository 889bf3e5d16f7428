// Autopilot tests: it collects treasure, opens doors with keys, shoots monsters and finishes the tutorial.
#include <catch2/catch.hpp>

#include "input/autopilot.hpp"
#include "sim_fixture.hpp"

using namespace deixis::game;

namespace {

int runAutopilot(Simulation& sim, int maxTicks, const std::function<bool(const RunStats&)>& done) {
    AutopilotState st;
    for (int t = 0; t < maxTicks; ++t) {
        if (done(sim.stats()) || sim.outcome() != Outcome::Running) return t;
        sim.tick(autopilot(sim.world(), st));
    }
    return maxTicks;
}

}  // namespace

TEST_CASE("the autopilot collects treasure in the tutorial level quickly", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom(testing::readSource("levels/tutorial.lvl"), "levels/tutorial.lvl"));
    const int t = runAutopilot(*sim, 600, [](const RunStats& x) { return x.treasureCollected >= 1; });
    CHECK(t < 600);
    CHECK(sim->world().hero().score >= sim->world().params().treasureScore);
}

TEST_CASE("the autopilot clears the tutorial: most treasure, then the exit", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom(testing::readSource("levels/tutorial.lvl"), "levels/tutorial.lvl"));
    runAutopilot(*sim, 180 * 60, [](const RunStats&) { return false; });
    CHECK(sim->outcome() == Outcome::Completed);
    CHECK(sim->stats().treasureCollected >= 5);
}

TEST_CASE("the autopilot fetches a key to open a door between it and the treasure", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom("health_drain = 0\nmap:\n#########\n#@..#..$#\n#...D...#\n#k..#...#\n#########\n"));
    runAutopilot(*sim, 900, [](const RunStats& x) { return x.treasureCollected >= 1; });
    CHECK(sim->stats().keysCollected == 1);
    CHECK(sim->stats().doorsOpened == 1);
    CHECK(sim->stats().treasureCollected == 1);
}

TEST_CASE("the autopilot shoots a monster that comes into view", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom("health_drain = 0\nmap:\n############\n#@.........#\n#..........#\n#.........g#\n############\n"));
    runAutopilot(*sim, 600, [](const RunStats& x) { return x.monstersKilled >= 1; });
    CHECK(sim->stats().monstersKilled == 1);
    CHECK(sim->stats().boltsFired >= 2);
}

TEST_CASE("the autopilot pushes an ice block at an aligned sno-bee", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom("health_drain = 0\nmonster_speed = 0\nperception_radius = 0\n"
                               "map:\n###########\n#.@=....s.#\n#.........#\n###########\n"));
    runAutopilot(*sim, 300, [](const RunStats& x) { return x.monstersCrushed >= 1; });
    CHECK(sim->stats().monstersCrushed == 1);
}
