// Scenario tests of the role-passing NPCs: purpose-built levels, headless, each asserting what a player sees.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "level/level.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

namespace deixis::game {
namespace {

Level loadLevel(const std::string& relative) {
    const std::string path = std::string(DEIXIS_SOURCE_DIR) + "/" + relative;
    std::string text;
    {
        FILE* f = std::fopen(path.c_str(), "rb");
        REQUIRE(f != nullptr);
        char buf[4096];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
        std::fclose(f);
    }
    LevelParse p = parseLevel(text, path);
    std::string all;
    for (const ai::Diagnostic& d : p.diagnostics) all += ai::format(d) + "\n";
    INFO(all);
    REQUIRE(p.level.has_value());
    return *p.level;
}

/// A run thinking with the shipped brains; fails the test on any diagnostic (warnings included).
std::unique_ptr<Simulation> think(const Level& level, NpcOptions options = {}) {
    const RunFilesLoad load = loadLevelBrains(level);
    std::string all;
    for (const ai::Diagnostic& d : load.diagnostics) all += ai::format(d) + "\n";
    INFO(all);
    REQUIRE(load.diagnostics.empty());
    REQUIRE(load.files);
    return std::make_unique<Simulation>(level, load.files->brains, options);
}

float distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::uint64_t ticksOf(const NpcSystem& npc, const std::string& behavior) {
    for (const auto& [name, n] : npc.behaviorTicks())
        if (name == behavior) return n;
    return 0;
}

std::uint32_t firstMonster(const World& world) {
    REQUIRE(!world.monsters().empty());
    return world.monsters().front().index;
}

std::uint8_t moveToward(Vec2 from, Vec2 to) {
    const float dx = to.x - from.x, dy = to.y - from.y;
    if (std::fabs(dx) < 0.3f && std::fabs(dy) < 0.3f) return 0;
    if (std::fabs(dx) >= std::fabs(dy)) return dx > 0 ? 1 : 5;
    return dy > 0 ? 3 : 7;
}

}  // namespace

TEST_CASE("a grunt reaches the hero through an L-shaped corridor", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_corridor.lvl"));
    World& world = sim->world();
    const std::uint32_t grunt = firstMonster(world);
    const Vec2 start = world.positionAt(grunt);
    REQUIRE(!world.lineOfSight(start, world.hero().position));  // the corner hides the hero
    int reached = -1;
    for (int t = 0; t < 900 && reached < 0; ++t) {
        sim->tick({});
        if (sim->stats().damageTaken > 0) reached = t;
    }
    INFO("grunt ended at " << world.positionAt(grunt).x << "," << world.positionAt(grunt).y);
    REQUIRE(reached >= 0);  // it got round the corner and hit the hero
    CHECK(ticksOf(sim->npcs(), "chase") > 0);
    CHECK(ticksOf(sim->npcs(), "attack") > 0);
}

TEST_CASE("a thief takes the nearest visible treasure, then runs when the hero comes", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_thief.lvl"));
    World& world = sim->world();
    const std::uint32_t thief = firstMonster(world);
    const Vec2 tp = world.positionAt(thief);
    std::uint32_t nearT = EntityId::kNone, farT = EntityId::kNone;
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i) {
        if (!world.aliveAt(i) || world.kindAt(i) != EntityKind::Treasure) continue;
        if (nearT == EntityId::kNone || distance(world.positionAt(i), tp) < distance(world.positionAt(nearT), tp)) {
            farT = nearT;
            nearT = i;
        } else {
            farT = i;
        }
    }
    REQUIRE(nearT != EntityId::kNone);
    REQUIRE(farT != EntityId::kNone);
    const EntityId nearId = world.idAt(nearT), farId = world.idAt(farT);
    int took = -1;
    for (int t = 0; t < 600 && took < 0; ++t) {
        sim->tick({});
        if (world.alive(world.idAt(thief)) && (world.flagsAt(thief) & kFlagCarrying)) took = t;
    }
    REQUIRE(took >= 0);
    CHECK(!world.alive(nearId));  // the nearer one is gone...
    CHECK(world.alive(farId));    // ...the farther one still lies there
    CHECK(sim->stats().treasureCollected == 0);
    CHECK(sim->stats().lootStolen == 1);

