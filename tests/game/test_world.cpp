// World rule tests: movement and walls, doors and keys, pickups, bolts, ice blocks, drain, generators, eggs, endings.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim_fixture.hpp"

using namespace deixis::game;
using deixis::game::testing::countOf;
using deixis::game::testing::firstOf;
using deixis::game::testing::levelFrom;
using deixis::game::testing::run;

namespace {

constexpr TickInput kEast{1, 0};
constexpr TickInput kFire{0, TickInput::kFire};
constexpr TickInput kUse{0, TickInput::kUse};

}  // namespace

TEST_CASE("the hero walks east into a wall and stops against it", "[world]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n#######\n#@....#\n#######\n"));
    World& w = sim->world();
    const Vec2 start = w.hero().position;
    CHECK(start.x == 1.5f);
    CHECK(start.y == 1.5f);
    run(*sim, 120, kEast);
    const HeroView h = w.hero();
    // The wall's face is at x = 6; the hero's radius keeps its centre just short of it.
    CHECK(h.position.x > 6.0f - w.params().heroRadius - 0.05f);
    CHECK(h.position.x <= 6.0f - w.params().heroRadius + 0.01f);
    CHECK(std::fabs(h.position.y - 1.5f) < 0.01f);
    run(*sim, 30, TickInput{});
    CHECK(std::fabs(w.hero().velocity.x) < 0.01f);  // stops when the stick is let go
}

TEST_CASE("the hero moves in all eight directions at hero speed", "[world]") {
    const std::string map = "health_drain = 0\nhero_speed = 4\nmap:\n"
                            "###########\n#.........#\n#.........#\n#.........#\n#.........#\n#....@....#\n"
                            "#.........#\n#.........#\n#.........#\n#.........#\n###########\n";
    const Level level = levelFrom(map);
    for (std::uint8_t dir = 1; dir <= 8; ++dir) {
        INFO("direction " << int(dir));
        auto sim = testing::thinking(level);
        World& w = sim->world();
        const Vec2 a = w.hero().position;
        run(*sim, 30, TickInput{dir, 0});
        const Vec2 b = w.hero().position;
        const MoveVector m = moveVector(dir);
        const float dx = b.x - a.x, dy = b.y - a.y;
        const float dist = std::sqrt(dx * dx + dy * dy);
        CHECK(dist > 1.5f);   // half a second at 4 m/s, minus the short acceleration
        CHECK(dist < 2.05f);
        CHECK((dx * m.x + dy * m.y) / dist > 0.999f);
        CHECK(w.hero().facing.x == m.x);
        CHECK(w.hero().facing.y == m.y);
        const Vec2 v = w.hero().velocity;
        CHECK(std::sqrt(v.x * v.x + v.y * v.y) == Approx(4.0f).epsilon(0.01));
    }
}

TEST_CASE("a door blocks the hero until a key opens it, and the key is used up", "[world][doors]") {
    SECTION("no key: the door is a wall") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n#########\n#@..D..$#\n#########\n"));
        World& w = sim->world();
        run(*sim, 120, kEast);
        CHECK(w.hero().position.x < 4.0f - w.params().heroRadius + 0.02f);
        CHECK(w.tile(4, 1) == Tile::Door);
        CHECK(w.hero().score == 0);
    }
    SECTION("with a key: the door opens on touch and the treasure behind it is reachable") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n##########\n#@k..D.$.#\n##########\n"));
        World& w = sim->world();
        run(*sim, 20, kEast);
        CHECK(w.hero().keys == 1);
        CHECK(sim->stats().keysCollected == 1);
        run(*sim, 100, kEast);
        CHECK(w.tile(5, 1) == Tile::Floor);
        CHECK(w.hero().keys == 0);
        CHECK(sim->stats().doorsOpened == 1);
        CHECK(countOf(w, EntityKind::Door) == 0);
        CHECK(w.hero().score == w.params().treasureScore);
    }
    SECTION("one key opens a whole door run") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n######\n#@k.D#\n#...D#\n#...D#\n######\n"));
        World& w = sim->world();
        run(*sim, 90, kEast);
        CHECK(sim->stats().doorsOpened == 3);
        CHECK(w.tile(4, 1) == Tile::Floor);
        CHECK(w.tile(4, 3) == Tile::Floor);
    }
}

