// `deixis why REPLAY|LEVEL --npc ID --tick T [ATOM] [--not] [--json]`: why a monster did what it did.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "deixis/ai/introspect.hpp"
#include "input/autopilot.hpp"
#include "npc/npc_why.hpp"
#include "replay/replay_run.hpp"
#include "replay_load.hpp"
#include "run_load.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {

namespace {

constexpr std::uint32_t kMaxTick = 100'000'000;

struct Options {
    std::string source;       // a replay, or a level with --autopilot / --input
    std::string atom;
    std::uint32_t npc = 0;
    std::uint32_t tick = 0;
    bool whyNot = false, json = false, autopilot = false, force = false;
    std::string input, levelOverride;
    std::optional<std::uint64_t> seed;
    int threads = 1;
};

/// Prints an answer with the line saying how its state was checked, as text or as one JSON object.
int print(const Options& o, const game::WhyAnswer& a, const std::string& checked) {
    if (!a.ok) {
        // The question names what is not there (a dead monster, an unknown atom): bad usage, exit 2.
        std::fprintf(stderr, "%s: error: tick %u: %s\n", o.source.c_str(), o.tick, ai::printable(a.error).c_str());
        return kExitUsage;
    }
    if (o.json) {
        std::string json = a.json;
        json.pop_back();  // the check is one more field of the same object
        std::string quoted;
        ai::appendJsonString(quoted, checked);
        std::printf("%s,\"checked\":%s}\n", json.c_str(), quoted.c_str());
    } else {
        std::printf("%s%s\n", a.text.c_str(), checked.c_str());
    }
    return kExitOk;
}

game::WhyAnswer explain(const Options& o, const game::Simulation& sim) {
    game::WhyQuery q;
    q.atom = o.atom;
    q.whyNot = o.whyNot;
    std::error_code ec;
    q.relativeTo = std::filesystem::current_path(ec).string();
    return game::explainMonster(sim.npcs(), sim.world(), o.npc, q);
}

int whyReplay(const Options& o) {
    for (const char* ext : {".lvl", ".tmx", ".tmj", ".json"})
        if (o.source.ends_with(ext)) {
            std::fprintf(stderr, "deixis why: %s is a level: say who plays the hero (--autopilot or --input FILE), or give a replay\n",
                         o.source.c_str());
            return kExitUsage;
        }
    int rc = kExitOk;
    const std::optional<game::Replay> replay = readReplayFile(o.source, &rc);
    if (!replay) return rc;
    if (o.tick > replay->finalTick) {
        std::fprintf(stderr, "%s: error: tick %u is past the end of the replay (%u ticks)\n", o.source.c_str(), o.tick,
                     replay->finalTick);
        return kExitUsage;
    }
    const std::unique_ptr<game::RunFiles> files = loadReplayRun(o.source, o.levelOverride, o.force, *replay, &rc);
    if (!files) return rc;
    game::NpcOptions options;
    options.threads = o.threads;
    game::ReplayRunner run(*replay, files->level, files->brains, options, /*stopAtMismatch=*/true);
    auto desync = [&] {
        const game::VerifyReport& r = run.report();
        std::fprintf(stderr, "%s: error: desync at tick %u (%s differs from the recording): this build does not "
                             "reproduce the replay, so the minds it would explain are not the recorded ones\n",
                     o.source.c_str(), r.mismatchTick, r.what.c_str());
        return kExitCheckFailed;
    };
    while (!run.done() && run.report().ticks < o.tick) run.step();
    if (!run.report().ok) return desync();
    const game::WhyAnswer a = explain(o, run.sim());
    if (!a.ok) return print(o, a, {});
    // The answer is of tick T; the run goes on to the next stored hash only to check it: the state explained
    // is the recorded one when that checkpoint (at most one interval later) or the final hash matches.
    const std::uint32_t k = replay->header.checkpointInterval;
    const std::uint32_t until = std::min(replay->finalTick, (o.tick + k - 1) / k * k);
    while (!run.done() && run.report().ticks < until) run.step();
    if (!run.report().ok) return desync();
    const std::string checked =
        "state: the replay's " + std::string(until % k == 0 ? "checkpoint" : "final") + " hash at tick " +
        std::to_string(until) + " matched" +
        (until == o.tick ? "" : " (" + std::to_string(until - o.tick) + " ticks after the one explained)");
    return print(o, a, checked);
}

int whyLevel(const Options& o) {
    int rc = kExitOk;
    game::InputScript script;
    if (!o.input.empty()) {
        std::optional<game::InputScript> loaded = loadInputScript(o.input, &rc);
        if (!loaded) return rc;
        script = std::move(*loaded);
    }
    const std::unique_ptr<game::RunFiles> files = loadRun(o.source, {}, false, &rc);
    if (!files) return rc;
    if (o.seed) files->level.params.seed = *o.seed;
    game::NpcOptions options;
    options.threads = o.threads;
    game::Simulation sim(files->level, files->brains, options);
    game::AutopilotState pilot = o.seed ? game::AutopilotState(*o.seed) : game::AutopilotState{};
    game::InputCursor cursor(script.runs);
    while (sim.tickCount() < o.tick) {
        if (sim.outcome() != game::Outcome::Running) {
            std::fprintf(stderr, "%s: error: tick %u is past the end of the run (it ended at tick %u: %s)\n", o.source.c_str(),
                         o.tick, sim.tickCount(), game::outcomeName(sim.outcome()));
            return kExitUsage;
        }
        sim.tick(o.autopilot ? game::autopilot(sim.world(), pilot) : cursor.next());
    }
    return print(o, explain(o, sim), "state: re-simulated from the level (no recording to check it against)");
}

int runWhy(int argc, char** argv) {
    CLI::App cli{"Explains a monster's mind at one tick: the derivation of each active behaviour (or of ATOM) down to\n"
                 "what perception showed, the goal paths that gave it strength, and who got the legs, gaze and hands.\n"
                 "ATOM is a predicate of its brain (prey(0), sees_hero) or a behaviour (chase, flee(3)).",
                 "deixis why"};
    Options o;
    cli.add_option("source", o.source, "replay file, or a level with --autopilot or --input FILE")->required();
    cli.add_option("atom", o.atom, "what to explain: pred(SLOT), a nullary pred, or a behaviour [ (SLOT) ]");
    cli.add_option("--npc", o.npc, "the monster's entity id (as F1 and --trace show it)")->required();
    cli.add_option("--tick", o.tick, "explain the mind after this tick (as --trace's tick field; 1 = the first)")
        ->required()
        ->check(CLI::Range(1u, kMaxTick));
    cli.add_flag("--not", o.whyNot, "why not: for a false ATOM each rule's first failing atom; no ATOM: the inactive behaviours");
    cli.add_flag("--json", o.json, "the same as one JSON object");
    auto* autoOpt = cli.add_flag("--autopilot", o.autopilot, "SOURCE is a level: the autopilot plays the hero");
    auto* inputOpt = cli.add_option("--input", o.input, "SOURCE is a level: per-tick inputs from this script");
    autoOpt->excludes(inputOpt);
    cli.add_option("--seed", o.seed, "with a level: world seed and autopilot style (as record --seed)");
    cli.add_option("--level", o.levelOverride, "with a replay: use this level file instead of the recorded path");
    cli.add_flag("--force", o.force, "with a replay: try a changed level or another build anyway");
    addThreadsOption(cli, o.threads);
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "why")) return *rc;
    return o.autopilot || !o.input.empty() ? whyLevel(o) : whyReplay(o);
}

const CommandRegistration kRegistration{{"why", "explain why a monster did what it did at one tick", runWhy}};

}  // namespace

}  // namespace deixis::app
