// `deixis sweep`: many seeded headless playthroughs per level, then a summary table, a heat map, a plot.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "run_load.hpp"
#include "sweep/sweep_pictures.hpp"
#include "sweep/sweep_run.hpp"
#include "sweep/sweep_summary.hpp"
#include "files/files.hpp"

namespace deixis::app {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json planJson(const SweepPlan& p) {
    nlohmann::ordered_json j;
    j["levels"] = p.levels;
    j["runs"] = p.runs;
    j["seed"] = p.seed;
    j["ticks"] = p.ticks;
    j["shard"] = p.shard;
    j["shards"] = p.shards;
    return j;
}

bool write(const fs::path& path, const std::string& text) {
    std::string error;
    if (game::writeFile(path.string(), text, &error)) return true;
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
}

/// Writes runs.jsonl, summary.json/.csv, the pictures of every level, and prints the table.
int writeResults(const fs::path& out, const SweepPlan& plan, const std::vector<nlohmann::ordered_json>& runs,
                 const std::vector<std::unique_ptr<game::RunFiles>>& levels) {
    std::string lines;
    for (const nlohmann::ordered_json& r : runs) lines += r.dump() + "\n";
    const nlohmann::ordered_json summary = summarize(plan.levels, runs);
    if (!write(out / "sweep.json", planJson(plan).dump(2) + "\n") || !write(out / "runs.jsonl", lines) ||
        !write(out / "summary.json", summary.dump(2) + "\n") || !write(out / "summary.csv", summaryCsv(summary)))
        return kExitUsage;
    bool pictures = true;
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
        std::vector<const nlohmann::ordered_json*> mine;
        for (const nlohmann::ordered_json& r : runs)
            if (r["level"] == plan.levels[l]) mine.push_back(&r);
        const std::string stem = fs::path(plan.levels[l]).stem().string();
        pictures = writeDamageMap((out / (stem + "-damage.png")).string(), levels[l]->level, mine) && pictures;
        pictures = writeOutcomePlot((out / (stem + "-outcomes.png")).string(), stem, mine) && pictures;
    }
    std::printf("%s", summaryTable(summary).c_str());
    std::printf("wrote %s/{runs.jsonl,summary.json,summary.csv} and %zu pictures\n", out.string().c_str(),
                pictures ? 2 * plan.levels.size() : 0);
    return pictures ? kExitOk : kExitUsage;
}

/// Every level of the plan with its brains, compiled once and shared by all its runs.
std::vector<std::unique_ptr<game::RunFiles>> loadLevels(const std::vector<std::string>& paths, int* rc) {
    std::vector<std::unique_ptr<game::RunFiles>> levels;
    for (const std::string& p : paths) {
        std::unique_ptr<game::RunFiles> files = loadRun(p, {}, false, rc);
        if (!files) return {};
        levels.push_back(std::move(files));
    }
    return levels;
}

std::optional<std::pair<int, int>> parseShard(const std::string& text) {
    int i = 0, n = 0;
    char slash = 0, rest = 0;
    std::istringstream in(text);
    if (!(in >> i >> slash >> n) || slash != '/' || (in >> rest) || n < 1 || i < 0 || i >= n) return std::nullopt;
    return std::make_pair(i, n);
}

int runSweepCommand(int argc, char** argv) {
    CLI::App cli{"Plays each LEVEL --runs times headless with the autopilot, each run with its own seed (the world's\n"
                 "and the autopilot's style), and writes DIR/runs.jsonl (one line per run, in level and run order),\n"
                 "DIR/summary.json and .csv (win rate with a 95% Wilson interval, time to finish, deaths and damage\n"
                 "by monster kind), a damage heat map and an outcome plot per level.\n"
                 "  deixis sweep merge DIR... --out DIR   combines the shards of one sweep.",
                 "deixis sweep"};
    SweepPlan plan;
    std::string out, shard;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    cli.add_option("levels", plan.levels, "level files")->required();
    cli.add_option("--runs", plan.runs, "runs per level")->required()->check(CLI::Range(1, 1000000));
    cli.add_option("--jobs", jobs, "worker threads (default: all cores)")->check(CLI::Range(1, 256));
    cli.add_option("--ticks", plan.ticks, "ticks per run at most (default: until the run is decided)")
        ->check(CLI::Range(1u, 100'000'000u));
    cli.add_option("--seed", plan.seed, "sweep seed S: run i plays the seed derived from S and i (default 1)");
    cli.add_option("--shard", shard, "I/N: play every N-th run starting at run I (merge the shards after)");
    cli.add_option("--out", out, "output directory")->required();
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "sweep")) return *rc;
    if (!shard.empty()) {
        const auto s = parseShard(shard);
        if (!s) {
            std::fprintf(stderr, "deixis sweep: --shard expects I/N with 0 <= I < N, not '%s'\n", shard.c_str());
            return kExitUsage;
        }
        std::tie(plan.shard, plan.shards) = *s;
    }
    int rc = kExitOk;
    const std::vector<std::unique_ptr<game::RunFiles>> levels = loadLevels(plan.levels, &rc);
    if (levels.empty()) return rc;
    const std::vector<RunRecord> records = playSweep(plan, levels, jobs);
    std::vector<nlohmann::ordered_json> runs;
    for (const RunRecord& r : records) runs.push_back(r.line);
    return writeResults(out, plan, runs, levels);
}