TEST_CASE("pickups: treasure scores, food heals up to the cap, a potion powers the hero", "[world][pickups]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nhero_health = 50\nfood_health = 30\nhero_max_health = 100\npotion_time = 2\n"
                      "map:\n#########\n#@$f!ff.#\n#########\n"));
    World& w = sim->world();
    run(*sim, 12, kEast);
    CHECK(w.hero().score == w.params().treasureScore);
    CHECK(sim->stats().treasureCollected == 1);
    run(*sim, 12, kEast);
    CHECK(w.hero().health == 80);
    run(*sim, 12, kEast);
    CHECK(w.hero().poweredTicks > 100);
    CHECK((w.entity(w.hero().id).flags & kFlagPowered) != 0);
    run(*sim, 40, kEast);
    CHECK(w.hero().health == 100);  // 80 + 30 + 30 capped at hero_max_health
    CHECK(sim->stats().foodEaten == 3);
    CHECK(countOf(w, EntityKind::Food) == 0);
    run(*sim, 120);
    CHECK(w.hero().poweredTicks == 0);  // potion_time = 2 s has run out
    CHECK((w.entity(w.hero().id).flags & kFlagPowered) == 0);
}

TEST_CASE("the hero takes a pickup on the tick after its circle first overlaps it", "[world][pickups]") {
    // Pickups have no Box2D fixture; the world tests the overlap where a sensor contact would, at the
    // hero's position as the step began, so a pickup is taken exactly when a sensor would report it.
    auto sim = testing::mindless(levelFrom("health_drain = 0\nmap:\n#########\n#@....$.#\n#########\n"));
    World& w = sim->world();
    const std::uint32_t t = firstOf(w, EntityKind::Treasure);
    const Vec2 tp = w.positionAt(t);
    const float touch = w.params().heroRadius + w.radiusAt(t);
    auto gap = [&](Vec2 p) { return std::hypot(p.x - tp.x, p.y - tp.y); };
    std::vector<Vec2> after{w.hero().position};  // after[k]: the hero after tick k
    int taken = 0;
    for (int k = 1; k <= 120 && taken == 0; ++k) {
        sim->tick(kEast);
        after.push_back(w.hero().position);
        if (!w.aliveAt(t)) taken = k;
    }
    REQUIRE(taken > 2);
    CHECK(w.hero().score == w.params().treasureScore);
    CHECK(gap(after[static_cast<std::size_t>(taken - 1)]) <= touch);  // overlapping as tick `taken` stepped
    CHECK(gap(after[static_cast<std::size_t>(taken - 2)]) > touch);   // not yet one tick before
}

TEST_CASE("bolts fly in the facing direction and damage then kill a monster", "[world][bolts]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_speed = 0\nfire_interval = 0.5\nmap:\n###########\n#@.......g#\n###########\n"));
    World& w = sim->world();
    const std::uint32_t m = firstOf(w, EntityKind::Monster);
    REQUIRE(m != EntityId::kNone);
    const EntityId monster = w.idAt(m);
    const std::int32_t full = w.healthAt(m);
    REQUIRE(full == 2);
    sim->tick(kFire);
    CHECK(countOf(w, EntityKind::Bolt) == 1);
    CHECK(w.entity(firstOf(w, EntityKind::Bolt)).velocity.x > 10.0f);
    bool wounded = false;
    for (int i = 0; i < 90 && w.alive(monster); ++i) {
        sim->tick(kFire);
        if (w.alive(monster) && w.healthAt(m) == full - 1) wounded = true;
    }
    CHECK(wounded);
    CHECK_FALSE(w.alive(monster));
    CHECK(sim->stats().monstersKilled == 1);
    CHECK(w.hero().score == w.params().killScore);
    run(*sim, 60);
    CHECK(countOf(w, EntityKind::Bolt) == 0);  // spent on the wall or fizzled
}

