// Sound end to end: the WorldEvents a scripted run maps to effects, and the PCM that `deixis play
// --headless --audio` writes through SDL's disk driver, lined up with the ticks sample for sample.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "audio/game_audio.hpp"
#include "audio/sound_cues.hpp"
#include "core/tick_input.hpp"
#include "files/files.hpp"
#include "files/process.hpp"
#include "input/input_script.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

using namespace deixis;
using audio::Effect;
using audio::GameAudio;

namespace {

const std::string kLevel = std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/audio_room.lvl";
const std::string kScript = std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/audio_room.txt";

struct TickCue {
    std::uint32_t tick;  // tickCount after the tick
    Effect effect;
};

struct ScriptedRun {
    std::vector<TickCue> cues;
    std::uint32_t ticks = 0;
    std::uint64_t hash = 0;
};

/// The scripted run in this process, without any sound: the cues each tick maps to, and the final hash.
ScriptedRun runScript() {
    game::RunFilesLoad load = game::loadRunFiles(kLevel);
    REQUIRE(load.files);
    const std::optional<std::string> text = game::readFile(kScript);
    REQUIRE(text);
    const game::InputScript script = game::parseInputScript(*text, kScript);
    REQUIRE(script.errors.empty());
    game::Simulation sim(load.files->level, load.files->brains);
    game::InputCursor cursor(script.runs);
    audio::SoundCues cues;
    ScriptedRun run;
    std::vector<audio::Cue> out;
    for (std::uint64_t t = 0; t < script.ticks(); ++t) {
        sim.tick(cursor.next());
        out.clear();
        cues.map(sim.world(), out);
        for (const audio::Cue& c : out) run.cues.push_back({sim.tickCount(), c.effect});
    }
    run.ticks = sim.tickCount();
    run.hash = sim.lastHash();
    return run;
}

struct Played {
    game::ProgramResult result;
    std::string hash;
    std::vector<std::int16_t> pcm;  // interleaved stereo
};

Played play(const std::vector<std::string>& extra, const std::string& pcmFile) {
    std::filesystem::remove(pcmFile);
    setenv("SDL_AUDIODRIVER", "disk", 1);
    setenv("SDL_DISKAUDIOFILE", pcmFile.c_str(), 1);
    std::vector<std::string> argv = {DEIXIS_EXE, "play", kLevel, "--headless", "--input", kScript};
    argv.insert(argv.end(), extra.begin(), extra.end());
    Played p;
    game::ProgramOptions options;
    options.captureOutput = true;
    p.result = game::runProgram(argv, options);
    std::smatch m;
    if (std::regex_search(p.result.output, m, std::regex("final hash (0x[0-9a-f]{16})"))) p.hash = m[1];
    std::ifstream in(pcmFile, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    p.pcm.resize(bytes.size() / 2);
    std::copy_n(bytes.data(), p.pcm.size() * 2, reinterpret_cast<char*>(p.pcm.data()));
    return p;
}

std::string hex(std::uint64_t v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
    return buf;
}

/// The first frame at or after `from` where either channel is not zero (or `to`).
std::size_t onsetFrame(const std::vector<std::int16_t>& pcm, std::size_t from, std::size_t to) {
    for (std::size_t f = from; f < to && 2 * f + 1 < pcm.size(); ++f)
        if (pcm[2 * f] != 0 || pcm[2 * f + 1] != 0) return f;
    return to;
}

int peakFrames(const std::vector<std::int16_t>& pcm, std::size_t from, std::size_t to) {
    int p = 0;
    for (std::size_t i = 2 * from; i < std::min(2 * to, pcm.size()); ++i) p = std::max(p, std::abs(static_cast<int>(pcm[i])));
    return p;
}

}  // namespace

TEST_CASE("the scripted run's events map to fire and pickup sounds at their ticks", "[audio][cues]") {
    const ScriptedRun run = runScript();
    std::vector<std::uint32_t> fires, pickups;
    for (const TickCue& c : run.cues) {
        if (c.effect == Effect::Fire) fires.push_back(c.tick);
        else if (c.effect == Effect::Pickup) pickups.push_back(c.tick);
        else FAIL("an unexpected effect: " << audio::effectName(c.effect) << " at tick " << c.tick);
    }
    // The script fires on ticks 31, 91 and 401 (one-based): the bolt is born at the end of that tick.
    CHECK(fires == std::vector<std::uint32_t>{31, 91, 401});
    // It walks east from tick 182 to 311 over the treasures at x 6.5 and 11.5.
    REQUIRE(pickups.size() == 2);
    CHECK(pickups[0] > 182);
    CHECK(pickups[1] > pickups[0] + 30);
    CHECK(pickups[1] <= 311);
}

TEST_CASE("play --headless --audio writes the run's sound, lined up with its ticks, and the same hash",
          "[audio][disk]") {
    const ScriptedRun run = runScript();
    const std::string dir = std::string(DEIXIS_BINARY_DIR) + "/test-audio";
    std::filesystem::create_directories(dir);
    const audio::SoundBank bank(GameAudio::kSampleRate);

    // The silent run: no device at all.
    const Played silent = play({}, dir + "/silent.raw");
    REQUIRE(silent.result.ok());
    CHECK(silent.hash == hex(run.hash));
    CHECK(!std::filesystem::exists(dir + "/silent.raw"));

    const Played loud = play({"--audio"}, dir + "/loud.raw");
    INFO(loud.result.output << loud.result.errors);
    REQUIRE(loud.result.ok());
    CHECK(loud.hash == hex(run.hash));
    CHECK(loud.result.output.find("audio: disk, 48000 Hz stereo") != std::string::npos);
    CHECK(loud.result.output.find("5 sounds (0 late, 0 stolen, 0 dropped)") != std::string::npos);
    const std::size_t frames = loud.pcm.size() / 2;
    REQUIRE(frames >= GameAudio::pacedFrameOfTick(run.ticks));

    // Alignment: tick T's sounds start at stream frame T * 800 + 6400 (pacedFrameOfTick): the game waits
    // for the device's clock before each tick and schedules its cues the lead ahead. The file may begin
    // with up to one buffer of silence the device wrote before its first callback (the race between
    // opening and unpausing it), so every sound's onset is shifted by the same `skew`, 0..512 frames.
    std::optional<std::int64_t> skew;
    for (const TickCue& c : run.cues) {
        INFO(audio::effectName(c.effect) << " at tick " << c.tick);
        const std::size_t due = GameAudio::pacedFrameOfTick(c.tick);
        const std::vector<std::int16_t>& s = bank.sound(c.effect);
        const std::size_t first = static_cast<std::size_t>(std::find_if(s.begin(), s.end(), [](std::int16_t v) { return v != 0; }) - s.begin());
        const std::size_t onset = onsetFrame(loud.pcm, due > 2048 ? due - 2048 : 0, due + 4096);
        const std::int64_t shift = static_cast<std::int64_t>(onset) - static_cast<std::int64_t>(due + first);
        if (!skew) skew = shift;
        CHECK(shift == *skew);
        // Non-silent within 50 ms of the tick's frame (2400 frames at 48 kHz).
        CHECK(peakFrames(loud.pcm, due, due + GameAudio::kSampleRate / 20) > 1000);
    }
    REQUIRE(skew);
    CHECK(*skew >= 0);
    CHECK(*skew <= GameAudio::kBufferFrames);

    // Silent where nothing happens: every frame outside [due, due + length) of some sound is zero.
    std::vector<bool> sounding(frames, false);
    for (const TickCue& c : run.cues) {
        const std::size_t from = GameAudio::pacedFrameOfTick(c.tick) + static_cast<std::size_t>(*skew);
        for (std::size_t f = from; f < std::min(frames, from + bank.sound(c.effect).size()); ++f) sounding[f] = true;
    }
    std::size_t quiet = 0, loudOutside = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        if (sounding[f]) continue;
        ++quiet;
        loudOutside += loud.pcm[2 * f] != 0 || loud.pcm[2 * f + 1] != 0;
    }
    CHECK(quiet > frames / 2);
    CHECK(loudOutside == 0);

