// The arcade shell in a real window under Xvfb, driven by xdotool: title screen, campaign, pause menu,
// Choose level, victory, name entry and the high-score table, as a player goes through them.
#include <catch2/catch.hpp>

#include <stb/stb_image.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "test_scratch.hpp"
#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::scratch;
using deixis::testing::Child;
using deixis::testing::focusWindow;
using deixis::testing::xdotool;

namespace {

/// `deixis play ARGS...` in a window of its own X server, focused, its high scores in `dir`/xdg.
struct Arcade {
    deixis::testing::Xvfb x;
    Child game;
    Arcade(const fs::path& dir, std::vector<std::string> args)
        : game((setenv("XDG_DATA_HOME", (dir / "xdg").c_str(), 1), withExe(std::move(args))), dir.string()) {
        REQUIRE(x.ok());
        REQUIRE(game.started());
        REQUIRE(focusWindow("^Deixis") == 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    static std::vector<std::string> withExe(std::vector<std::string> args) {
        args.insert(args.begin(), {DEIXIS_EXE, "play", "--mute"});
        return args;
    }
};

/// How many pixels of a PNG are the menus' gold (titles, the selected item).
int goldPixels(const fs::path& png) {
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(png.c_str(), &w, &h, &n, 3);
    if (!px) return -1;
    int gold = 0;
    for (int i = 0; i < w * h; ++i) {
        const unsigned char* p = px + 3 * i;
        gold += p[0] > 200 && p[1] > 150 && p[1] < 240 && p[2] < 140;
    }
    stbi_image_free(px);
    return gold;
}

/// Every shipped level's `name` (the .lvl files' `name =` lines; a Tiled map is named by its file here).
std::set<std::string> shippedLevelNames() {
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(DEIXIS_SOURCE_DIR) / "levels")) {
        const std::string ext = e.path().extension().string();
        if (ext != ".lvl" && ext != ".tmx" && ext != ".tmj" && ext != ".json") continue;
        std::smatch m;
        const std::string text = deixis::testing::slurp(e.path());
        static const std::regex kName("(^|\n)name = ([^\n]*)|name=\"name\"[^>]*value=\"([^\"]*)\"");
        if (std::regex_search(text, m, kName)) names.insert(m[2].matched ? m[2].str() : m[3].str());
        else names.insert(e.path().filename().string());
    }
    return names;
}

}  // namespace