TEST_CASE("bolts fizzle at their range and respect the fire interval", "[world][bolts]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nbolt_range = 3\nfire_interval = 1\nmap:\n####################\n#@.................#\n####################\n"));
    World& w = sim->world();
    for (int i = 0; i < 30; ++i) sim->tick(kFire);
    CHECK(sim->stats().boltsFired == 1);  // one shot per second
    run(*sim, 30);
    CHECK(countOf(w, EntityKind::Bolt) == 0);  // 3 m at 12 m/s is 15 ticks
}

TEST_CASE("a bolt damages and finally destroys a generator, which then stops spawning", "[world][bolts][generators]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\ngenerator_health = 2\ngenerator_interval = 100\nfire_interval = 0.3\n"
                      "map:\n########\n#@....G#\n########\n"));
    World& w = sim->world();
    for (int i = 0; i < 120 && countOf(w, EntityKind::Generator) > 0; ++i) sim->tick(kFire);
    CHECK(countOf(w, EntityKind::Generator) == 0);
    CHECK(sim->stats().generatorsDestroyed == 1);
    CHECK(w.hero().score == w.params().generatorScore);
    CHECK_FALSE(w.grid().occupied(6, 1));
}

TEST_CASE("a pushed ice block slides, crushes a monster in its way and stops at the wall", "[world][blocks]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_speed = 0\nmap:\n###########\n#@=....s..#\n###########\n"));
    World& w = sim->world();
    const std::uint32_t b = firstOf(w, EntityKind::Block);
    REQUIRE(w.grid().occupied(2, 1));
    sim->tick(kUse);
    CHECK((w.flagsAt(b) & kFlagSliding) != 0);
    CHECK_FALSE(w.grid().occupied(2, 1));
    run(*sim, 90);
    CHECK(sim->stats().monstersCrushed == 1);
    CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::SnoBee)] == 0);
    CHECK((w.flagsAt(b) & kFlagSliding) == 0);
    CHECK(w.positionAt(b).x == 9.5f);  // the last cell before the wall
    CHECK(w.positionAt(b).y == 1.5f);
    CHECK(w.grid().occupied(9, 1));
    CHECK(w.hero().score == 5 * w.params().killScore);
}

TEST_CASE("a sliding block blocks sight while it passes, the tile grid alone cannot see it", "[world][blocks][sight]") {
    // The block slides east along row 2, between an observer at (5.5, 3.5) and a target at (5.5, 0.5)...
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n##########\n#........#\n#@=......#\n#........#\n##########\n"));
    World& w = sim->world();
    const std::uint32_t b = firstOf(w, EntityKind::Block);
    const Vec2 eye{5.5f, 3.5f}, far{5.5f, 1.5f};
    CHECK_FALSE(w.slidingBlockNear(eye, far));
    CHECK(w.lineOfSight(eye, far));
    sim->tick(kUse);
    REQUIRE((w.flagsAt(b) & kFlagSliding) != 0);
    bool sawBlocked = false;
    for (int t = 0; t < 60 && (w.flagsAt(b) & kFlagSliding); ++t) {
        sim->tick({});
        const float x = w.positionAt(b).x;
        if (std::fabs(x - 5.5f) < 0.3f) {
            // ...so while it crosses x = 5.5 it is near the line, and Box2D's ray hits it,
            CHECK(w.slidingBlockNear(eye, far));
            CHECK_FALSE(w.lineOfSight(eye, far));
            // unless it is the thing being looked at.
            CHECK(w.lineOfSight(eye, {5.5f, 2.2f}, b));
            sawBlocked = true;
        }
        if (std::fabs(x - 5.5f) > 2.5f) CHECK_FALSE(w.slidingBlockNear(eye, far));
    }
    CHECK(sawBlocked);
}

