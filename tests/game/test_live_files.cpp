// Live editing's parts: the file watcher (both save styles, debounce, polling), LiveFiles, swapping a brain.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "test_scratch.hpp"
#include "files/watch.hpp"
#include "input/autopilot.hpp"
#include "sim/live_files.hpp"
#include "sim_fixture.hpp"

namespace fs = std::filesystem;
using deixis::testing::scratch;

namespace deixis::game {
namespace {

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary | std::ios::trunc) << text; }

/// Saved the way vim saves by default: a new file renamed over the old one (a new inode).
void saveByRename(const fs::path& p, const std::string& text) {
    write(p.string() + ".tmp", text);
    fs::rename(p.string() + ".tmp", p);
}

/// Polls until the watcher reports something or `seconds` pass.
std::vector<std::string> reported(FileWatcher& w, double seconds = 3) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        std::vector<std::string> r = w.poll();
        if (!r.empty() || std::chrono::steady_clock::now() > until) return r;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

}  // namespace

TEST_CASE("the watcher sees saves by rename and in place, once each, and ignores other files", "[watch]") {
    for (const bool polling : {false, true}) {
        INFO((polling ? "polling" : "inotify"));
        const fs::path dir = scratch(polling ? "watch_poll" : "watch_inotify");
        const fs::path a = dir / "a.pl", b = dir / "b.pl";
        write(a, "one.\n");
        write(b, "one.\n");
        FileWatchOptions options;
        options.forcePolling = polling;
        FileWatcher w({a.string()}, options);
        CHECK(w.usingInotify() == !polling);
        CHECK(w.poll().empty());

        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a new mtime for the poller
        saveByRename(a, "two.\n");
        CHECK(reported(w) == std::vector<std::string>{a.string()});
        CHECK(w.poll().empty());  // once

        // Truncate, then write in place in pieces, as VS Code does: one report after the burst settles.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        {
            std::ofstream out(a, std::ios::binary | std::ios::trunc);
            out << "thr" << std::flush;
            std::this_thread::sleep_for(std::chrono::milliseconds(40));
            out << "ee.\n";
        }
        CHECK(reported(w) == std::vector<std::string>{a.string()});
        CHECK(reported(w, 0.4).empty());

        write(b, "another file in the same directory\n");
        CHECK(reported(w, 0.4).empty());
    }
}

