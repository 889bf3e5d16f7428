// Simulation level of detail (lod_radius): far monsters leave the Box2D step, move on the grid, rejoin near a hero.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/arena.hpp"
#include "sim_fixture.hpp"
#include "tiled_fixture.hpp"

namespace deixis::game {
namespace {

// A corridor 40 cells long: the hero at its west end, one grunt 30 m east of it, a wall across the
// corridor 4 cells past the grunt (column 37, the whole corridor's height). lod_radius 8: the grunt starts far.
const char* kCorridor =
    "lod_radius = 8\n"
    "time_limit = 0\n"
    "health_drain = 0\n"
    "map:\n"
    "##########################################\n"
    "#....................................#...#\n"
    "#.@..............................g...#...#\n"
    "#....................................#...#\n"
    "##########################################\n"
    "##########################################\n";

bool isLod(const World& world, std::uint32_t i) { return (world.entity(i).flags & kFlagLod) != 0; }

TEST_CASE("lod: a far monster leaves the Box2D step and rejoins it when the hero comes near", "[lod]") {
    const Level level = testing::levelFrom(kCorridor);
    auto sim = testing::mindless(level);
    const World& world = sim->world();
    const std::uint32_t grunt = testing::firstOf(world, EntityKind::Monster);
    REQUIRE(grunt != EntityId::kNone);
    sim->tick({});
    CHECK(isLod(world, grunt));
    // Its body is gone from the step, and so are the wall chunks round it, which nothing else needs.
    Level off = level;
    off.params.lodRadius = 0;
    auto dynamic = testing::mindless(off);
    dynamic->tick({});
    CHECK_FALSE(isLod(dynamic->world(), grunt));
    const int bodiesFar = world.box2dBodyCount();
    CHECK(bodiesFar < dynamic->world().box2dBodyCount());
    // The hero walks east; the grunt rejoins once within 8 m, and stays in while the hero is near.
    TickInput east;
    east.move = 1;
    int rejoinedAt = -1;
    for (int t = 0; t < 600 && rejoinedAt < 0; ++t) {
        sim->tick(east);
        if (!isLod(world, grunt)) rejoinedAt = t;
    }
    REQUIRE(rejoinedAt >= 0);
    const Vec2 h = world.hero().position, g = world.entity(grunt).position;
    CHECK(std::hypot(g.x - h.x, g.y - h.y) < 8.0f + 0.2f);
}

TEST_CASE("lod: between the radius and radius + hysteresis a monster keeps its state", "[lod]") {
    // Back in the step within 8 m; off it again only beyond 8 + kLodHysteresis m.
    const Level level = testing::levelFrom(kCorridor);
    auto sim = testing::mindless(level);
    const World& world = sim->world();
    const std::uint32_t grunt = testing::firstOf(world, EntityKind::Monster);
    TickInput east, west;
    east.move = 1;
    west.move = 5;
    auto distance = [&] {
        const Vec2 h = world.hero().position, g = world.entity(grunt).position;
        return std::hypot(g.x - h.x, g.y - h.y);
    };
    for (int t = 0; t < 600 && (isLod(world, grunt) || t == 0); ++t) sim->tick(east);
    REQUIRE_FALSE(isLod(world, grunt));
    bool leftAgain = false;
    for (int t = 0; t < 600 && !leftAgain; ++t) {
        sim->tick(west);
        leftAgain = isLod(world, grunt);
        if (!leftAgain) continue;
        CHECK(distance() > 8.0f + kLodHysteresis - 0.01f);
    }
    CHECK(leftAgain);
}

TEST_CASE("lod: a monster off the step never passes through a wall", "[lod]") {
    const Level level = testing::levelFrom(kCorridor);
    auto sim = testing::mindless(level);
    World& world = sim->world();
    const std::uint32_t grunt = testing::firstOf(world, EntityKind::Monster);
    sim->tick({});
    REQUIRE(isLod(world, grunt));
    const float wallX = 37.0f;  // the west face of the wall across the corridor (column 37)
    const float r = world.entity(grunt).radius;
    const Vec2 start = world.entity(grunt).position;
    float maxX = 0;
    for (int t = 0; t < 240; ++t) {
        // Straight at the wall, then slanting into it: it stops at the wall, slides along it.
        world.setVelocity(world.idAt(grunt), t < 120 ? Vec2{3.0f, 0.0f} : Vec2{3.0f, 1.5f});
        sim->tick({});
        REQUIRE(isLod(world, grunt));
        maxX = std::fmax(maxX, world.entity(grunt).position.x);
    }
    CHECK(maxX <= wallX - (r - 0.05f) + 1e-4f);
    CHECK(maxX > wallX - r - 0.2f);  // it did get there
    // The slanted push slid it along the wall (+y) until the corridor's side wall stopped it there too.
    const Vec2 p = world.entity(grunt).position;
    CHECK(p.y > start.y + 0.5f);
    CHECK(p.y < start.y + 1.5f);  // inside the corridor: rows start.y - 1 .. start.y + 1 are floor
    CHECK(world.entity(grunt).velocity.x == 0.0f);
}

// Hash after every tick of an arena whose monsters mostly start far from the hero (lod_radius 12),
// with the NPC phases on `threads` threads (their parts on the workers whatever the count).
std::vector<std::uint64_t> arenaHashes(float lodRadius, int threads, int ticks, double* lodShare = nullptr) {
    ArenaSpec spec;
    spec.npcs = 700;
    spec.worldObjects = 200;
    Level level = buildArena(spec);
    level.params.lodRadius = lodRadius;
    level.params.velocityIterations = 4;
    level.params.positionIterations = 2;
    NpcOptions options;
    options.threads = threads;
    options.minParallelNpcs = 0;
    auto sim = testing::thinking(level, options);
    std::vector<std::uint64_t> out;
    for (int t = 0; t < ticks; ++t) out.push_back(sim->tick({}));
    if (lodShare) {
        int far = 0;
        for (const EntityId id : sim->world().monsters()) far += isLod(sim->world(), id.index) ? 1 : 0;
        *lodShare = static_cast<double>(far) / static_cast<double>(sim->world().monsters().size());
    }
    return out;
}

TEST_CASE("lod: the same hashes on 1 and 2 threads, and the level of detail is in the hash", "[lod][thread]") {
    double share = 0;
    const std::vector<std::uint64_t> one = arenaHashes(12.0f, 1, 150, &share);
    const std::vector<std::uint64_t> two = arenaHashes(12.0f, 2, 150);
    CHECK(share > 0.5);  // most of the arena is far from the hero
    REQUIRE(one.size() == two.size());
    for (std::size_t t = 0; t < one.size(); ++t) {
        INFO("first differing tick " << t);
        REQUIRE(one[t] == two[t]);
    }
    // The same arena without level of detail (and with today's iterations) is another run.
    CHECK(arenaHashes(0.0f, 1, 2).back() != one[1]);
}

TEST_CASE("lod: lod_radius and the solver iterations are level keys and Tiled map properties", "[lod][level]") {
    const LevelParse bad = parseLevel("lod_radius = -1\nvelocity_iterations = 0\nmap:\n###\n#@#\n###\n", "bad.lvl");
    REQUIRE(bad.diagnostics.size() >= 2);
    CHECK_THAT(ai::format(bad.diagnostics[0]), Catch::Contains("bad.lvl:1:") && Catch::Contains("0..10000"));
    CHECK_THAT(ai::format(bad.diagnostics[1]), Catch::Contains("bad.lvl:2:") && Catch::Contains("1..20"));
    CHECK_FALSE(bad.level);
    const Level tmx = testing::tiledLevel(testing::tmxMap({{"######", "#@.$g#", "#..kX#", "######"}},
                                                          "  <property name=\"lod_radius\" type=\"float\" value=\"12.5\"/>\n"
                                                          "  <property name=\"position_iterations\" type=\"int\" value=\"2\"/>\n"),
                                          "lod.tmx");
    CHECK(tmx.params.lodRadius == 12.5f);
    CHECK(tmx.params.positionIterations == 2);
    CHECK(tmx.params.velocityIterations == kVelocityIterations);
    CHECK(Level{}.params.lodRadius == 0.0f);  // off unless a level asks
}

}  // namespace
}  // namespace deixis::game