TEST_CASE("a block pushed by a hero leaning on it slides away", "[world][blocks]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n##########\n#@=......#\n##########\n"));
    World& w = sim->world();
    run(*sim, 30, kEast);  // lean on the block
    const std::uint32_t b = firstOf(w, EntityKind::Block);
    CHECK(w.positionAt(b).x == 2.5f);
    sim->tick(TickInput{1, TickInput::kUse});
    run(*sim, 60);
    CHECK(w.positionAt(b).x == 8.5f);

}

TEST_CASE("a block pushed against another block shatters, an unfaced block does not move", "[world][blocks]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n######\n#@==.#\n#....#\n######\n"));
    World& w = sim->world();
    sim->tick(TickInput{7, 0});  // face south: nothing to push there
    sim->tick(kUse);
    CHECK(countOf(w, EntityKind::Block) == 2);
    sim->tick(TickInput{1, 0});  // face east
    sim->tick(kUse);
    CHECK(countOf(w, EntityKind::Block) == 1);
    CHECK_FALSE(w.grid().occupied(2, 2));
    CHECK(w.grid().occupied(3, 2));
    CHECK(sim->stats().blocksPushed == 1);
}

TEST_CASE("a sliding block crushes eggs it passes over", "[world][blocks]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\negg_hatch = 100\nmap:\n#########\n#@=..e..#\n#########\n"));
    World& w = sim->world();
    sim->tick(kUse);
    run(*sim, 60);
    CHECK(countOf(w, EntityKind::Egg) == 0);
    CHECK(w.positionAt(firstOf(w, EntityKind::Block)).x == 7.5f);
}

TEST_CASE("health drains over time and food restores it, running out of health ends the run", "[world][health]") {
    auto sim = testing::thinking(levelFrom("hero_health = 20\nhealth_drain = 6\nfood_health = 10\nmap:\n#######\n#@...f#\n#######\n"));
    World& w = sim->world();
    run(*sim, 60);
    CHECK(w.hero().health == 14);  // 6 points per second
    run(*sim, 50, kEast);
    CHECK(sim->stats().foodEaten == 1);
    CHECK(w.hero().health == 14 - 5 + 10);
    run(*sim, 60 * 4);
    CHECK(w.outcome() == Outcome::Died);
    CHECK(w.hero().health == 0);
    const std::uint32_t t = w.tickCount();
    const std::uint64_t h = sim->lastHash();
    CHECK(sim->tick(kEast) == h);  // a finished run no longer changes
    CHECK(w.tickCount() == t);
}

TEST_CASE("monsters touching the hero hurt it, while powered the hero tramples them", "[world][monsters]") {
    SECTION("melee hits repeat at the hit interval") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_damage = 5\nmonster_hit_interval = 0.5\nhero_health = 100\n"
                          "map:\n#######\n#@g...#\n#######\n"));
        World& w = sim->world();
        run(*sim, 60);
        CHECK(w.hero().health <= 90);
        CHECK(w.hero().health >= 80);
        CHECK(sim->stats().damageTaken == 100 - w.hero().health);
    }
    SECTION("a ghost hits once and is gone") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nghost_damage = 10\nmap:\n#######\n#@o...#\n#######\n"));
        World& w = sim->world();
        run(*sim, 60);
        CHECK(w.hero().health == w.params().heroHealth - 10);
        CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::Ghost)] == 0);
    }
    SECTION("powered") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_speed = 0\nmap:\n########\n#@!..g.#\n########\n"));
        World& w = sim->world();
        run(*sim, 60, kEast);
        CHECK(sim->stats().potionsTaken == 1);
        CHECK(sim->stats().monstersKilled == 1);
        CHECK(w.hero().health == w.params().heroHealth);
    }
}

