// The scrubbable replay window under Xvfb, driven by xdotool: pause, step back, click a monster, and the
// panel holds that tick's mind, the same as `deixis why --json` prints for it.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::Child;
using deixis::testing::focusWindow;
using deixis::testing::RunOptions;
using deixis::testing::run;
using deixis::testing::xdotool;
using nlohmann::json;

namespace {

/// The panel file once `ready` holds of it (the window rewrites it whenever what it says changes).
std::optional<json> panelWhen(const fs::path& file, const std::function<bool(const json&)>& ready, double seconds = 20) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
        const json j = json::parse(deixis::testing::slurp(file), nullptr, false);
        if (!j.is_discarded() && ready(j)) return j;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
}

}  // namespace

TEST_CASE("replay window: pause, ten ticks back, click a monster: the panel is why's answer at that tick", "[app][window][scrub]") {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-out" / "replay_window";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path panel = dir / "panel.json";
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    // From the source tree, so the brain files are named as `deixis why` run there names them.
    Child replay({DEIXIS_EXE, "replay", "tests/replays/dungeon.replay", "--mute", "--panel-json", panel.string()}, DEIXIS_SOURCE_DIR);
    REQUIRE(replay.started());
    REQUIRE(focusWindow("Deixis replay") == 0);
    REQUIRE(panelWhen(panel, [](const json& j) { return j["tick"].get<int>() >= 120; }));  // two seconds of play
    xdotool("key", "space");
    const std::optional<json> paused = panelWhen(panel, [](const json& j) { return !j["playing"].get<bool>(); });
    REQUIRE(paused);
    const int t0 = (*paused)["tick"];
    for (int i = 0; i < 10; ++i) xdotool("key", "Left");
    const int t = t0 - 10;
    const std::optional<json> back = panelWhen(panel, [&](const json& j) { return j["tick"].get<int>() == t; });
    REQUIRE(back);
    REQUIRE_FALSE((*back)["monsters"].empty());
    // A monster spawned this very tick has no mind yet (it starts with its first sense): the panel says
    // so, and the test clicks the next one.
    int npc = -1;
    std::optional<json> clicked;
    for (const json& monster : (*back)["monsters"]) {
        const int id = monster["id"];
        xdotool("search", "--name", "Deixis replay", "mousemove", "--window", "%1",
                std::to_string(static_cast<int>(monster["x"].get<double>())),
                std::to_string(static_cast<int>(monster["y"].get<double>())), "click", "1");
        clicked = panelWhen(panel, [&](const json& j) {
            return j["selected"] == id && j.contains("mind") && j["mind"]["tick"] == t && j["mind"]["npc"] == id;
        });
        REQUIRE(clicked);
        if ((*clicked)["mind"]["ok"] == true) {
            npc = id;
            break;
        }
        CHECK((*clicked)["mind"]["error"].get<std::string>().find("not a monster with a brain") != std::string::npos);
    }
    REQUIRE(npc >= 0);
    const json& mind = (*clicked)["mind"];
    CHECK(mind["inspector"].get<std::string>().find("memory (") != std::string::npos);

    const fs::path whyOut = dir / "why.json";
    RunOptions inSource;
    inSource.workdir = DEIXIS_SOURCE_DIR;
    inSource.stdoutFile = whyOut.string();
    REQUIRE(run({DEIXIS_EXE, "why", "tests/replays/dungeon.replay", "--npc", std::to_string(npc), "--tick", std::to_string(t), "--json"},
                inSource) == 0);
    json why = json::parse(deixis::testing::slurp(whyOut));
    why.erase("checked");  // how the CLI checked its state; the window checks each frame against the index
    CHECK(mind["why"] == why);
    CHECK(why["tick"] == t);
    CHECK(why["entity"] == npc);

    xdotool("key", "Escape");
    CHECK(replay.wait(20) == 0);
}

TEST_CASE("replay window: a malformed replay is one line and exit 1, before any window", "[app][window][scrub]") {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-out" / "replay_window_bad";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string bytes = deixis::testing::slurp(fs::path(DEIXIS_SOURCE_DIR) / "tests/replays/dungeon.replay");
    deixis::testing::saveInPlace(dir / "cut.replay", bytes.substr(0, 300));
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    Child replay({DEIXIS_EXE, "replay", "cut.replay"}, dir.string());
    REQUIRE(replay.started());
    CHECK(replay.wait(20) == 1);
    CHECK(replay.err().find("cut.replay: error: truncated replay") != std::string::npos);
}
