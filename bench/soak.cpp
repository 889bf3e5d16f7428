// `deixis-bench soak`: simulated hours of a crowded arena with a lockstep twin, checking invariants every tick and memory for growth.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_parse.hpp"
#include "bench.hpp"
#include "input/autopilot.hpp"
#include "scenarios/arena.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "soak/soak_checks.hpp"
#include "timer.hpp"

namespace deixis::bench {

namespace {

using game::Simulation;

struct SoakOptions {
    double minutes = 10;          // simulated minutes (60 ticks per second)
    int npcs = 2000;              // monsters in the arena at the start of each run
    std::uint64_t seed = 1;       // the arena's; run r plays world seed `seed + r` and autopilot style `seed + r`
    int threads = 1;              // NPC-phase threads of the main run (the twin runs on one: any count, same hashes)
    int heroHealth = 1000;        // the hero's hit points at each start (a run lasts until they are gone)
    int cacheEvery = 60;          // ticks between two samples of the cached against the uncached hash
    int rssEvery = 60;            // ticks between two RSS samples
    double rssLimitMib = 0;       // RSS growth after the warm-up above this is a violation; 0 = 5% of the
                                  // baseline, at least 1 MiB (a leak of a few bytes a tick shows in an hour)
    std::string csvDir;           // write DIR/soak.csv (one row per RSS sample) when set
    bool json = false;
    bool quick = false;
};

/// Generators of the soak's arena: one per 100 monsters, at least one.
int generatorsFor(int npcs) { return std::max(1, npcs / 100); }

/// The soak's level: the frame benchmark's arena with generators among the monsters and a hero who can
/// die, so runs end and restart; half as many objects as monsters.
game::Level soakLevel(const SoakOptions& o) {
    game::ArenaSpec spec;
    spec.npcs = o.npcs;
    spec.worldObjects = o.npcs / 2;
    spec.generators = generatorsFor(o.npcs);
    spec.mortalHero = true;
    spec.seed = o.seed;
    game::Level level = game::buildArena(spec);
    level.params.heroHealth = o.heroHealth;
    level.params.heroMaxHealth = std::max(level.params.heroMaxHealth, o.heroHealth);
    return level;
}

/// Runs the NPC-population check between sense and think, the one moment it is valid.
struct SenseCheck final : game::TickObserver {
    SenseCheck(SoakChecker& c, const Simulation& s) : checker(c), sim(s) {}
    SoakChecker& checker;
    const Simulation& sim;
    void phaseDone(game::TickPhase phase) override {
        if (phase == game::TickPhase::Sense) checker.afterSense(sim);
    }
};

/// One run and its twin: same level, same brains, same inputs.
struct RunPair {
    std::unique_ptr<Simulation> main, twin;
    game::AutopilotState pilot;
    bool inStep = true;  // the twin has agreed so far (a twin that diverged stays diverged: compared no more)
};

/// What the soak saw, besides the violations.
struct SoakReport {
    std::uint64_t ticks = 0, warmupTicks = 0;
    int runs = 0;
    double wallS = 0, cpuS = 0;
    std::uint64_t twinCompared = 0, cacheSamples = 0;
    std::size_t monstersMin = SIZE_MAX, monstersMax = 0, monstersEnd = 0;
    std::uint64_t generatorSpawns = 0, monsterDeaths = 0;
    std::uint64_t peakRss = 0;
    int generators = 0, arenaSide = 0;
    struct Row {
        std::uint64_t tick;
        int run;
        std::uint64_t rss;
        std::uint32_t entities;
        std::size_t monsters;
    };
    std::vector<Row> rows;  // one per RSS sample (the CSV)
};

std::uint32_t liveEntities(const game::World& w) {
    std::uint32_t n = 0;
    for (std::uint32_t i = 0; i < w.entityCapacity(); ++i) n += w.aliveAt(i) ? 1u : 0u;
    return n;
}

class Soak {
public:
    Soak(const SoakOptions& o, const game::Level& level, std::shared_ptr<const game::BrainSet> brains)
        : o_(o), level_(level), brains_(std::move(brains)) {}

