// Autopilot tests: it collects treasure, opens doors with keys, shoots monsters and finishes the tutorial.
#include <catch2/catch.hpp>

#include "input/autopilot.hpp"
#include "sim_fixture.hpp"

using namespace deixis::game;

namespace {

int runAutopilot(World& w, int maxTicks, const std::function<bool(const World&)>& done) {
    AutopilotState st;
    for (int t = 0; t < maxTicks; ++t) {
        if (done(w) || w.outcome() != Outcome::Running) return t;
        w.tick(autopilot(w, st));
    }
    return maxTicks;
}

}  // namespace

TEST_CASE("the autopilot collects treasure in the tutorial level quickly", "[autopilot]") {
    World w(testing::levelFrom(testing::readSource("levels/tutorial.lvl"), "levels/tutorial.lvl"));
    const int t = runAutopilot(w, 600, [](const World& x) { return x.stats().treasureCollected >= 1; });
    CHECK(t < 600);
    CHECK(w.hero().score >= w.params().treasureScore);
}

TEST_CASE("the autopilot clears the tutorial: most treasure, then the exit", "[autopilot]") {
    World w(testing::levelFrom(testing::readSource("levels/tutorial.lvl"), "levels/tutorial.lvl"));
    runAutopilot(w, 180 * 60, [](const World&) { return false; });
    CHECK(w.outcome() == Outcome::Completed);
    CHECK(w.stats().treasureCollected >= 5);
}

TEST_CASE("the autopilot fetches a key to open a door between it and the treasure", "[autopilot]") {
    World w(testing::levelFrom("health_drain = 0\nmap:\n#########\n#@..#..$#\n#...D...#\n#k..#...#\n#########\n"));
    runAutopilot(w, 900, [](const World& x) { return x.stats().treasureCollected >= 1; });
    CHECK(w.stats().keysCollected == 1);
    CHECK(w.stats().doorsOpened == 1);
    CHECK(w.stats().treasureCollected == 1);
}

TEST_CASE("the autopilot shoots a monster that comes into view", "[autopilot]") {
    World w(testing::levelFrom("health_drain = 0\nmap:\n############\n#@.........#\n#..........#\n#.........g#\n############\n"));
    runAutopilot(w, 600, [](const World& x) { return x.stats().monstersKilled >= 1; });
    CHECK(w.stats().monstersKilled == 1);
    CHECK(w.stats().boltsFired >= 2);
}

TEST_CASE("the autopilot pushes an ice block at an aligned sno-bee", "[autopilot]") {
    World w(testing::levelFrom("health_drain = 0\nmonster_speed = 0\nperception_radius = 0\n"
                               "map:\n###########\n#.@=....s.#\n#.........#\n###########\n"));
    runAutopilot(w, 300, [](const World& x) { return x.stats().monstersCrushed >= 1; });
    CHECK(w.stats().monstersCrushed == 1);
}
