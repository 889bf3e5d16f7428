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

/// What the bottom of a screenshot shows: the live-editing panel's band (red: an error; amber: warnings
/// only) and how many rows high it is.
struct Panel {
    enum Colour { None, Red, Amber } colour = None;
    int rows = 0;
};

Panel panelOf(const std::string& png) {
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(png.c_str(), &w, &h, &n, 3);
    if (!px) return {};
    auto band = [&](int y) {
        int red = 0, amber = 0, samples = 0;
        for (int x = 0; x < w; x += 16, ++samples) {
            const unsigned char* p = px + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
            red += p[0] > 80 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
            amber += p[0] > 60 && p[1] > p[0] / 2 && p[1] < p[0] && p[2] < p[0] / 4;
        }
        return red > samples * 3 / 4 ? Panel::Red : amber > samples * 3 / 4 ? Panel::Amber : Panel::None;
    };
    Panel panel;
    panel.colour = band(h - 3);
    // Up from the bottom while the band's colour holds on most of the row (text covers a few pixels).
    for (int y = h - 3; y >= 0 && panel.colour != Panel::None && band(y) == panel.colour; --y) panel.rows = h - 2 - y;
    stbi_image_free(px);
    return panel;
}

bool showsErrorPanel(const std::string& png) { return panelOf(png).colour == Panel::Red; }

/// The PNG a `screenshot PATH ...` line names, in the scratch directory.
std::string shotIn(const fs::path& dir, const std::string& line) {
    const std::size_t from = line.find(' ') + 1;
    return (dir / line.substr(from, line.find(' ', from) - from)).string();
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
    const std::string from = "goal(struck, 2.0, prey).";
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
    CHECK(game.waitFor("grunt\\.pl: not reloaded: keeping the last good version", true));
    const unsigned tickAtError = chosen(trace, "flee").traced;
    screenshot();
    const std::optional<std::string> shot = game.waitFor("^screenshot (\\S+) at tick [0-9]+$");
    REQUIRE(shot);
    CHECK(showsErrorPanel(shotIn(s.dir, *shot)));
    CHECK(waitChosen(trace, "flee", tickAtError) > tickAtError);  // still running the last good brain

    // 4. Undone: back to exactly the version that runs. One line says so and the panel is gone.
    deixis::testing::saveByRename(s.dir / "grunt.pl", fleeing);
    CHECK(game.waitFor("grunt\\.pl: back to the running version at tick [0-9]+"));
    screenshot();
    const std::optional<std::string> undone = game.waitFor("^screenshot (\\S+) at tick [0-9]+$");
    REQUIRE(undone);
    CHECK(panelOf(shotIn(s.dir, *undone)).colour == Panel::None);
    // A save of the same bytes again: still one line.
    deixis::testing::saveInPlace(s.dir / "grunt.pl", fleeing);
    CHECK(game.waitFor("grunt\\.pl: unchanged at tick [0-9]+ \\(the same bytes as the running version\\)"));

    // 5. A brain that compiles with a warning (a misspelt sensor, now always false): reloaded, and the
    // warning stays in an amber panel, wrapped to the window's width, not only on stderr.
    deixis::testing::saveByRename(s.dir / "grunt.pl", fleeing + "\nwary(X) :- hero(X), visibel(X).\n");
    CHECK(game.waitFor("^reloaded .*grunt\\.pl at tick [0-9]+ \\(1 warning\\)$"));
    CHECK(game.waitFor("grunt\\.pl:[0-9]+:[0-9]+: warning: visibel/1 is neither a sensor nor defined by a rule", true));
    screenshot();
    const std::optional<std::string> warned = game.waitFor("^screenshot (\\S+) at tick [0-9]+$");
    REQUIRE(warned);
    const Panel amber = panelOf(shotIn(s.dir, *warned));
    CHECK(amber.colour == Panel::Amber);
    // The title and the warning wrapped onto two lines (it is longer than one): three lines of text,
    // 20 px each with the font at twice its size in a 720 px frame, where one line of warning is 52 px.
    CHECK(amber.rows >= 60);

    // 6. Fixed: reloaded, the panel gone.
    deixis::testing::saveByRename(s.dir / "grunt.pl", original);
    CHECK(game.waitFor("^reloaded .*grunt\\.pl at tick [0-9]+$"));

    // 7. The level edited: it restarts from the new contents.
    std::string level = deixis::testing::slurp(s.dir / "live.lvl");
    level.replace(level.find("seed = 3"), 8, "seed = 4");
    deixis::testing::saveInPlace(s.dir / "live.lvl", level);
    CHECK(game.waitFor("^reloaded .*live\\.lvl at tick [0-9]+ \\(level restarted\\)$"));
}

}  // namespace

TEST_CASE("live editing headless: brain rewritten, broken, undone, warned, fixed, level edited, exit 0", "[app][live]") {
    const Scratch s("live_headless");
    Child game({kDeixis, "play", "live.lvl", "--headless", "--watch", "--input", "idle.txt", "--trace", "1",
                "trace.jsonl", "--screenshot", "shot.png", "--stats", "stats.json"},
               s.dir.string());
    // It says what it watches as it starts: the level and the brains it uses.
    CHECK(game.waitFor("^watching [0-9]+ files \\((inotify|polling)\\): a save reloads it$"));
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
    REQUIRE(deixis::testing::focusWindow("Deixis - Live arena") == 0);
    liveEditWalkthrough(game, s, [] { deixis::testing::xdotool("key", "F12"); });
    deixis::testing::xdotool("key", "Escape", "q");  // the pause menu, then quit
    CHECK(game.wait() == 0);
    CHECK(game.out().find("play live.lvl (window)") != std::string::npos);
}

