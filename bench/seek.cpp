// `deixis-bench seek`: seeking in a 10-minute dungeon replay by fork-based checkpoints: indexing time, seek
// and `why` latencies forward and backward, as ratios to the targets.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench.hpp"
#include "cli/cli_parse.hpp"
#include "npc/npc_why.hpp"
#include "replay/replay_run.hpp"
#include "scrub/autopilot_replay.hpp"
#include "scrub/seek_server.hpp"
#include "sim/run_files.hpp"
#include "timer.hpp"

namespace deixis::bench {

namespace {

// The targets.
constexpr double kIndexTargetS = 5.0, kSeekTargetMs = 250.0, kWhyIndexedTargetMs = 100.0, kWhyLinearTargetMs = 2000.0;

struct SeekOptions {
    std::string level = "levels/dungeon.lvl";
    std::uint32_t ticks = 36'000;
    std::uint32_t interval = 300;
    int seeks = 50;
    std::uint64_t seed = 22;
    bool json = false;
};

struct Figures {
    std::vector<double> ms;
    double median() const {
        std::vector<double> v = ms;
        if (v.empty()) return 0;
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }
    double worst() const { return ms.empty() ? 0 : *std::max_element(ms.begin(), ms.end()); }
    nlohmann::json toJson(double target) const {
        return {{"count", ms.size()}, {"median_ms", median()}, {"worst_ms", worst()}, {"target_ms", target},
                {"median_ratio", median() / target}, {"worst_ratio", worst() / target}};
    }
};

/// Seeks alternately forward and backward of the current position to random ticks; every frame's hash
/// must be the linear pass's. False (a message printed) when one is not.
bool timeSeeks(scrub::SeekServer& server, const SeekOptions& o, Figures& forward, Figures& backward,
               std::vector<std::uint32_t>& monsterTicks, std::vector<std::uint32_t>& monsters) {
    std::mt19937_64 rng(o.seed);
    std::uint32_t at = server.totalTicks() / 2;
    const std::uint32_t total = server.totalTicks();
    for (int i = 0; i < 2 * o.seeks; ++i) {
        const bool ahead = i % 2 == 0 ? at < total : at == 0;
        const std::uint32_t lo = ahead ? at + 1 : 0, hi = ahead ? total : at - 1;
        const std::uint32_t target = std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng);
        std::string error;
        Stopwatch watch;
        const std::optional<scrub::Frame> f = server.frameAt(target, &error);
        const double ms = watch.wallNs() * 1e-6;
        if (!f || !server.frameVerified(*f)) {
            std::fprintf(stderr, "deixis-bench seek: tick %u: %s\n", target, f ? "hash differs from the linear pass" : error.c_str());
            return false;
        }
        (ahead ? forward : backward).ms.push_back(ms);
        if (!f->monsters.empty()) {
            monsterTicks.push_back(target);
            monsters.push_back(f->monsters[rng() % f->monsters.size()].id);
        }
        at = target;
    }
    return true;
}

/// `deixis why` without an index: re-simulate from tick 0 to the last tick and explain one monster.
double timeLinearWhy(const game::Replay& replay, const game::RunFiles& files, std::uint32_t npc) {
    Stopwatch watch;
    game::NpcOptions options;
    game::ReplayRunner run(replay, files.level, files.brains, options, true);
    run.run();
    const game::WhyAnswer a = game::explainMonster(run.sim().npcs(), run.sim().world(), npc, {});
    (void)a;
    return watch.wallNs() * 1e-6;
}

int report(const SeekOptions& o, const scrub::SeekServer& server, double recordS, const Figures& fwd, const Figures& back,
           const Figures& why, double linearWhyMs) {
    Figures all;
    all.ms = fwd.ms;
    all.ms.insert(all.ms.end(), back.ms.begin(), back.ms.end());
    const double indexS = server.indexSeconds();
    if (o.json) {
        const nlohmann::json j = {
            {"level", o.level}, {"ticks", server.totalTicks()}, {"interval", server.interval()},
            {"record_s", recordS},
            {"index", {{"seconds", indexS}, {"target_s", kIndexTargetS}, {"ratio", indexS / kIndexTargetS}}},
            {"seek_forward", fwd.toJson(kSeekTargetMs)}, {"seek_backward", back.toJson(kSeekTargetMs)},
            {"seek_all", all.toJson(kSeekTargetMs)}, {"why_indexed", why.toJson(kWhyIndexedTargetMs)},
            {"why_linear", {{"ms", linearWhyMs}, {"target_ms", kWhyLinearTargetMs}, {"ratio", linearWhyMs / kWhyLinearTargetMs}}}};
        std::printf("%s\n", j.dump(2).c_str());
        return kBenchOk;
    }
    std::printf("seek in %s, %u ticks recorded with the autopilot in %.2f s (endless hero: no time limit, 1e9 hit points)\n",
                o.level.c_str(), server.totalTicks(), recordS);
    std::printf("  indexing (one linear pass, a checkpoint process every %u ticks): %.2f s   target %.1f s   ratio %.2f\n",
                server.interval(), indexS, kIndexTargetS, indexS / kIndexTargetS);
    auto line = [](const char* what, const Figures& f, double target) {
        std::printf("  %-24s n=%-3zu median %7.1f ms  worst %7.1f ms   target %5.0f ms   ratios %.2f / %.2f\n", what,
                    f.ms.size(), f.median(), f.worst(), target, f.median() / target, f.worst() / target);
    };
    line("seek forward", fwd, kSeekTargetMs);
    line("seek backward", back, kSeekTargetMs);
    line("seek (all)", all, kSeekTargetMs);
    line("why, with the index", why, kWhyIndexedTargetMs);
    std::printf("  %-24s to the last tick: %.1f ms   target %.0f ms   ratio %.2f\n", "why, no index", linearWhyMs,
                kWhyLinearTargetMs, linearWhyMs / kWhyLinearTargetMs);
    std::printf("  every frame's state hash equalled the linear pass's, itself checked against the replay's checkpoints\n");
    return kBenchOk;
}

}  // namespace

