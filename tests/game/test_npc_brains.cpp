// The shipped brain files and the brain loader: every brain compiles cleanly and every shipped level thinks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "input/autopilot.hpp"
#include "level/brain_files.hpp"
#include "scenarios/arena.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "test_spawn.hpp"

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

TEST_CASE("a level's brain.<kind> overrides the default, a missing file is an error naming it", "[npc][brains]") {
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

namespace deixis::game {
namespace {

/// The goal network section of `deixis brain dump FILE`, run as a user would.
std::string dumpedNetwork(const std::string& path) {
    deixis::testing::RunOptions quiet;
    quiet.stderrFile = "/dev/null";
    quiet.captureOut = true;
    const deixis::testing::RunResult dump = deixis::testing::Process({DEIXIS_EXE, "brain", "dump", path}, quiet).wait();
    REQUIRE(dump.code == 0);
    const std::string& out = dump.out;
    const std::string marker = "% goal network (8 slots)\n";
    const auto at = out.find(marker);
    REQUIRE(at != std::string::npos);
    return out.substr(at + marker.size());
}

/// Every goal form a brain file can use, in a brain the game accepts.
constexpr const char* kGoalForms =
    ":- sensor([hero/1, heard/1, near/1, touching/1, far/1, watched/1]).\n"
    ":- sensor([hero_powered/0, sees_hero/0]).\n"
    ":- function(distance/1).\n"
    "calm(X) :- hero(X), \\+ hero_powered.\n"
    "threat(X) :- hero(X), heard(X), hero_powered.\n"
    "goal(touching, 2.0, true).\n"            // every occupied slot
    "goal(near, 1.0, host).\n"                // the host asserts it (the game: none, with a warning)
    "goal(far, 3.0, threat).\n"               // a positive condition
    "goal(watched, 0.5, \\+ calm).\n"         // a negated condition
    "goal(sees_hero, 0.3, hero_powered).\n"   // a nullary goal on a nullary condition
    "goal(touching, -1.5, calm, distance).\n" // scaled per slot by a function
    "precondition(touching, [near, \\+ far]).\n"
    "behavior(chase, near, [resource(legs, 2), resource(gaze, 1)]).\n"
    "behavior(attack, touching, [resource(legs, 3)]).\n"
    "behavior(flee, far, [resource(legs, 4)]).\n"
    "behavior(look_at, watched, [resource(gaze, 2)]).\n"
    "behavior(wander, sees_hero, [resource(legs, 1)]).\n";

}  // namespace

TEST_CASE("the goal network the game installs is the one `deixis brain dump` prints", "[npc][brains]") {
    std::vector<std::pair<std::string, std::string>> brains;  // path, text
    for (const char* kind : {"grunt", "ghost", "thief", "snobee"}) {
        const std::string path = std::string(DEIXIS_SOURCE_DIR) + "/assets/brains/" + kind + ".pl";
        brains.emplace_back(path, readAll(path));
    }
    const std::filesystem::path forms = std::filesystem::path(DEIXIS_BINARY_DIR) / "test-out" / "goal_forms.pl";
    std::filesystem::create_directories(forms.parent_path());
    std::ofstream(forms) << kGoalForms;
    brains.emplace_back(forms.string(), kGoalForms);
    const Level level = buildArena({});  // 8 working-memory slots, as brain dump assumes
    for (const auto& [path, text] : brains) {
        INFO(path);
        BrainSource src;
        src.kind = MonsterKind::Grunt;
        src.path = path;
        src.text = text;
        const NpcBrainBuild built = compileNpcBrain(src, level.params.wmSlots);
        INFO(formatAll(built.diagnostics));
        REQUIRE(built.def);
        auto set = std::make_shared<BrainSet>();
        set->kinds[0] = built.def;
        Simulation sim(level, set);  // the network as installed, read back from the running population
        const NpcPopulation* grunts = sim.npcs().population(MonsterKind::Grunt);
        REQUIRE(grunts != nullptr);
        const std::string installed = ai::describeGoalNetwork(grunts->brain().brain);
        CHECK(installed == dumpedNetwork(path));
        if (path == forms.string()) {
            // The forms are all there: `true`, negated, nullary and self, scaled; the host goal makes `near`
            // a goal of the network but is asserted by nobody, so 5 of the 6 goals are the brain's.
            CHECK(installed.find("when $true") != std::string::npos);
            CHECK(installed.find("when \\+ calm") != std::string::npos);
            CHECK(installed.find("self goal") != std::string::npos);
            CHECK(installed.find("scale f0") != std::string::npos);
            CHECK(installed.find("node 1 near#2") != std::string::npos);
            CHECK(installed.find("5 asserted goals") != std::string::npos);
        }
    }
}

}  // namespace deixis::game