    // The hero walks up to 4 m and stops; the thief must run and open the gap to a safe distance.
    bool fled = false, arrived = false;
    float after = 0;
    for (int t = 0; t < 600; ++t) {
        const Vec2 hp = world.hero().position, th = world.positionAt(thief);
        if (distance(hp, th) <= 4.0f) arrived = true;
        sim->tick({arrived ? std::uint8_t{0} : moveToward(hp, th), 0});
        if (world.flagsAt(thief) & kFlagAfraid) fled = true;
        after = distance(world.hero().position, world.positionAt(thief));
        if (fled && arrived && after >= 4.4f) break;
    }
    REQUIRE(arrived);
    CHECK(fled);
    CHECK(ticksOf(sim->npcs(), "flee") > 0);
    CHECK(after >= 4.4f);  // it got away to a safe distance (0.75 x perception) while carrying
    CHECK((world.flagsAt(thief) & kFlagCarrying) != 0);
}

TEST_CASE("every monster flees within a few ticks of a potion and chases again after it", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_potion.lvl"));
    World& world = sim->world();
    REQUIRE(world.monsters().size() == 3);
    // Step onto the potion just east of the start.
    int drank = -1;
    for (int t = 0; t < 60 && drank < 0; ++t) {
        sim->tick({1, 0});
        if (sim->stats().potionsTaken > 0) drank = static_cast<int>(world.tickCount());
    }
    REQUIRE(drank >= 0);
    auto allAfraid = [&] {
        for (const EntityId id : world.monsters())
            if (!(world.flagsAt(id.index) & kFlagAfraid)) return false;
        return true;
    };
    int afraidAt = -1;
    for (int t = 0; t < 10 && afraidAt < 0; ++t) {
        sim->tick({});
        if (allAfraid()) afraidAt = t + 1;
    }
    INFO("ticks until all flee: " << afraidAt);
    REQUIRE(afraidAt > 0);
    REQUIRE(afraidAt <= 5);
    // Potion lasts 2 s; within half a second after it ends nobody is afraid and they chase again.
    const std::uint64_t chaseBefore = ticksOf(sim->npcs(), "chase");
    while (world.hero().poweredTicks > 0) sim->tick({});
    for (int t = 0; t < 30; ++t) sim->tick({});
    for (const EntityId id : world.monsters()) CHECK(!(world.flagsAt(id.index) & kFlagAfraid));
    CHECK(world.monsters().size() == 3);
    CHECK(ticksOf(sim->npcs(), "chase") > chaseBefore);
}

TEST_CASE("a sno-bee steps out of the path of a sliding block", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_slide.lvl"));
    World& world = sim->world();
    const EntityId bee = world.monsters().front();
    sim->tick({1, 0});  // face the block (east)
    sim->tick({0, TickInput::kUse});
    REQUIRE(sim->stats().blocksPushed == 1);
    for (int t = 0; t < 150; ++t) sim->tick({});
    CHECK(world.alive(bee));
    CHECK(sim->stats().monstersCrushed == 0);
    CHECK(ticksOf(sim->npcs(), "avoid") > 0);
}

TEST_CASE("a grunt pushed away from the hero re-fires its approach", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_open.lvl"));
    World& world = sim->world();
    const EntityId grunt = world.monsters().front();
    const NpcSystem& npc = sim->npcs();
    auto gap = [&] { return distance(world.positionAt(grunt.index), world.hero().position); };
    int t = 0;
    while (gap() > 1.2f && t++ < 600) sim->tick({});
    REQUIRE(gap() <= 1.2f);
    // Knock it back hard for a few ticks.
    for (int i = 0; i < 8; ++i) {
        world.setVelocity(grunt, {-25.0f, 0.0f});
        sim->tick({});
    }
    REQUIRE(gap() > 3.0f);
    sim->tick({});
    CHECK(npc.activeBehavior(grunt.index) == "chase");  // nothing told it to: the masks changed
    t = 0;
    while (gap() > 1.2f && t++ < 600) sim->tick({});
    CHECK(gap() <= 1.2f);
}

TEST_CASE("a thief in a room of 200 treasures keeps N slots and still picks one", "[npc]") {
    Level level = loadLevel("tests/levels/npc_hoard.lvl");
    auto sim = think(level);
    World& world = sim->world();
    const EntityId thief = world.monsters().front();
    const NpcSystem& npc = sim->npcs();
    int took = -1;
    int maxUsed = 0;
    for (int t = 0; t < 300 && took < 0; ++t) {
        sim->tick({});
        const auto [slots, used] = npc.memoryUse(thief.index);
        REQUIRE(slots == level.params.wmSlots);
        maxUsed = std::max(maxUsed, used);
        if (world.flagsAt(thief.index) & kFlagCarrying) took = t;
    }
    CHECK(maxUsed == level.params.wmSlots);  // full, never more
    CHECK(took >= 0);
    CHECK(sim->stats().lootStolen == 1);
}

