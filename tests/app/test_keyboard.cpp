// Keyboard play in a real SDL2 window under Xvfb, driven by xdotool: what a player presses, what they see.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "test_scratch.hpp"
#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::scratch;
using deixis::testing::Child;
using deixis::testing::focusWindow;
using deixis::testing::xdotool;

namespace {

/// Holds a key down for a while: the game samples held keys once per tick, so a bare tap can fall
/// between two samples.
void hold(const std::string& key, double seconds) {
    xdotool("keydown", key);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    xdotool("keyup", key);
}

/// `deixis play` on the tutorial in a window of its own X server, focused.
struct WindowGame {
    deixis::testing::Xvfb x;
    Child game;
    explicit WindowGame(const fs::path& dir, const std::string& players = "1")
        : game({DEIXIS_EXE, "play", std::string(DEIXIS_SOURCE_DIR) + "/levels/tutorial.lvl", "--stats", "stats.json",
                "--players", players},
               dir.string()) {
        REQUIRE(x.ok());
        REQUIRE(game.started());
        REQUIRE(focusWindow("Deixis - Tutorial Arena") == 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
};

}  // namespace

TEST_CASE("arrows move the hero, space fires, F1 toggles the overlay, P pauses, Esc then Q quits with 0", "[app][window][keys]") {
    const fs::path dir = scratch("keys_play");
    WindowGame w(dir);
    hold("Right", 0.8);  // the tutorial's hero starts in the top-left corner, facing east
    hold("space", 0.3);
    xdotool("key", "F1");
    CHECK(w.game.waitFor("^overlay on at tick [0-9]+$"));
    xdotool("key", "F1");
    CHECK(w.game.waitFor("^overlay off at tick [0-9]+$"));
    xdotool("key", "p");
    const std::optional<std::string> paused = w.game.waitFor("^paused at tick [0-9]+$");
    REQUIRE(paused);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // paused: no tick passes
    xdotool("key", "p");
    const std::optional<std::string> resumed = w.game.waitFor("^resumed at tick [0-9]+$");
    REQUIRE(resumed);
    CHECK(resumed->substr(resumed->find("tick")) == paused->substr(paused->find("tick")));
    xdotool("key", "Escape", "q");  // Esc opens the pause menu, Q in it quits
    REQUIRE(w.game.wait() == 0);
    const nlohmann::json stats = nlohmann::json::parse(deixis::testing::slurp(dir / "stats.json"));
    INFO(stats.dump());
    CHECK(stats["hero"]["position"][0].get<double>() > 3.0);  // walked east from x = 1.5
    CHECK(stats["hero"]["bolts_fired"].get<int>() >= 1);
    CHECK(stats["outcome"] == "running");
}

TEST_CASE("R restarts the level from tick 0, and Esc then Q still quits with 0", "[app][window][keys]") {
    const fs::path dir = scratch("keys_restart");
    WindowGame w(dir);
    hold("Right", 0.5);
    xdotool("key", "r");
    const std::optional<std::string> restarted = w.game.waitFor("^restarted .*tutorial\\.lvl at tick [0-9]+$");
    REQUIRE(restarted);
    xdotool("key", "Escape", "q");  // Esc opens the pause menu, Q in it quits
    REQUIRE(w.game.wait() == 0);
    const nlohmann::json stats = nlohmann::json::parse(deixis::testing::slurp(dir / "stats.json"));
    const unsigned before = static_cast<unsigned>(std::stoul(restarted->substr(restarted->rfind(' ') + 1)));
    INFO(stats.dump());
    CHECK(before > 0);
    CHECK(stats["hero"]["position"][0].get<double>() == Approx(1.5));  // back at the start, not moved since
    CHECK(stats["hero"]["bolts_fired"].get<int>() == 0);
}

TEST_CASE("two players on one keyboard: WASD moves player 1, arrows and right Ctrl are player 2's", "[app][window][keys][coop]") {
    const fs::path dir = scratch("keys_coop");
    WindowGame w(dir, "2");
    hold("Down", 0.6);       // player 2 (east of player 1) walks south, out of player 1's way
    hold("d", 0.8);          // player 1 walks east
    hold("Control_R", 0.3);  // player 2 fires
    xdotool("key", "Escape", "q");  // Esc opens the pause menu, Q in it quits
    REQUIRE(w.game.wait() == 0);
    const nlohmann::json stats = nlohmann::json::parse(deixis::testing::slurp(dir / "stats.json"));
    INFO(stats.dump());
    REQUIRE(stats["heroes"].size() == 2);
    const nlohmann::json& one = stats["heroes"][0];
    const nlohmann::json& two = stats["heroes"][1];
    CHECK(one["position"][0].get<double>() > 3.0);  // walked east from x = 1.5
    CHECK(two["position"][1].get<double>() < one["position"][1].get<double>() - 1.0);  // went south
    CHECK(two["position"][0].get<double>() == Approx(2.5).margin(0.2));  // and only south
    CHECK(stats["hero"]["bolts_fired"].get<int>() >= 1);  // the run's bolts: player 2's shot
}
