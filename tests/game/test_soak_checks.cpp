// The soak benchmark's checks catch what they are for: each is fed a world, a population or a twin that breaks it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "scenarios/arena.hpp"
#include "sim_fixture.hpp"
#include "soak/soak_checks.hpp"

using namespace deixis::game;
using namespace deixis::game::testing;
using deixis::bench::EventCounts;
using deixis::bench::RssTrack;
using deixis::bench::SoakChecker;
using deixis::bench::Violation;

namespace {

/// Runs a check right after the sense phase of a tick (when the populations have taken in the last
/// tick's births and deaths), as the soak does.
struct AfterSense final : TickObserver {
    explicit AfterSense(const Simulation& s) : sim(s) {}
    const Simulation& sim;
    std::optional<std::string> found;
    bool ran = false;
    void phaseDone(TickPhase phase) override {
        if (phase != TickPhase::Sense) return;
        ran = true;
        found = deixis::bench::findPopulationMismatch(sim.npcs(), sim.world());
    }
};

EntityId firstId(const World& world, EntityKind kind) {
    const std::uint32_t i = firstOf(world, kind);
    REQUIRE(i != EntityId::kNone);
    return world.idAt(i);
}

}  // namespace

TEST_CASE("soak: a NaN velocity set through Box2D is a nonfinite violation", "[soak]") {
    auto sim = mindless(levelFrom("health_drain = 0\nmap:\n#########\n#..g@...#\n#########\n"));
    SoakChecker checker;
    checker.beginRun(sim->world());
    sim->tick({});
    checker.afterTick(*sim);
    REQUIRE(checker.violations().total() == 0);

    sim->world().setVelocity(firstId(sim->world(), EntityKind::Monster), {std::numeric_limits<float>::quiet_NaN(), 0});
    const std::optional<std::string> found = deixis::bench::findNonfinite(sim->world());
    REQUIRE(found);
    CHECK_THAT(*found, Catch::Contains("(monster grunt)") && Catch::Contains("velocity (nan, 0)"));
    checker.checkEntities(sim->world());
    CHECK(checker.violations()[Violation::Nonfinite] == 1);
    CHECK(checker.violations()[Violation::OutsideMap] == 0);  // a NaN is nonfinite's, not counted twice
    CHECK_THAT(checker.violations().first[0], Catch::StartsWith("run 1, tick 1: entity "));
}

TEST_CASE("soak: a monster flung through the wall is outside the map", "[soak]") {
    // Continuous collision is off (docs/architecture.md), so 120 m/s carries it through a 1 m wall.
    auto sim = mindless(levelFrom("health_drain = 0\nmap:\n#########\n#g...@..#\n#########\n"));
    SoakChecker checker;
    checker.beginRun(sim->world());
    sim->world().setVelocity(firstId(sim->world(), EntityKind::Monster), {-120, 0});
    for (int t = 0; t < 5 && checker.violations()[Violation::OutsideMap] == 0; ++t) {
        sim->tick({});
        checker.afterTick(*sim);
    }
    CHECK(checker.violations()[Violation::OutsideMap] == 1);
    CHECK_THAT(checker.violations().first[static_cast<int>(Violation::OutsideMap)], Catch::Contains("map 9 x 3"));
    CHECK(checker.violations()[Violation::Nonfinite] == 0);
    CHECK(checker.violations()[Violation::CountMismatch] == 0);
}

TEST_CASE("soak: entity counts follow the events, and a lost event is one mismatch", "[soak]") {
    auto sim = mindless(levelFrom("health_drain = 0\nmap:\n#########\n#$.$@..g#\n#########\n"));
    EventCounts counts;
    counts.add(sim->world().events());  // the level's spawns
    CHECK_FALSE(counts.mismatch(sim->world()));
    CHECK(counts.expected(EntityKind::Treasure) == 2);

    // The tick's Died event taken into account: the counts agree.
    sim->world().requestKill(firstId(sim->world(), EntityKind::Treasure));
    sim->tick({});
    EventCounts kept = counts;
    kept.add(sim->world().events());
    CHECK_FALSE(kept.mismatch(sim->world()));

    // The same tick with its events lost: one mismatch, then the counts start again from the world's.
    const std::optional<std::string> lost = counts.mismatch(sim->world());
    REQUIRE(lost);
    CHECK(*lost == "treasure: 1 live, the events add up to 2");
    CHECK_FALSE(counts.mismatch(sim->world()));

    // Through the checker: counts begun on one world and checked on another are a violation.
    auto fresh = mindless(levelFrom("health_drain = 0\nmap:\n#########\n#$.$@..g#\n#########\n"));
    auto other = mindless(levelFrom("health_drain = 0\nmap:\n#########\n#$.$@.$g#\n#########\n"));
    SoakChecker checker;
    checker.beginRun(fresh->world());
    CHECK(checker.violations().total() == 0);
    other->tick({});
    checker.checkCounts(other->world());
    CHECK(checker.violations()[Violation::CountMismatch] == 1);
}