int runSeekBench(int argc, char** argv) {
    CLI::App app{"Seeking in a replay: records a dungeon run with the autopilot, indexes it (fork-based checkpoints),\n"
                 "then times random seeks forward and backward and `why` with and without the index.",
                 "deixis-bench seek"};
    SeekOptions o;
    app.add_option("--level", o.level, "level to record on (default levels/dungeon.lvl)");
    app.add_option("--ticks", o.ticks, "ticks to record (default 36000: ten minutes)")->check(CLI::Range(10u, 10'000'000u));
    app.add_option("--interval", o.interval, "ticks between checkpoints (default 300)")->check(CLI::Range(1u, 1'000'000u));
    app.add_option("--seeks", o.seeks, "seeks each way (default 50)")->check(CLI::Range(1, 100000));
    app.add_option("--seed", o.seed, "seed of the seek targets");
    app.add_flag("--json", o.json, "print one JSON object");
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench seek")) return *rc;

    game::RunFilesLoad load = game::loadRunFiles(o.level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return kBenchUsage;
    game::RunFiles& files = *load.files;
    scrub::makeEndless(files.level);
    Stopwatch recordWatch;
    const game::Replay replay = scrub::recordAutopilot(files, o.ticks);
    const double recordS = recordWatch.wallNs() * 1e-9;
    if (replay.finalTick < o.ticks)
        std::fprintf(stderr, "deixis-bench seek: the run ended at tick %u (%s)\n", replay.finalTick, game::outcomeName(replay.outcome));

    std::string error;
    scrub::SeekOptions so;
    so.interval = o.interval;
    std::unique_ptr<scrub::SeekServer> server = scrub::SeekServer::start(replay, files.level, files.brains, so, &error);
    if (!server) {
        std::fprintf(stderr, "deixis-bench seek: %s\n", error.c_str());
        return kBenchCheckFailed;
    }
    if (!server->waitIndexed() || server->desyncTick()) {
        std::fprintf(stderr, "deixis-bench seek: the linear pass failed%s\n", server->desyncTick() ? " (desync)" : "");
        return kBenchCheckFailed;
    }
    Figures fwd, back, why;
    std::vector<std::uint32_t> ticks, npcs;
    if (!timeSeeks(*server, o, fwd, back, ticks, npcs)) return kBenchCheckFailed;
    for (std::size_t i = 0; i < ticks.size() && i < static_cast<std::size_t>(o.seeks); ++i) {
        Stopwatch watch;
        const std::optional<scrub::Mind> m = server->mindAt(ticks[i], npcs[i], &error);
        if (!m || !m->ok || m->whyText.empty()) {
            std::fprintf(stderr, "deixis-bench seek: why at tick %u: %s\n", ticks[i], m ? m->error.c_str() : error.c_str());
            return kBenchCheckFailed;
        }
        why.ms.push_back(watch.wallNs() * 1e-6);
    }
    const double linearWhyMs = timeLinearWhy(replay, files, npcs.empty() ? 0 : npcs.back());
    return report(o, *server, recordS, fwd, back, why, linearWhyMs);
}

}  // namespace deixis::bench
