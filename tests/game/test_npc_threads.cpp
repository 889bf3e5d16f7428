// NPC phases on several threads: the same world evolves tick for tick identically to one thread.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/task_pool.hpp"
#include "files/files.hpp"
#include "files/named_path.hpp"
#include "input/autopilot.hpp"
#include "npc/npc_system.hpp"
#include "replay/replay.hpp"
#include "replay/replay_run.hpp"
#include "scenarios/arena.hpp"
#include "sim/run_files.hpp"
#include "sim_fixture.hpp"

namespace deixis::game {
namespace {

// Hash after every tick of `ticks` ticks of autopilot play with the NPC phases on `threads` threads,
// their parts on the pool's workers whatever the NPC count (minParallelNpcs 0), so a small level really
// runs on several threads.
std::vector<std::uint64_t> hashes(const Level& level, int threads, int ticks, std::string& stats) {
    NpcOptions options;
    options.threads = threads;
    options.minParallelNpcs = 0;
    auto sim = testing::thinking(level, options);
    AutopilotState pilot;
    std::vector<std::uint64_t> out;
    for (int t = 0; t < ticks && sim->outcome() == Outcome::Running; ++t) out.push_back(sim->tick(autopilot(sim->world(), pilot)));
    for (const auto& [name, n] : sim->npcs().behaviorTicks()) stats += name + "=" + std::to_string(n) + " ";
    stats += "stolen=" + std::to_string(sim->stats().lootStolen);
    stats += " broken=" + std::to_string(sim->stats().blocksBroken);
    if (threads > 1) CHECK(sim->npcs().workerParts() > 0);  // the workers really ran
    return out;
}

Level shipped(const std::string& name) {
    const std::string rel = "levels/" + name + ".lvl";
    return testing::levelFrom(testing::readSource(rel), std::string(DEIXIS_SOURCE_DIR) + "/" + rel);
}

void sameOnTwoThreads(const Level& level, int ticks) {
    std::string one, two;
    const std::vector<std::uint64_t> a = hashes(level, 1, ticks, one);
    const std::vector<std::uint64_t> b = hashes(level, 2, ticks, two);
    REQUIRE(a.size() == b.size());
    for (std::size_t t = 0; t < a.size(); ++t) {
        INFO("first differing tick " << t);
        REQUIRE(a[t] == b[t]);
    }
    CHECK(one == two);
}

/// Re-simulates a committed replay with the NPC phases on `threads` threads, the workers forced on.
VerifyReport verifyOnThreads(const std::string& name, int threads, std::uint64_t& workerParts) {
    const std::string file = std::string(DEIXIS_SOURCE_DIR) + "/tests/replays/" + name + ".replay";
    const std::optional<std::string> bytes = readFile(file);
    REQUIRE(bytes);
    const ReplayParse parse = parseReplay(std::span(reinterpret_cast<const std::uint8_t*>(bytes->data()), bytes->size()), file);
    REQUIRE(parse.replay);
    const NamedPath level = resolveNamedPath(parse.replay->header.levelPath, file, DEIXIS_SOURCE_DIR);  // as `replay` finds it
    REQUIRE(level.ok());
    const RunFilesLoad load = loadRunFiles(level.path);
    REQUIRE(load.files);
    NpcOptions options;
    options.threads = threads;
    options.minParallelNpcs = 0;
    ReplayRunner run(*parse.replay, load.files->level, load.files->brains, options);
    run.run();
    workerParts = run.sim().npcs().workerParts();
    return run.report();
}

}  // namespace

TEST_CASE("TaskPool ranges cover every item once, on aligned boundaries", "[npc][threads]") {
    for (int count : {0, 1, 63, 64, 65, 1000, 4096}) {
        for (int parts : {1, 2, 3}) {
            int next = 0;
            for (int p = 0; p < parts; ++p) {
                const auto [b, e] = TaskPool::range(count, p, parts, 64);
                CHECK(b == next);
                CHECK(e >= b);
                if (e < count) CHECK(e % 64 == 0);
                next = e;
            }
            CHECK(next == count);
        }
    }
    TaskPool pool(2);
    std::vector<int> hit(2, 0);
    for (int round = 0; round < 100; ++round) pool.run([&](int part) { ++hit[static_cast<std::size_t>(part)]; });
    CHECK(hit == std::vector<int>{100, 100});
}

TEST_CASE("every golden replay verifies with its NPCs on 1, 2 and 4 threads", "[npc][threads][replay]") {
    // The committed hashes were recorded on one thread; the workers are forced on even where the
    // level has few monsters, and must really have run.
    for (const char* name : {"tutorial", "dungeon", "icefield", "icefield_patrol", "arena_fight", "crowd", "coop_dungeon", "coop_arena4"}) {
        for (int threads : {1, 2, 4}) {
            INFO(name << " on " << threads << " threads");
            std::uint64_t workerParts = 0;
            const VerifyReport r = verifyOnThreads(name, threads, workerParts);
            CHECK(r.ok);
            CHECK(r.ticks > 0);
            if (threads > 1) CHECK(workerParts > 0);
            if (threads == 1) CHECK(workerParts == 0);
        }
    }
}

TEST_CASE("two NPC threads give the same hashes as one, tick for tick", "[npc][threads]") {
    SECTION("a crowded arena: every kind, treasure and blocks, 1,200 NPCs") {
        ArenaSpec spec;
        spec.npcs = 1200;
        spec.worldObjects = 1500;
        spec.seed = 7;
        sameOnTwoThreads(buildArena(spec), 240);
    }
    SECTION("the dungeon with generators spawning and thieves stealing") {
        sameOnTwoThreads(shipped("dungeon"), 1500);
    }
    SECTION("the icefield: shoves, sliding blocks, sno-bees breaking ice") {
        sameOnTwoThreads(shipped("icefield"), 1500);
    }
}

}  // namespace deixis::game