    /// Plays `ticks` ticks in runs, restarting whenever a run ends (the hero died).
    void play(std::uint64_t ticks, RssTrack& rss, SoakReport& report) {
        const Stopwatch sw;
        auto lastProgress = std::chrono::steady_clock::now();
        startRun(0);
        for (std::uint64_t t = 0; t < ticks; ++t) {
            if (pair_.main->outcome() != game::Outcome::Running) startRun(checker_.runs());
            step(t, report);
            if ((t + 1) % static_cast<std::uint64_t>(o_.rssEvery) == 0) {
                const std::uint64_t bytes = residentBytes();
                rss.sample(t + 1, bytes);
                report.rows.push_back({t + 1, checker_.runs(), bytes, liveEntities(pair_.main->world()),
                                       pair_.main->world().monsters().size()});
            }
            if (const auto now = std::chrono::steady_clock::now(); now - lastProgress > std::chrono::seconds(2)) {
                lastProgress = now;
                const double s = sw.wallNs() / 1e9, rate = static_cast<double>(t + 1) / s;
                std::fprintf(stderr, "\rsoak: %.1f/%.1f simulated min, run %d, %.0f ticks/s, ETA %.0f s   ",
                             static_cast<double>(t + 1) / game::kTickRate / 60, o_.minutes, checker_.runs(), rate,
                             static_cast<double>(ticks - t - 1) / rate);
                std::fflush(stderr);
            }
        }
        report.ticks = ticks;
        report.runs = checker_.runs();
        report.wallS = sw.wallNs() / 1e9;
        report.cpuS = sw.cpuNs() / 1e9;
        report.monstersEnd = pair_.main->world().monsters().size();
        std::fprintf(stderr, "\rsoak: done.%60s\n", "");
    }

    SoakChecker& checker() { return checker_; }

private:
    void startRun(int run) {
        // The old worlds go first, so two generations of worlds never share the heap.
        pair_.main.reset();
        pair_.twin.reset();
        game::Level level = level_;
        level.params.seed = o_.seed + static_cast<std::uint64_t>(run);
        game::NpcOptions mainOptions;
        mainOptions.threads = o_.threads;
        pair_.main = std::make_unique<Simulation>(level, brains_, mainOptions);
        pair_.twin = std::make_unique<Simulation>(level, brains_);
        pair_.pilot = game::AutopilotState(o_.seed + static_cast<std::uint64_t>(run));
        pair_.inStep = true;
        checker_.beginRun(pair_.main->world());
    }

    void step(std::uint64_t t, SoakReport& report) {
        Simulation& main = *pair_.main;
        const game::TickInput input = game::autopilot(main.world(), pair_.pilot);
        SenseCheck senseCheck(checker_, main);
        const std::uint64_t hash = main.tick(input, &senseCheck);
        const std::uint64_t twinHash = pair_.twin->tick(input);
        checker_.afterTick(main);
        // Every tick computes its hash anyway, so the twin is compared on every tick, not a sample.
        if (pair_.inStep) {
            pair_.inStep = checker_.compareTwin(hash, twinHash, main.tickCount());
            ++report.twinCompared;
        }
        if ((t + 1) % static_cast<std::uint64_t>(o_.cacheEvery) == 0) {
            checker_.compareCache(main.lastHash(), main.stateHashUncached(), main.tickCount());
            ++report.cacheSamples;
        }
        for (const game::WorldEvent& e : main.world().events()) {
            if (e.kind == game::EventKind::Spawned && e.cause == game::Cause::Generator) ++report.generatorSpawns;
            if (e.kind == game::EventKind::Died && e.subjectKind == game::EntityKind::Monster) ++report.monsterDeaths;
        }
        const std::size_t monsters = main.world().monsters().size();
        report.monstersMin = std::min(report.monstersMin, monsters);
        report.monstersMax = std::max(report.monstersMax, monsters);
    }

