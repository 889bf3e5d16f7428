// `deixis play [LEVEL]`: the game in an SDL2 window (fixed 60 Hz sim, render every frame), or headless via OSMesa.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arcade.hpp"
#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "play_loops.hpp"
#include "play_sound.hpp"
#include "run_load.hpp"
#include "score_table.hpp"
#include "signals.hpp"
#include "files/dirs.hpp"
#include "render/context.hpp"

namespace deixis::app {
namespace {

constexpr std::uint32_t kDefaultHeadlessTicks = 3600;  // 60 s of game time
constexpr std::uint32_t kMaxTicks = 100'000'000;

void addPlayOptions(CLI::App& cli, PlayOptions& opt) {
    cli.add_option("level", opt.levelPath, "level file: .lvl, or a Tiled map (.tmx, .tmj, .json); none: the title screen in a window");
    cli.add_flag("--headless", opt.headless, "no window: simulate with OSMesa rendering (automatic without a display)");
    auto* autoOpt = cli.add_flag("--autopilot", opt.autopilot,
                                 "[PLAYERS] the autopilot plays every hero, or only PLAYERS (2, 2-4, 1,3); also in a window");
    auto* inputOpt = cli.add_option("--input", opt.inputPath, "script of per-tick inputs (text, see the README)");
    autoOpt->excludes(inputOpt);
    cli.add_flag("--watch", opt.watch,
                 "live editing headless: reload saved levels and brains, paced at 60 ticks per second "
                 "(always on in a window)");
    cli.add_option("--ticks", opt.ticks,
                   "stop after N ticks (60 a second; headless default 3600; with --watch, N ticks of real time)")
        ->check(CLI::Range(1u, kMaxTicks));
    cli.add_option("--record", opt.recordPath, "write a replay of the run to FILE");
    cli.add_option("--screenshot", opt.screenshotPath, "write a PNG of the last frame to FILE (F12 / SIGUSR1: one now)");
    cli.add_option("--stats", opt.statsPath, "write run statistics as JSON to FILE");
    cli.add_option("--seed", opt.seed, "world RNG seed and the autopilot's play style (default: the level's seed, the default style)");
    cli.add_option("--trace", opt.trace, "NPC_ID FILE: per-tick JSON lines of that NPC's mind (entity index)")
        ->expected(2);
    cli.add_flag("--overlay", opt.overlay,
                 "draw what the monsters think (F1: memory lines, behaviour labels), also into --screenshot");
    addPlayersOption(cli, opt.players);
    cli.add_flag("--mute", opt.mute, "start with the sound muted (M toggles it)");
    cli.add_flag("--audio", opt.audio,
                 "headless with sound: ticks keep time with the audio device (tick N sounds at frame N*800+6400 "
                 "of a 48 kHz stream; tests use SDL_AUDIODRIVER=disk)");
    addThreadsOption(cli, opt.threads);
    addArcadeOptions(cli, opt);  // --campaign, --scores, --name (arcade_options.cpp)
}

/// Whether a window will be tried: not --headless, and a display to open it on.
bool displayAsked(const PlayOptions& opt) {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return !opt.headless && ((x11 && *x11) || (wayland && *wayland));
}

/// A window unless asked not to, or there is no display, or SDL cannot open one (then: headless).
std::unique_ptr<render::RenderContext> openWindow(const PlayOptions& opt, const std::string& title, bool& autoHeadless) {
    autoHeadless = false;
    if (opt.headless) return nullptr;
    if (!displayAsked(opt)) {
        autoHeadless = true;
        return nullptr;
    }
    std::string error;
    auto window = render::createSdlWindowContext({"Deixis - " + title, 1280, 720, true, true}, &error);
    if (!window) {
        std::fprintf(stderr, "deixis play: no window (%s), playing headless\n", error.c_str());
        autoHeadless = true;
    }
    return window;
}

int runPlay(int argc, char** argv) {
    CLI::App cli{"Plays LEVEL in a window, or headless when there is no display (default levels/tutorial.lvl);\n"
                 "in a window without LEVEL, the title screen (campaign, levels, high scores). --campaign plays\n"
                 "levels/campaign.txt (or FILE) in order, headless one line per level.\n"
                 "Keys: arrows/WASD move (8 directions), space fires, E pushes/uses, P or Esc pause (the menu:\n"
                 "Resume, Restart level, Quit to title; Esc then Q quits the game), R restarts,\n"
                 "With --players 2: player 1 WASD + space/E, player 2 arrows + right Ctrl (fire) / right Shift (use).\n"
                 "F1 shows what the monsters perceive, F12 saves a screenshot, M mutes, - and = change the volume.\n"
                 "In a window, saving the level or a\n"
                 "brain file reloads it (live editing; --watch does the same headless). Started on files that\n"
                 "do not load, a window or --watch shows their problems and waits for a save that fixes them.\n"
                 "Headless runs use the autopilot unless --input is given, for --ticks (default 3600 = 60 s).",
                 "deixis play"};
    PlayOptions opt;
    addPlayOptions(cli, opt);
    std::vector<std::string> args;
    std::string pilotSet;
    std::vector<char*> argvNow = takeAutopilotPlayers(argc, argv, args, &pilotSet);
    if (const std::optional<int> rc = parseCommandLine(cli, static_cast<int>(argvNow.size()), argvNow.data(), "play")) return *rc;
    if (!pilotSet.empty()) {
        std::string why;
        const std::optional<std::uint32_t> set = parsePlayerSet(pilotSet, opt.players, &why);
        if (!set) {
            std::fprintf(stderr, "deixis play: %s (try deixis play --help)\n", why.c_str());
            return kExitUsage;
        }
        opt.piloted = *set;
    }
    opt.levelGiven = cli.get_option("level")->count() > 0;
    if (const std::optional<int> bad = checkArcadeOptions(cli, opt)) return *bad;
    if (opt.campaign && (opt.headless || !displayAsked(opt))) return playCampaignHeadless(opt);
    if (opt.campaign || (!opt.levelGiven && displayAsked(opt) && !opt.ticks && opt.inputPath.empty())) {
        bool autoHeadless = false;
        std::unique_ptr<render::RenderContext> window = openWindow(opt, opt.campaign ? "Campaign" : "Arcade", autoHeadless);
        if (window) {
            const int arcadeRc = playArcade(opt, *window, opt.campaign ? ArcadeStart::Campaign : ArcadeStart::Title);
            window.reset();
            return arcadeRc;
        }
        if (opt.campaign) return playCampaignHeadless(opt);  // no window after all: the campaign headless
    }
    int rc = kExitOk;
    game::InputScript script;
    if (!opt.inputPath.empty()) {
        std::optional<game::InputScript> loaded = loadInputScript(opt.inputPath, &rc);
        if (!loaded) return rc;
        script = std::move(*loaded);
        if (!checkScriptPlayers(script, opt.inputPath, opt.players)) return kExitUsage;
    }
    // The level and its brains, read and compiled once: every restart (R) builds on the same files.
    game::RunFilesLoad load = game::loadRunFiles(opt.levelPath);
    printDiagnostics(load.diagnostics, true);
    if (!load.files && (load.levelUnreadable || (!opt.watch && !displayAsked(opt)))) return load.exitCode;

    bool autoHeadless = false;
    const std::string title = load.files ? load.files->level.name : std::filesystem::path(opt.levelPath).filename().string();
    std::unique_ptr<render::RenderContext> window = openWindow(opt, title, autoHeadless);
    const bool headless = !window;
    if (!headless) opt.watch = true;  // a window always edits live
    installStopSignals();
    std::vector<ai::Diagnostic> warnings = load.diagnostics;
    std::unique_ptr<game::RunFiles> files = std::move(load.files);
    if (!files) {
        // Broken from the start: watched, it shows the problems and waits for the fix instead of quitting.
        if (!opt.watch) return load.exitCode;
        files = waitForValidFiles(opt, std::move(load), window.get(), warnings);
        if (!files) {
            window.reset();
            return kExitCheckFailed;  // stopped while the files were still invalid
        }
    }
    // The headless main job: with no display and nothing asked for, leave a picture and a replay behind.
    const bool defaultOutputs = autoHeadless && !opt.watch && opt.screenshotPath.empty() && opt.recordPath.empty();
    if (defaultOutputs) {
        opt.screenshotPath = game::ownOutputPath(game::OwnOutput::Picture, "last.png");
        opt.recordPath = game::ownOutputPath(game::OwnOutput::Data, "last.replay");
    }
    // `--autopilot 2-4` in a window: the autopilot drives those, the keyboard the rest.
    const InputSource source = !opt.inputPath.empty()                          ? InputSource::Script
                               : ((opt.autopilot && opt.piloted == 0) || headless) ? InputSource::Autopilot
                                                                               : InputSource::Keyboard;
    const std::uint64_t scriptTicks = script.ticks();
    if (opt.watch) std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each live-editing event as it happens
    PlaySession session(std::move(files), opt, source, std::move(script), warnings);
    if (!session.openTrace()) return kExitUsage;
    // Sound in a window, or headless when asked (--audio); none at all in other headless runs.
    std::unique_ptr<audio::GameAudio> sound = headless && !opt.audio ? nullptr : openSound("play", opt.mute, headless);
    session.setAudio(sound.get());
    if (!headless) {
        rc = playLevelWindow(session, *window, sound.get());
        window.reset();  // no SDL_Quit: see SdlWindowContext's destructor
        return rc;
    }
    const std::uint32_t ticks =
        opt.ticks ? *opt.ticks
        : opt.watch ? 0  // until stopped
        : (source == InputSource::Script ? static_cast<std::uint32_t>(std::clamp<std::uint64_t>(scriptTicks, 1, kMaxTicks))
                                         : kDefaultHeadlessTicks);
    rc = playHeadless(session, ticks);
    if (!opt.scoresPath.empty() && rc == kExitOk)  // asked for: the run's score enters the level's table
        saveScore(opt.scoresPath, levelTableKey(levelTitle(session.sim().world().level().name, opt.levelPath)),
                  {scores::arcadeName(opt.name), session.sim().world().hero().score, session.sim().tickCount(), todayUtc()});
    if (sound) {  // headless --audio: the last sounds play out, then what was played
        sound->playOut();
        std::printf("%s\n", sound->summary().c_str());
    }
    if (defaultOutputs && rc == kExitOk) {
        const std::uint32_t played = session.sim().tickCount();
        std::printf("no display: played %s headless with the autopilot for %u ticks (%.0f s of game time)\n"
                    "wrote %s and %s\n"
                    "replay it: %s replay %s --verify   (or in a window: %s replay %s)\n",
                    opt.levelPath.c_str(), played, static_cast<double>(played) / game::kTickRate,
                    opt.screenshotPath.c_str(), opt.recordPath.c_str(), game::commandName(), opt.recordPath.c_str(),
                    game::commandName(), opt.recordPath.c_str());
    }
    return rc;
}

const CommandRegistration kRegistration{{"play", "play a level in a window, or headless with the autopilot", runPlay}};

}  // namespace
}  // namespace deixis::app