namespace {

/// A broken copy of the grunt brain in `s` (a rule that does not parse).
void breakBrain(const Scratch& s) { deixis::testing::saveInPlace(s.dir / "grunt.pl", s.brain() + "\noops(X :- hero(X).\n"); }

/// Started broken: the problem on stderr and in the panel, a wait, then the fix starts the game.
void startBrokenThenFix(Child& game, const Scratch& s, const std::string& original, const std::function<void()>& screenshot) {
    REQUIRE(game.started());
    CHECK(game.waitFor("grunt\\.pl:[0-9]+:[0-9]+: error: ", true));
    REQUIRE(game.waitFor("^live\\.lvl: nothing runs yet; watching [0-9]+ files .*: a save that fixes it starts the game$"));
    screenshot();
    const std::optional<std::string> shot = game.waitFor("^screenshot (\\S+) \\(waiting for a fix\\)$");
    REQUIRE(shot);
    CHECK(showsErrorPanel(shotIn(s.dir, *shot)));
    // Still broken in another way: one line, and it goes on waiting.
    deixis::testing::saveInPlace(s.dir / "grunt.pl", original + "\nalso(X :- .\n");
    CHECK(game.waitFor("grunt\\.pl: saved: still not valid, waiting for a fix", true));
    // Fixed: the game starts, and the grunt thinks with the fixed brain.
    deixis::testing::saveByRename(s.dir / "grunt.pl", original);
    CHECK(game.waitFor("grunt\\.pl: saved: the files are valid now, starting$"));
    CHECK(game.waitFor("^watching [0-9]+ files .*: a save reloads it$"));
    CHECK(waitChosen(s.dir / "trace.jsonl", "chase", 0) > 0);
}

}  // namespace

TEST_CASE("play --watch started on a broken brain shows the problem and waits for the fix, then plays", "[app][live]") {
    const Scratch s("live_broken_start");
    const std::string original = s.brain();
    breakBrain(s);
    Child game({kDeixis, "play", "live.lvl", "--headless", "--watch", "--input", "idle.txt", "--trace", "1", "trace.jsonl",
                "--screenshot", "shot.png"},
               s.dir.string());
    startBrokenThenFix(game, s, original, [&] { game.signal(SIGUSR1); });
    game.signal(SIGTERM);
    CHECK(game.wait() == 0);

    // Stopped before any fix: nothing was played, the files are still invalid: exit 1. Without --watch
    // (and no window) it does not wait at all.
    breakBrain(s);
    Child stopped({kDeixis, "play", "live.lvl", "--headless", "--watch"}, s.dir.string());
    REQUIRE(stopped.waitFor("nothing runs yet"));
    stopped.signal(SIGTERM);
    CHECK(stopped.wait() == 1);
    Child once({kDeixis, "play", "live.lvl", "--headless", "--ticks", "10"}, s.dir.string());
    CHECK(once.wait() == 1);
    CHECK(once.err().find("grunt.pl:") != std::string::npos);
}

TEST_CASE("a window started on a broken brain shows the panel over the level and starts once fixed", "[app][live][window]") {
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    const Scratch s("live_broken_window");
    const std::string original = s.brain();
    breakBrain(s);
    Child game({kDeixis, "play", "live.lvl", "--input", "idle.txt", "--trace", "1", "trace.jsonl"}, s.dir.string());
    REQUIRE(deixis::testing::focusWindow("Deixis - live.lvl") == 0);
    startBrokenThenFix(game, s, original, [] { deixis::testing::xdotool("key", "F12"); });
    deixis::testing::xdotool("key", "Escape", "q");  // the pause menu, then quit
    CHECK(game.wait() == 0);
}

TEST_CASE("level check --watch checks the level again when a brain it names is saved", "[app][live]") {
    const Scratch s("live_level_check");
    Child check({kDeixis, "level", "check", "--watch", "live.lvl"}, s.dir.string());
    REQUIRE(check.waitFor("^live\\.lvl: ok "));
    CHECK(check.waitFor("^  brain\\.grunt = grunt\\.pl \\(next to the level\\)$"));
    CHECK(check.waitFor("^watching [0-9]+ files \\((inotify|polling)\\); Ctrl-C stops$"));
    breakBrain(s);
    CHECK(check.waitFor("^.*grunt\\.pl saved: checking live\\.lvl again$"));
    CHECK(check.waitFor("grunt\\.pl:[0-9]+:[0-9]+: error: ", true));
    deixis::testing::saveByRename(s.dir / "grunt.pl", deixis::testing::slurp(fs::path(kSource) / "assets/brains/grunt.pl"));
    CHECK(check.waitFor("^live\\.lvl: ok "));
    check.signal(SIGINT);
    CHECK(check.wait() == 0);
}
