// Live editing end to end: a real `deixis play` (headless --watch, or a window under Xvfb) while its files change.
#include <catch2/catch.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <filesystem>
#include <string>

#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::Child;

namespace {

const std::string kSource = DEIXIS_SOURCE_DIR;
const std::string kDeixis = DEIXIS_EXE;

/// A scratch copy of the live arena and the shipped grunt brain, per test.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name) : dir(fs::path(DEIXIS_BINARY_DIR) / "test-out" / name) {
        fs::remove_all(dir);
        fs::create_directories(dir);
        fs::copy_file(kSource + "/tests/levels/live_arena.lvl", dir / "live.lvl");
        fs::copy_file(kSource + "/assets/brains/grunt.pl", dir / "grunt.pl");
        std::ofstream(dir / "idle.txt") << "# the hero stands still\n10000000 -\n";
    }
    std::string brain() const { return deixis::testing::slurp(dir / "grunt.pl"); }
};

struct Chosen {
    unsigned first = 0, last = 0;  // ticks the traced NPC chose the behavior first and last (0: never)
    unsigned traced = 0;           // the last tick traced at all
};

/// When the traced NPC chose `behavior`, from the trace file as it stands.
Chosen chosen(const fs::path& trace, const std::string& behavior) {
    std::istringstream lines(deixis::testing::slurp(trace));
    Chosen c;
    const std::regex tick("^\\{\"tick\":([0-9]+)");
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, tick)) continue;
        c.traced = static_cast<unsigned>(std::stoul(m[1]));
        if (line.find("\"chosen\":{\"name\":\"" + behavior + "\"") == std::string::npos) continue;
        if (c.first == 0) c.first = c.traced;
        c.last = c.traced;
    }
    return c;
}

/// Waits until the trace shows `behavior` chosen at a tick after `after`; that tick, or 0.
unsigned waitChosen(const fs::path& trace, const std::string& behavior, unsigned after) {
    for (int i = 0; i < 400; ++i) {
        const unsigned t = chosen(trace, behavior).last;
        if (t > after) return t;
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return 0;
}

unsigned tickOf(const std::string& line) {
    std::smatch m;
    std::regex_search(line, m, std::regex("at tick ([0-9]+)"));
    return m.empty() ? 0 : static_cast<unsigned>(std::stoul(m[1]));
}

/// Whether the bottom rows of a screenshot are the error panel's red band.
bool showsErrorPanel(const std::string& png) {
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(png.c_str(), &w, &h, &n, 3);
    if (!px) return false;
    int red = 0;
    for (int x = 0; x < w; x += 16) {
        const unsigned char* p = px + (static_cast<std::size_t>(h - 3) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
        red += p[0] > 80 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
    }
    stbi_image_free(px);
    return red > (w / 16) * 3 / 4;
}

/// The walk-through, the same whichever way the session runs. `screenshot` asks for one.
void liveEditWalkthrough(Child& game, const Scratch& s, const std::function<void()>& screenshot) {
    const fs::path trace = s.dir / "trace.jsonl";
    REQUIRE(game.started());
    // 1. The grunt hears the idle hero and comes for it.
    REQUIRE(waitChosen(trace, "chase", 0) > 0);
    const std::string original = s.brain();

    // 2. A rewrite (saved the vim way) makes it run instead: the trace says so after the reload.
    std::string fleeing = original;
    const std::string from = "goal(touching, 2.0, prey).";
    REQUIRE(fleeing.find(from) != std::string::npos);
    fleeing.replace(fleeing.find(from), from.size(), "goal(far, 3.0, prey).");
    deixis::testing::saveByRename(s.dir / "grunt.pl", fleeing);
    const std::optional<std::string> reloaded = game.waitFor("^reloaded .*grunt\\.pl at tick [0-9]+$");
    INFO(game.out() << game.err());
    REQUIRE(reloaded);
    const unsigned firstFlee = chosen(trace, "flee").first;
    CHECK((firstFlee == 0 || firstFlee > tickOf(*reloaded)));  // never before the edit
    CHECK(waitChosen(trace, "flee", tickOf(*reloaded)) > tickOf(*reloaded));

    // 3. A broken save (the VS Code way): the error line, the game runs on, the panel shows it.
    deixis::testing::saveInPlace(s.dir / "grunt.pl", fleeing + "\noops(X :- hero(X).\n");
    const std::optional<std::string> error = game.waitFor("grunt\\.pl:[0-9]+:[0-9]+: error: ", true);
    REQUIRE(error);
    const unsigned tickAtError = chosen(trace, "flee").traced;
    screenshot();
    const std::optional<std::string> shot = game.waitFor("^screenshot (\\S+) at tick [0-9]+$");
    REQUIRE(shot);
    const std::string png = (s.dir / shot->substr(11, shot->find(" at tick") - 11)).string();
    CHECK(showsErrorPanel(png));
    CHECK(waitChosen(trace, "flee", tickAtError) > tickAtError);  // still running the last good brain

    // 4. Fixed: reloaded.
    deixis::testing::saveByRename(s.dir / "grunt.pl", original);
    CHECK(game.waitFor("^reloaded .*grunt\\.pl at tick [0-9]+$"));

    // 5. The level edited: it restarts from the new contents.
    std::string level = deixis::testing::slurp(s.dir / "live.lvl");
    level.replace(level.find("seed = 3"), 8, "seed = 4");
    deixis::testing::saveInPlace(s.dir / "live.lvl", level);
    CHECK(game.waitFor("^reloaded .*live\\.lvl at tick [0-9]+ \\(level restarted\\)$"));
}

}  // namespace

TEST_CASE("live editing headless: brain rewritten, broken, fixed; level edited; exit 0", "[app][live]") {
    const Scratch s("live_headless");
    Child game({kDeixis, "play", "live.lvl", "--headless", "--watch", "--input", "idle.txt", "--trace", "1",
                "trace.jsonl", "--screenshot", "shot.png", "--stats", "stats.json"},
               s.dir.string());
    liveEditWalkthrough(game, s, [&] { game.signal(SIGUSR1); });
    // 6. A clean stop: exit 0, the summary and the stats written.
    game.signal(SIGTERM);
    CHECK(game.wait() == 0);
    CHECK(game.out().find("play live.lvl (headless, scripted input)") != std::string::npos);
    CHECK(fs::exists(s.dir / "stats.json"));
}

TEST_CASE("live editing in a window under Xvfb: the same walk-through, quit with Esc", "[app][live][window]") {
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    const Scratch s("live_window");
    Child game({kDeixis, "play", "live.lvl", "--input", "idle.txt", "--trace", "1", "trace.jsonl"}, s.dir.string());
    REQUIRE(deixis::testing::sh("xdotool search --sync --name 'Deixis - Live arena' windowfocus --sync >/dev/null") == 0);
    liveEditWalkthrough(game, s, [] { deixis::testing::sh("xdotool key F12"); });
    deixis::testing::sh("xdotool key Escape");
    CHECK(game.wait() == 0);
    CHECK(game.out().find("play live.lvl (window)") != std::string::npos);
}
