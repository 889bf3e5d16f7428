// The shipped brain files and the brain loader: every brain compiles cleanly and every shipped level thinks.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "input/autopilot.hpp"
#include "level/brain_files.hpp"
#include "scenarios/arena.hpp"
#include "npc/npc_system.hpp"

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
    World world(level);
    const BrainFiles files = loadBrainFiles(level);
    REQUIRE(files.ok());
    const auto diags = installNpcBrains(world, files.brains);
    INFO(formatAll(diags));
    CHECK(diags.empty());
    const NpcSystem* npc = npcSystemOf(world);
    REQUIRE(npc != nullptr);
    for (int k = 0; k < kMonsterKindCount; ++k) CHECK(npc->hasBrain(static_cast<MonsterKind>(k)));
}

TEST_CASE("a brain naming an unknown sensor or behavior is rejected with its position", "[npc][brains]") {
    const Level level = buildArena({});
    World world(level);
    BrainSource bad;
    bad.kind = MonsterKind::Grunt;
    bad.path = "bad.pl";
    bad.text = ":- sensor(hero/1).\n:- sensor(smell/1).\ngoal(near, 1.0, hero).\n:- sensor(near/1).\n"
               "behavior(teleport, near, [resource(legs, 1)]).\n";
    const auto diags = installNpcBrains(world, {bad});
    REQUIRE(ai::hasErrors(diags));
    const std::string all = formatAll(diags);
    CHECK(all.find("bad.pl:2:") != std::string::npos);
    CHECK(all.find("unknown sensor smell/1") != std::string::npos);
    CHECK(all.find("bad.pl:5:") != std::string::npos);
    CHECK(all.find("unknown behavior 'teleport'") != std::string::npos);
    CHECK(npcSystemOf(world) == nullptr);  // the world keeps its controller
}

TEST_CASE("the shipped levels run with NPC brains and monsters chase, flee and steal", "[npc][levels]") {
    std::uint64_t chase = 0, flee = 0, pickup = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(DEIXIS_SOURCE_DIR) + "/levels")) {
        if (e.path().extension() != ".lvl") continue;
        World world(parsed(e.path().string()));
        const auto diags = installLevelBrains(world);
        INFO(e.path().string() << "\n" << formatAll(diags));
        REQUIRE(!ai::hasErrors(diags));
        // A minute of the autopilot playing (as `deixis play LEVEL --headless --autopilot` does).
        AutopilotState pilot;
        for (int t = 0; t < 3600 && world.outcome() == Outcome::Running; ++t) world.tick(autopilot(world, pilot));
        const NpcSystem* npc = npcSystemOf(world);
        REQUIRE(npc != nullptr);
        for (const auto& [name, n] : npc->behaviorTicks()) {
            if (name == "chase" || name == "attack") chase += n;
            if (name == "flee") flee += n;
            if (name == "pickup") pickup += n;
        }
    }
    CHECK(chase > 0);
    CHECK(pickup > 0);
    CHECK(flee > 0);
}

TEST_CASE("per-NPC trace is one JSON line with memory, masks, goals, behaviors and grants", "[npc][trace]") {
    World world(parsed(std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/npc_open.lvl"));
    REQUIRE(installLevelBrains(world).empty());
    for (int t = 0; t < 30; ++t) world.tick({});
    const NpcSystem& npc = *npcSystemOf(world);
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
