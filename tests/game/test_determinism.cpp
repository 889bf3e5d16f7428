// Determinism: same level + same inputs give the same hash at every tick; one changed input changes it.
#include <catch2/catch.hpp>

#include <vector>

#include "input/autopilot.hpp"
#include "sim_fixture.hpp"

using namespace deixis::game;

namespace {

/// A scripted input stream with plenty of turning, firing and pushing (own RNG, not the world's).
std::vector<TickInput> scriptedInputs(int ticks, std::uint64_t seed) {
    Rng r(seed);
    std::vector<TickInput> in;
    TickInput cur;
    for (int t = 0; t < ticks; ++t) {
        if (r.below(20) == 0) cur.move = static_cast<std::uint8_t>(r.below(9));
        const std::uint32_t b = r.below(4);
        cur.buttons = static_cast<std::uint8_t>(b == 0 ? TickInput::kFire : b == 1 ? TickInput::kUse : 0);
        in.push_back(cur);
    }
    return in;
}

std::vector<std::uint64_t> hashes(const Level& level, const std::vector<TickInput>& inputs) {
    auto sim = testing::thinking(level);
    std::vector<std::uint64_t> out;
    for (const TickInput& in : inputs) out.push_back(sim->tick(in));
    return out;
}

Level shipped(const char* name) { return testing::levelFrom(testing::readSource(name), name); }

}  // namespace

TEST_CASE("two runs of the same level and inputs give identical hashes at every tick", "[determinism]") {
    for (const char* name : {"levels/dungeon.lvl", "levels/icefield.lvl"}) {
        INFO(name);
        const Level level = shipped(name);
        const auto inputs = scriptedInputs(900, 11);
        const auto a = hashes(level, inputs);
        const auto b = hashes(level, inputs);
        REQUIRE(a.size() == b.size());
        int firstDiff = -1;
        for (std::size_t t = 0; t < a.size() && firstDiff < 0; ++t)
            if (a[t] != b[t]) firstDiff = static_cast<int>(t);
        CHECK(firstDiff == -1);
        // The hash really moves: the game is not standing still.
        CHECK(a.front() != a.back());
    }
}

TEST_CASE("one different input changes the hash from that tick on", "[determinism]") {
    const Level level = shipped("levels/tutorial.lvl");
    auto inputs = scriptedInputs(300, 5);
    const auto a = hashes(level, inputs);
    inputs[120].move = static_cast<std::uint8_t>(inputs[120].move % 8 + 1);  // any other direction
    const auto b = hashes(level, inputs);
    for (int t = 0; t < 120; ++t) REQUIRE(a[static_cast<std::size_t>(t)] == b[static_cast<std::size_t>(t)]);
    CHECK(a[120] != b[120]);
    CHECK(a.back() != b.back());
}

TEST_CASE("two runs stepped interleaved in one process stay equal, with the autopilot driving", "[determinism]") {
    const Level level = shipped("levels/dungeon.lvl");
    auto a = testing::thinking(level), b = testing::thinking(level);
    AutopilotState sa, sb;
    for (int t = 0; t < 1200; ++t) {
        const TickInput ia = autopilot(a->world(), sa);
        const TickInput ib = autopilot(b->world(), sb);
        REQUIRE(ia == ib);
        const std::uint64_t ha = a->tick(ia);
        const std::uint64_t hb = b->tick(ib);
        REQUIRE(ha == hb);
    }
    // Generators ran: the dungeon fills with monsters, and per-entity states agree one by one.
    CHECK(a->world().monsters().size() >= 20);
    const auto ea = a->world().entityStates(), eb = b->world().entityStates();
    REQUIRE(ea.size() == eb.size());
    for (std::size_t i = 0; i < ea.size(); ++i) CHECK(ea[i].hash == eb[i].hash);
}

