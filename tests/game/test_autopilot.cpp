// Autopilot tests: it collects treasure, opens doors, shoots, finishes the tutorial; seeded styles vary and repeat.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>
#include <tuple>

#include "input/autopilot.hpp"
#include "scenarios/big_map.hpp"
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

/// What a player of a sweep would compare between runs.
struct RunSummary {
    Outcome outcome;
    std::uint32_t ticks;
    std::int32_t score;
    std::uint64_t hash;
    friend bool operator<(const RunSummary& a, const RunSummary& b) {
        return std::tie(a.outcome, a.ticks, a.score, a.hash) < std::tie(b.outcome, b.ticks, b.score, b.hash);
    }
};

/// A shipped level played as `deixis play` does (its NPC brains installed) by an autopilot of style `seed`.
RunSummary playShipped(const char* level, std::uint64_t seed, int ticks, std::vector<TickInput>* inputs = nullptr) {
    auto sim = testing::thinking(testing::levelFrom(testing::readSource(level), level));
    AutopilotState st(seed);
    for (int t = 0; t < ticks && sim->outcome() == Outcome::Running; ++t) {
        const TickInput in = autopilot(sim->world(), st);
        if (inputs) inputs->push_back(in);
        sim->tick(in);
    }
    return {sim->outcome(), sim->tickCount(), sim->world().hero().score, sim->lastHash()};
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

TEST_CASE("the autopilot changes nothing in the world it reads", "[autopilot]") {
    auto sim = testing::thinking(testing::levelFrom(testing::readSource("levels/dungeon.lvl"), "levels/dungeon.lvl"));
    AutopilotState st(5);
    for (int t = 0; t < 300; ++t) {
        const std::uint64_t hash = sim->stateHashUncached();
        const std::uint64_t rng = sim->world().rng().state();
        const TickInput in = autopilot(sim->world(), st);
        REQUIRE(sim->stateHashUncached() == hash);
        REQUIRE(sim->world().rng().state() == rng);
        sim->tick(in);
    }
}

TEST_CASE("an autopilot seed gives the same run every time", "[autopilot]") {
    std::vector<TickInput> a, b;
    const RunSummary first = playShipped("levels/dungeon.lvl", 42, 1200, &a);
    const RunSummary second = playShipped("levels/dungeon.lvl", 42, 1200, &b);
    CHECK(a == b);
    CHECK(first.hash == second.hash);
    CHECK(first.score == second.score);
}

TEST_CASE("different autopilot seeds play a shipped level differently", "[autopilot]") {
    // Styles differ in what they go for first, how far they shoot, when they eat: over a minute of the
    // tutorial, runs end at different ticks, with different scores or in different states.
    std::set<RunSummary> runs;
    std::set<std::tuple<Outcome, std::uint32_t, std::int32_t>> visible;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const RunSummary r = playShipped("levels/tutorial.lvl", seed, 3600);
        runs.insert(r);
        visible.insert({r.outcome, r.ticks, r.score});
    }
    CHECK(runs.size() == 6);
    CHECK(visible.size() >= 4);  // what a balance sweep reports (outcome, ticks, score) differs too
}

TEST_CASE("seed 0 is the default style, other seeds draw their own", "[autopilot]") {
    const AutopilotStyle def;
    const AutopilotStyle zero = AutopilotStyle::fromSeed(0);
    CHECK(zero.eatBelow == def.eatBelow);
    CHECK(zero.shootRange == def.shootRange);
    CHECK(zero.keepAway == def.keepAway);
    CHECK(zero.preference == def.preference);
    std::set<float> ranges, eats;
    std::set<int> keepAway;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const AutopilotStyle s = AutopilotStyle::fromSeed(seed);
        ranges.insert(s.shootRange);
        eats.insert(s.eatBelow);
        keepAway.insert(s.keepAway);
        CHECK(s.shootRange >= 3.5f);
        CHECK(s.shootRange <= 9.0f);
        CHECK(s.replanTicks >= 15);
        CHECK(s.replanTicks <= 45);
    }
    CHECK(ranges.size() == 20);
    CHECK(eats.size() == 20);
    CHECK(keepAway.size() == 3);
}

TEST_CASE("a cautious autopilot routes around a monster, a reckless one brushes past it", "[autopilot]") {
    // A monster that never moves stands beside the straight line to the treasure; the room is wide enough
    // to walk around it. Nobody shoots, so the monster stays where it is.
    const char* text = "health_drain = 0\nmonster_speed = 0\nperception_radius = 0\nmap:\n"
                       "##############\n"
                       "#............#\n"
                       "#............#\n"
                       "#......g.....#\n"
                       "#@..........$#\n"
                       "#............#\n"
                       "#............#\n"
                       "##############\n";
    auto closest = [&](int keepAway) {
        auto sim = testing::mindless(testing::levelFrom(text));  // the monster stands where it starts
        const World& w = sim->world();
        AutopilotState st;
        st.style.shootRange = 0;
        st.style.keepAway = keepAway;
        const Vec2 m = w.positionAt(testing::firstOf(w, EntityKind::Monster));
        int nearest = 1 << 20;
        for (int t = 0; t < 600 && sim->stats().treasureCollected == 0; ++t) {
            sim->tick(autopilot(w, st));
            const CellPos h = World::cellOf(w.hero().position), mc = World::cellOf(m);
            nearest = std::min(nearest, std::max(std::abs(h.x - mc.x), std::abs(h.y - mc.y)));
        }
        CHECK(sim->stats().treasureCollected == 1);
        return nearest;
    };
    CHECK(closest(0) <= 1);
    CHECK(closest(2) >= 3);
}

TEST_CASE("a hungry style eats before it collects, a greedy one collects first", "[autopilot]") {
    // Food and treasure are equally far. Thresholds are shares of the starting health (60): one style
    // counts 60 as hungry, the other does not.
    const char* text = "health_drain = 0\nhero_health = 60\nhero_max_health = 200\nmap:\n"
                       "###########\n"
                       "#f...@...$#\n"
                       "###########\n";
    auto firstTaken = [&](float eatBelow) {
        auto sim = testing::mindless(testing::levelFrom(text));  // the monster stands where it starts
        const World& w = sim->world();
        AutopilotState st;
        st.style.eatBelow = eatBelow;
        st.style.hungryFoodWeight = 0.25f;
        st.style.foodWeight = 1.5f;
        for (int t = 0; t < 600 && sim->stats().foodEaten == 0 && sim->stats().treasureCollected == 0; ++t)
            sim->tick(autopilot(w, st));
        return sim->stats().foodEaten > 0 ? EntityKind::Food : EntityKind::Treasure;
    };
    CHECK(firstTaken(1.5f) == EntityKind::Food);
    CHECK(firstTaken(0.3f) == EntityKind::Treasure);
}

TEST_CASE("on a large map the autopilot plans locally and rarely searches far", "[autopilot]") {
    BigMapSpec spec;
    spec.width = 200;
    spec.height = 150;
    spec.monsters = 100;
    auto sim = testing::thinking(buildBigMap(spec));
    AutopilotState st;
    const int ticks = 1200;
    for (int t = 0; t < ticks; ++t) sim->tick(autopilot(sim->world(), st));
    // The cost is in the searches: one per plan, most of them over a window around the hero, and plans
    // a few times a second at most rather than every tick.
    CHECK(sim->stats().treasureCollected >= 5);
    CHECK(st.localPlans + st.widePlans + st.mapPlans < static_cast<std::uint32_t>(ticks / 5));
    CHECK(st.widePlans + st.mapPlans <= 3);
}
