// `deixis play [LEVEL]`: the game in an SDL2 window (fixed 60 Hz sim, render every frame), or headless via OSMesa.
#include <CLI/CLI.hpp>
#include <SDL2/SDL.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli_parse.hpp"
#include "app/command.hpp"
#include "input/input_script.hpp"
#include "app/run_load.hpp"
#include "files/files.hpp"
#include "render/context.hpp"
#include "render/npc_overlay.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "render/screenshot.hpp"
#include "input/autopilot.hpp"
#include "replay/replay_run.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {
namespace {

constexpr const char* kDefaultLevel = "levels/tutorial.lvl";
constexpr std::uint32_t kDefaultHeadlessTicks = 3600;  // 60 s of game time
constexpr std::uint32_t kMaxTicks = 100'000'000;
constexpr int kHeadlessWidth = 1280;  // screenshot size of a headless run
constexpr int kHeadlessHeight = 720;

struct PlayOptions {
    std::string levelPath = kDefaultLevel;
    bool headless = false;
    bool autopilot = false;
    std::optional<std::uint32_t> ticks;
    std::string recordPath, screenshotPath, statsPath, inputPath;
    int threads = 1;
    bool overlay = false;  // F1 overlay on from the start (window) / drawn into the screenshot (headless)
    std::optional<std::uint64_t> seed;
    std::vector<std::string> trace;  // --trace NPC_ID FILE
};

/// Where the hero's input comes from each tick: the keyboard (window only), the autopilot or a script.
enum class InputSource { Keyboard, Autopilot, Script };

/// One run of a level: the simulation, its optional recorder and the input state. Rebuilt on restart (R).
struct Run {
    std::unique_ptr<game::Simulation> sim;
    std::unique_ptr<game::Recorder> recorder;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace{nullptr, std::fclose};  // --trace output
    std::uint32_t traceEntity = 0;
    game::AutopilotState pilot;
    std::optional<game::InputCursor> cursor;
};

/// Everything a run is rebuilt from on restart: the files (read and compiled once) and the settings.
struct RunSource {
    const game::RunFiles& files;
    bool record;
    const game::InputScript& script;
    game::NpcOptions npcOptions;
};

/// A fresh simulation at tick 0. A restart (R) while recording starts the recording over: the file
/// holds the last attempt, which is the one a replay can reproduce from tick 0.
void startRun(Run& run, const RunSource& src) {
    run.recorder.reset();
    run.sim = std::make_unique<game::Simulation>(src.files.level, src.files.brains, src.npcOptions);
    if (src.record) run.recorder = std::make_unique<game::Recorder>(*run.sim, src.files);
    run.pilot = {};
    run.cursor.emplace(src.script.runs);
}

/// Advances one tick on `raw` input; when recording, the simulation plays the quantized input that is stored.
void stepRun(Run& run, game::TickInput raw) {
    if (run.recorder) {
        run.sim->tick(run.recorder->push(raw));
        run.recorder->afterTick(*run.sim);
    } else {
        run.sim->tick(raw);
    }
    // --trace: one JSON line per tick while the NPC is alive (its working memory, masks, goals, behaviors).
    if (run.trace) {
        const std::string line = run.sim->npcs().traceJson(run.sim->world(), run.traceEntity);
        if (!line.empty()) std::fprintf(run.trace.get(), "{\"tick\":%u,\"npc\":%s}\n", run.sim->tickCount(), line.c_str());
    }
}

game::TickInput nextInput(Run& run, InputSource source, const Uint8* keys) {
    switch (source) {
        case InputSource::Autopilot: return game::autopilot(run.sim->world(), run.pilot);
        case InputSource::Script: return run.cursor->next();
        case InputSource::Keyboard: break;
    }
    game::TickInput in;
    if (!keys) return in;
    const int dx = (keys[SDL_SCANCODE_RIGHT] || keys[SDL_SCANCODE_D]) - (keys[SDL_SCANCODE_LEFT] || keys[SDL_SCANCODE_A]);
    const int dy = (keys[SDL_SCANCODE_UP] || keys[SDL_SCANCODE_W]) - (keys[SDL_SCANCODE_DOWN] || keys[SDL_SCANCODE_S]);
    // TickInput directions counter-clockwise from east; index [dy + 1][dx + 1].
    constexpr std::uint8_t kDir[3][3] = {{6, 7, 8}, {5, 0, 1}, {4, 3, 2}};
    in.move = kDir[dy + 1][dx + 1];
    if (keys[SDL_SCANCODE_SPACE]) in.buttons |= game::TickInput::kFire;
    if (keys[SDL_SCANCODE_E]) in.buttons |= game::TickInput::kUse;
    return in;
}

bool writeStats(const std::string& path, const game::Simulation& sim, std::string* error) {
    const game::World& world = sim.world();
    const game::RunStats& stats = sim.stats();
    nlohmann::json monsters = nlohmann::json::object();
    nlohmann::json damage = nlohmann::json::object();
    const std::array<int, game::kMonsterKindCount> counts = world.monsterCounts();
    for (int k = 0; k < game::kMonsterKindCount; ++k) {
        const char* name = game::monsterKindName(static_cast<game::MonsterKind>(k));
        monsters[name] = counts[static_cast<std::size_t>(k)];
        damage[name] = stats.damageByKind[static_cast<std::size_t>(k)];
    }
    nlohmann::json ticks = nlohmann::json::object();
    for (const auto& [name, count] : sim.npcs().behaviorTicks()) ticks[name] = count;
    const game::HeroView hero = world.hero();
    const nlohmann::json j = {{"level", world.level().file},
                              {"ticks", world.tickCount()},
                              {"outcome", game::outcomeName(world.outcome())},
                              {"score", hero.score},
                              {"health", hero.health},
                              {"monsters", monsters},
                              {"behavior_ticks", ticks},
                              {"damage_by_kind", damage},
                              {"loot_stolen", stats.lootStolen},
                              {"blocks_broken", stats.blocksBroken}};
    const std::string text = j.dump(2) + "\n";
    return game::writeFile(path, text, error);
}

// Writes what the run produced (replay, stats). Returns an exit code.
int finishRun(Run& run, const PlayOptions& opt) {
    std::string error;
    if (run.recorder && !opt.recordPath.empty()) {
        const std::vector<std::uint8_t> bytes = run.recorder->finish(*run.sim);
        if (!game::writeFile(opt.recordPath, bytes, &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return kExitUsage;
        }
    }
    if (!opt.statsPath.empty() && !writeStats(opt.statsPath, *run.sim, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kExitUsage;
    }
    return kExitOk;
}

void printSummary(const Run& run, const PlayOptions& opt, const char* mode) {
    const game::World& w = run.sim->world();
    const game::HeroView hero = w.hero();
    std::printf("play %s (%s): %u ticks, outcome %s, score %d, health %d, final hash 0x%016llx\n",
                opt.levelPath.c_str(), mode, w.tickCount(), game::outcomeName(w.outcome()), hero.score, hero.health,
                static_cast<unsigned long long>(run.sim->lastHash()));
}

bool saveScreenshot(render::RenderContext& ctx, const std::string& path) {
    const render::Image image = render::readFramebuffer(ctx.gl(), ctx.width(), ctx.height());
    std::string error;
    if (!render::writePng(path, image, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    return true;
}

// --- Headless: simulate as fast as possible, render only the frame the screenshot needs. ----------------
int playHeadless(Run& run, const PlayOptions& opt, InputSource source, std::uint32_t ticks) {
    while (run.sim->tickCount() < ticks && run.sim->outcome() == game::Outcome::Running)
        stepRun(run, nextInput(run, source, nullptr));

    bool shotOk = true;
    if (!opt.screenshotPath.empty()) {
        std::string error;
        auto ctx = render::createOsmesaContext(kHeadlessWidth, kHeadlessHeight, &error);
        std::unique_ptr<render::Renderer> renderer;
        if (ctx) renderer = render::Renderer::create(ctx->gl(), &error);
        if (!renderer) {
            std::fprintf(stderr, "deixis play: cannot render headless: %s\n", error.c_str());
            shotOk = false;
        } else {
            if (opt.overlay) render::drawNpcOverlay(*run.sim, *renderer);
            renderer->draw(run.sim->world(), ctx->width(), ctx->height(), {});
            ctx->present();
            shotOk = saveScreenshot(*ctx, opt.screenshotPath);
            renderer.reset();  // before its context
        }
    }
    const int rc = finishRun(run, opt);
    printSummary(run, opt, source == InputSource::Script ? "headless, scripted input" : "headless, autopilot");
    if (rc != kExitOk) return rc;
    return shotOk ? kExitOk : kExitUsage;
}

// --- Window: fixed 60 Hz simulation on an accumulator, one rendered frame per display refresh. ------------
int playWindow(Run& run, const PlayOptions& opt, InputSource source, std::optional<std::uint32_t> ticks,
               render::RenderContext& ctx, const RunSource& src) {
    std::string error;
    std::unique_ptr<render::Renderer> renderer = render::Renderer::create(ctx.gl(), &error);
    if (!renderer) {
        std::fprintf(stderr, "deixis play: %s\n", error.c_str());
        return kExitUsage;
    }
    const double freq = static_cast<double>(SDL_GetPerformanceFrequency());
    Uint64 last = SDL_GetPerformanceCounter();
    Uint64 fpsStart = last;
    int fpsFrames = 0;
    float fps = 0;
    double accumulator = 0;
    bool paused = false, quit = false, overlay = opt.overlay;
    constexpr std::uint32_t kNobody = game::EntityId::kNone;
    std::uint32_t inspected = kNobody;  // the monster last clicked: its mind is drawn beside it
    render::Scene scene;

    while (!quit) {
        // Input events: quitting, pausing, restarting. Movement is sampled per tick below.
        SDL_Event ev;
        while (SDL_PollEvent(&ev)) {
            if (ev.type == SDL_QUIT) quit = true;
            if (ev.type == SDL_KEYDOWN && !ev.key.repeat) {
                switch (ev.key.keysym.sym) {
                    case SDLK_ESCAPE: quit = true; break;
                    case SDLK_p: paused = !paused; break;
                    case SDLK_F1: overlay = !overlay; break;
                    case SDLK_r: startRun(run, src); inspected = kNobody; break;
                    default: break;
                }
            }
            if (ev.type == SDL_MOUSEBUTTONDOWN && ev.button.button == SDL_BUTTON_LEFT) {
                // Window coordinates -> drawable pixels (high-DPI) -> world metres via the last frame's camera.
                int winW = 1, winH = 1;
                SDL_GetWindowSize(SDL_GetWindowFromID(ev.button.windowID), &winW, &winH);
                const render::Point px{static_cast<float>(ev.button.x) * static_cast<float>(ctx.width()) / static_cast<float>(std::max(winW, 1)),
                                       static_cast<float>(ev.button.y) * static_cast<float>(ctx.height()) / static_cast<float>(std::max(winH, 1))};
                inspected = render::pickMonster(run.sim->world(), renderer->camera().screenToWorld(px)).value_or(kNobody);
                if (inspected != kNobody)
                    std::printf("tick %u: %s", run.sim->tickCount(), render::inspectorText(*run.sim, inspected).c_str());
            }
        }

        // Update: as many fixed ticks as real time allows (at most a quarter second of catch-up).
        const Uint64 now = SDL_GetPerformanceCounter();
        accumulator = std::min(accumulator + static_cast<double>(now - last) / freq, 0.25);
        last = now;
        const Uint8* keys = SDL_GetKeyboardState(nullptr);
        while (accumulator >= static_cast<double>(game::kTickSeconds)) {
            accumulator -= static_cast<double>(game::kTickSeconds);
            if (paused || run.sim->outcome() != game::Outcome::Running) continue;
            if (ticks && run.sim->tickCount() >= *ticks) break;
            stepRun(run, nextInput(run, source, keys));
        }
        // A bounded run (tests, demos) ends at its tick count or when the game is decided.
        if (ticks && (run.sim->tickCount() >= *ticks || run.sim->outcome() != game::Outcome::Running)) quit = true;

        // Draw
        render::buildScene(run.sim->world(), scene);
        if (paused && scene.hud.status.empty()) scene.hud.status = "PAUSED";
        if (overlay) render::drawNpcOverlay(*run.sim, *renderer);
        if (inspected != kNobody) {
            const float spacing = static_cast<float>(render::hudFontScale(ctx.height()) * 9) /
                                  std::max(renderer->camera().pixelsPerMetre, 1.0f);
            if (!render::drawInspector(*run.sim, *renderer, inspected, spacing)) inspected = kNobody;
        }
        renderer->draw(scene, ctx.width(), ctx.height(), {fps, true, -1});
        if (quit && !opt.screenshotPath.empty()) saveScreenshot(ctx, opt.screenshotPath);
        ctx.present();

        ++fpsFrames;
        const double span = static_cast<double>(now - fpsStart) / freq;
        if (span >= 0.5) {
            fps = static_cast<float>(fpsFrames / span);
            fpsFrames = 0;
            fpsStart = now;
        }
    }
    renderer.reset();
    const int rc = finishRun(run, opt);
    printSummary(run, opt, "window");
    return rc;
}

int runPlay(int argc, char** argv) {
    CLI::App cli{"Plays LEVEL (default levels/tutorial.lvl) in a window, or headless when there is no display.\n"
                 "Keys: arrows/WASD move (8 directions), space fires, E pushes/uses, P pauses, R restarts, Esc quits,\n"
                 "F1 shows what the monsters perceive.\n"
                 "Headless runs use the autopilot unless --input is given, for --ticks (default 3600 = 60 s).",
                 "deixis play"};
    PlayOptions opt;
    cli.add_option("level", opt.levelPath, "level file (*.lvl)");
    cli.add_flag("--headless", opt.headless, "no window: simulate with OSMesa rendering (automatic without a display)");
    auto* autoOpt = cli.add_flag("--autopilot", opt.autopilot, "the autopilot plays the hero (also in a window)");
    auto* inputOpt = cli.add_option("--input", opt.inputPath, "script of per-tick inputs (text, see the README)");
    autoOpt->excludes(inputOpt);
    cli.add_option("--ticks", opt.ticks, "stop after N ticks (60 a second; headless default 3600)")
        ->check(CLI::Range(1u, kMaxTicks));
    cli.add_option("--record", opt.recordPath, "write a replay of the run to FILE");
    cli.add_option("--screenshot", opt.screenshotPath, "write a PNG of the last frame to FILE");
    cli.add_option("--stats", opt.statsPath, "write run statistics as JSON to FILE");
    cli.add_option("--seed", opt.seed, "world RNG seed (default: the level's seed)");
    cli.add_option("--trace", opt.trace, "NPC_ID FILE: per-tick JSON lines of that NPC's mind (entity index)")
        ->expected(2);
    cli.add_flag("--overlay", opt.overlay,
                 "draw what the monsters think (F1: memory lines, behaviour labels), also into --screenshot");
    addThreadsOption(cli, opt.threads);
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "play")) return *rc;
    int rc = kExitOk;
    game::InputScript script;
    if (!opt.inputPath.empty()) {
        std::optional<game::InputScript> loaded = loadInputScript(opt.inputPath, &rc);
        if (!loaded) return rc;
        script = std::move(*loaded);
    }
    // The level and its brains, read and compiled once: every restart (R) builds on the same files.
    const std::unique_ptr<game::RunFiles> files = loadRun(opt.levelPath, {}, true, &rc);
    if (!files) return rc;
    if (opt.seed) files->level.params.seed = *opt.seed;
    std::string error;

    // Window unless asked not to, or there is no display, or SDL cannot open one.
    bool autoHeadless = false;
    std::unique_ptr<render::RenderContext> window;
    if (!opt.headless) {
        const char* x11 = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if ((!x11 || !*x11) && (!wayland || !*wayland)) {
            autoHeadless = true;
        } else {
            window = render::createSdlWindowContext({"Deixis - " + files->level.name, 1280, 720, true, true}, &error);
            if (!window) {
                std::fprintf(stderr, "deixis play: no window (%s), playing headless\n", error.c_str());
                autoHeadless = true;
            }
        }
    }
    const bool headless = opt.headless || autoHeadless;
    // The headless main job: with no display and nothing asked for, leave a picture and a replay behind.
    const bool defaultOutputs = autoHeadless && opt.screenshotPath.empty() && opt.recordPath.empty();
    if (defaultOutputs) {
        opt.screenshotPath = "out/last.png";
        opt.recordPath = "out/last.replay";
    }

    const InputSource source = !opt.inputPath.empty() ? InputSource::Script
                               : (opt.autopilot || headless) ? InputSource::Autopilot
                                                             : InputSource::Keyboard;
    game::NpcOptions npcOptions;
    npcOptions.threads = opt.threads;  // any count gives the same hashes: recordings do not store it
    const RunSource src{*files, !opt.recordPath.empty(), script, npcOptions};
    Run run;
    startRun(run, src);
    if (!opt.trace.empty()) {
        const std::string& id = opt.trace[0];
        char* end = nullptr;
        const unsigned long entity = std::strtoul(id.c_str(), &end, 10);
        if (id.empty() || *end != '\0' || entity > 0xffffffffUL) {
            std::fprintf(stderr, "deixis play: --trace expects an NPC id (entity index), not '%s'\n", id.c_str());
            return kExitUsage;
        }
        run.traceEntity = static_cast<std::uint32_t>(entity);
        run.trace.reset(std::fopen(opt.trace[1].c_str(), "w"));
        if (!run.trace) {
            std::fprintf(stderr, "%s: error: cannot write trace file\n", opt.trace[1].c_str());
            return kExitUsage;
        }
    }

    if (!headless) {
        rc = playWindow(run, opt, source, opt.ticks, *window, src);
        window.reset();  // no SDL_Quit: see SdlWindowContext's destructor
        return rc;
    }
    const std::uint32_t ticks =
        opt.ticks ? *opt.ticks
                  : (source == InputSource::Script ? static_cast<std::uint32_t>(std::min<std::uint64_t>(script.ticks(), kMaxTicks))
                                                   : kDefaultHeadlessTicks);
    rc = playHeadless(run, opt, source, std::max<std::uint32_t>(ticks, 1));
    if (defaultOutputs && rc == kExitOk) {
        std::printf("no display: played %s headless with the autopilot for %u ticks (%.0f s of game time)\n"
                    "wrote %s and %s\n"
                    "replay it: ./deixis replay %s --verify   (or in a window: ./deixis replay %s)\n",
                    opt.levelPath.c_str(), run.sim->tickCount(),
                    static_cast<double>(run.sim->tickCount()) / game::kTickRate, opt.screenshotPath.c_str(),
                    opt.recordPath.c_str(), opt.recordPath.c_str(), opt.recordPath.c_str());
    }
    return rc;
}

const CommandRegistration kRegistration{{"play", "play a level in a window, or headless with the autopilot", runPlay}};

}  // namespace
}  // namespace deixis::app