TEST_CASE("LiveFiles: a good brain save swaps, a broken one leaves a positioned problem until fixed", "[live]") {
    const fs::path dir = scratch("live_files_brain");
    fs::copy_file(std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/live_arena.lvl", dir / "live.lvl");
    const std::string grunt = testing::readSource("assets/brains/grunt.pl");
    write(dir / "grunt.pl", grunt);
    RunFilesLoad load = loadRunFiles((dir / "live.lvl").string());
    REQUIRE(load.files);
    LiveFiles live(std::move(load.files));
    const std::vector<std::string> watched = live.watched();
    const fs::path brainPath = live.files().brainSources[static_cast<int>(MonsterKind::Grunt)].path;
    CHECK(watched.front() == (dir / "live.lvl").string());
    CHECK(std::find(watched.begin(), watched.end(), brainPath.string()) != watched.end());
    const auto before = live.files().brains;

    CHECK(live.reload(brainPath.string()).kind == EditKind::Unchanged);  // touched, not changed

    write(brainPath, grunt + "\nbroken(X :- hero(X).\n");
    const Edit bad = live.reload(brainPath.string());
    CHECK(bad.kind == EditKind::Invalid);
    REQUIRE_FALSE(live.problems().empty());
    CHECK(ai::format(live.problems().front()).find("grunt.pl:") != std::string::npos);
    CHECK(live.files().brains == before);  // the last good version stays

    write(brainPath, grunt + "\n% an edit that changes nothing a grunt does\n");
    const Edit good = live.reload(brainPath.string());
    REQUIRE(good.kind == EditKind::BrainReloaded);
    CHECK(live.problems().empty());
    CHECK(good.brains->of(MonsterKind::Grunt) != before->of(MonsterKind::Grunt));
    CHECK(good.brains->kinds[static_cast<int>(MonsterKind::Thief)] == before->kinds[static_cast<int>(MonsterKind::Thief)]);
    CHECK(live.files().brainSources[static_cast<int>(MonsterKind::Grunt)].hash == hashBytes(grunt + "\n% an edit that changes nothing a grunt does\n"));
}

TEST_CASE("LiveFiles: a level save restarts, a broken level keeps the old one and says where", "[live]") {
    const fs::path dir = scratch("live_files_level");
    const std::string text = testing::readSource("tests/levels/live_arena.lvl");
    write(dir / "live.lvl", text);
    write(dir / "grunt.pl", testing::readSource("assets/brains/grunt.pl"));
    RunFilesLoad load = loadRunFiles((dir / "live.lvl").string());
    REQUIRE(load.files);
    LiveFiles live(std::move(load.files), 99);
    CHECK(live.files().level.params.seed == 99);  // --seed holds
    const std::string level = (dir / "live.lvl").string();

    std::string ragged = text;
    ragged.replace(ragged.find("#..@"), 4, "#..@..");
    write(level, ragged);
    const Edit bad = live.reload(level);
    REQUIRE(bad.kind == EditKind::Invalid);
    CHECK(ai::format(bad.diagnostics.front()).find("live.lvl:") != std::string::npos);
    CHECK(live.files().levelBytes == text);

    std::string moved = text;
    moved.replace(moved.find("#..@"), 4, "#.@.");
    write(level, moved);
    REQUIRE(live.reload(level).kind == EditKind::LevelReloaded);
    CHECK(live.problems().empty());
    CHECK(live.files().level.heroX == 2);
    CHECK(live.files().level.params.seed == 99);  // still
}

TEST_CASE("a swapped brain keeps every monster's body and memory, and leaves other kinds alone", "[live][npc]") {
    const Level level = testing::levelFrom(testing::readSource("levels/dungeon.lvl"),
                                           std::string(DEIXIS_SOURCE_DIR) + "/levels/dungeon.lvl");
    auto sim = testing::thinking(level);
    AutopilotState pilot;
    for (int t = 0; t < 600; ++t) sim->tick(autopilot(sim->world(), pilot));
    const World& world = sim->world();
    std::vector<std::string> thieves;
    std::vector<std::vector<EntityId>> memories;
    for (const EntityId m : world.monsters()) {
        memories.push_back(sim->npcs().memoryOf(world, m.index));
        if (world.monsterKindAt(m.index) == MonsterKind::Thief) thieves.push_back(sim->npcs().traceJson(world, m.index));
    }
    REQUIRE(!thieves.empty());
    const std::vector<EntityState> bodies = world.entityStates();

    // A grunt brain that only ever flees.
    BrainSource runner;
    runner.kind = MonsterKind::Grunt;
    runner.path = "fleeing.pl";
    runner.text = ":- sensor([hero/1, heard/1, far/1]).\nthreat(X) :- hero(X), heard(X).\n"
                   "goal(far, 3.0, threat).\nbehavior(flee, far, [resource(legs, 4)]).\n";
    const NpcBrainBuild built = compileNpcBrain(runner, level.params.wmSlots);
    REQUIRE(built.def);
    auto set = std::make_shared<BrainSet>(sim->brains());
    set->kinds[static_cast<int>(MonsterKind::Grunt)] = built.def;
    sim->replaceBrains(set);

    const std::vector<EntityState> after = world.entityStates();
    REQUIRE(after.size() == bodies.size());
    for (std::size_t i = 0; i < after.size(); ++i) CHECK(after[i].hash == bodies[i].hash);  // the world is untouched
    std::size_t k = 0, t = 0;
    for (const EntityId m : world.monsters()) {
        CHECK(sim->npcs().memoryOf(world, m.index) == memories[k++]);
        if (world.monsterKindAt(m.index) == MonsterKind::Thief) CHECK(sim->npcs().traceJson(world, m.index) == thieves[t++]);
    }
    // And from the next tick on the grunts think with it: they flee or idle, and never chase again.
    int grunts = 0, fleeing = 0;
    for (int i = 0; i < 1200 && fleeing < 30; ++i) {
        sim->tick(autopilot(world, pilot));
        for (const EntityId m : world.monsters()) {
            if (world.monsterKindAt(m.index) != MonsterKind::Grunt) continue;
            const std::string b = sim->npcs().activeBehavior(m.index);
            ++grunts;
            fleeing += b == "flee";
            REQUIRE((b.empty() || b == "flee"));
        }
    }
    CHECK(grunts > 0);
    CHECK(fleeing > 0);
}

}  // namespace deixis::game

