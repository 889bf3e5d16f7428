// `deixis-bench pilot`: what the autopilot costs on a large generated map, against the same run with the hero idle.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_parse.hpp"
#include "bench.hpp"
#include "input/autopilot.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "scenarios/big_map.hpp"
#include "timer.hpp"
#include "world/world.hpp"

namespace deixis::bench {

namespace {

using game::World;

constexpr double kTargetRatio = 1.25;  // the issue: the autopilot costs at most 25% more than standing still

struct PilotOptions {
    game::BigMapSpec map;
    int ticks = 1200;
    int warmup = 60;
    int reps = 3;                // runs per mode; per tick the fastest of them is kept (runs are identical)
    std::uint64_t pilotSeed = 0; // the autopilot's play style (0 = the default style)
    bool json = false;
    bool quick = false;
};

/// The benchmark's run: the level with its NPC brains, as `deixis play` builds it.
std::unique_ptr<game::Simulation> buildPilotWorld(const game::Level& level) {
    const game::RunFilesLoad load = game::loadLevelBrains(level);
    for (const auto& d : load.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    if (!load.files) return nullptr;
    return std::make_unique<game::Simulation>(level, load.files->brains);
}

/// What one run did, tick by tick (timed ticks only) and in total.
struct Run {
    std::vector<double> tickCpuNs;   // the whole tick including the autopilot's call, this thread's CPU
    std::vector<double> tickWallNs;
    std::vector<double> pilotCpuNs;  // the autopilot call alone
    game::RunStats stats;
    std::int32_t score = 0;
    int cellsVisited = 0;            // distinct cells the hero stood in: it went places
    int liveMonsters = 0;
    std::uint32_t localPlans = 0, widePlans = 0, mapPlans = 0;  // the autopilot's searches, by reach
    game::Outcome outcome = game::Outcome::Running;
};

bool runOnce(const PilotOptions& o, const game::Level& level, bool pilot, Run& run) {
    const std::unique_ptr<game::Simulation> sim = buildPilotWorld(level);
    if (!sim) return false;
    const World* world = &sim->world();
    game::AutopilotState state(o.pilotSeed);
    std::vector<std::uint8_t> visited(static_cast<std::size_t>(level.width * level.height), 0);
    for (int t = 0; t < o.warmup + o.ticks; ++t) {
        const Stopwatch sw;
        const game::TickInput input = pilot ? game::autopilot(*world, state) : game::TickInput{};
        const double pilotNs = sw.cpuNs();
        sim->tick(input);
        const game::CellPos c = World::cellOf(world->hero().position);
        if (world->grid().inside(c.x, c.y)) visited[static_cast<std::size_t>(world->grid().index(c.x, c.y))] = 1;
        if (t < o.warmup) continue;
        run.tickCpuNs.push_back(sw.cpuNs());
        run.tickWallNs.push_back(sw.wallNs());
        run.pilotCpuNs.push_back(pilotNs);
    }
    run.stats = sim->stats();
    run.score = world->hero().score;
    run.cellsVisited = static_cast<int>(std::count(visited.begin(), visited.end(), std::uint8_t{1}));
    run.liveMonsters = static_cast<int>(world->monsters().size());
    run.outcome = world->outcome();
    run.localPlans = state.localPlans;
    run.widePlans = state.widePlans;
    run.mapPlans = state.mapPlans;
    return true;
}

/// One mode's figures over its repetitions: per tick the fastest repetition (runs are deterministic,
/// so tick i is the same work in every repetition), summed and divided by the tick count.
struct Mode {
    explicit Mode(std::size_t ticks) : tick(ticks), pilotPart(ticks) {}
    ItemBest tick, pilotPart;
    Run last;
    void add(Run&& run) {
        for (std::size_t i = 0; i < run.tickCpuNs.size(); ++i) {
            tick.add(i, run.tickWallNs[i], run.tickCpuNs[i]);
            pilotPart.add(i, run.pilotCpuNs[i], run.pilotCpuNs[i]);
        }
        last = std::move(run);
    }
    double msPerTick() const { return tick.cpu() / static_cast<double>(tick.items.size()) / 1e6; }
    double wallMsPerTick() const { return tick.wall() / static_cast<double>(tick.items.size()) / 1e6; }
    double pilotMsPerTick() const { return pilotPart.cpu() / static_cast<double>(pilotPart.items.size()) / 1e6; }
    double pilotMaxMs() const {
        double m = 0;
        for (const Best& b : pilotPart.items) m = std::max(m, b.cpu / 1e6);
        return m;
    }
};

/// Idle and autopilot runs alternate, so a change in the machine's load hits both modes alike.
bool measure(const PilotOptions& o, const game::Level& level, Mode& idle, Mode& pilot) {
    for (int r = 0; r < o.reps; ++r)
        for (Mode* mode : {&idle, &pilot}) {
            const bool flying = mode == &pilot;
            std::fprintf(stderr, "\rpilot: run %d/%d, %s...   ", r + 1, o.reps, flying ? "autopilot" : "hero idle");
            std::fflush(stderr);
            Run run;
            if (!runOnce(o, level, flying, run)) return false;
            mode->add(std::move(run));
        }
    return true;
}

std::string fmt(double v, const char* f = "%.4f") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

void printJson(const PilotOptions& o, const game::Level& level, const Mode& idle, const Mode& pilot, double ratio) {
    const Run& p = pilot.last;
    std::printf("{\"map\":{\"width\":%d,\"height\":%d,\"monsters\":%d,\"generators\":%d},\"ticks\":%d,\"warmup\":%d,"
                "\"reps\":%d,\"pilot_seed\":%llu,\"clock\":\"thread_cpu\","
                "\"idle\":{\"ms_per_tick\":%s,\"wall_ms_per_tick\":%s},"
                "\"autopilot\":{\"ms_per_tick\":%s,\"wall_ms_per_tick\":%s,\"autopilot_ms_per_tick\":%s,"
                "\"autopilot_max_ms\":%s,\"local_plans\":%u,\"wide_plans\":%u,\"map_plans\":%u,\"score\":%d,\"treasure\":%d,\"kills\":%d,\"cells_visited\":%d,"
                "\"monsters_alive_at_end\":%d,\"outcome\":\"%s\"},"
                "\"targets\":{\"autopilot_cost_ratio\":{\"value\":%s,\"bar\":%.3f,\"met\":%s}}}\n",
                level.width, level.height, o.map.monsters, o.map.generators, o.ticks, o.warmup, o.reps,
                static_cast<unsigned long long>(o.pilotSeed), fmt(idle.msPerTick(), "%.6f").c_str(),
                fmt(idle.wallMsPerTick(), "%.6f").c_str(), fmt(pilot.msPerTick(), "%.6f").c_str(),
                fmt(pilot.wallMsPerTick(), "%.6f").c_str(), fmt(pilot.pilotMsPerTick(), "%.6f").c_str(),
                fmt(pilot.pilotMaxMs(), "%.6f").c_str(), p.localPlans, p.widePlans, p.mapPlans, p.score, p.stats.treasureCollected, p.stats.monstersKilled,
                p.cellsVisited, p.liveMonsters, game::outcomeName(p.outcome), fmt(ratio, "%.6f").c_str(), kTargetRatio,
                ratio <= kTargetRatio ? "true" : "false");
}

void printTable(const PilotOptions& o, const game::Level& level, const Mode& idle, const Mode& pilot, double ratio) {
    const Run& p = pilot.last;
    std::printf("deixis pilot benchmark: %s (%dx%d, %d generators), %d timed ticks after %d warm-up, "
                "fastest of %d run(s) per tick\n",
                level.name.c_str(), level.width, level.height, o.map.generators, o.ticks, o.warmup, o.reps);
    std::printf("%-16s %10s %10s %14s %14s\n", "", "ms/tick", "wall", "autopilot", "autopilot max");
    std::printf("%-16s %10.3f %10.3f\n", "hero idle", idle.msPerTick(), idle.wallMsPerTick());
    std::printf("%-16s %10.3f %10.3f %14.4f %14.3f\n", "hero autopilot", pilot.msPerTick(), pilot.wallMsPerTick(),
                pilot.pilotMsPerTick(), pilot.pilotMaxMs());
    std::printf("(ms per tick, mean: this thread's CPU time; 'wall' = wall clock; 'autopilot' = the autopilot call\n"
                " alone, mean and slowest tick; the whole tick includes it)\n");
    std::printf("autopilot (style seed %llu) played: score %d, treasure %d, kills %d, %d cells visited, %d monsters "
                "alive at the end, outcome %s\n",
                static_cast<unsigned long long>(o.pilotSeed), p.score, p.stats.treasureCollected,
                p.stats.monstersKilled, p.cellsVisited, p.liveMonsters, game::outcomeName(p.outcome));
    const int side = 2 * game::kAutopilotPlanRadius + 1, wide = 8 * game::kAutopilotPlanRadius + 1;
    std::printf("autopilot searches in %d ticks: %u over %dx%d cells around the hero, %u over %dx%d, %u over the whole map\n",
                o.warmup + o.ticks, p.localPlans, side, side, p.widePlans, wide, wide, p.mapPlans);
    std::printf("target: %-58s %9.3f  bar %6.3f  %s\n", "autopilot run / idle run, ms per tick (one core)", ratio,
                kTargetRatio, ratio <= kTargetRatio ? "met" : "MISSED");
}

}  // namespace

int runPilotBench(int argc, char** argv) {
    PilotOptions o;
    CLI::App app{"deixis-bench pilot: a large generated map played by the autopilot and again with the hero "
                 "standing still, same world and ticks; the ratio of ms per tick is what the autopilot costs",
                 "deixis-bench pilot"};
    app.add_option("--ticks", o.ticks, "timed ticks per run")->capture_default_str();
    app.add_option("--warmup", o.warmup, "untimed ticks first")->capture_default_str();
    app.add_option("--reps", o.reps, "runs per mode; per tick the fastest is kept")->capture_default_str();
    app.add_option("--width", o.map.width, "map width in cells")->capture_default_str();
    app.add_option("--height", o.map.height, "map height in cells")->capture_default_str();
    app.add_option("--monsters", o.map.monsters, "monsters on the map at the start")->capture_default_str();
    app.add_option("--seed", o.map.seed, "map seed")->capture_default_str();
    app.add_option("--pilot-seed", o.pilotSeed, "the autopilot's play style (0 = default)")->capture_default_str();
    app.add_flag("--json", o.json, "print one JSON object instead of the table");
    app.add_flag("--quick", o.quick, "a smaller map and few ticks, for a smoke test (a few seconds)");
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench pilot")) return *rc;
    if (o.quick) {
        auto unless = [&](const char* name, auto& field, auto value) {
            if (app.count(name) == 0) field = value;
        };
        unless("--ticks", o.ticks, 120);
        unless("--warmup", o.warmup, 10);
        unless("--reps", o.reps, 1);
        unless("--width", o.map.width, 120);
        unless("--height", o.map.height, 90);
        unless("--monsters", o.map.monsters, 60);
    }
    if (o.ticks < 1 || o.warmup < 0 || o.reps < 1 || o.map.width < 16 || o.map.height < 16 || o.map.monsters < 0) {
        std::fprintf(stderr, "deixis bench pilot: --ticks and --reps must be >= 1, --warmup and --monsters >= 0, "
                             "--width and --height >= 16\n");
        return kBenchUsage;
    }
    const game::Level level = game::buildBigMap(o.map);
    Mode idle(static_cast<std::size_t>(o.ticks)), pilot(static_cast<std::size_t>(o.ticks));
    if (!measure(o, level, idle, pilot)) return kBenchCheckFailed;
    std::fprintf(stderr, "\rpilot: done.%40s\n", "");
    const double ratio = idle.msPerTick() > 0 ? pilot.msPerTick() / idle.msPerTick() : 0;
    if (o.json)
        printJson(o, level, idle, pilot, ratio);
    else
        printTable(o, level, idle, pilot, ratio);
    return kBenchOk;
}

}  // namespace deixis::bench
