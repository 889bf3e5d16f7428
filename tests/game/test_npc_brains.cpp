// The shipped brain files and the brain loader: every brain compiles cleanly and every shipped level thinks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "input/autopilot.hpp"
#include "level/brain_files.hpp"
#include "scenarios/arena.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

namespace deixis::game {
namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string formatAll(const std::vector<ai::Diagnostic>& ds) {
    std::string all;
    for (const ai::Diagnostic& d : ds) all += ai::format(d) + "\n";
    return all;
}

Level parsed(const std::string& path) {
    LevelParse p = parseLevel(readAll(path), path);
    INFO(formatAll(p.diagnostics));
    REQUIRE(p.level.has_value());
    return *p.level;
}

}  // namespace

TEST_CASE("default brains resolve to assets/brains and load with content hashes", "[npc][brains]") {
    Level level;
    level.file = "inline.lvl";
    const BrainFiles files = loadBrainFiles(level);
    INFO(formatAll(files.diagnostics));
    REQUIRE(files.ok());
    REQUIRE(files.brains.size() == kMonsterKindCount);
    for (const BrainSource& b : files.brains) {
        CHECK(b.path == defaultBrainPath(b.kind));
        CHECK(!b.text.empty());
        CHECK(b.hash == hashBytes(b.text));
    }
    CHECK(files.brains[0].hash != files.brains[1].hash);
}

TEST_CASE("a level's brain.<kind> overrides the default; a missing file is an error naming it", "[npc][brains]") {
    Level level;
    level.file = std::string(DEIXIS_SOURCE_DIR) + "/levels/none.lvl";
    level.brains[static_cast<int>(MonsterKind::Grunt)] = "../assets/brains/ghost.pl";  // relative to the level
    level.brains[static_cast<int>(MonsterKind::Thief)] = "no/such/brain.pl";
    const BrainFiles files = loadBrainFiles(level);
    REQUIRE(!files.ok());
    REQUIRE(files.diagnostics.size() == 1);
    CHECK(files.diagnostics[0].message.find("no/such/brain.pl") != std::string::npos);
    CHECK(files.diagnostics[0].message.find("thief") != std::string::npos);
    REQUIRE(files.brains[0].kind == MonsterKind::Grunt);
    CHECK(files.brains[0].text == readAll(defaultBrainPath(MonsterKind::Ghost)));
}

TEST_CASE("every shipped brain compiles without a warning and names only known sensors", "[npc][brains]") {
    const Level level = buildArena({});
    const BrainFiles files = loadBrainFiles(level);
    REQUIRE(files.ok());
    const BrainSetBuild built = compileBrains(files.brains, level.params.wmSlots);
    INFO(formatAll(built.diagnostics));
    CHECK(built.diagnostics.empty());
    REQUIRE(built.ok());
    Simulation sim(level, built.brains);
    for (int k = 0; k < kMonsterKindCount; ++k) CHECK(sim.npcs().population(static_cast<MonsterKind>(k)) != nullptr);
}

TEST_CASE("a brain naming an unknown sensor or behavior is rejected with its position", "[npc][brains]") {
    BrainSource bad;
    bad.kind = MonsterKind::Grunt;
    bad.path = "bad.pl";
    bad.text = ":- sensor(hero/1).\n:- sensor(smell/1).\ngoal(near, 1.0, hero).\n:- sensor(near/1).\n"
               "behavior(teleport, near, [resource(legs, 1)]).\n";
    const BrainSetBuild built = compileBrains({bad}, ai::kDefaultSlots);
    REQUIRE(ai::hasErrors(built.diagnostics));
    const std::string all = formatAll(built.diagnostics);
    CHECK(all.find("bad.pl:2:") != std::string::npos);
    CHECK(all.find("unknown sensor smell/1") != std::string::npos);
    CHECK(all.find("bad.pl:5:") != std::string::npos);
    CHECK(all.find("unknown behavior 'teleport'") != std::string::npos);
    CHECK_FALSE(built.ok());  // no brains at all: a run does not start on half of them
}

TEST_CASE("each shipped level runs with NPC brains, and its monsters do what the level is for", "[npc][levels]") {
    // A minute of the autopilot playing (as `deixis play LEVEL --headless --autopilot` does). Every level
    // has monsters that hunt and flee a powered hero; the dungeon's thieves steal, the icefield's
    // sno-bees push ice.
    struct Expect {
        const char* level;
        const char* behavior;
    };
    const Expect expected[] = {{"tutorial", "chase"}, {"tutorial", "flee"}, {"dungeon", "chase"}, {"dungeon", "flee"},
                               {"dungeon", "pickup"}, {"icefield", "chase"}, {"icefield", "flee"}, {"icefield", "push"}};
    for (const char* name : {"tutorial", "dungeon", "icefield"}) {
        const Level level = parsed(std::string(DEIXIS_SOURCE_DIR) + "/levels/" + name + ".lvl");
        const RunFilesLoad load = loadLevelBrains(level);
        INFO(name << "\n" << formatAll(load.diagnostics));
        REQUIRE(load.files);
        Simulation sim(level, load.files->brains);
        AutopilotState pilot;
        for (int t = 0; t < 3600 && sim.outcome() == Outcome::Running; ++t) sim.tick(autopilot(sim.world(), pilot));
        const auto ticks = sim.npcs().behaviorTicks();
        for (const Expect& e : expected) {
            if (std::string(e.level) != name) continue;
            INFO(name << ": " << e.behavior);
            const auto it = std::find_if(ticks.begin(), ticks.end(), [&](const auto& t) { return t.first == e.behavior; });
            REQUIRE(it != ticks.end());
            CHECK(it->second > 0);
        }
    }
}

TEST_CASE("per-NPC trace is one JSON line with memory, masks, goals, behaviors and grants", "[npc][trace]") {
    const Level level = parsed(std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/npc_open.lvl");
    const RunFilesLoad load = loadLevelBrains(level);
    REQUIRE(load.diagnostics.empty());
    Simulation sim(level, load.files->brains);
    for (int t = 0; t < 30; ++t) sim.tick({});
    const World& world = sim.world();
    const NpcSystem& npc = sim.npcs();
    const std::uint32_t grunt = world.monsters().front().index;
    const std::string line = npc.traceJson(world, grunt);
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line.rfind("{\"entity\":" + std::to_string(grunt) + ",\"kind\":\"grunt\"", 0) == 0);
    for (const char* part : {"\"slots\":", "\"predicates\":", "\"goals\":", "\"behaviors\":", "\"chosen\":", "\"resources\":"})
        CHECK(line.find(part) != std::string::npos);
    CHECK(line.find("\"name\":\"chase\"") != std::string::npos);
    CHECK(npc.traceJson(world, world.hero().id.index).empty());  // the hero is not an NPC
    CHECK(npc.memoryOf(world, grunt).size() == 1);                // it has the hero in mind
}

}  // namespace deixis::game
