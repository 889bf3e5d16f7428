// `bench frame`'s physics section: arena and big_horde rows with level of detail and a cheaper step, each beside its baseline.
#include "frame_physics.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "files/gnuplot.hpp"
#include "input/autopilot.hpp"
#include "scenarios/arena.hpp"
#include "scenarios/big_map.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "timer.hpp"

namespace deixis::bench {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

namespace {

constexpr int kPhysics = static_cast<int>(game::TickPhase::Physics);

double wallNs() {
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Phase ends on this thread's CPU clock with one thread (the machine is shared), on the wall with
// more (the main thread's CPU clock misses the workers' share): as the NPC sweep times them.
struct PhaseMarks final : game::TickObserver {
    explicit PhaseMarks(int npcThreads) : threads(npcThreads) {}
    int threads;
    double mark[game::kTickPhaseCount + 1] = {};
    double now() const { return threads > 1 ? wallNs() : Stopwatch::threadCpuNs(); }
    void phaseDone(game::TickPhase phase) override { mark[static_cast<int>(phase) + 1] = now(); }
};

struct Job {
    std::string scenario, config;
    int npcs, threads;
};

/// The scenario's level in a configuration: the arena (1,000 world objects, the hero in the middle,
/// every monster after it) or big_horde (a 400 x 300 map of rooms, monsters spread over it,
/// generators), with the lod configuration's level keys set or today's defaults.
game::Level scenarioLevel(const PhysicsBenchOptions& o, const Job& job) {
    game::Level level;
    if (job.scenario == "arena") {
        game::ArenaSpec spec;
        spec.npcs = job.npcs;
        spec.seed = o.seed;
        level = game::buildArena(spec);
    } else {
        game::BigMapSpec spec;
        spec.monsters = job.npcs;
        spec.seed = o.seed;
        level = game::buildBigMap(spec);
    }
    if (job.config == "lod") {
        level.params.lodRadius = o.lodRadius;
        level.params.velocityIterations = o.velocityIterations;
        level.params.positionIterations = o.positionIterations;
    }
    return level;
}

/// Runs one row: warm-up ticks, then timed ticks. big_horde's hero is on the autopilot, whose call
/// (an input source, outside the tick) is not timed.
PhysicsRow runRow(const PhysicsBenchOptions& o, const Job& job) {
    PhysicsRow r;
    r.scenario = job.scenario;
    r.config = job.config;
    r.npcs = job.npcs;
    r.threads = job.threads;
    const game::Level level = scenarioLevel(o, job);
    const game::RunFilesLoad load = game::loadLevelBrains(level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return r;
    game::NpcOptions no;
    no.senseInterval = o.senseInterval;
    no.threads = job.threads;
    game::Simulation sim(level, load.files->brains, no);
    const bool pilot = job.scenario == "big_horde";
    game::AutopilotState autopilot;
    PhaseMarks clock(job.threads);
    double sum[game::kTickPhaseCount] = {}, wall = 0, lod = 0, bodies = 0;
    for (int t = 0; t < o.warmup + o.ticks; ++t) {
        const game::TickInput input = pilot ? game::autopilot(sim.world(), autopilot) : game::TickInput{};
        const double w0 = wallNs();
        clock.mark[0] = clock.now();
        sim.tick(input, &clock);
        const double w1 = wallNs();
        if (t < o.warmup) continue;
        wall += w1 - w0;
        for (int p = 0; p < game::kTickPhaseCount; ++p) sum[p] += clock.mark[p + 1] - clock.mark[p];
        const game::World& world = sim.world();
        std::size_t far = 0;
        for (const game::EntityId id : world.monsters()) far += (world.entity(id).flags & game::kFlagLod) ? 1 : 0;
        lod += world.monsters().empty() ? 0.0 : static_cast<double>(far) / static_cast<double>(world.monsters().size());
        bodies += world.box2dBodyCount();
    }
    for (int p = 0; p < game::kTickPhaseCount; ++p) {
        r.ms[p] = sum[p] / o.ticks / 1e6;
        r.total += r.ms[p];
    }
    r.wall = wall / o.ticks / 1e6;
    r.physicsShare = r.total > 0 ? r.ms[kPhysics] / r.total : 0;
    r.lodShare = lod / o.ticks;
    r.bodies = bodies / o.ticks;
    r.monstersEnd = static_cast<int>(sim.world().monsters().size());
    return r;
}

std::vector<Job> planJobs(const PhysicsBenchOptions& o) {
    std::vector<Job> jobs;
    const std::vector<int> npcs = o.plot.empty() ? o.npcs : std::vector<int>{1000, 2000, 5000, 10000, 20000};
    for (const int n : npcs)
        for (const int t : o.threads)
            for (const std::string& config : o.configs) jobs.push_back({"arena", config, n, t});
    if (o.hordeMonsters > 0)
        for (const int t : o.threads)
            for (const std::string& config : o.configs) jobs.push_back({"big_horde", config, o.hordeMonsters, t});
    return jobs;
}

std::string fmt(double v, const char* f = "%.6f") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

const PhysicsRow* findRow(const std::vector<PhysicsRow>& rows, const std::string& scenario, const std::string& config,
                          int npcs, int threads) {
    for (const PhysicsRow& r : rows)
        if (r.scenario == scenario && r.config == config && r.npcs == npcs && r.threads == threads) return &r;
    return nullptr;
}

std::string countName(int n) { return n % 1000 == 0 ? std::to_string(n / 1000) + "k" : std::to_string(n); }

}  // namespace

void addPhysicsOptions(CLI::App& app, PhysicsBenchOptions& o) {
    app.add_option("--physics-npcs", o.npcs, "arena NPC counts of the physics rows (lod and baseline)")->capture_default_str();
    app.add_option("--physics-threads", o.threads, "NPC threads of the physics rows")->capture_default_str();
    app.add_option("--physics-configs", o.configs, "configurations of the physics rows (lod, baseline; targets need both)")
        ->check(CLI::IsMember({"lod", "baseline"}))
        ->capture_default_str();
    app.add_option("--physics-ticks", o.ticks, "timed ticks per physics row")->capture_default_str();
    app.add_option("--physics-warmup", o.warmup, "untimed ticks first, per physics row")->capture_default_str();
    app.add_option("--horde", o.hordeMonsters, "big_horde: monsters over a 400 x 300 map (0 = skip the scenario)")
        ->capture_default_str();
    app.add_option("--lod-radius", o.lodRadius, "lod rows: the level key lod_radius, m")->capture_default_str();
    app.add_option("--lod-velocity-iterations", o.velocityIterations, "lod rows: Box2D velocity iterations")
        ->capture_default_str();
    app.add_option("--lod-position-iterations", o.positionIterations, "lod rows: Box2D position iterations")
        ->capture_default_str();
    app.add_flag("--no-physics", [&o](std::int64_t) { o.enabled = false; }, "skip the physics rows");
    app.add_option("--plot", o.plot,
                   "PNG: the arena rows at 1k..20k NPCs on 1 and 2 threads, tick ms beside the physics share");
}

void quickPhysics(const CLI::App& app, PhysicsBenchOptions& o) {
    auto unless = [&](const char* name, auto& field, auto value) {
        if (app.count(name) == 0) field = value;
    };
    unless("--physics-npcs", o.npcs, std::vector<int>{300});
    unless("--physics-ticks", o.ticks, 10);
    unless("--physics-warmup", o.warmup, 5);
    unless("--horde", o.hordeMonsters, 300);
}

std::optional<std::string> physicsOptionsProblem(const PhysicsBenchOptions& o) {
    if (o.ticks < 1 || o.warmup < 0) return "--physics-ticks must be >= 1, --physics-warmup >= 0";
    for (const int n : o.npcs)
        if (n < 1) return "--physics-npcs values must be >= 1";
    for (const int t : o.threads)
        if (t < 1 || t > 16) return "--physics-threads values must be 1..16";
    if (o.hordeMonsters < 0 || o.hordeMonsters > 100000) return "--horde must be 0..100000";
    if (!(o.lodRadius >= 0.0f && o.lodRadius <= 10000.0f)) return "--lod-radius must be 0..10000";
    if (o.velocityIterations < 1 || o.velocityIterations > 20 || o.positionIterations < 1 || o.positionIterations > 20)
        return "--lod-velocity-iterations and --lod-position-iterations must be 1..20";
    return std::nullopt;
}

std::vector<std::vector<PhysicsRow>> runPhysicsSweeps(const PhysicsBenchOptions& o, int runs) {
    std::vector<std::vector<PhysicsRow>> out(static_cast<std::size_t>(runs));
    if (!o.enabled) return out;
    const std::vector<Job> jobs = planJobs(o);
    for (int r = 0; r < runs; ++r)
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            std::fprintf(stderr, "\rframe physics: run %d/%d, row %zu/%zu: %s %s, %d NPCs, %d thread(s)...          ", r + 1,
                         runs, i + 1, jobs.size(), jobs[i].scenario.c_str(), jobs[i].config.c_str(), jobs[i].npcs,
                         jobs[i].threads);
            std::fflush(stderr);
            out[static_cast<std::size_t>(r)].push_back(runRow(o, jobs[i]));
        }
    std::fprintf(stderr, "\rframe physics: %d run(s) of %zu rows done.%50s\n", runs, jobs.size(), "");
    return out;
}

std::vector<PhysicsRow> medianPhysicsRows(const std::vector<std::vector<PhysicsRow>>& runs) {
    std::vector<PhysicsRow> out;
    if (runs.empty()) return out;
    for (std::size_t j = 0; j < runs.front().size(); ++j) {
        PhysicsRow m = runs.front()[j];
        auto med = [&](auto field) {
            std::vector<double> v;
            for (const std::vector<PhysicsRow>& run : runs) v.push_back(field(run[j]));
            return median(v);
        };
        for (int p = 0; p < game::kTickPhaseCount; ++p) m.ms[p] = med([p](const PhysicsRow& r) { return r.ms[p]; });
        m.total = med([](const PhysicsRow& r) { return r.total; });
        m.wall = med([](const PhysicsRow& r) { return r.wall; });
        m.physicsShare = med([](const PhysicsRow& r) { return r.physicsShare; });
        m.lodShare = med([](const PhysicsRow& r) { return r.lodShare; });
        m.bodies = med([](const PhysicsRow& r) { return r.bodies; });
        m.runTotals.clear();
        for (const std::vector<PhysicsRow>& run : runs) m.runTotals.push_back(run[j].threads > 1 ? run[j].wall : run[j].total);
        out.push_back(std::move(m));
    }
    return out;
}

std::vector<FrameTarget> physicsTargets(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& run) {
    std::vector<FrameTarget> out;
    auto add = [&](std::string name, std::string text, double value, double bar) {
        out.push_back({std::move(name), std::move(text), value, bar, value <= bar, {}});
    };
    for (const int n : {10000, 20000})
        if (const PhysicsRow* r = findRow(run, "arena", "lod", n, 1))
            add("physics_share_arena_" + countName(n), "arena " + countName(n) + " NPCs: physics share of the tick (lod)",
                r->physicsShare, 0.5);
    const PhysicsRow* lod20 = findRow(run, "arena", "lod", 20000, 1);
    const PhysicsRow* base20 = findRow(run, "arena", "baseline", 20000, 1);
    if (lod20 && base20 && base20->total > 0)
        add("tick_vs_baseline_arena_20k", "arena 20k NPCs: tick, lod / baseline", lod20->total / base20->total, 0.6);
    const PhysicsRow* lod5 = findRow(run, "arena", "lod", 5000, 1);
    if (lod20 && lod5 && lod5->total > 0)
        add("per_npc_growth_arena_5k_to_20k", "arena: tick per NPC at 20k / at 5k (lod)",
            (lod20->total / 20000.0) / (lod5->total / 5000.0), 1.1);
    const PhysicsRow* horde = findRow(run, "big_horde", "lod", o.hordeMonsters, 1);
    const PhysicsRow* hordeBase = findRow(run, "big_horde", "baseline", o.hordeMonsters, 1);
    if (horde && hordeBase && hordeBase->total > 0)
        add("tick_vs_baseline_big_horde", "big_horde: tick, lod / baseline", horde->total / hordeBase->total, 0.3);
    const PhysicsRow* two = findRow(run, "arena", "lod", 20000, 2);
    if (lod20 && two && lod20->wall > 0)
        add("two_threads_vs_one_arena_20k", "arena 20k NPCs: wall per tick, 2 threads / 1 (lod)", two->wall / lod20->wall, 0.65);
    return out;
}

std::string physicsJson(const std::vector<PhysicsRow>& rows) {
    std::string out = "[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const PhysicsRow& r = rows[i];
        out += (i ? "," : "") + std::string("{\"scenario\":\"") + r.scenario + "\",\"config\":\"" + r.config +
               "\",\"npcs\":" + std::to_string(r.npcs) + ",\"threads\":" + std::to_string(r.threads) + ",\"ms_per_tick\":{";
        for (int p = 0; p < game::kTickPhaseCount; ++p)
            out += (p ? ",\"" : "\"") + std::string(game::tickPhaseName(static_cast<game::TickPhase>(p))) + "\":" + fmt(r.ms[p]);
        out += ",\"total\":" + fmt(r.total) + "},\"wall_ms_per_tick\":" + fmt(r.wall) + ",\"clock\":\"" +
               (r.threads > 1 ? "wall" : "thread_cpu") + "\",\"physics_share\":" + fmt(r.physicsShare) +
               ",\"lod_share\":" + fmt(r.lodShare) + ",\"box2d_bodies\":" + fmt(r.bodies, "%.1f") +
               ",\"npcs_alive_at_end\":" + std::to_string(r.monstersEnd) + ",\"runs\":{\"total\":[";
        for (std::size_t k = 0; k < r.runTotals.size(); ++k) out += (k ? "," : "") + fmt(r.runTotals[k]);
        out += "]}}";
    }
    return out + "]";
}

void printPhysicsTable(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& rows) {
    if (rows.empty()) return;
    std::printf("physics: %d timed ticks after %d warm-up; lod = lod_radius %g m, %d/%d iterations; baseline = 8/3, no lod\n",
                o.ticks, o.warmup, static_cast<double>(o.lodRadius), o.velocityIterations, o.positionIterations);
    std::printf("%-10s %-8s %6s %3s | %7s %7s %7s %8s %7s %8s | %6s %6s %8s %8s\n", "scenario", "config", "npcs", "thr",
                "sense", "think", "act", "physics", "mech", "total", "phys%", "lod%", "bodies", "wall");
    for (const PhysicsRow& r : rows)
        std::printf("%-10s %-8s %6d %3d | %7.3f %7.3f %7.3f %8.3f %7.3f %8.3f | %6.1f %6.1f %8.0f %8.3f\n", r.scenario.c_str(),
                    r.config.c_str(), r.npcs, r.threads, r.ms[1], r.ms[2], r.ms[3], r.ms[kPhysics], r.ms[5], r.total,
                    100.0 * r.physicsShare, 100.0 * r.lodShare, r.bodies, r.wall);
}

void writePhysicsPlot(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& rows, const std::string& dataDir) {
    if (o.plot.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(dataDir, ec);
    const std::string dat = dataDir + "/frame_physics.dat";
    {
        // One line per NPC count: tick ms and physics share of lod and baseline, on 1 and 2 threads
        // (the tick figure of a 2-thread row is its wall time).
        std::ofstream out(dat);
        out << "# npcs lod1 lod2 base1 base2 lod1_share base1_share\n";
        for (const int n : {1000, 2000, 5000, 10000, 20000}) {
            auto tick = [&](const char* config, int t) {
                const PhysicsRow* r = findRow(rows, "arena", config, n, t);
                return !r ? std::string("NaN") : fmt(t > 1 ? r->wall : r->total, "%.4f");
            };
            auto share = [&](const char* config) {
                const PhysicsRow* r = findRow(rows, "arena", config, n, 1);
                return !r ? std::string("NaN") : fmt(100.0 * r->physicsShare, "%.2f");
            };
            out << n << ' ' << tick("lod", 1) << ' ' << tick("lod", 2) << ' ' << tick("baseline", 1) << ' '
                << tick("baseline", 2) << ' ' << share("lod") << ' ' << share("baseline") << '\n';
        }
    }
    // The script goes to gnuplot's stdin, every path quoted for gnuplot: no shell sees a file name.
    const std::string d = game::gnuplotString(dat);
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1200,500 noenhanced\n"
       << "set output " << game::gnuplotString(o.plot) << "\n"
       << "set multiplot layout 1,2 title 'deixis bench frame: arena, lod_radius " << o.lodRadius << " m, "
       << o.velocityIterations << "/" << o.positionIterations << " iterations vs baseline 8/3'\n"
       << "set xlabel 'NPCs'\nset grid\nset key left top\nset xrange [0:21000]\n"
       << "set ylabel 'ms per tick'\nset title 'tick time'\n"
       << "plot " << d << " u 1:2 w lp lw 2 t 'lod, 1 thread', '' u 1:3 w lp lw 2 t 'lod, 2 threads (wall)', "
       << "'' u 1:4 w lp dt 2 t 'baseline, 1 thread', '' u 1:5 w lp dt 2 t 'baseline, 2 threads (wall)'\n"
       << "set ylabel 'physics, % of the tick'\nset title 'physics share (1 thread)'\nset yrange [0:100]\n"
       << "plot " << d << " u 1:6 w lp lw 2 t 'lod', '' u 1:7 w lp dt 2 t 'baseline', 50 w l dt 3 t 'target 50%'\n"
       << "unset multiplot\n";
    std::string error;
    // On stderr: with --json, stdout holds the JSON object alone.
    if (game::runGnuplot(gp.str(), o.plot, &error))
        std::fprintf(stderr, "wrote %s and %s\n", o.plot.c_str(), dat.c_str());
    else
        std::fprintf(stderr, "no plot %s: %s\n", o.plot.c_str(), error.c_str());
}

}  // namespace deixis::bench