/// Reads one shard directory: its plan and its run lines.
bool readShard(const fs::path& dir, SweepPlan& plan, std::vector<nlohmann::ordered_json>& runs) {
    const std::optional<std::string> planText = game::readFile((dir / "sweep.json").string());
    const std::optional<std::string> lines = game::readFile((dir / "runs.jsonl").string());
    if (!planText || !lines) {
        std::fprintf(stderr, "%s: error: not a sweep directory (sweep.json and runs.jsonl expected)\n", dir.string().c_str());
        return false;
    }
    try {
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(*planText);
        plan.levels = j["levels"].get<std::vector<std::string>>();
        plan.runs = j["runs"];
        plan.seed = j["seed"];
        plan.ticks = j["ticks"];
        plan.shard = j["shard"];
        plan.shards = j["shards"];
        std::istringstream in(*lines);
        for (std::string line; std::getline(in, line);)
            if (!line.empty()) runs.push_back(nlohmann::ordered_json::parse(line));
    } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "%s: error: unreadable sweep results: %s\n", dir.string().c_str(), e.what());
        return false;
    }
    return true;
}

int runMerge(int argc, char** argv) {
    CLI::App cli{"Combines the shard directories of one sweep into DIR, as if it had run unsharded.", "deixis sweep merge"};
    std::vector<std::string> dirs;
    std::string out;
    cli.add_option("dirs", dirs, "shard directories")->required();
    cli.add_option("--out", out, "output directory")->required();
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "sweep merge")) return *rc;
    SweepPlan plan;
    std::vector<nlohmann::ordered_json> runs;
    std::vector<int> seen;
    for (const std::string& d : dirs) {
        SweepPlan p;
        if (!readShard(d, p, runs)) return kExitUsage;
        if (!seen.empty() && (p.levels != plan.levels || p.runs != plan.runs || p.seed != plan.seed ||
                              p.ticks != plan.ticks || p.shards != plan.shards)) {
            std::fprintf(stderr, "%s: error: a shard of another sweep (levels, runs, seed, ticks or shard count differ)\n", d.c_str());
            return kExitCheckFailed;
        }
        plan = p;
        seen.push_back(p.shard);
    }
    std::sort(seen.begin(), seen.end());
    for (int i = 0; i < plan.shards; ++i)
        if (i >= static_cast<int>(seen.size()) || seen[static_cast<std::size_t>(i)] != i) {
            std::fprintf(stderr, "deixis sweep merge: error: shard %d/%d is missing or given twice\n", i, plan.shards);
            return kExitCheckFailed;
        }
    const auto levelIndex = [&](const nlohmann::ordered_json& r) {
        return std::find(plan.levels.begin(), plan.levels.end(), r["level"].get<std::string>()) - plan.levels.begin();
    };
    std::stable_sort(runs.begin(), runs.end(), [&](const auto& a, const auto& b) {
        const auto la = levelIndex(a), lb = levelIndex(b);
        return la != lb ? la < lb : a["run"].template get<int>() < b["run"].template get<int>();
    });
    plan.shard = 0;
    plan.shards = 1;
    int rc = kExitOk;
    const std::vector<std::unique_ptr<game::RunFiles>> levels = loadLevels(plan.levels, &rc);
    if (levels.empty()) return rc;
    return writeResults(out, plan, runs, levels);
}

int runSweep(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "merge") return runMerge(argc - 1, argv + 1);
    return runSweepCommand(argc, argv);
}

const CommandRegistration kRegistration{{"sweep", "balance a level: many seeded autopilot runs, a summary, pictures", runSweep}};

}  // namespace
}  // namespace deixis::app
