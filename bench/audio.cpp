// `deixis-bench audio`: what sound costs on the simulation thread per tick (event mapping + queueing) and
// in the audio callback per buffer (the mix), on a shipped level played by the autopilot.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "audio/game_audio.hpp"
#include "audio/mixer.hpp"
#include "audio/sound_cues.hpp"
#include "bench.hpp"
#include "cli/cli_parse.hpp"
#include "input/autopilot.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "timer.hpp"

namespace deixis::bench {

namespace {

struct Series {
    std::vector<double> ns;
    double mean() const { return ns.empty() ? 0 : std::accumulate(ns.begin(), ns.end(), 0.0) / static_cast<double>(ns.size()); }
    double max() const { return ns.empty() ? 0 : *std::max_element(ns.begin(), ns.end()); }
    double p99() const {
        if (ns.empty()) return 0;
        std::vector<double> s = ns;
        std::sort(s.begin(), s.end());
        return s[std::min(s.size() - 1, s.size() * 99 / 100)];
    }
};

}  // namespace

int runAudioBench(int argc, char** argv) {
    CLI::App app{"What sound costs: per tick on the simulation thread (events -> cues -> the mixer's queue) and per\n"
                 "512-frame buffer in the audio callback (the mix), on a level played by the autopilot. No device is\n"
                 "opened: the mix runs on this thread between ticks, 800 frames per tick, as the callback would.",
                 "deixis-bench audio"};
    std::string level = "levels/dungeon.lvl";
    int ticks = 3600;
    bool json = false, quick = false;
    app.add_option("level", level, "level file")->capture_default_str();
    app.add_option("--ticks", ticks, "ticks to play")->capture_default_str();
    app.add_flag("--json", json, "print one JSON object instead of the table");
    app.add_flag("--quick", quick, "600 ticks, for a smoke test");
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench audio")) return *rc;
    if (quick && app.count("--ticks") == 0) ticks = 600;
    if (ticks < 1) {
        std::fprintf(stderr, "deixis bench audio: --ticks must be >= 1\n");
        return kBenchUsage;
    }
    game::RunFilesLoad load = game::loadRunFiles(level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return load.exitCode;

    game::Simulation sim(load.files->level, load.files->brains);
    game::AutopilotState pilot;
    const audio::SoundBank bank(audio::GameAudio::kSampleRate);
    audio::Mixer mixer(bank);
    audio::SoundCues cues;
    std::vector<audio::Cue> tickCues;
    std::vector<std::int16_t> buffer(2 * audio::GameAudio::kBufferFrames);
    Series tick, sound, mix;
    using Clock = std::chrono::steady_clock;
    double clockNs = 1e300;  // an empty timing, the smallest of many
    for (int i = 0; i < 1000; ++i) {
        const auto a = Clock::now();
        const auto b = Clock::now();
        clockNs = std::min(clockNs, std::chrono::duration<double, std::nano>(b - a).count());
    }
    std::uint64_t cueCount = 0, events = 0, pending = 0;
    for (int t = 0; t < ticks && sim.outcome() == game::Outcome::Running; ++t) {
        Stopwatch sw;
        sim.tick(game::autopilot(sim.world(), pilot));
        tick.ns.push_back(sw.cpuNs());
        events += sim.world().events().size();
        // The simulation thread's part: exactly GameAudio::afterTick's work. It takes about a
        // microsecond, less than a thread-CPU clock read (a system call), so it is timed on the steady
        // clock (vDSO, tens of ns) with the cost of an empty timing taken off.
        const auto s0 = Clock::now();
        tickCues.clear();
        cues.map(sim.world(), tickCues);
        for (const audio::Cue& c : tickCues) mixer.submit(c);
        const auto s1 = Clock::now();
        sound.ns.push_back(std::max(0.0, std::chrono::duration<double, std::nano>(s1 - s0).count() - clockNs));
        cueCount += tickCues.size();
        // The callback's part: 800 frames a tick, in 512-frame buffers.
        pending += audio::GameAudio::kFramesPerTick;
        while (pending >= static_cast<std::uint64_t>(audio::GameAudio::kBufferFrames)) {
            const Stopwatch sm;
            mixer.render(buffer.data(), audio::GameAudio::kBufferFrames);
            mix.ns.push_back(sm.cpuNs());
            pending -= audio::GameAudio::kBufferFrames;
        }
    }
    // The mix at its worst: every voice busy (the voice limit's 12 long sounds, topped up as they end).
    Series full;
    for (int b = 0; b < 2000; ++b) {
        for (int v = mixer.activeVoices(); v < mixer.voiceLimit(); ++v) mixer.submit({audio::Effect::Death, 0.3f, 1});
        const Stopwatch sm;
        mixer.render(buffer.data(), audio::GameAudio::kBufferFrames);
        full.ns.push_back(sm.cpuNs());
    }
    const double budgetNs = 1e9 * audio::GameAudio::kBufferFrames / audio::GameAudio::kSampleRate;
    if (json) {
        std::printf("{\"level\": \"%s\", \"ticks\": %zu, \"events\": %llu, \"cues\": %llu, \"stolen\": %llu,\n"
                    " \"tick_us_mean\": %.3f, \"sound_ns_per_tick_mean\": %.1f, \"sound_ns_per_tick_p99\": %.1f, "
                    "\"sound_ns_per_tick_max\": %.1f, \"sound_share_of_tick\": %.6f,\n"
                    " \"mix_us_per_buffer_mean\": %.3f, \"mix_us_per_buffer_max\": %.3f, \"mix_share_of_buffer\": %.6f,\n"
                    " \"mix_full_us_per_buffer_mean\": %.3f, \"mix_full_us_per_buffer_max\": %.3f}\n",
                    level.c_str(), tick.ns.size(), static_cast<unsigned long long>(events),
                    static_cast<unsigned long long>(cueCount), static_cast<unsigned long long>(mixer.stolen()),
                    tick.mean() / 1e3, sound.mean(), sound.p99(), sound.max(), sound.mean() / std::max(1.0, tick.mean()),
                    mix.mean() / 1e3, mix.max() / 1e3, mix.mean() / budgetNs, full.mean() / 1e3, full.max() / 1e3);
        return kBenchOk;
    }
    std::printf("audio bench: %s, %zu ticks by the autopilot, %llu events, %llu cues (%llu voices stolen);\n"
                "  the tick and the mix on the thread's CPU clock, sound per tick on the steady clock less %.0f ns per timing\n",
                level.c_str(), tick.ns.size(), static_cast<unsigned long long>(events),
                static_cast<unsigned long long>(cueCount), static_cast<unsigned long long>(mixer.stolen()), clockNs);
    std::printf("  %-44s %10s %10s %10s\n", "", "mean", "p99", "max");
    std::printf("  %-44s %8.1f us %8.1f us %8.1f us\n", "the tick itself", tick.mean() / 1e3, tick.p99() / 1e3, tick.max() / 1e3);
    std::printf("  %-44s %8.0f ns %8.0f ns %8.0f ns   (%.4f%% of the tick)\n", "sound per tick (events -> cues -> queue)",
                sound.mean(), sound.p99(), sound.max(), 100 * sound.mean() / std::max(1.0, tick.mean()));
    std::printf("  %-44s %8.2f us %8.2f us %8.2f us   (%.3f%% of its %.1f ms)\n", "mix per 512-frame buffer (audio callback)",
                mix.mean() / 1e3, mix.p99() / 1e3, mix.max() / 1e3, 100 * mix.mean() / budgetNs, budgetNs / 1e6);
    std::printf("  %-44s %8.2f us %8.2f us %8.2f us   (%.3f%% of its %.1f ms)\n", "mix per buffer, all 12 voices playing",
                full.mean() / 1e3, full.p99() / 1e3, full.max() / 1e3, 100 * full.mean() / budgetNs, budgetNs / 1e6);
    return kBenchOk;
}

}  // namespace deixis::bench