    const Played muted = play({"--audio", "--mute"}, dir + "/muted.raw");
    REQUIRE(muted.result.ok());
    CHECK(muted.hash == hex(run.hash));
    CHECK(muted.pcm.size() / 2 >= GameAudio::pacedFrameOfTick(run.ticks));
    CHECK(std::all_of(muted.pcm.begin(), muted.pcm.end(), [](std::int16_t v) { return v == 0; }));
}

TEST_CASE("no audio device: one notice and the run goes on silent with the same hash", "[audio][disk]") {
    const ScriptedRun run = runScript();
    setenv("SDL_AUDIODRIVER", "no-such-driver", 1);
    game::ProgramOptions options;
    options.captureOutput = true;
    const game::ProgramResult r = game::runProgram({DEIXIS_EXE, "play", kLevel, "--headless", "--input", kScript, "--audio"}, options);
    REQUIRE(r.ok());
    CHECK(r.errors.find("deixis play: SDL audio init failed") != std::string::npos);
    CHECK(r.errors.find("playing silent") != std::string::npos);
    CHECK(std::count(r.errors.begin(), r.errors.end(), '\n') == 1);
    CHECK(r.output.find("final hash " + hex(run.hash)) != std::string::npos);
}

TEST_CASE("no sound card behind ALSA: one notice, not ALSA's own line too", "[audio][disk]") {
    setenv("SDL_AUDIODRIVER", "alsa", 1);
    game::ProgramOptions options;
    options.captureOutput = true;
    const game::ProgramResult r =
        game::runProgram({DEIXIS_EXE, "play", kLevel, "--headless", "--input", kScript, "--audio", "--ticks", "2"}, options);
    REQUIRE(r.ok());
    if (r.output.find("audio: alsa") != std::string::npos) SUCCEED("this machine has an ALSA device: nothing to report");
    else {
        CHECK(r.errors.find("ALSA lib") == std::string::npos);
        CHECK(r.errors.find("deixis play: no audio device: ALSA") != std::string::npos);
        CHECK(std::count(r.errors.begin(), r.errors.end(), '\n') == 1);
    }
}