namespace deixis::game {

TEST_CASE("LiveFiles: back to the running version is Unchanged and says it was broken, warnings stay while they run", "[live]") {
    const fs::path dir = scratch("live_files_warnings");
    fs::copy_file(std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/live_arena.lvl", dir / "live.lvl");
    const std::string grunt = testing::readSource("assets/brains/grunt.pl");
    write(dir / "grunt.pl", grunt);
    RunFilesLoad load = loadRunFiles((dir / "live.lvl").string());
    REQUIRE(load.files);
    LiveFiles live(std::move(load.files));
    const std::string brain = live.files().brainSources[static_cast<int>(MonsterKind::Grunt)].path;

    write(brain, grunt + "\nbroken(X :- hero(X).\n");
    CHECK(live.reload(brain).kind == EditKind::Invalid);
    write(brain, grunt);  // undone: the bytes that run
    const Edit undone = live.reload(brain);
    CHECK(undone.kind == EditKind::Unchanged);
    CHECK(undone.wasBroken);
    CHECK(live.problems().empty());
    const Edit touched = live.reload(brain);
    CHECK(touched.kind == EditKind::Unchanged);
    CHECK_FALSE(touched.wasBroken);

    // A version with a warning runs, and its warning stands until a save replaces that version.
    write(brain, grunt + "\nwary(X) :- hero(X), visibel(X).\n");
    const Edit warned = live.reload(brain);
    REQUIRE(warned.kind == EditKind::BrainReloaded);
    REQUIRE(live.problems().size() == 1);
    CHECK(live.problems()[0].severity == ai::Severity::Warning);
    CHECK_THAT(live.problems()[0].message, Catch::Contains("visibel/1"));
    // Broken on top of it: the error shows (not the warning of a version that does not run now) ...
    write(brain, grunt + "\nbroken(X :- hero(X).\n");
    REQUIRE(live.reload(brain).kind == EditKind::Invalid);
    REQUIRE_FALSE(live.problems().empty());
    CHECK(live.problems()[0].severity == ai::Severity::Error);
    // ... and back to the version with the warning: the warning again.
    write(brain, grunt + "\nwary(X) :- hero(X), visibel(X).\n");
    CHECK(live.reload(brain).kind == EditKind::Unchanged);
    REQUIRE(live.problems().size() == 1);
    CHECK(live.problems()[0].severity == ai::Severity::Warning);
    // Fixed: nothing left.
    write(brain, grunt);
    CHECK(live.reload(brain).kind == EditKind::BrainReloaded);
    CHECK(live.problems().empty());

    // Warnings of the start-up load stand too, until their file is saved.
    RunFilesLoad again = loadRunFiles((dir / "live.lvl").string());
    LiveFiles started(std::move(again.files), std::nullopt, {{brain, 3, 1, ai::Severity::Warning, "a start-up warning"}});
    REQUIRE(started.problems().size() == 1);
    CHECK(started.reload(brain).kind == EditKind::Unchanged);
    CHECK(started.problems().size() == 1);
}

}  // namespace deixis::game