    const SoakOptions& o_;
    const game::Level& level_;
    std::shared_ptr<const game::BrainSet> brains_;
    SoakChecker checker_;
    RunPair pair_;
};

constexpr double kMib = 1024.0 * 1024.0;

// A sanitizer's allocator keeps freed memory in quarantine (ASan holds up to 256 MiB) and TSan keeps
// shadow and history pages, so resident memory grows with allocation churn, not with leaks: in those
// builds the growth is reported but not judged, unless --rss-limit asks for it. LeakSanitizer, on in the
// ASan build, catches the leaks themselves.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitizerBuild = true;
#else
constexpr bool kSanitizerBuild = false;
#endif
#else
constexpr bool kSanitizerBuild = false;
#endif

/// Whether RSS growth can be a violation in this run (see kSanitizerBuild).
bool rssJudged(const SoakOptions& o) { return !kSanitizerBuild || o.rssLimitMib > 0; }

/// The RSS growth that counts as a violation, in bytes (SoakOptions::rssLimitMib).
double rssLimitBytes(const SoakOptions& o, const RssTrack& rss) {
    return o.rssLimitMib > 0 ? o.rssLimitMib * kMib : std::max(kMib, 0.05 * static_cast<double>(rss.baseline()));
}

void writeCsv(const SoakOptions& o, const SoakReport& r) {
    std::error_code ec;
    std::filesystem::create_directories(o.csvDir, ec);
    const std::string path = o.csvDir + "/soak.csv";
    std::ofstream out(path);
    out << "tick,simulated_s,run,rss_bytes,live_entities,monsters\n";
    for (const SoakReport::Row& row : r.rows)
        out << row.tick << ',' << static_cast<double>(row.tick) / game::kTickRate << ',' << row.run << ',' << row.rss << ','
            << row.entities << ',' << row.monsters << '\n';
    if (out)
        std::fprintf(stderr, "soak: wrote %s\n", path.c_str());
    else
        std::fprintf(stderr, "deixis bench soak: cannot write %s\n", path.c_str());
}

void printJson(const SoakOptions& o, const SoakReport& r, const RssTrack& rss, const Violations& v) {
    nlohmann::ordered_json j;
    j["ticks"] = r.ticks;
    j["ticks_per_s"] = r.wallS > 0 ? static_cast<double>(r.ticks) / r.wallS : 0.0;
    j["peak_rss_bytes"] = r.peakRss;
    j["rss_growth_bytes"] = rss.growth();
    nlohmann::ordered_json counts, first = nlohmann::ordered_json::object();
    for (int k = 0; k < kViolationKinds; ++k) {
        const auto kind = static_cast<Violation>(k);
        counts[violationName(kind)] = v[kind];
        if (v[kind] > 0) first[violationName(kind)] = v.first[static_cast<std::size_t>(k)];
    }
    j["violations"] = counts;
    j["first_violations"] = first;
    j["npcs"] = o.npcs;
    j["minutes"] = o.minutes;
    j["seed"] = o.seed;
    j["threads"] = o.threads;
    j["runs"] = r.runs;
    j["restarts"] = r.runs - 1;
    j["generators"] = r.generators;
    j["arena_side"] = r.arenaSide;
    j["wall_s"] = r.wallS;
    j["cpu_s"] = r.cpuS;
    j["twin_compared_ticks"] = r.twinCompared;
    j["cache_samples"] = r.cacheSamples;
    j["monsters"] = {{"min", r.monstersMin}, {"max", r.monstersMax}, {"end", r.monstersEnd}};
    j["generator_spawns"] = r.generatorSpawns;
    j["monster_deaths"] = r.monsterDeaths;
    j["rss"] = {{"warmup_ticks", r.warmupTicks},     {"samples", rss.samples().size()}, {"judged_samples", rss.judged()},
                {"baseline_bytes", rss.baseline()}, {"end_bytes", rss.end()},           {"limit_bytes", rssLimitBytes(o, rss)},
                {"judged", rssJudged(o)}};
    const double growthMib = static_cast<double>(rss.growth()) / kMib, limitMib = rssLimitBytes(o, rss) / kMib;
    j["targets"] = {{"violations", {{"value", v.total()}, {"bar", 0}, {"met", v.total() == 0}}},
                    {"rss_growth_mib",
                     {{"value", growthMib}, {"bar", limitMib}, {"met", !rssJudged(o) || growthMib <= limitMib}, {"judged", rssJudged(o)}}}};
    std::printf("%s\n", j.dump().c_str());
}

void printTable(const SoakOptions& o, const SoakReport& r, const RssTrack& rss, const Violations& v) {
    std::printf("deixis soak benchmark: %dx%d arena, %d NPCs and %d generators at each start, seed %llu, %.1f simulated "
                "minutes, a lockstep twin\n",
                r.arenaSide, r.arenaSide, o.npcs, r.generators, static_cast<unsigned long long>(o.seed), o.minutes);
    std::printf("%-12s %llu in %.1f s wall, %.1f s CPU (%.0f ticks/s on the wall; each tick runs twice, the run and its twin)\n",
                "ticks", static_cast<unsigned long long>(r.ticks), r.wallS, r.cpuS,
                r.wallS > 0 ? static_cast<double>(r.ticks) / r.wallS : 0.0);
    std::printf("%-12s %d (%d restart%s: the hero died)\n", "runs", r.runs, r.runs - 1, r.runs == 2 ? "" : "s");
    std::printf("%-12s min %zu, max %zu, %zu at the end; %llu spawned by generators, %llu died\n", "monsters", r.monstersMin,
                r.monstersMax, r.monstersEnd, static_cast<unsigned long long>(r.generatorSpawns),
                static_cast<unsigned long long>(r.monsterDeaths));
    std::printf("%-12s %.1f MiB\n", "peak RSS", static_cast<double>(r.peakRss) / kMib);
    std::printf("%-12s %+.2f MiB after the warm-up of %llu ticks (limit %.2f MiB): median of the last tenth of %zu "
                "samples %.2f MiB, of the first tenth %.2f MiB\n",
                "RSS growth", static_cast<double>(rss.growth()) / kMib, static_cast<unsigned long long>(r.warmupTicks),
                rssLimitBytes(o, rss) / kMib, rss.judged(), static_cast<double>(rss.end()) / kMib,
                static_cast<double>(rss.baseline()) / kMib);
    std::printf("violations   (ticks on which a check failed; the twin compared on %llu ticks, the hash cache on %llu)\n",
                static_cast<unsigned long long>(r.twinCompared), static_cast<unsigned long long>(r.cacheSamples));
    for (int k = 0; k < kViolationKinds; ++k) {
        const auto kind = static_cast<Violation>(k);
        std::printf("  %-20s %llu%s%s\n", violationName(kind), static_cast<unsigned long long>(v[kind]),
                    v[kind] > 0 ? "   first: " : "", v[kind] > 0 ? v.first[static_cast<std::size_t>(k)].c_str() : "");
    }
    const double growthMib = static_cast<double>(rss.growth()) / kMib, limitMib = rssLimitBytes(o, rss) / kMib;
    std::printf("target: %-62s %9llu  bar %6d  %s\n", "violations of every kind", static_cast<unsigned long long>(v.total()), 0,
                v.total() == 0 ? "met" : "MISSED");
    std::printf("target: %-62s %9.3f  bar %6.3f  %s\n", "RSS growth after the warm-up, MiB", growthMib, limitMib,
                !rssJudged(o)          ? "not judged (sanitizer build: its allocator holds freed memory)"
                : growthMib <= limitMib ? "met"
                                        : "MISSED");
}

// Parses the options; returns an exit code when the bench should stop (help, bad usage).
std::optional<int> parseSoakOptions(int argc, char** argv, SoakOptions& o) {
    CLI::App app{"deixis-bench soak: a crowded arena with generators for simulated minutes, the hero on the autopilot "
                 "(restarting when it dies) and a lockstep twin; every tick checks finite positions and velocities, "
                 "everything inside the map, entity counts against the spawn and death events, NPC populations "
                 "against the world, the twin's hash and (sampled) the hash cache; resident memory must stay flat",
                 "deixis-bench soak"};
    app.add_option("--minutes", o.minutes, "simulated minutes (60 ticks per second)")->capture_default_str();
    app.add_option("--npcs", o.npcs, "monsters at the start of each run (one generator per 100 of them)")->capture_default_str();
    app.add_option("--seed", o.seed, "arena seed; run r plays world seed S + r and autopilot style S + r")->capture_default_str();
    app::addThreadsOption(app, o.threads);
    app.add_option("--hero-health", o.heroHealth, "the hero's hit points at each start (runs end when it dies)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    app.add_option("--rss-limit", o.rssLimitMib,
                   "MiB of RSS growth after the warm-up that count as a violation (default: 5% of the baseline, at least 1; judged in sanitizer builds only when given)");
    app.add_option("--csv", o.csvDir, "write DIR/soak.csv: one row per RSS sample (tick, run, RSS, entities, monsters)");
    app.add_flag("--json", o.json, "print one JSON object instead of the table");
    app.add_flag("--quick", o.quick, "a short run for CI (seconds): half a minute, 200 NPCs, a hero of 250 hit points (so it dies and restarts)");
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench soak")) return *rc;
    if (o.quick) {
        if (app.count("--minutes") == 0) o.minutes = 0.5;
        if (app.count("--npcs") == 0) o.npcs = 200;
        if (app.count("--hero-health") == 0) o.heroHealth = 250;
    }
    if (!(o.minutes > 0 && o.minutes <= 100000)) {
        std::fprintf(stderr, "deixis bench soak: --minutes must be a number above 0 (up to 100000)\n");
        return kBenchUsage;
    }
    if (o.npcs < 1 || o.npcs > 100000) {
        std::fprintf(stderr, "deixis bench soak: --npcs must be 1..100000\n");
        return kBenchUsage;
    }
    if (!(o.rssLimitMib >= 0)) {
        std::fprintf(stderr, "deixis bench soak: --rss-limit must be a number of MiB >= 0\n");
        return kBenchUsage;
    }
    return std::nullopt;
}

}  // namespace

int runSoakBench(int argc, char** argv) {
    SoakOptions o;
    if (const std::optional<int> rc = parseSoakOptions(argc, argv, o)) return *rc;
    const game::Level level = soakLevel(o);
    const game::RunFilesLoad load = game::loadLevelBrains(level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return kBenchCheckFailed;

    const auto ticks = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.minutes * 60 * game::kTickRate)));
    SoakReport report;
    // The warm-up: a tenth of the run, and at least a simulated minute (or half of a shorter run), for
    // the heap to reach the size a world of this crowd keeps.
    report.warmupTicks = std::max<std::uint64_t>(ticks / 10, std::min<std::uint64_t>(60 * game::kTickRate, ticks / 2));
    report.generators = generatorsFor(o.npcs);
    report.arenaSide = level.width;
    RssTrack rss(report.warmupTicks);
    // The soak's own records (about 70 bytes a simulated second) are in place before the first sample.
    const std::size_t samples = static_cast<std::size_t>(ticks / static_cast<std::uint64_t>(o.rssEvery)) + 1;
    rss.reserve(samples);
    report.rows.resize(samples);
    report.rows.clear();
    Soak soak(o, level, load.files->brains);
    soak.play(ticks, rss, report);
    report.peakRss = peakResidentBytes();

    SoakChecker& checker = soak.checker();
    const std::int64_t growth = rss.growth();
    if (rssJudged(o) && static_cast<double>(growth) > rssLimitBytes(o, rss))
        checker.add(Violation::RssGrowth, "RSS grew " + std::to_string(growth) + " bytes after tick " +
                                              std::to_string(report.warmupTicks) + " (limit " +
                                              std::to_string(static_cast<std::uint64_t>(rssLimitBytes(o, rss))) + ")");
    if (!o.csvDir.empty()) writeCsv(o, report);
    if (o.json)
        printJson(o, report, rss, checker.violations());
    else
        printTable(o, report, rss, checker.violations());
    return checker.violations().total() == 0 ? kBenchOk : kBenchCheckFailed;
}

}  // namespace deixis::bench
