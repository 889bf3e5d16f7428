// `deixis replay FILE`: play a replay in the window, or verify / render frames / timedemo it headless.
#include <CLI/CLI.hpp>
#include <SDL2/SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "replay_load.hpp"
#include "replay_plot.hpp"
#include "replay_window.hpp"
#include "files/files.hpp"
#include "files/named_path.hpp"
#include "level/brain_files.hpp"
#include "render/context.hpp"
#include "render/npc_overlay.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"
#include "replay/replay_run.hpp"
#include "sim/run_files.hpp"
#include "world/world.hpp"

namespace deixis::app {

namespace {

constexpr int kFrameWidth = 1280;  // --render frame size in pixels
constexpr int kFrameHeight = 720;
constexpr std::size_t kMaxListedDifferences = 12;

struct Options {
    std::string file;
    std::string levelOverride;
    bool headless = false, verify = false, timedemo = false, force = false;
    std::string renderDir;
    std::uint32_t every = 1;
    int threads = 1;
    bool overlay = false;  // draw the NPC overlay into frames and the window
    bool mute = false;     // the window's sound starts muted
    bool paused = false;
    std::string panelJson, screenshot;
    std::optional<std::uint32_t> npc;  // with --plot
    std::string plot;
};

unsigned long long u(std::uint64_t v) { return static_cast<unsigned long long>(v); }

/// Prints the outcome of a re-simulation; returns the exit code (0 verified, 1 desync).
int report(const Options& o, const game::ReplayRunner& run) {
    const game::VerifyReport& r = run.report();
    if (r.ok && r.ticks == run.totalTicks()) {
        std::printf("verified %u ticks, %u checkpoints, final hash 0x%016llx\n", r.ticks, r.checkpoints, u(r.finalHash));
        return kExitOk;
    }
    const char* file = o.file.c_str();
    if (r.what == "outcome")
        std::fprintf(stderr, "%s: error: desync at tick %u: outcome %s, recorded %s\n", file, r.mismatchTick,
                     game::outcomeName(static_cast<game::ReplayOutcome>(r.actual)),
                     game::outcomeName(static_cast<game::ReplayOutcome>(r.expected)));
    else if (r.what == "score")
        std::fprintf(stderr, "%s: error: desync at tick %u: %s %lld, recorded %lld\n", file, r.mismatchTick,
                     r.what.c_str(), static_cast<long long>(r.actual), static_cast<long long>(r.expected));
    else
        std::fprintf(stderr, "%s: error: desync at tick %u: %s 0x%016llx, recorded 0x%016llx%s\n", file, r.mismatchTick,
                     r.what.c_str(), u(r.actual), u(r.expected),
                     r.mismatchTick ? (" (last match at tick " + std::to_string(r.lastMatchTick) + ")").c_str() : "");
    if (r.groupsCompared) {
        std::fprintf(stderr, "%s: tick %u: the hero %s, the monsters (bodies and minds) %s, the rest (items, blocks, bolts, RNG) %s\n",
                     file, r.mismatchTick, r.heroDiffers ? "differs" : "matches", r.monstersDiffer ? "differ" : "match",
                     r.restDiffers ? "differs" : "matches");
    }
    if (r.diffed && r.diffTick != r.mismatchTick && !r.differences.empty())
        std::fprintf(stderr, "%s: tick %u is the first entity digest after the desync (the recording keeps one every "
                             "few checkpoints on crowded levels); by then the difference may have spread\n",
                     file, r.diffTick);
    if (r.diffed && r.differences.empty())
        std::fprintf(stderr, "%s: tick %u: no entity digest differs (the difference is in state outside the "
                             "entities: RNG, monster minds, hero status, or a digest collision)\n", file, r.diffTick);
    for (std::size_t i = 0; i < r.differences.size() && i < kMaxListedDifferences; ++i)
        std::fprintf(stderr, "%s: tick %u: %s\n", file, r.diffTick, game::describe(r.differences[i]).c_str());
    if (r.differences.size() > kMaxListedDifferences)
        std::fprintf(stderr, "%s: tick %u: ... and %zu more entities differ\n", file, r.diffTick,
                     r.differences.size() - kMaxListedDifferences);
    return kExitCheckFailed;
}

bool hasDisplay() {
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (w && *w);
}

/// Headless re-simulation; frames every K ticks into DIR when asked; timing when --timedemo.
int runHeadless(const Options& o, game::ReplayRunner& run) {
    std::unique_ptr<render::RenderContext> context;
    std::unique_ptr<render::Renderer> renderer;
    int frameIndex = 0;
    auto frame = [&]() -> bool {
        if (o.overlay) render::drawNpcOverlay(run.sim(), *renderer);
        renderer->draw(run.world(), context->width(), context->height(), render::FrameInfo{});
        const render::Image image = render::readFramebuffer(context->gl(), context->width(), context->height());
        context->present();
        // Named by the tick it shows (tick_000120.png), so a frame says where in the replay it is.
        char name[40];
        std::snprintf(name, sizeof name, "/tick_%06u.png", static_cast<unsigned>(run.sim().tickCount()));
        ++frameIndex;
        std::string error;
        if (!render::writePng(o.renderDir + name, image, &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return false;
        }
        return true;
    };
    if (!o.renderDir.empty()) {
        std::string error;
        context = render::createOsmesaContext(kFrameWidth, kFrameHeight, &error);
        if (context) renderer = render::Renderer::create(context->gl(), &error);
        if (!context || !renderer) {
            std::fprintf(stderr, "deixis replay: error: cannot render frames: %s\n", error.c_str());
            return kExitUsage;
        }
        if (!frame()) return kExitUsage;  // the initial state is frame 0
    }

    // The clock is read here, around the re-simulation, never inside it.
    const auto start = std::chrono::steady_clock::now();
    std::size_t mostMonsters = run.world().monsters().size();
    while (!run.done()) {
        run.step();
        mostMonsters = std::max(mostMonsters, run.world().monsters().size());
        if (renderer && (run.report().ticks % o.every == 0 || run.done()))
            if (!frame()) return kExitUsage;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.timedemo) {
        const std::uint32_t ticks = run.report().ticks;
        std::printf("%u ticks in %.3f s (%.0f ticks/s)\n", ticks, seconds, seconds > 0 ? ticks / seconds : 0.0);
        std::printf("monsters alive: %zu at the end, %zu at most\n", run.world().monsters().size(), mostMonsters);
    }
    if (renderer) std::printf("wrote %d frames to %s\n", frameIndex, o.renderDir.c_str());
    return report(o, run);
}

/// The scrubbable window (replay_window.cpp). The seek processes start first: they must not inherit the
/// window. nullopt when there is no window (or no processes): the caller re-simulates headless.
std::optional<int> runWindow(const Options& o, const game::Replay& replay, const game::RunFiles& files) {
    std::string error;
    scrub::SeekOptions seek;
    std::error_code ec;
    seek.relativeTo = std::filesystem::current_path(ec).string();  // brain files named as `deixis why` names them
    std::unique_ptr<scrub::SeekServer> server = scrub::SeekServer::start(replay, files.level, files.brains, seek, &error);
    if (!server) {
        std::fprintf(stderr, "deixis replay: cannot start seeking (%s); re-simulating headless\n", error.c_str());
        return std::nullopt;
    }
    ReplayWindowOptions w;
    w.file = o.file;
    w.overlay = o.overlay;
    w.mute = o.mute;
    w.paused = o.paused;
    w.panelJson = o.panelJson;
    w.screenshot = o.screenshot;
    return runReplayWindow(w, replay, *server);
}

int runReplay(int argc, char** argv) {
    CLI::App cli{"Plays a replay in the window, or re-simulates it headless to verify, render frames or time it.",
                 "deixis replay"};
    Options o;
    cli.add_option("file", o.file, "replay file (*.replay)")->required();
    cli.add_flag("--headless", o.headless, "no window: re-simulate and report");
    cli.add_flag("--verify", o.verify, "re-simulate headless comparing every stored hash (exit 1 on desync)");
    auto* renderOpt = cli.add_option("--render", o.renderDir, "write PNG frames into DIR (headless, OSMesa)");
    cli.add_option("--every", o.every, "with --render: one frame every K ticks (default 1)")
        ->check(CLI::Range(1u, 1'000'000u))
        ->needs(renderOpt);
    cli.add_flag("--timedemo", o.timedemo, "re-simulate as fast as possible and print ticks per second");
    cli.add_flag("--force", o.force, "try a changed level or another build anyway, and report where it desyncs");
    cli.add_option("--level", o.levelOverride, "use this level file instead of the recorded path");
    cli.add_flag("--overlay", o.overlay, "draw what the monsters think (memory lines, behaviour labels) into frames and the window");
    cli.add_flag("--mute", o.mute, "in the window: start with the sound muted (M toggles it, - and = change the volume)");
    cli.add_flag("--paused", o.paused, "in the window: start paused at tick 0 (space plays)");
    cli.add_option("--panel-json", o.panelJson, "in the window: keep FILE up to date with the tick shown, where its monsters are "
                                                "on screen and the clicked one's mind and why (for tools and tests)");
    cli.add_option("--screenshot", o.screenshot, "in the window: F12 writes the frame to FILE (default replay_tick_N.png)");
    auto* plotOpt = cli.add_option("--plot", o.plot, "with --npc: draw that monster's behaviours, goal strengths and "
                                                     "working memory over the replay into OUT.png (gnuplot), no window");
    cli.add_option("--npc", o.npc, "with --plot: the monster's entity id (as F1 and deixis why show it)")->needs(plotOpt);
    plotOpt->needs("--npc");
    addThreadsOption(cli, o.threads);
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "replay")) return *rc;
    // Initialization: the file, then everything it depends on, each refusal one line.
    int rc = kExitOk;
    const std::optional<game::Replay> loaded = readReplayFile(o.file, &rc);
    if (!loaded) return rc;
    const game::Replay& replay = *loaded;
    const std::unique_ptr<game::RunFiles> files = loadReplayRun(o.file, o.levelOverride, o.force, replay, &rc);
    if (!files) return rc;
    if (!o.plot.empty()) return plotMonster(o.file, replay, *files, *o.npc, o.plot);
    const bool headless = o.headless || o.verify || o.timedemo || !o.renderDir.empty() || !hasDisplay();
    if (!headless)
        if (const std::optional<int> windowRc = runWindow(o, replay, *files)) return *windowRc;
    game::NpcOptions options;
    options.threads = o.threads;  // any count gives the same hashes
    game::ReplayRunner run(replay, files->level, files->brains, options, /*stopAtMismatch=*/true);
    return runHeadless(o, run);
}

const CommandRegistration kRegistration{
    {"replay", "play, verify, render or timedemo a replay file", runReplay}};

}  // namespace

}  // namespace deixis::app
