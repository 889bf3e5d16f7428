// Sound in a real window under Xvfb (SDL's disk audio driver as the device): --mute, M, - and =, as a
// player presses them, and what the device was given.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "child.hpp"

namespace fs = std::filesystem;
using deixis::testing::Child;
using deixis::testing::focusWindow;
using deixis::testing::RunOptions;
using deixis::testing::run;
using deixis::testing::xdotool;

TEST_CASE("a window starts muted with --mute, M unmutes, minus and equals step the volume, and fire is heard", "[app][window][sound]") {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-out" / "sound_keys";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path pcm = dir / "window.raw";
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", pcm.c_str(), 1);
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    Child game({DEIXIS_EXE, "play", std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/audio_room.lvl", "--mute"}, dir.string());
    REQUIRE(game.started());
    REQUIRE(focusWindow("Deixis - Audio room") == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    // Muted: firing makes no sound.
    xdotool("keydown", "space");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    xdotool("keyup", "space");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::uintmax_t mutedBytes = fs::file_size(pcm);
    xdotool("key", "m");
    CHECK(game.waitFor("^sound on at tick [0-9]+$"));
    xdotool("key", "equal");
    CHECK(game.waitFor("^volume 90% at tick [0-9]+$"));
    xdotool("key", "equal", "equal");
    CHECK(game.waitFor("^volume 100% at tick [0-9]+$"));
    CHECK(game.waitFor("^volume 100% at tick [0-9]+$"));  // the top: a press more stays there
    xdotool("key", "minus");
    CHECK(game.waitFor("^volume 90% at tick [0-9]+$"));
    xdotool("keydown", "space");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdotool("keyup", "space");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    xdotool("key", "Escape", "q");  // Esc opens the pause menu, Q in it quits
    REQUIRE(game.wait() == 0);
    CHECK(game.err().find("playing silent") == std::string::npos);
    const std::string bytes = deixis::testing::slurp(pcm);
    REQUIRE(bytes.size() > mutedBytes);
    REQUIRE(mutedBytes % 4 == 0);
    const auto* samples = reinterpret_cast<const std::int16_t*>(bytes.data());
    const std::size_t mutedSamples = static_cast<std::size_t>(mutedBytes / 2), all = bytes.size() / 2;
    // While muted the device got only zeros; once M unmuted it, the bolts were heard.
    CHECK(std::all_of(samples, samples + mutedSamples, [](std::int16_t v) { return v == 0; }));
    CHECK(std::any_of(samples + mutedSamples, samples + all, [](std::int16_t v) { return std::abs(static_cast<int>(v)) > 1000; }));
}

TEST_CASE("replay in a window is heard, and silent with --mute", "[app][window][sound]") {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-out" / "sound_replay";
    fs::remove_all(dir);
    fs::create_directories(dir);
    // The sound test's script fires at ticks 31 and 91: two seconds of it are enough.
    RunOptions inDir;
    inDir.workdir = dir.string();
    inDir.stdoutFile = "/dev/null";
    REQUIRE(run({DEIXIS_EXE, "record", DEIXIS_SOURCE_DIR "/tests/levels/audio_room.lvl", "--input",
                 DEIXIS_SOURCE_DIR "/tests/levels/audio_room.txt", "--ticks", "120", "--out", "run.replay"},
                inDir) == 0);
    deixis::testing::Xvfb x;
    REQUIRE(x.ok());
    setenv("SDL_AUDIODRIVER", "disk", 1);
    for (const bool mute : {false, true}) {
        INFO((mute ? "--mute" : "with sound"));
        const fs::path pcm = dir / (mute ? "muted.raw" : "heard.raw");
        setenv("SDL_DISKAUDIOFILE", pcm.c_str(), 1);
        std::vector<std::string> argv{DEIXIS_EXE, "replay", "run.replay"};
        if (mute) argv.push_back("--mute");
        Child replay(argv, dir.string());
        REQUIRE(replay.started());
        REQUIRE(replay.wait(30) == 0);  // it plays the 120 ticks, holds the last frame, and closes
        CHECK(replay.err().find("playing silent") == std::string::npos);
        const std::string bytes = deixis::testing::slurp(pcm);
        REQUIRE(bytes.size() > 4 * 48000);  // two seconds of stream at least
        const auto* s = reinterpret_cast<const std::int16_t*>(bytes.data());
        const std::size_t n = bytes.size() / 2;
        const bool any = std::any_of(s, s + n, [](std::int16_t v) { return std::abs(static_cast<int>(v)) > 1000; });
        CHECK(any == !mute);
        if (mute) CHECK(std::all_of(s, s + n, [](std::int16_t v) { return v == 0; }));
    }
}
