// `deixis record LEVEL --autopilot|--input FILE --ticks N --out FILE`: a headless recording, no rendering.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

#include "app/cli_parse.hpp"
#include "app/command.hpp"
#include "input/input_script.hpp"
#include "app/replay_files.hpp"
#include "input/autopilot.hpp"
#include "replay/replay_run.hpp"
#include "world/world.hpp"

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
    cli.add_option("level", levelPath, "level file (*.lvl)")->required();
    auto* autoOpt = cli.add_flag("--autopilot", useAutopilot, "the autopilot plays the hero");
    auto* inputOpt = cli.add_option("--input", inputPath, "script of per-tick inputs (text)");
    autoOpt->excludes(inputOpt);
    cli.add_option("--ticks", ticks, "ticks to record (60 a second; default 3600, or the script's length)")
        ->check(CLI::Range(1u, kMaxTicks));
    cli.add_option("--out", outPath, "replay file to write")->required();
    cli.add_option("--every", every, "ticks between state-hash checkpoints (default 60)")
        ->check(CLI::Range(1u, 1'000'000u));
    cli.add_option("--digest-every", digestEvery,
                   "ticks between per-entity digests, rounded up to a multiple of --every (default 300, 0 = only at the end)")
        ->check(CLI::Range(0u, 100'000'000u));
    cli.add_option("--seed", seed, "world RNG seed (default: the level's seed)");
    addThreadsOption(cli, threads);
    try {
        cli.parse(argc, argv);
        if (!useAutopilot && inputPath.empty()) throw CLI::ValidationError("one of --autopilot or --input FILE is required");
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", cli.help().c_str());
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "deixis record: %s (try deixis record --help)\n", e.what());
        return kExitUsage;
    }
    setNpcThreads(threads);

    game::InputScript script;
    if (!inputPath.empty()) {
        const std::optional<std::string> text = game::readFile(inputPath);
        if (!text) {
            std::fprintf(stderr, "%s: error: cannot read input script\n", inputPath.c_str());
            return kExitUsage;
        }
        script = game::parseInputScript(*text, inputPath);
        for (const ai::Diagnostic& d : script.errors) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
        if (!script.errors.empty()) return kExitCheckFailed;
    }

    LoadedLevel level;
    if (const int rc = loadLevel(levelPath, {}, false, level)) return rc;
    if (seed) level.level.params.seed = *seed;
    std::string error;
    const std::optional<std::vector<game::FileStamp>> brains = stampBrains(level.level, level.found, &error);
    if (!brains) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kExitUsage;
    }

    const std::uint64_t scriptTicks = script.ticks();
    const std::uint32_t total =
        ticks ? *ticks : (useAutopilot ? kDefaultTicks : static_cast<std::uint32_t>(std::min<std::uint64_t>(scriptTicks, kMaxTicks)));

    if (const int rc = checkLevelBrains(level.level)) return rc;

    // Initialization
    game::World world(level.level);
    setupWorld(world);
    game::WorldRecorder recorder(world, levelPath, level.bytes, *brains, every, digestEvery);
    game::AutopilotState pilot;
    game::InputCursor cursor(script.runs);

    // Update: the world plays on exactly the quantized input the recorder stores.
    while (recorder.ticks() < total && world.outcome() == game::Outcome::Running) {
        const game::TickInput raw = useAutopilot ? game::autopilot(world, pilot) : cursor.next();
        world.tick(recorder.push(raw));
        recorder.afterTick(world);
    }
    const std::vector<std::uint8_t> bytes = recorder.finish(world);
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
