// `bench frame`'s physics section: the arena and big_horde scenarios with level of detail and a cheaper step, beside their baseline.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace deixis::bench {

/// One of the targets: a ratio or share measured in one run, its bar, each run's value.
struct FrameTarget {
    std::string name;     // JSON key
    std::string text;     // one line for the table
    double value = 0, bar = 0;
    bool met = false;
    std::vector<double> runs;  // the value in each run of the sweep, when there are several
};

double median(std::vector<double> v);

/// How the physics section runs. The `lod` configuration is the level keys lod_radius,
/// velocity_iterations and position_iterations set as below; `baseline` is today's step (8, 3), every
/// monster a dynamic body, no level of detail.
struct PhysicsBenchOptions {
    bool enabled = true;
    int ticks = 120;
    int warmup = 30;
    int senseInterval = 8;
    std::uint64_t seed = 1;
    std::vector<int> npcs{5000, 10000, 20000};  // arena sizes
    std::vector<int> threads{1, 2};
    std::vector<std::string> configs{"lod", "baseline"};  // --physics-configs: one alone, for profiling
    int hordeMonsters = 20000;                  // big_horde: monsters spread over a 400 x 300 map (0 = skip)
    float lodRadius = 20.0f;
    int velocityIterations = 8;                 // measured: 4/2 or 2/1 save under 10% of the step (README)
    int positionIterations = 3;
    std::string plot;                           // --plot OUT.png: the NPC sweep 1k..20k and its picture
};

/// The section's options on `bench frame`'s command line; --quick's smaller defaults (what the user
/// did not set); one line naming what is out of range.
void addPhysicsOptions(CLI::App& app, PhysicsBenchOptions& o);
void quickPhysics(const CLI::App& app, PhysicsBenchOptions& o);
std::optional<std::string> physicsOptionsProblem(const PhysicsBenchOptions& o);

/// One scenario in one configuration, the mean of its timed ticks.
struct PhysicsRow {
    std::string scenario;   // "arena" or "big_horde"
    std::string config;     // "lod" or "baseline"
    int npcs = 0, threads = 1;
    double ms[7] = {};      // per phase (game::TickPhase), thread CPU with 1 thread, wall with more
    double total = 0;       // sum of the phases
    double wall = 0;        // wall-clock ms per tick
    double physicsShare = 0;  // physics / total
    double lodShare = 0;    // mean share of the live monsters out of the Box2D step
    double bodies = 0;      // mean Box2D bodies during the timed ticks
    int monstersEnd = 0;
    std::vector<double> runTotals;  // every run's tick figure (total, or wall with several threads)
};

/// Every row of the section, `runs` times over (runs[r][j]: run r of row j); the rows of one run are
/// measured one after another, so a spell of load on the machine falls on a row and its baseline alike.
std::vector<std::vector<PhysicsRow>> runPhysicsSweeps(const PhysicsBenchOptions& o, int runs);
/// Each row's figures, the median over the runs.
std::vector<PhysicsRow> medianPhysicsRows(const std::vector<std::vector<PhysicsRow>>& runs);
/// The physics targets of one run (those it has the rows for).
std::vector<FrameTarget> physicsTargets(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& run);
/// The rows as a JSON array.
std::string physicsJson(const std::vector<PhysicsRow>& rows);
/// The rows as the table's second part.
void printPhysicsTable(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& rows);
/// The plot of --plot (tick ms against NPCs beside the physics share), through gnuplot's stdin.
void writePhysicsPlot(const PhysicsBenchOptions& o, const std::vector<PhysicsRow>& rows, const std::string& dataDir);

}  // namespace deixis::bench
