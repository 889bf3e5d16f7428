// Joining mid-level: a new hero next to player 1, recorded in the replay as an absent-then-present stream.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include "input/autopilot.hpp"
#include "replay/replay.hpp"
#include "replay/replay_run.hpp"
#include "sim_fixture.hpp"

namespace deixis::game {
namespace {

using testing::readSource;

RunFiles arenaFiles(Level& level) {
    const std::string path = "tests/replays/replay_arena.lvl";
    const std::string bytes = readSource(path);
    level = testing::levelFrom(bytes, std::string(DEIXIS_SOURCE_DIR) + "/" + path);
    RunFilesLoad load = loadLevelBrains(level);
    REQUIRE(load.files);
    RunFiles files = std::move(*load.files);
    files.levelPath = path;
    files.levelBytes = bytes;
    return files;
}

/// Records a run where player 2 joins at tick `joinAt` and walks east, player 1 on the autopilot.
std::vector<std::uint8_t> recordJoin(const Level& level, const RunFiles& files, std::uint32_t joinAt, std::uint32_t ticks) {
    Simulation sim(level, files.brains);
    Recorder rec(sim, files, files.levelPath);
    AutopilotState pilot;
    while (rec.ticks() < ticks && sim.outcome() == Outcome::Running) {
        if (rec.ticks() == joinAt) {
            REQUIRE(sim.joinPlayer() == 1);
            REQUIRE(rec.playerJoined(sim));
        }
        PlayerInputs in{};
        in[0] = autopilot(sim.world(), pilot);
        in[1] = {1, static_cast<std::uint8_t>(rec.ticks() % 40 < 20 ? TickInput::kFire : 0)};
        sim.tickPlayers(rec.pushPlayers(in));
        rec.afterTick(sim);
    }
    return rec.finish(sim);
}

}  // namespace

TEST_CASE("a player who joins mid-level gets a hero on free floor next to player 1", "[coop][join]") {
    const Level level = testing::levelFrom("health_drain = 0\nmap:\n#######\n#.$...#\n#.@..X#\n#######\n");
    Simulation sim(level, nullptr);
    CHECK(sim.joinPlayer() == -1);  // not at tick 0: a starting hero is --players' business
    testing::run(sim, 10, {1, 0});  // player 1 walks east (not as far as the exit)
    const CellPos one = World::cellOf(sim.world().hero(0).position);
    REQUIRE(sim.joinPlayer() == 1);
    REQUIRE(sim.players() == 2);
    const HeroView two = sim.world().hero(1);
    CHECK(two.alive);
    CHECK(two.health == level.params.heroHealth);
    const CellPos c = World::cellOf(two.position);
    CHECK(std::abs(c.x - one.x) + std::abs(c.y - one.y) <= 2);
    CHECK(sim.world().tile(c.x, c.y) == Tile::Floor);  // never the exit, never the treasure's cell
    CHECK(c != CellPos{2, 2});
    CHECK(sim.stats().heroes.size() == 2);
    // It plays: its own input moves it, and its kills and items are its own.
    const float x0 = two.position.x;
    for (int t = 0; t < 20; ++t) {
        PlayerInputs in{};
        in[1] = {5, 0};  // west
        sim.tickPlayers(in);
    }
    CHECK(sim.world().hero(1).position.x < x0);
    REQUIRE(sim.joinPlayer() == 2);
    REQUIRE(sim.joinPlayer() == 3);
    CHECK(sim.joinPlayer() == -1);  // four at most
}

TEST_CASE("a mid-level join replays bit-exactly, older replays read as before", "[coop][join][replay]") {
    Level level;
    const RunFiles files = arenaFiles(level);
    const std::vector<std::uint8_t> bytes = recordJoin(level, files, 150, 600);
    const ReplayParse p = parseReplay(bytes, "join.replay");
    REQUIRE(p.replay);
    const Replay& r = *p.replay;
    CHECK(r.players() == 2);
    CHECK(r.startingPlayers() == 1);
    CHECK(r.joinTick(1) == 150);
    CHECK(r.joinTick(0) == 0);
    ReplayRunner run(r, level, files.brains);
    run.run();
    INFO(run.report().what << " at tick " << run.report().mismatchTick);
    CHECK(run.report().ok);
    CHECK(run.sim().players() == 2);
    CHECK(run.report().finalHash == r.finalHash);

    // The shipped one-player golden has no absent records and reads as one starting player.
    const std::string golden = readSource("tests/replays/arena_autopilot.replay");
    const ReplayParse g = parseReplay(std::span(reinterpret_cast<const std::uint8_t*>(golden.data()), golden.size()), "g");
    REQUIRE(g.replay);
    CHECK(g.replay->startingPlayers() == g.replay->players());
}

TEST_CASE("a replay whose first player is absent, or a player absent after joining, is corrupt", "[coop][join][replay]") {
    Level level;
    const RunFiles files = arenaFiles(level);
    Replay r = *parseReplay(recordJoin(level, files, 10, 60), "join.replay").replay;
    Replay bad = r;
    bad.inputs.insert(bad.inputs.begin(), {TickInput{kAbsentMove, 0}, 1});  // player 1 absent
    bad.inputs.back().count -= 1;
    if (bad.inputs.back().count == 0) bad.inputs.pop_back();
    ReplayParse p = parseReplay(encodeReplay(bad), "bad.replay");
    CHECK_FALSE(p.replay);
    CHECK(p.kind == ReplayError::Corrupt);
    bad = r;
    bad.moreInputs[0].back().count -= 1;  // player 2 absent again at the end
    if (bad.moreInputs[0].back().count == 0) bad.moreInputs[0].pop_back();
    bad.moreInputs[0].push_back({TickInput{kAbsentMove, 0}, 1});
    p = parseReplay(encodeReplay(bad), "bad.replay");
    CHECK_FALSE(p.replay);
    CHECK(p.kind == ReplayError::Corrupt);
}

}  // namespace deixis::game