TEST_CASE("grunts chase a hero around a corner and flee it while it is powered", "[world][monsters]") {
    SECTION("chase through an L-shaped corridor") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\nhero_health = 1000\nperception_radius = 20\nmap:\n"
                          "#########\n#@......#\n#######.#\n#######.#\n#######g#\n#########\n"));
        World& w = sim->world();
        // The grunt cannot see round the corner, but it hears the hero in range and closes in.
        run(*sim, 1, TickInput{});
        const EntityId g = w.monsters().front();
        for (int i = 0; i < 60; ++i) sim->tick(kEast);
        int t = 0;
        while (t < 300 && sim->stats().damageTaken == 0) {
            sim->tick(TickInput{});
            ++t;
        }
        CHECK(w.alive(g));
        CHECK(sim->stats().damageTaken > 0);  // it came up the corridor and hit the hero
    }
    SECTION("flee") {
        auto sim = testing::thinking(levelFrom("health_drain = 0\npotion_time = 5\nmap:\n"
                          "##################\n#@!..............#\n#................#\n#.....g..........#\n##################\n"));
        World& w = sim->world();
        run(*sim, 12, kEast);  // drink the potion
        REQUIRE(w.hero().poweredTicks > 0);
        const EntityId g = w.monsters().front();
        auto gap = [&] {
            const Vec2 a = w.hero().position, b = w.positionAt(g.index);
            return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
        };
        const float before = gap();
        int afraid = 0;
        for (int t = 0; t < 60; ++t) {
            sim->tick({});
            afraid += (w.flagsAt(g.index) & kFlagAfraid) != 0;
        }
        CHECK(afraid > 20);  // it runs (and stops running once far enough)
        CHECK(gap() > before + 1.0f);
        run(*sim, 300);  // the potion has worn off: it is not afraid any more
        CHECK((w.flagsAt(g.index) & kFlagAfraid) == 0);
    }
}

TEST_CASE("generators spawn their kind at the interval up to the cap", "[world][generators]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_speed = 0\ngenerator_interval = 0.25\ngenerator_cap = 3\n"
                      "map:\n#########\n#@......#\n#...T...#\n#.......#\n#########\n"));
    World& w = sim->world();
    CHECK(w.monsters().empty());
    run(*sim, 15);
    CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::Thief)] == 1);
    run(*sim, 300);
    CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::Thief)] == 3);
    CHECK(sim->stats().monstersSpawned == 3);
    // The cap counts live children: kill one and the generator replaces it.
    w.requestKill(w.monsters().front());
    run(*sim, 30);
    CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::Thief)] == 3);
    CHECK(sim->stats().monstersSpawned == 4);
}

TEST_CASE("eggs hatch sno-bees after their time", "[world][eggs]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\negg_hatch = 1\nmap:\n#######\n#@..e.#\n#######\n"));
    World& w = sim->world();
    run(*sim, 59);
    CHECK(countOf(w, EntityKind::Egg) == 1);
    run(*sim, 40);  // hatch time plus up to half of it again
    CHECK(countOf(w, EntityKind::Egg) == 0);
    CHECK(w.monsterCounts()[static_cast<int>(MonsterKind::SnoBee)] == 1);
}

TEST_CASE("reaching the exit completes the level, the time limit ends it otherwise", "[world][outcome]") {
    auto doneSim = testing::thinking(levelFrom("map:\n#####\n#@.X#\n#####\n"));
    World& done = doneSim->world();
    for (int i = 0; i < 60 && done.outcome() == Outcome::Running; ++i) doneSim->tick(kEast);
    CHECK(done.outcome() == Outcome::Completed);
    CHECK(std::string(outcomeName(done.outcome())) == "completed");

    auto slowSim = testing::thinking(levelFrom("time_limit = 1\nmap:\n#####\n#@.X#\n#####\n"));
    World& slow = slowSim->world();
    run(*slowSim, 100);
    CHECK(slow.outcome() == Outcome::TimeUp);
    CHECK(slow.tickCount() == 60);
}

