// `deixis record LEVEL --autopilot|--input FILE --ticks N --out FILE`: a headless recording, no rendering.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "run_load.hpp"
#include "files/files.hpp"
#include "input/autopilot.hpp"
#include "replay/replay_run.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {

namespace {

constexpr std::uint32_t kDefaultTicks = 3600;
constexpr std::uint32_t kMaxTicks = 100'000'000;

int runRecord(int argc, char** argv) {
    CLI::App cli{"Records a headless run of LEVEL into a replay file (no rendering).\n"
                 "Input comes from the autopilot or from a plain-text script (see the README).",
                 "deixis record"};
    std::string levelPath, inputPath, outPath;
    bool useAutopilot = false;
    std::optional<std::uint32_t> ticks;
    std::uint32_t every = game::kDefaultCheckpointInterval;
    std::uint32_t digestEvery = game::kDefaultDigestInterval;
    std::optional<std::uint64_t> seed;
    int threads = 1;
    cli.add_option("level", levelPath, "level file: .lvl, or a Tiled map (.tmx, .tmj, .json)")->required();
    int players = 1;
    auto* autoOpt = cli.add_flag("--autopilot", useAutopilot, "[PLAYERS] the autopilot plays every hero, or only PLAYERS (2, 2-4, 1,3)");
    auto* inputOpt = cli.add_option("--input", inputPath, "script of per-tick inputs (text)");
    autoOpt->excludes(inputOpt);
    cli.add_option("--ticks", ticks, "ticks to record (60 a second; default 3600, or the script's length)")
        ->check(CLI::Range(1u, kMaxTicks));
    cli.add_option("--out", outPath, "replay file to write")->required();
    cli.add_option("--every", every, "ticks between state-hash checkpoints (default 60)")
        ->check(CLI::Range(1u, 1'000'000u));
    cli.add_option("--digest-every", digestEvery,
                   "ticks between per-entity digests, rounded up to a multiple of --every (default " + std::to_string(game::kDefaultDigestInterval) + ", 0 = only at the end)")
        ->check(CLI::Range(0u, 100'000'000u));
    cli.add_option("--seed", seed, "world RNG seed and the autopilot's play style (default: the level's seed, the default style)");
    addPlayersOption(cli, players);
    addThreadsOption(cli, threads);
    std::vector<std::string> args;
    std::string pilotSet;
    std::vector<char*> argvNow = takeAutopilotPlayers(argc, argv, args, &pilotSet);
    std::uint32_t piloted = 0;
    try {
        cli.parse(static_cast<int>(argvNow.size()), argvNow.data());
        if (!pilotSet.empty()) {
            std::string why;
            const std::optional<std::uint32_t> set = parsePlayerSet(pilotSet, players, &why);
            if (!set) throw CLI::ValidationError(why);
            piloted = *set;
        }
        if (!useAutopilot && inputPath.empty()) throw CLI::ValidationError("one of --autopilot or --input FILE is required");
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", cli.help().c_str());
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "deixis record: %s (try deixis record --help)\n", e.what());
        return kExitUsage;
    }
    int rc = kExitOk;
    game::InputScript script;
    if (!inputPath.empty()) {
        std::optional<game::InputScript> loaded = loadInputScript(inputPath, &rc);
        if (!loaded) return rc;
        script = std::move(*loaded);
        if (!checkScriptPlayers(script, inputPath, players)) return kExitUsage;
    }
    const std::unique_ptr<game::RunFiles> files = loadRun(levelPath, {}, true, &rc);
    if (!files) return rc;
    if (seed) files->level.params.seed = *seed;
    const std::uint32_t total =
        ticks ? *ticks : (useAutopilot ? kDefaultTicks : static_cast<std::uint32_t>(std::min<std::uint64_t>(script.ticks(), kMaxTicks)));

    // Initialization
    game::NpcOptions options;
    options.threads = threads;  // any count gives the same hashes: recordings do not store it
    game::Simulation sim(files->level, files->brains, options, players);
    const std::string storedLevel = game::replayLevelPath(files->levelFound, outPath);
    if (const std::string w = game::replayLevelWarning(storedLevel, outPath); !w.empty()) std::fprintf(stderr, "%s\n", w.c_str());
    game::Recorder recorder(sim, *files, storedLevel, every, digestEvery);
    recorder.nameBrainsFrom(outPath);
    // One autopilot (--seed: its style too) and one script cursor per player.
    std::vector<game::AutopilotState> pilots;
    std::vector<game::InputCursor> cursors;
    for (int p = 0; p < players; ++p) {
        pilots.push_back(game::AutopilotState::forPlayer(seed, p));
        cursors.emplace_back(script.runsOf(p));
    }

    // Update: the simulation plays on exactly the quantized input the recorder stores. Players the
    // autopilot does not drive (--autopilot 2-4) stand still.
    while (recorder.ticks() < total && sim.outcome() == game::Outcome::Running) {
        game::PlayerInputs raw{};
        for (int p = 0; p < players; ++p) {
            const auto i = static_cast<std::size_t>(p);
            if (!useAutopilot) raw[i] = cursors[i].next();
            else if (piloted == 0 || ((piloted >> p) & 1u)) raw[i] = game::autopilot(sim.world(), pilots[i], p);
        }
        sim.tickPlayers(recorder.pushPlayers(raw));
        recorder.afterTick(sim);
    }
    const std::vector<std::uint8_t> bytes = recorder.finish(sim);
    std::string error;
    if (!game::writeFile(outPath, bytes, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kExitUsage;
    }

    const game::Replay& r = recorder.replay();
    const double perTick = r.finalTick ? static_cast<double>(bytes.size()) / r.finalTick : 0.0;
    std::printf("recorded %u ticks of %s (%s, score %lld) to %s: %zu bytes, %.3f bytes/tick, final hash 0x%016llx\n",
                r.finalTick, levelPath.c_str(), game::outcomeName(r.outcome), static_cast<long long>(r.score),
                outPath.c_str(), bytes.size(), perTick, static_cast<unsigned long long>(r.finalHash));
    return kExitOk;
}

const CommandRegistration kRegistration{{"record", "record a headless run into a replay file", runRecord}};

}  // namespace

}  // namespace deixis::app
