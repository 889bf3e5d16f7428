// Seeking in a replay (game/scrub): the state shown after a seek is the linear run's at that tick, whatever
// the seek came from, and a mind at a tick is what `deixis why` computes there.
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "npc/npc_why.hpp"
#include "replay/replay_run.hpp"
#include "scrub/autopilot_replay.hpp"
#include "scrub/seek_server.hpp"
#include "sim/run_files.hpp"

using namespace deixis;

namespace {

struct Fixture {
    game::RunFilesLoad load = game::loadRunFiles(DEIXIS_SOURCE_DIR "/levels/dungeon.lvl");
    game::Replay replay;
    std::vector<std::uint64_t> linear;  // state hash after each tick of one plain re-simulation
    Fixture() {
        REQUIRE(load.files);
        replay = scrub::recordAutopilot(*load.files, 1500);
        game::ReplayRunner run(replay, load.files->level, load.files->brains);
        linear.push_back(run.sim().lastHash());
        while (!run.done()) {
            run.step();
            linear.push_back(run.sim().lastHash());
        }
        REQUIRE(run.report().ok);
    }
    std::unique_ptr<scrub::SeekServer> server(std::uint32_t interval) {
        std::string error;
        scrub::SeekOptions o;
        o.interval = interval;
        auto s = scrub::SeekServer::start(replay, load.files->level, load.files->brains, o, &error);
        INFO(error);
        REQUIRE(s);
        return s;
    }
};

std::uint64_t hashAt(scrub::SeekServer& s, std::uint32_t tick) {
    std::string error;
    const std::optional<scrub::Frame> f = s.frameAt(tick, &error);
    INFO(error);
    REQUIRE(f);
    REQUIRE(f->tick == tick);
    return f->hash;
}

}  // namespace

TEST_CASE("a seek shows the linear run's state at the tick, from before, after and far away", "[scrub][seek]") {
    Fixture fx;
    REQUIRE(fx.replay.finalTick > 1000);
    auto server = fx.server(100);
    const auto total = static_cast<std::uint32_t>(fx.linear.size() - 1);
    std::mt19937 rng(22);
    std::uniform_int_distribution<std::uint32_t> any(0, total);
    for (int i = 0; i < 100; ++i) {
        const std::uint32_t t = any(rng);
        INFO("tick " << t);
        const std::uint32_t before = t >= 7 ? t - 7 : 0, after = std::min(total, t + 7);
        const std::uint32_t far = t > total / 2 ? 0 : total;
        for (const std::uint32_t from : {before, after, far}) {
            CHECK(hashAt(*server, from) == fx.linear[from]);
            CHECK(hashAt(*server, t) == fx.linear[t]);
        }
    }
    // The index agrees, and says so of every frame.
    REQUIRE(server->waitIndexed());
    CHECK_FALSE(server->desyncTick());
    for (std::uint32_t t = 0; t <= total; t += 37) CHECK(server->linearHash(t) == fx.linear[t]);
    // The timeline's markers: in 25 s of the dungeon the autopilot shoots monsters and picks things up.
    int deaths = 0, pickups = 0;
    for (std::uint32_t t = 0; t <= total; ++t) {
        deaths += (server->markers(t) & scrub::kMarkDeath) != 0;
        pickups += (server->markers(t) & scrub::kMarkPickup) != 0;
        CHECK((server->markers(t) & scrub::kMarkReload) == 0);  // replays record no reloads
    }
    CHECK(deaths > 0);
    CHECK(pickups > 0);
    CHECK(server->markers(0) == 0);
}

TEST_CASE("a frame stream from a seek is the linear run tick after tick", "[scrub][seek]") {
    Fixture fx;
    auto server = fx.server(120);
    REQUIRE(server->waitIndexed());
    const std::uint32_t from = 700, count = 90;
    server->requestFrames(from, count);
    std::vector<scrub::Frame> frames;
    scrub::SeekServer::Received got;
    while (!got.framesEnded && server->pump(1000, got)) {
    }
    REQUIRE(got.errors.empty());
    REQUIRE(got.frames.size() == count);
    for (std::uint32_t i = 0; i < count; ++i) {
        const scrub::Frame& f = got.frames[i];
        CHECK(f.tick == from + i);
        CHECK(f.hash == fx.linear[from + i]);
        CHECK(server->frameVerified(f));
        REQUIRE(f.tiles);
        CHECK_FALSE(f.tiles->empty());
    }
    CHECK_FALSE(got.frames.front().scene.entities.empty());
}

TEST_CASE("a mind at a tick is what why computes there, a monster not alive then is an error", "[scrub][seek]") {
    Fixture fx;
    auto server = fx.server(100);
    std::string error;
    const std::uint32_t tick = 818;
    const std::optional<scrub::Frame> f = server->frameAt(tick, &error);
    REQUIRE(f);
    REQUIRE_FALSE(f->monsters.empty());
    const std::uint32_t npc = f->monsters.front().id;
    const std::optional<scrub::Mind> m = server->mindAt(tick, npc, &error);
    REQUIRE(m);
    REQUIRE(m->ok);
    CHECK(m->hash == fx.linear[tick]);
    CHECK_FALSE(m->inspector.empty());

    game::ReplayRunner run(fx.replay, fx.load.files->level, fx.load.files->brains);
    while (run.report().ticks < tick) run.step();
    const game::WhyAnswer a = game::explainMonster(run.sim().npcs(), run.sim().world(), npc, {});
    CHECK(m->whyText == a.text);
    CHECK(m->whyJson == a.json);

    const std::optional<scrub::Mind> dead = server->mindAt(tick, 100000, &error);
    REQUIRE(dead);
    CHECK_FALSE(dead->ok);
    CHECK(dead->error.find("no live monster with id 100000") != std::string::npos);
}