TEST_CASE("queries: radius results sorted by distance then id, line of sight blocked by walls and blocks", "[world][queries]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmonster_speed = 0\nmap:\n#########\n#@.$.g..#\n#...#...#\n#$..=.g.#\n#########\n"));
    World& w = sim->world();
    std::vector<Neighbor> near;
    w.queryRadius(w.hero().position, 10.0f, kAllKinds & ~kindBit(EntityKind::Hero), near);
    REQUIRE(near.size() >= 5);
    for (std::size_t i = 1; i < near.size(); ++i) {
        CHECK((near[i - 1].distance < near[i].distance ||
               (near[i - 1].distance == near[i].distance && near[i - 1].id < near[i].id)));
    }
    w.queryRadius(w.hero().position, 2.5f, kindBit(EntityKind::Treasure), near);
    REQUIRE(near.size() == 2);  // (3,3) at 2 m, (1,1) at 2 m: equal distance, id order
    CHECK(near[0].distance == near[1].distance);
    CHECK(near[0].id < near[1].id);
    const Vec2 hero = w.hero().position;
    CHECK(w.lineOfSight(hero, {5.5f, 3.5f}));        // open floor
    CHECK_FALSE(w.lineOfSight({3.5f, 2.5f}, {5.5f, 2.5f}));  // the wall tile at (4, 2)
    CHECK_FALSE(w.lineOfSight({3.5f, 1.5f}, {5.5f, 1.5f}));  // the ice block at (4, 1)
    CHECK(w.lineOfSight({3.5f, 1.5f}, {5.5f, 1.5f}, firstOf(w, EntityKind::Block)));  // unless it is what is looked at
    CHECK(w.lineOfSight(hero, hero));
    w.queryRadius(hero, -1.0f, kAllKinds, near);  // no radius, no answer
    CHECK(near.empty());
    w.queryRadius(hero, NAN, kAllKinds, near);
    CHECK(near.empty());
}

TEST_CASE("a closed door blocks sight and bolts, an opened one neither", "[world][doors][sight]") {
    auto shoot = [](Simulation& sim) {
        sim.tick(kEast);                                  // face east
        for (int t = 0; t < 40; ++t) sim.tick(kFire);     // a few bolts at the grunt 6 m away
        return sim.stats().monstersKilled;
    };
    auto open = testing::mindless(levelFrom("health_drain = 0\nmap:\n##########\n#@k....g.#\n##########\n"));
    CHECK(shoot(*open) == 1);
    auto sim = testing::mindless(levelFrom("health_drain = 0\nmap:\n##########\n#@k..D.g.#\n##########\n"));
    World& w = sim->world();
    const Vec2 eye{4.5f, 1.5f}, far{7.5f, 1.5f};
    CHECK_FALSE(w.lineOfSight(eye, far));
    CHECK(w.lineOfSight(eye, far, firstOf(w, EntityKind::Door)));
    CHECK(shoot(*sim) == 0);
    run(*sim, 60, kEast);  // fetch the key, open the door
    REQUIRE(countOf(w, EntityKind::Door) == 0);
    CHECK(w.lineOfSight(eye, far));
}

TEST_CASE("distance fields route around walls and are shared within a tick", "[world][grid]") {
    auto sim = testing::thinking(levelFrom("health_drain = 0\nmap:\n#######\n#@.#..#\n#..#.$#\n#.....#\n#######\n"));
    World& w = sim->world();
    const DistanceField& f = w.field(FieldTarget::Treasure);
    CHECK(f.at(5, 2) == 0);
    CHECK(f.at(1, 3) == 5);  // around the wall, no corner cutting past (3, 2)
    CHECK(f.at(3, 3) == DistanceField::kUnreachable);
    CHECK(&w.field(FieldTarget::Treasure) == &f);
    const CellPos next = f.downhill(w.grid(), 1, 3);
    CHECK(f.at(next.x, next.y) == 4);
}