TEST_CASE("the state hash covers positions, score and the RNG", "[determinism]") {
    const Level level = shipped("levels/tutorial.lvl");
    auto a = testing::thinking(level), b = testing::thinking(level);
    CHECK(a->stateHash() == b->stateHash());
    b->world().rng().next();  // only the RNG differs
    CHECK(a->stateHash() != b->stateHash());
    // Only the score differs: the same walk onto a treasure worth one point more.
    const char* map = "health_drain = 0\nmap:\n######\n#@$..#\n######\n";
    auto c = testing::mindless(testing::levelFrom(std::string("treasure_score = 100\n") + map));
    auto s = testing::mindless(testing::levelFrom(std::string("treasure_score = 101\n") + map));
    testing::run(*c, 30, TickInput{1, 0});
    testing::run(*s, 30, TickInput{1, 0});
    REQUIRE(c->world().hero().score == 100);
    REQUIRE(s->world().hero().score == 101);
    CHECK(c->world().hero().position == s->world().hero().position);
    CHECK(c->stateHash() != s->stateHash());
    // One tick of walking north against one of walking east: the hero alone differs (the monsters
    // sensed the hero before the step moved it), and entityStates says so.
    auto d = testing::thinking(level), e = testing::thinking(level);
    d->tick(TickInput{3, 0});
    e->tick(TickInput{1, 0});
    CHECK(d->stateHash() != e->stateHash());
    const auto sd = d->world().entityStates(), se = e->world().entityStates();
    REQUIRE(sd.size() == se.size());
    int differing = 0;
    for (std::size_t i = 0; i < sd.size(); ++i) differing += sd[i].hash != se[i].hash;
    CHECK(differing == 1);
    CHECK(sd[0].view.kind == EntityKind::Hero);
    CHECK(sd[0].hash != se[0].hash);
}

TEST_CASE("a fixed scenario reaches a committed hash in every build type", "[determinism]") {
    // Release and the Debug+ASan/UBSan build must agree bit for bit (replays cross between them).
    // When a change alters the simulation on purpose, update the constant and say why in the commit.
    // The monsters think with the shipped brains, as in the game.
    // Both layouts of the minds' part: Chained (replays of format 1 and 2) keeps the value it had before
    // PerNpc existed, which shows the simulation itself did not change with the hash's layout.
    const Level level = shipped("levels/dungeon.lvl");
    const auto finalHash = [&](MindHash layout) {
        NpcOptions options;
        options.mindHash = layout;
        auto sim = testing::thinking(level, options);
        std::uint64_t h = 0;
        for (const TickInput& in : scriptedInputs(600, 99)) h = sim->tick(in);
        return h;
    };
    const std::uint64_t chained = finalHash(MindHash::Chained), perNpc = finalHash(MindHash::PerNpc);
    INFO("final hashes 0x" << std::hex << chained << " (chained), 0x" << perNpc << " (per NPC)");
    CHECK(chained == 0x21f71dcf95ab5fecull);  // struck/1: grunts and sno-bees attack through the melee; routes round walls
    CHECK(perNpc == 0x660524bdd82272c5ull);   // the minds hashed one NPC at a time (replay format 3)
}

TEST_CASE("with level of detail, a fixed scenario reaches a committed hash in every build type", "[determinism][lod]") {
    // The dungeon with lod_radius 10: monsters leave the Box2D step and rejoin it as the hero walks.
    // Release and Debug must agree here too (the moves on the grid are floats like Box2D's).
    Level level = shipped("levels/dungeon.lvl");
    level.params.lodRadius = 10.0f;
    NpcOptions options;
    options.mindHash = MindHash::Chained;  // the layout the constant was first committed in
    auto sim = testing::thinking(level, options);
    std::uint64_t h = 0;
    int changes = 0;
    bool wasLod = false;
    for (const TickInput& in : scriptedInputs(600, 99)) {
        h = sim->tick(in);
        const std::uint32_t m = testing::firstOf(sim->world(), EntityKind::Monster);
        const bool lod = m != EntityId::kNone && (sim->world().entity(m).flags & kFlagLod) != 0;
        changes += lod != wasLod;
        wasLod = lod;
    }
    INFO("final hash 0x" << std::hex << h);
    CHECK(changes > 0);
    CHECK(h == 0x8ff4f9531e0831dcull);  // lod_radius 10 on the dungeon: the level of detail as first built
}
