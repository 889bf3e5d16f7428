// `deixis-bench frame`: whole-game ticks of arena scenarios with many thinking NPCs, per-phase ms per tick.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_parse.hpp"
#include "bench.hpp"
#include "frame_physics.hpp"
#include "files/gnuplot.hpp"
#include "scenarios/arena.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "timer.hpp"

namespace deixis::bench {

namespace {


struct FrameOptions {
    int ticks = 300;
    int warmup = 60;
    int senseInterval = 8;
    std::uint64_t seed = 1;
    std::vector<int> npcSweep{100, 1000, 5000, 10000};
    int fixedObjects = 1000;
    std::vector<int> objectSweep{1000, 10000, 100000};
    int fixedNpcs = 1000;
    int threads = 1;          // NPC-phase threads of every sweep scenario (the targets are for one core)
    int stretchThreads = 2;   // the largest NPC count again with this many threads; 0 = skip
    std::string outDir = "out/bench";
    bool json = false;
    bool quick = false;
    int runs = 5;             // whole sweeps; each figure reported is the median of its runs
    int heroes = 1;           // heroes in the arena (co-op: the others start next to the first)
    PhysicsBenchOptions physics;  // the arena and big_horde rows, lod beside baseline
};

enum Phase { kInput, kSense, kThink, kAct, kPhysics, kMechanics, kHash, kPhaseCount };  // = game::TickPhase

struct Result {
    int npcs = 0;
    int threads = 1;
    int worldObjects = 0;
    int liveNpcsEnd = 0;
    int arenaSide = 0;
    double ms[kPhaseCount] = {};  // mean per tick (over runs: the median of the runs' means)
    double total = 0;
    double wallTotal = 0;         // wall-clock ms per tick (includes time lost to other processes)
    double aiUsPerNpc = 0;        // (sense + think + act) / NPCs alive
    // With several runs: every run's total and AI per NPC, in run order (the raw figures of a median).
    std::vector<double> runTotals, runAiUsPerNpc;
};

// Phases are timed on this thread's CPU clock: the machine is shared, and wall time would charge this
// run for other processes' time slices. The wall-clock total is reported beside it. With several NPC
// threads the main thread's CPU clock misses the workers' share, so those runs time phases on the wall.
double wallNs() {
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Marks the end of every phase of a tick on the chosen clock.
struct PhaseClock final : game::TickObserver {
    explicit PhaseClock(int npcThreads) : threads(npcThreads) {}
    int threads;
    double mark[kPhaseCount + 1] = {};
    double now() const { return threads > 1 ? wallNs() : Stopwatch::threadCpuNs(); }
    void phaseDone(game::TickPhase phase) override { mark[static_cast<int>(phase) + 1] = now(); }
};

Result runScenario(const FrameOptions& o, int npcs, int objects, int threads) {
    game::ArenaSpec spec;
    spec.npcs = npcs;
    spec.worldObjects = objects;
    spec.seed = o.seed;
    const game::Level level = game::buildArena(spec);
    Result r;
    r.npcs = npcs;
    r.threads = threads;
    r.worldObjects = objects;
    r.arenaSide = level.width;
    const game::RunFilesLoad load = game::loadLevelBrains(level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return r;
    game::NpcOptions no;
    no.senseInterval = o.senseInterval;
    no.threads = threads;
    game::Simulation sim(level, load.files->brains, no, o.heroes);
    double sum[kPhaseCount] = {};
    double npcTicks = 0;
    const game::TickInput idle{};
    double wall = 0;
    PhaseClock clock(threads);
    for (int t = 0; t < o.warmup + o.ticks; ++t) {
        const double w0 = wallNs();
        clock.mark[0] = clock.now();
        sim.tick(idle, &clock);
        if (t < o.warmup) continue;
        wall += wallNs() - w0;
        for (int p = 0; p < kPhaseCount; ++p) sum[p] += clock.mark[p + 1] - clock.mark[p];
        npcTicks += static_cast<double>(sim.world().monsters().size());
    }
    for (int p = 0; p < kPhaseCount; ++p) {
        r.ms[p] = sum[p] / o.ticks / 1e6;
        r.total += r.ms[p];
    }
    r.wallTotal = wall / o.ticks / 1e6;
    const double aiNs = sum[kSense] + sum[kThink] + sum[kAct];
    r.aiUsPerNpc = npcTicks > 0 ? aiNs / npcTicks / 1e3 : 0;
    r.liveNpcsEnd = static_cast<int>(sim.world().monsters().size());
    return r;
}

std::string fmt(double v, const char* f = "%.3f") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

// The targets, checked against one run of the sweep (only those it has the scenarios for).
using Target = FrameTarget;

// "1k", "100k", "2500": world sizes in target names.
std::string countName(int n) { return n % 1000 == 0 ? std::to_string(n / 1000) + "k" : std::to_string(n); }

std::vector<Target> checkTargets(const FrameOptions& o, const std::vector<Result>& rs) {
    std::vector<Target> out;
    auto find = [&](int npcs, int objects, int threads) -> const Result* {
        for (const Result& r : rs)
            if (r.npcs == npcs && r.worldObjects == objects && r.threads == threads) return &r;
        return nullptr;
    };
    if (const Result* r = find(5000, o.fixedObjects, 1)) {
        out.push_back({"total_ms_5000_npcs", "5,000 NPCs, total ms per tick (one core)", r->total, 16.6, r->total <= 16.6, {}});
        out.push_back({"ai_us_per_npc_5000_npcs", "5,000 NPCs, AI us per NPC (one core)", r->aiUsPerNpc, 0.3, r->aiUsPerNpc <= 0.3, {}});
    }
    if (!o.objectSweep.empty()) {
        // The world grows, the NPCs stay: what a tick costs must not grow with it (both scenarios come
        // from the same run of the sweep, so they saw the same machine).
        const int lo = *std::min_element(o.objectSweep.begin(), o.objectSweep.end());
        const int hi = *std::max_element(o.objectSweep.begin(), o.objectSweep.end());
        const Result* a = find(o.fixedNpcs, lo, 1);
        const Result* b = find(o.fixedNpcs, hi, 1);
        if (a && b && lo != hi && a->total > 0 && a->aiUsPerNpc > 0) {
            const std::string span = countName(lo) + "_to_" + countName(hi);
            const std::string of = std::to_string(hi) + " / " + std::to_string(lo) + " objects, " +
                                   std::to_string(o.fixedNpcs) + " NPCs (one core)";
            const double total = b->total / a->total, ai = b->aiUsPerNpc / a->aiUsPerNpc;
            out.push_back({"total_per_tick_growth_" + span, "total ms per tick, " + of, total, 1.25, total <= 1.25, {}});
            out.push_back({"ai_per_npc_growth_" + span, "AI per NPC, " + of, ai, 1.15, ai <= 1.15, {}});
        }
    }
    for (const Result& r : rs)
        if (r.threads > 1)
            out.push_back({"stretch_wall_ms_" + std::to_string(r.npcs) + "_npcs_" + std::to_string(r.threads) + "_threads",
                           std::to_string(r.npcs) + " NPCs on " + std::to_string(r.threads) +
                               " threads, wall ms per tick (stretch)", r.wallTotal, 16.6, r.wallTotal <= 16.6, {}});
    return out;
}

// Each target's median over the runs of the sweep, each run's value kept beside it.
std::vector<Target> medianTargets(const FrameOptions& o, const std::vector<std::vector<Result>>& runs,
                                  const std::vector<std::vector<PhysicsRow>>& physicsRuns) {
    std::vector<Target> out;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        std::vector<Target> of = checkTargets(o, runs[r]);
        if (r < physicsRuns.size())
            for (Target& t : physicsTargets(o.physics, physicsRuns[r])) of.push_back(std::move(t));
        for (const Target& t : of) {
            auto at = std::find_if(out.begin(), out.end(), [&](const Target& x) { return x.name == t.name; });
            if (at == out.end()) at = out.insert(out.end(), t);
            at->runs.push_back(t.value);
        }
    }
    for (Target& t : out) {
        t.value = median(t.runs);
        t.met = t.value <= t.bar;
    }
    return out;
}

// Per scenario, every figure's median over the runs (total is the median total, not a sum of medians).
std::vector<Result> medianResults(const std::vector<std::vector<Result>>& runs) {
    std::vector<Result> out;
    if (runs.empty()) return out;
    for (std::size_t j = 0; j < runs.front().size(); ++j) {
        Result m = runs.front()[j];
        auto med = [&](auto field) {
            std::vector<double> v;
            for (const std::vector<Result>& run : runs) v.push_back(field(run[j]));
            return median(v);
        };
        for (int p = 0; p < kPhaseCount; ++p) m.ms[p] = med([p](const Result& r) { return r.ms[p]; });
        m.total = med([](const Result& r) { return r.total; });
        m.wallTotal = med([](const Result& r) { return r.wallTotal; });
        m.aiUsPerNpc = med([](const Result& r) { return r.aiUsPerNpc; });
        m.runTotals.clear();
        m.runAiUsPerNpc.clear();
        for (const std::vector<Result>& run : runs) {
            m.runTotals.push_back(run[j].threads > 1 ? run[j].wallTotal : run[j].total);
            m.runAiUsPerNpc.push_back(run[j].aiUsPerNpc);
        }
        out.push_back(std::move(m));
    }
    return out;
}

void writeCsvAndPlot(const FrameOptions& o, const std::vector<Result>& rs) {
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    const std::string csv = o.outDir + "/frame.csv";
    {
        std::ofstream out(csv);
        out << "npcs,threads,world_objects,sense_ms,think_ms,act_ms,physics_ms,mechanics_ms,total_ms,wall_ms,ai_us_per_npc\n";
        for (const Result& r : rs)
            out << r.npcs << ',' << r.threads << ',' << r.worldObjects << ',' << fmt(r.ms[kSense], "%.4f") << ',' << fmt(r.ms[kThink], "%.4f")
                << ',' << fmt(r.ms[kAct], "%.4f") << ',' << fmt(r.ms[kPhysics], "%.4f") << ',' << fmt(r.ms[kMechanics], "%.4f")
                << ',' << fmt(r.total, "%.4f") << ',' << fmt(r.wallTotal, "%.4f") << ',' << fmt(r.aiUsPerNpc, "%.4f") << '\n';
    }
    // Plot ms per tick against NPCs for the NPC sweep (fixed world objects).
    const std::string dat = o.outDir + "/frame_npcs.dat";
    {
        // The object sweep may repeat an NPC count at the same world size: one point per NPC count,
        // in increasing order, so the lines run left to right.
        std::vector<const Result*> points;
        for (const Result& r : rs)
            if (r.worldObjects == o.fixedObjects && r.threads == o.threads &&
                std::none_of(points.begin(), points.end(), [&](const Result* p) { return p->npcs == r.npcs; }))
                points.push_back(&r);
        std::sort(points.begin(), points.end(), [](const Result* a, const Result* b) { return a->npcs < b->npcs; });
        std::ofstream out(dat);
        for (const Result* r : points)
            out << r->npcs << ' ' << r->ms[kSense] << ' ' << r->ms[kThink] << ' ' << r->ms[kAct] << ' '
                << r->ms[kPhysics] << ' ' << r->ms[kMechanics] << ' ' << r->total << '\n';
    }
    // The script goes to gnuplot's stdin, every path quoted for gnuplot: no shell sees a directory name.
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,600 noenhanced\n"
       << "set output " << game::gnuplotString(o.outDir + "/frame.png") << "\n"
       << "set title 'deixis frame benchmark: ms per tick (" << o.fixedObjects << " world objects)'\n"
       << "set xlabel 'NPCs'\nset ylabel 'ms per tick'\nset logscale x\nset key left top\nset grid\n"
       << "set arrow from graph 0, first 16.6 to graph 1, first 16.6 nohead dt 2\n"
       << "plot " << game::gnuplotString(dat) << " u 1:7 w lp t 'total', '' u 1:2 w lp t 'sense', '' u 1:3 w lp t 'think', "
       << "'' u 1:4 w lp t 'act', '' u 1:5 w lp t 'physics', '' u 1:6 w lp t 'mechanics'\n";
    std::string error;
    if (game::runGnuplot(gp.str(), o.outDir + "/frame.png", &error))
        std::printf("wrote %s and %s/frame.png\n", csv.c_str(), o.outDir.c_str());
    else
        std::printf("wrote %s (no PNG: %s)\n", csv.c_str(), error.c_str());
}

// Parses the options; returns an exit code when the bench should stop (help, bad usage).
std::optional<int> parseFrameOptions(int argc, char** argv, FrameOptions& o) {
    CLI::App app{"deixis-bench frame: whole-game ticks (input, sense, think, act, physics, mechanics, hash) of arena "
                 "scenarios with many role-passing NPCs, mean ms per tick per phase",
                 "deixis-bench frame"};
    app.add_option("--ticks", o.ticks, "timed ticks per scenario")->capture_default_str();
    app.add_option("--warmup", o.warmup, "untimed ticks first")->capture_default_str();
    app.add_option("--sense-interval", o.senseInterval, "ticks between two full senses of one NPC (1..64)")
        ->capture_default_str();
    app.add_option("--npcs", o.npcSweep, "NPC counts of the NPC sweep")->capture_default_str();
    app.add_option("--objects", o.fixedObjects, "world objects in the NPC sweep")->capture_default_str();
    app.add_option("--object-sweep", o.objectSweep, "world-object counts of the object sweep")->capture_default_str();
    app.add_option("--sweep-npcs", o.fixedNpcs, "NPCs in the object sweep")->capture_default_str();
    app.add_option("--seed", o.seed, "arena seed")->capture_default_str();
    app.add_option("--out", o.outDir, "directory for frame.csv and frame.png")->capture_default_str();
    app.add_option("--threads", o.threads, "threads for the NPC phases in the sweeps (1..16; targets are for 1)")
        ->capture_default_str();
    app.add_option("--stretch-threads", o.stretchThreads,
                   "then run the largest NPC count with this many NPC threads (0 = skip)")
        ->capture_default_str();
    app.add_option("--runs", o.runs,
                   "runs of the whole sweep, each scenario in a fresh world; every figure is the median of its runs")
        ->capture_default_str();
    app.add_option("--heroes", o.heroes, "heroes in the arena (1..4; co-op sensing and the multi-source hero field)")
        ->capture_default_str()
        ->check(CLI::Range(1, 4));
    app.add_flag("--json", o.json, "print one JSON object instead of the table");
    app.add_flag("--quick", o.quick, "small scenarios and few ticks, for a smoke test (a few seconds)");
    addPhysicsOptions(app, o.physics);
    // The same parse (help, one-line usage errors) as the deixis subcommands: users run `./deixis bench`.
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench frame")) return *rc;
    if (o.quick) {
        auto unless = [&](const char* name, auto& field, auto value) {
            if (app.count(name) == 0) field = value;
        };
        unless("--ticks", o.ticks, 20);
        unless("--warmup", o.warmup, 5);
        unless("--npcs", o.npcSweep, std::vector<int>{100, 500});
        unless("--object-sweep", o.objectSweep, std::vector<int>{1000, 4000});
        unless("--sweep-npcs", o.fixedNpcs, 200);
        unless("--runs", o.runs, 1);
        quickPhysics(app, o.physics);
    }
    o.physics.seed = o.seed;
    o.physics.senseInterval = o.senseInterval;
    if (const std::optional<std::string> bad = physicsOptionsProblem(o.physics)) {
        std::fprintf(stderr, "deixis bench frame: %s\n", bad->c_str());
        return kBenchUsage;
    }
    if (o.ticks < 1 || o.warmup < 0 || o.senseInterval < 1 || o.senseInterval > 64) {
        std::fprintf(stderr, "deixis bench frame: --ticks must be >= 1, --warmup >= 0, --sense-interval 1..64\n");
        return kBenchUsage;
    }
    if (o.threads < 1 || o.threads > 16 || o.stretchThreads < 0 || o.stretchThreads > 16 || o.runs < 1) {
        std::fprintf(stderr, "deixis bench frame: --threads must be 1..16, --stretch-threads 0..16, --runs >= 1\n");
        return kBenchUsage;
    }
    for (int n : o.npcSweep)
        if (n < 1) {
            std::fprintf(stderr, "deixis bench frame: --npcs values must be >= 1\n");
            return kBenchUsage;
        }
    return std::nullopt;
}

struct Job {
    int npcs, objects, threads;
};

// The NPC sweep, the object sweep (without repeating a point), and the stretch row.
std::vector<Job> planJobs(const FrameOptions& o) {
    std::vector<Job> jobs;
    for (int n : o.npcSweep) jobs.push_back({n, o.fixedObjects, o.threads});
    for (int m : o.objectSweep)
        if (std::none_of(jobs.begin(), jobs.end(), [&](const Job& j) { return j.npcs == o.fixedNpcs && j.objects == m; }))
            jobs.push_back({o.fixedNpcs, std::max(0, m), o.threads});
    const int largest = o.npcSweep.empty() ? 0 : *std::max_element(o.npcSweep.begin(), o.npcSweep.end());
    if (o.stretchThreads > 0 && o.stretchThreads != o.threads && largest > 0)
        jobs.push_back({largest, o.fixedObjects, o.stretchThreads});
    return jobs;
}

// runs[r][j]: run r of job j. The whole sweep repeats, rather than each scenario several times in a
// row, so that a spell of load on the shared machine falls on every scenario of one run alike, and
// the growth targets compare scenarios measured side by side.
std::vector<std::vector<Result>> runSweeps(const FrameOptions& o, const std::vector<Job>& jobs) {
    std::vector<std::vector<Result>> runs(static_cast<std::size_t>(o.runs));
    for (int r = 0; r < o.runs; ++r)
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            std::fprintf(stderr, "\rframe: run %d/%d, scenario %zu/%zu: %d NPCs, %d objects, %d thread(s), %d ticks...   ",
                         r + 1, o.runs, i + 1, jobs.size(), jobs[i].npcs, jobs[i].objects, jobs[i].threads,
                         o.warmup + o.ticks);
            std::fflush(stderr);
            runs[static_cast<std::size_t>(r)].push_back(runScenario(o, jobs[i].npcs, jobs[i].objects, jobs[i].threads));
        }
    std::fprintf(stderr, "\rframe: %d run(s) of %zu scenarios done.%40s\n", o.runs, jobs.size(), "");
    return runs;
}

std::string jsonList(const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + fmt(v[i], "%.6f");
    return out + "]";
}

void printJson(const FrameOptions& o, const std::vector<Result>& results, const std::vector<PhysicsRow>& physics,
               const std::vector<Target>& targets) {
    std::string out = "{\"scenarios\":[";
    for (std::size_t i = 0; i < results.size(); ++i) {
        const Result& r = results[i];
        out += (i ? "," : "") + std::string("{\"npcs\":") + std::to_string(r.npcs) +
               ",\"world_objects\":" + std::to_string(r.worldObjects) + ",\"ms_per_tick\":{\"sense\":" +
               fmt(r.ms[kSense], "%.6f") + ",\"think\":" + fmt(r.ms[kThink], "%.6f") + ",\"act\":" +
               fmt(r.ms[kAct], "%.6f") + ",\"physics\":" + fmt(r.ms[kPhysics], "%.6f") + ",\"mechanics\":" +
               fmt(r.ms[kMechanics], "%.6f") + ",\"total\":" + fmt(r.total, "%.6f") + "},\"wall_ms_per_tick\":" +
               fmt(r.wallTotal, "%.6f") + ",\"threads\":" + std::to_string(r.threads) + ",\"clock\":\"" +
               (r.threads > 1 ? "wall" : "thread_cpu") + "\",\"ai_us_per_npc\":" +
               fmt(r.aiUsPerNpc, "%.6f") + ",\"npcs_alive_at_end\":" + std::to_string(r.liveNpcsEnd) +
               ",\"runs\":{\"total\":" + jsonList(r.runTotals) + ",\"ai_us_per_npc\":" + jsonList(r.runAiUsPerNpc) + "}}";
    }
    out += "],\"physics\":" + physicsJson(physics) + ",\"targets\":{";
    for (std::size_t i = 0; i < targets.size(); ++i)
        out += (i ? ",\"" : "\"") + targets[i].name + "\":{\"value\":" + fmt(targets[i].value, "%.6f") +
               ",\"bar\":" + fmt(targets[i].bar, "%.3f") + ",\"met\":" + (targets[i].met ? "true" : "false") +
               ",\"runs\":" + jsonList(targets[i].runs) + "}";
    out += "},\"ticks\":" + std::to_string(o.ticks) + ",\"warmup\":" + std::to_string(o.warmup) +
           ",\"sense_interval\":" + std::to_string(o.senseInterval) + ",\"runs\":" + std::to_string(o.runs) + "}";
    std::printf("%s\n", out.c_str());
}

void printTable(const FrameOptions& o, const std::vector<Result>& results, const std::vector<Target>& targets) {
    std::printf("deixis frame benchmark: %d timed ticks after %d warm-up, full sense every %d ticks, median of %d run(s)\n",
                o.ticks, o.warmup, o.senseInterval, o.runs);
    std::printf("%7s %3s %8s %6s | %7s %7s %7s %8s %7s %8s | %9s %8s %s\n", "npcs", "thr", "objects", "side", "sense",
                "think", "act", "physics", "mech", "total", "AI us/npc", "wall", "");
    for (const Result& r : results) {
        std::printf("%7d %3d %8d %6d | %7.3f %7.3f %7.3f %8.3f %7.3f %8.3f | %9.3f %8.3f %s\n", r.npcs, r.threads,
                    r.worldObjects, r.arenaSide, r.ms[kSense], r.ms[kThink], r.ms[kAct], r.ms[kPhysics], r.ms[kMechanics],
                    r.total, r.aiUsPerNpc, r.wallTotal, r.total <= 16.6 ? "" : "(over 16.6 ms)");
    }
    std::printf("(ms per tick: the mean over the timed ticks, then the median over the runs; thread CPU time with 1\n"
                " thread, wall clock with several ('thr'); 'wall' = wall-clock ms per tick; 'side' = arena side in\n"
                " cells; AI = sense + think + act per live NPC; total includes input and hash; mech = game mechanics;\n"
                " a target is the median of its value in each run, each run's value in parentheses)\n");
    for (const Target& t : targets) {
        std::string runs;
        if (t.runs.size() > 1) {
            runs = "  (runs:";
            for (double v : t.runs) runs += " " + fmt(v);
            runs += ")";
        }
        std::printf("target: %-62s %9.3f  bar %6.3f  %s%s\n", t.text.c_str(), t.value, t.bar, t.met ? "met" : "MISSED",
                    runs.c_str());
    }
}

}  // namespace

int runFrameBench(int argc, char** argv) {
    FrameOptions o;
    if (const std::optional<int> rc = parseFrameOptions(argc, argv, o)) return *rc;
    const std::vector<std::vector<Result>> runs = runSweeps(o, planJobs(o));
    const std::vector<std::vector<PhysicsRow>> physicsRuns = runPhysicsSweeps(o.physics, o.runs);
    const std::vector<Result> results = medianResults(runs);
    const std::vector<PhysicsRow> physics = medianPhysicsRows(physicsRuns);
    const std::vector<Target> targets = medianTargets(o, runs, physicsRuns);
    writePhysicsPlot(o.physics, physics, o.outDir);
    if (o.json) {
        printJson(o, results, physics, targets);
        return kBenchOk;
    }
    printPhysicsTable(o.physics, physics);
    printTable(o, results, targets);
    writeCsvAndPlot(o, results);
    return kBenchOk;
}

}  // namespace deixis::bench