TEST_CASE("a monster fleeing while glancing back keeps moving", "[npc]") {
    auto sim = think(loadLevel("tests/levels/npc_gaze.lvl"));
    World& world = sim->world();
    const EntityId grunt = world.monsters().front();
    while (sim->stats().potionsTaken == 0 && world.tickCount() < 60) sim->tick({1, 0});
    REQUIRE(world.hero().poweredTicks > 0);
    int lookBack = 0, lookAhead = 0, stalled = 0, afraid = 0;
    const Vec2 start = world.positionAt(grunt.index);
    for (int t = 0; t < 150; ++t) {
        sim->tick({});
        REQUIRE(world.alive(grunt));
        const EntityView v = world.entity(grunt.index);
        const Vec2 toHero{world.hero().position.x - v.position.x, world.hero().position.y - v.position.y};
        const float d = std::hypot(toHero.x, toHero.y);
        const float facingHero = (v.facing.x * toHero.x + v.facing.y * toHero.y) / d;
        if (facingHero > 0.5f) ++lookBack;
        if (facingHero < -0.5f) ++lookAhead;
        if (v.flags & kFlagAfraid) {
            ++afraid;
            if (t > 20 && std::hypot(v.velocity.x, v.velocity.y) < 1.0f) ++stalled;
        }
    }
    CHECK(afraid > 60);
    CHECK(lookBack > 0);   // it glanced at the hero...
    CHECK(lookAhead > 0);  // ...and looked where it was running
    CHECK(stalled == 0);   // and never stalled while fleeing
    CHECK(distance(world.positionAt(grunt.index), start) > 4.0f);
    CHECK(ticksOf(sim->npcs(), "look_at") > 0);
}

TEST_CASE("NPC worlds are deterministic", "[npc]") {
    const Level level = loadLevel("tests/levels/npc_potion.lvl");
    auto a = think(level), b = think(level);
    for (int t = 0; t < 240; ++t) {
        const TickInput in{static_cast<std::uint8_t>(t < 40 ? 1 : (t / 30) % 9), 0};
        REQUIRE(a->tick(in) == b->tick(in));
    }
}

}  // namespace deixis::game

namespace deixis::game {
namespace {

// A grunt whose one goal is to touch what `condition` picks; calm(X) holds of the hero.
std::unique_ptr<Simulation> gruntWithGoalOn(const Level& level, const std::string& condition) {
    BrainSource src;
    src.kind = MonsterKind::Grunt;
    src.path = "calm.pl";
    src.text = ":- sensor([hero/1, heard/1, near/1, touching/1]).\n"
               "calm(X) :- hero(X).\n"
               "goal(touching, 2.0, " + condition + ").\n"
               "precondition(touching, [near]).\n"
               "behavior(chase, near, [resource(legs, 2)]).\n"
               "behavior(attack, touching, [resource(legs, 3)]).\n";
    const BrainSetBuild built = compileBrains({src}, level.params.wmSlots);
    for (const ai::Diagnostic& d : built.diagnostics) FAIL_CHECK(ai::format(d));
    REQUIRE(built.ok());
    return std::make_unique<Simulation>(level, built.brains);
}

}  // namespace

TEST_CASE("a goal on \\+ calm keeps a grunt off the calm hero, on calm it chases", "[npc][brains]") {
    // The game runs the goal network the library builds, so a negated condition means "where it does
    // not hold": the hero is calm, so `\+ calm` asserts nothing on it and the grunt stays put.
    const Level level = loadLevel("tests/levels/npc_open.lvl");
    for (const bool negated : {false, true}) {
        INFO((negated ? "\\+ calm" : "calm"));
        auto sim = gruntWithGoalOn(level, negated ? "\\+ calm" : "calm");
        const World& world = sim->world();
        const std::uint32_t grunt = firstMonster(world);
        const float before = distance(world.positionAt(grunt), world.hero().position);
        for (int t = 0; t < 120; ++t) sim->tick({});
        const float after = distance(world.positionAt(grunt), world.hero().position);
        if (negated) {
            CHECK(ticksOf(sim->npcs(), "chase") == 0);
            CHECK(after == Approx(before).margin(0.05));
        } else {
            CHECK(ticksOf(sim->npcs(), "chase") > 30);
            CHECK(after < before - 3.0f);
        }
    }
}

}  // namespace deixis::game