TEST_CASE("soak: the hero's own Died event ends the run and its entity, and the counts follow", "[soak]") {
    auto sim = mindless(levelFrom("hero_health = 1\nhealth_drain = 60\nmap:\n#######\n#@....#\n#######\n"));
    SoakChecker checker;
    checker.beginRun(sim->world());
    for (int t = 0; t < 10 && sim->outcome() == Outcome::Running; ++t) {
        sim->tick({});
        checker.afterTick(*sim);
    }
    REQUIRE(sim->outcome() == Outcome::Died);
    CHECK_FALSE(sim->world().alive(sim->world().hero().id));
    CHECK(checker.violations().total() == 0);
}

TEST_CASE("soak: NPC populations against the world's monsters, valid right after the sense", "[soak]") {
    auto sim = thinking(levelFrom("health_drain = 0\nmap:\n##########\n#g.g.@..g#\n##########\n"));
    sim->tick({});
    CHECK_FALSE(deixis::bench::findPopulationMismatch(sim->npcs(), sim->world()));

    // A monster killed this tick is still thought for until the next sense: out of step in between.
    sim->world().requestKill(firstId(sim->world(), EntityKind::Monster));
    sim->tick({});
    const std::optional<std::string> between = deixis::bench::findPopulationMismatch(sim->npcs(), sim->world());
    REQUIRE(between);
    CHECK(*between == "grunt: 3 NPCs think, the world has 2 live");
    SoakChecker checker;
    checker.afterSense(*sim);
    CHECK(checker.violations()[Violation::PopulationMismatch] == 1);

    AfterSense observer(*sim);
    sim->tick({}, &observer);
    REQUIRE(observer.ran);
    CHECK_FALSE(observer.found);
}

TEST_CASE("soak: a twin on another seed is a hash mismatch, one on the same seed agrees tick for tick", "[soak]") {
    ArenaSpec spec;
    spec.npcs = 40;
    spec.worldObjects = 20;
    spec.generators = 2;
    spec.mortalHero = true;
    const Level level = buildArena(spec);
    Level otherSeed = level;
    otherSeed.params.seed += 1;
    auto a = thinking(level), same = thinking(level), other = thinking(otherSeed);
    SoakChecker checker;
    bool otherAgrees = true;
    for (int t = 0; t < 120; ++t) {
        const std::uint64_t h = a->tick({});
        CHECK(checker.compareTwin(h, same->tick({}), a->tickCount()));
        if (otherAgrees) otherAgrees = checker.compareTwin(h, other->tick({}), a->tickCount());
    }
    CHECK_FALSE(otherAgrees);
    CHECK(checker.violations()[Violation::HashMismatch] == 1);
    CHECK_THAT(checker.violations().first[static_cast<int>(Violation::HashMismatch)], Catch::Contains(", the twin's "));

    CHECK(checker.compareCache(a->lastHash(), a->stateHashUncached(), a->tickCount()));
    CHECK_FALSE(checker.compareCache(0x1234, 0x5678, a->tickCount()));
    CHECK(checker.violations()[Violation::HashCache] == 1);
    CHECK_THAT(checker.violations().first[static_cast<int>(Violation::HashCache)],
               Catch::Contains("cached hash 0000000000001234, rehashed 0000000000005678"));
}

TEST_CASE("soak: RSS growth compares medians of windows after the warm-up", "[soak]") {
    RssTrack flat(100), leak(100), spike(100);
    for (std::uint64_t tick = 0; tick <= 1000; tick += 10) {
        flat.sample(tick, tick < 100 ? 9'000'000 : 1'000'000);  // the warm-up's own size is not judged
        leak.sample(tick, 1'000'000 + 100 * tick);
        spike.sample(tick, tick == 500 || tick == 990 ? 50'000'000 : 1'000'000);
    }
    CHECK(flat.judged() == 91);
    CHECK(flat.growth() == 0);
    CHECK(flat.baseline() == 1'000'000);
    // 100 bytes a tick: the last tenth's median (tick 960) against the first tenth's (tick 140).
    CHECK(leak.growth() == 100 * (960 - 140));
    CHECK(spike.growth() == 0);  // one sample on a spike, even among the last ones, is not growth

    RssTrack reserved(0);
    reserved.reserve(1000);  // room made, nothing sampled
    CHECK(reserved.samples().empty());
    CHECK(reserved.growth() == 0);

    RssTrack short_(100);
    short_.sample(200, 5);
    CHECK(short_.growth() == 0);  // one judged sample: nothing to compare

    CHECK(deixis::bench::residentBytes() > 0);
    CHECK(deixis::bench::peakResidentBytes() >= deixis::bench::residentBytes() / 2);
}
