// Monsters that go round walls and keep attacking in melee: what a designer sees in the F1 labels and stats.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "sim_fixture.hpp"

namespace deixis::game {
namespace {

using testing::levelFrom;
using testing::thinking;

std::uint64_t ticksOf(const NpcSystem& npc, const std::string& behavior) {
    for (const auto& [name, n] : npc.behaviorTicks())
        if (name == behavior) return n;
    return 0;
}

// The hero stands still south of a wall; the grunt starts right across it, where it hears the hero
// (2 m away) but cannot see it. The only way round is the gap five tiles east.
const char* kWallLevel = R"(name = Wall with a gap
seed = 3
perception_radius = 7
time_limit = 120

map:
##############
#............#
#............#
#....g.......#
##########.###
#....@.......#
#............#
##############
)";

}  // namespace

TEST_CASE("a grunt that hears the hero through a wall goes round by the gap and hits it", "[npc][route]") {
    auto sim = thinking(levelFrom(kWallLevel));
    World& world = sim->world();
    const std::uint32_t grunt = world.monsters().front().index;
    REQUIRE(!world.lineOfSight(world.positionAt(grunt), world.hero().position));
    int firstHit = -1;
    for (int t = 0; t < 10 * 60 && firstHit < 0; ++t) {
        sim->tick({});
        if (sim->stats().damageTaken > 0) firstHit = t;
    }
    INFO("grunt ended at " << world.positionAt(grunt).x << "," << world.positionAt(grunt).y);
    REQUIRE(firstHit >= 0);       // within 10 s of game time (the way round is about 12 m at 2.4 m/s)
    CHECK(firstHit < 8 * 60);
    CHECK(ticksOf(sim->npcs(), "chase") > 0);
}

TEST_CASE("a grunt hitting the hero in melee is attacking the whole time, as labels and stats say", "[npc][melee]") {
    auto sim = thinking(levelFrom(R"(name = Melee
seed = 5
time_limit = 120

map:
#########
#.......#
#.@..g..#
#.......#
#########
)"));
    World& world = sim->world();
    const std::uint32_t grunt = world.monsters().front().index;
    // Walk up to the hero (a few ticks), then count from the first blow on.
    int firstHit = -1;
    for (int t = 0; t < 5 * 60 && firstHit < 0; ++t) {
        sim->tick({});
        if (sim->stats().damageTaken > 0) firstHit = t;
    }
    REQUIRE(firstHit >= 0);
    const std::uint64_t attackBefore = ticksOf(sim->npcs(), "attack");
    const int window = 4 * 60;
    int attacking = 0, touching = 0;
    for (int t = 0; t < window; ++t) {
        sim->tick({});
        const Vec2 d{world.positionAt(grunt).x - world.hero().position.x, world.positionAt(grunt).y - world.hero().position.y};
        if (std::hypot(d.x, d.y) <= world.radiusAt(grunt) + world.radiusAt(world.hero().id.index) + 0.05f) ++touching;
        if (sim->npcs().activeBehavior(grunt).find("attack") != std::string::npos) ++attacking;
    }
    INFO("touching " << touching << " of " << window << " ticks, attack label on " << attacking);
    CHECK(touching > window * 8 / 10);     // it stays on the hero...
    CHECK(attacking > window * 9 / 10);    // ...and the label says attack, not idle, while it hits
    CHECK(ticksOf(sim->npcs(), "attack") - attackBefore == static_cast<std::uint64_t>(attacking));  // stats agree
    CHECK(sim->stats().damageTaken >= 7 * 5);  // 4 s of blows every 0.5 s (5 hp each by default)
}

}  // namespace deixis::game