TEST_CASE("title -> Start campaign plays the first level, pause -> Quit to title, Esc on the title quits", "[app][window][arcade]") {
    const fs::path dir = scratch("arcade_title");
    Arcade a(dir, {});
    REQUIRE(a.game.waitFor("^ui title: Start campaign \\| Choose level \\| High scores \\| Controls \\| Quit$"));
    a.game.signal(SIGUSR1);  // what the title screen shows
    const std::optional<std::string> shot = a.game.waitFor("^screenshot .*shot-deixis\\.png$");
    REQUIRE(shot);
    CHECK(goldPixels(dir / shot->substr(11)) > 2000);  // the DEIXIS banner and the selected item, drawn
    xdotool("key", "Return");
    REQUIRE(a.game.waitFor("^ui level .*levels/tutorial\\.lvl$"));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    xdotool("key", "Escape");
    const std::optional<std::string> paused = a.game.waitFor("^paused at tick [0-9]+$");
    REQUIRE(paused);
    CHECK(std::stoul(paused->substr(paused->rfind(' ') + 1)) > 5);  // the level was playing
    REQUIRE(a.game.waitFor("^ui pause: Resume \\| Restart level \\| Quit to title$"));
    xdotool("key", "Down", "Return");  // Restart level: tick 0 again, playing
    REQUIRE(a.game.waitFor("^restarted .*levels/tutorial\\.lvl at tick [0-9]+$"));
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    xdotool("key", "p");
    REQUIRE(a.game.waitFor("^paused at tick [0-9]+$"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    xdotool("key", "Down", "Down", "Return");
    REQUIRE(a.game.waitFor("^ui quit to title$"));
    REQUIRE(a.game.waitFor("^ui title: "));
    xdotool("key", "Escape");
    REQUIRE(a.game.wait() == 0);
}

TEST_CASE("Choose level lists every shipped level by its name, and plays the one chosen", "[app][window][arcade]") {
    const fs::path dir = scratch("arcade_choose");
    Arcade a(dir, {});
    REQUIRE(a.game.waitFor("^ui title: "));
    xdotool("key", "Down", "Return");
    const std::optional<std::string> listed = a.game.waitFor("^ui choose level: ");
    REQUIRE(listed);
    std::set<std::string> items;
    std::string rest = listed->substr(std::string("ui choose level: ").size());
    for (std::size_t bar; (bar = rest.find(" | ")) != std::string::npos; rest = rest.substr(bar + 3)) items.insert(rest.substr(0, bar));
    CHECK(rest == "Back");
    CHECK(items == shippedLevelNames());
    xdotool("key", "Return");  // the first: a level plays
    REQUIRE(a.game.waitFor("^ui level .*levels/.*$"));
    xdotool("key", "Escape", "q");
    REQUIRE(a.game.wait() == 0);
}

TEST_CASE("a won campaign shows the victory screen, takes three letters and keeps them in the table", "[app][window][arcade][scores]") {
    const fs::path dir = scratch("arcade_victory");
    Arcade a(dir, {"--campaign", std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/campaign_two.txt", "--autopilot"});
    REQUIRE(a.game.waitFor("^ui level .*campaign_one\\.lvl$"));
    REQUIRE(a.game.waitFor("^ui level end: completed, score 200$"));
    REQUIRE(a.game.waitFor("^ui level .*campaign_two\\.lvl$"));  // on by itself after LEVEL COMPLETE
    REQUIRE(a.game.waitFor("^ui level end: completed, score 300$"));  // started with level 1's 200
    REQUIRE(a.game.waitFor("^ui victory: Continue$"));
    xdotool("key", "Return");
    REQUIRE(a.game.waitFor("^ui name entry campaign:campaign_two, score 300$"));
    xdotool("key", "Up", "Return", "Down", "Return", "Up", "Up", "Return");  // B, Z, C
    REQUIRE(a.game.waitFor("^ui name BZC$"));
    const fs::path table = dir / "xdg" / "deixis" / "scores.json";
    REQUIRE(a.game.waitFor("^high score: BZC 300 is number 1 of campaign:campaign_two \\(" + table.string() + "\\)$"));
    REQUIRE(a.game.waitFor("^ui high scores campaign:campaign_two$"));
    xdotool("key", "Return");
    REQUIRE(a.game.waitFor("^ui title: "));
    xdotool("key", "Escape");
    REQUIRE(a.game.wait() == 0);
    const nlohmann::json j = nlohmann::json::parse(deixis::testing::slurp(table));
    REQUIRE(j["tables"]["campaign:campaign_two"].size() == 1);
    CHECK(j["tables"]["campaign:campaign_two"][0]["name"] == "BZC");
    CHECK(j["tables"]["campaign:campaign_two"][0]["score"] == 300);
}

TEST_CASE("an XDG_DATA_HOME that cannot be written: the name is taken, one line says why it was not saved, the game goes on", "[app][window][arcade][scores]") {
    const fs::path dir = scratch("arcade_unwritable");
    Arcade a(dir, {"--campaign", std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/campaign_two.txt", "--autopilot"});
    // A file where the data folder should be: no one, not even root, can make deixis/ under it.
    std::ofstream(dir / "xdg") << "not a folder\n";
    REQUIRE(a.game.waitFor("^ui victory: Continue$", false, 40));
    xdotool("key", "Return");
    REQUIRE(a.game.waitFor("^ui name entry campaign:campaign_two, score 300$"));
    xdotool("key", "Return", "Return", "Return");
    REQUIRE(a.game.waitFor("^ui name AAA$"));
    REQUIRE(a.game.waitFor("^ui high scores campaign:campaign_two$"));
    xdotool("key", "Return");
    REQUIRE(a.game.waitFor("^ui title: "));
    xdotool("key", "Escape");
    REQUIRE(a.game.wait() == 0);
    const std::string err = a.game.err();
    INFO(err);
    const std::string table = (dir / "xdg" / "deixis" / "scores.json").string();
    CHECK(err.find(table + ": error: ") != std::string::npos);
    CHECK(a.game.out().find("high score: AAA") == std::string::npos);  // not claimed as saved
}
