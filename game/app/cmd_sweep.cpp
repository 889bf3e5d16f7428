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
#include <tuple>

#include "cli/cli_parse.hpp"
#include "command.hpp"
#include "core/hex.hpp"
#include "run_load.hpp"
#include "sweep/sweep_pictures.hpp"
#include "sweep/sweep_run.hpp"
#include "sweep/sweep_summary.hpp"
#include "core/hash.hpp"
#include "files/files.hpp"
#include "sim/run_files.hpp"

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
    j["players"] = p.players;
    j["set"] = p.sets;
    j["level_files"] = p.levelFiles;
    j["level_hashes"] = p.levelHashes;
    j["brain_hashes"] = p.brainHashes;
    return j;
}

/// The content hash of a level's brains, together (in MonsterKind order).
std::string brainsHash(const game::RunFiles& files) {
    std::string all;
    for (const game::BrainSource& b : files.brainSources) all += game::hashHex(b.hash);
    return game::hashHex(game::hashBytes(all));
}

/// `file` relative to the directory `dir` (both made absolute, links followed), as the plan stores it.
std::string relativeTo(const std::string& file, const fs::path& dir) {
    std::error_code ec;
    const fs::path rel = fs::weakly_canonical(fs::absolute(file, ec), ec).lexically_relative(fs::weakly_canonical(fs::absolute(dir, ec), ec));
    return rel.empty() ? file : rel.generic_string();
}

/// The plan's per-level files and hashes, for the levels as read (null: not found, kept as planned).
void stampLevels(SweepPlan& plan, const fs::path& out, const std::vector<std::unique_ptr<game::RunFiles>>& levels) {
    plan.levelFiles.resize(plan.levels.size());
    plan.levelHashes.resize(plan.levels.size());
    plan.brainHashes.resize(plan.levels.size());
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
        if (!levels[l]) continue;
        plan.levelFiles[l] = relativeTo(levels[l]->levelFound, out);
        plan.levelHashes[l] = game::hashHex(game::hashBytes(levels[l]->levelBytes));
        plan.brainHashes[l] = brainsHash(*levels[l]);
    }
}

bool write(const fs::path& path, const std::string& text) {
    std::string error;
    if (game::writeFile(path.string(), text, &error)) return true;
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
}

/// Writes runs.jsonl, summary.json/.csv, the pictures of every level found (a null level: no pictures),
/// and prints the table and the pictures' names.
int writeResults(const fs::path& out, const SweepPlan& plan, const std::vector<nlohmann::ordered_json>& runs,
                 const std::vector<std::unique_ptr<game::RunFiles>>& levels, double scale) {
    std::string lines;
    for (const nlohmann::ordered_json& r : runs) lines += r.dump() + "\n";
    const std::vector<std::string> names = pictureNames(plan.levels);
    const nlohmann::ordered_json summary = summarize(plan.levels, runs, names);
    if (!write(out / "sweep.json", planJson(plan).dump(2) + "\n") || !write(out / "runs.jsonl", lines) ||
        !write(out / "summary.json", summary.dump(2) + "\n") || !write(out / "summary.csv", summaryCsv(summary)))
        return kExitUsage;
    bool pictures = true;
    std::vector<std::string> written;
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
        if (!levels[l]) {
            pictures = false;
            continue;
        }
        std::vector<const nlohmann::ordered_json*> mine;
        for (const nlohmann::ordered_json& r : runs)
            if (r["level"] == plan.levels[l]) mine.push_back(&r);
        const game::Level& level = levels[l]->level;
        const fs::path damage = out / (names[l] + "-damage.png"), outcomes = out / (names[l] + "-outcomes.png");
        DamageMapOptions options;
        options.file = plan.levels[l];
        options.scale = scale;
        if (writeDamageMap(damage.string(), level, mine, options)) written.push_back(damage.string());
        else pictures = false;
        if (writeOutcomePlot(outcomes.string(), plan.levels[l] + " (" + level.name + ")", mine, level.params.timeLimit))
            written.push_back(outcomes.string());
        else pictures = false;
    }
    std::printf("%s", summaryTable(summary).c_str());
    std::printf("\nwrote %s/{runs.jsonl,summary.json,summary.csv} and %zu picture%s%s\n", out.string().c_str(),
                written.size(), written.size() == 1 ? "" : "s", written.empty() ? "" : ":");
    for (const std::string& w : written) std::printf("  %s\n", w.c_str());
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

/// sweep --set KEY=VALUE, on every level (after the plan stamped the files' own hashes). false with a
/// printed line on a malformed pair, an unknown key or a bad value.
bool applySets(const SweepPlan& plan, std::vector<std::unique_ptr<game::RunFiles>>& levels) {
    for (const std::string& set : plan.sets) {
        const std::size_t eq = set.find('=');
        if (eq == std::string::npos || eq == 0) {
            std::fprintf(stderr, "deixis sweep: --set expects KEY=VALUE, not '%s'\n", set.c_str());
            return false;
        }
        for (std::size_t l = 0; l < levels.size(); ++l) {
            std::string why;
            levels[l] = withLevelKey(*levels[l], set.substr(0, eq), set.substr(eq + 1), &why);
            if (!levels[l]) {
                std::fprintf(stderr, "deixis sweep: --set %s: %s\n", set.c_str(), why.c_str());
                return false;
            }
        }
    }
    return true;
}

std::optional<std::pair<int, int>> parseShard(const std::string& text) {
    int i = 0, n = 0;
    char slash = 0, rest = 0;
    std::istringstream in(text);
    if (!(in >> i >> slash >> n) || slash != '/' || (in >> rest) || n < 1 || i < 0 || i >= n) return std::nullopt;
    return std::make_pair(i, n);
}

void addScaleOption(CLI::App& cli, double& scale) {
    cli.add_option("--scale", scale,
                   "HP: the heat map's colour scale runs from 0 to HP hit points per cell (default: the worst cell's), "
                   "so two sweeps compare by colour")
        ->check(CLI::PositiveNumber);
}

int runSweepCommand(int argc, char** argv) {
    CLI::App cli{"Plays each LEVEL --runs times headless with the autopilot, each run with its own seed (the world's\n"
                 "and the autopilot's style), and writes DIR/runs.jsonl (one line per run, in level and run order),\n"
                 "DIR/summary.json and .csv (win rate with a 95% Wilson interval, time to finish in seconds, time-ups,\n"
                 "deaths, medians of score, end health, treasure, thefts and kills, damage per run with a 95%\n"
                 "interval, damage by monster kind, the 5 earliest deaths with the command that replays each),\n"
                 "a damage heat map (with its colour scale) and an outcome plot per level, each named after the\n"
                 "level's file (its extension or folder added where two levels share a name).\n"
                 "  deixis sweep merge DIR... --out DIR   combines the shards of one sweep.",
                 "deixis sweep"};
    SweepPlan plan;
    std::string out, shard;
    double scale = 0;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    cli.add_option("levels", plan.levels, "level files")->required();
    cli.add_option("--runs", plan.runs, "runs per level")->required()->check(CLI::Range(1, 1000000));
    cli.add_option("--jobs", jobs, "worker threads (default: all cores)")->check(CLI::Range(1, 256));
    cli.add_option("--ticks", plan.ticks, "ticks per run at most (default: until the run is decided)")
        ->check(CLI::Range(1u, 100'000'000u));
    cli.add_option("--seed", plan.seed, "sweep seed S: run i plays the seed derived from S and i (default 1)");
    cli.add_option("--shard", shard, "I/N: play every N-th run starting at run I (merge the shards after)");
    cli.add_option("--players", plan.players, "heroes per run, 1..4, all on the autopilot (default 1): co-op win rates")
        ->check(CLI::Range(1, 4));
    cli.add_option("--set", plan.sets, "KEY=VALUE: play every level with this level key (or Tiled map property) changed "
                   "(repeatable; tune's fan-out uses it)");
    cli.add_option("--out", out, "output directory")->required();
    addScaleOption(cli, scale);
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
    std::vector<std::unique_ptr<game::RunFiles>> levels = loadLevels(plan.levels, &rc);
    if (levels.empty()) return rc;
    stampLevels(plan, out, levels);
    if (!applySets(plan, levels)) return kExitUsage;
    const std::vector<RunRecord> records = playSweep(plan, levels, jobs);
    std::vector<nlohmann::ordered_json> runs;
    for (const RunRecord& r : records) runs.push_back(r.line);
    return writeResults(out, plan, runs, levels, scale);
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
        plan.players = j.value("players", 1);
        plan.sets = j.value("set", std::vector<std::string>{});
        plan.levelFiles = j.value("level_files", std::vector<std::string>{});
        plan.levelHashes = j.value("level_hashes", std::vector<std::string>{});
        plan.brainHashes = j.value("brain_hashes", std::vector<std::string>{});
        std::istringstream in(*lines);
        for (std::string line; std::getline(in, line);)
            if (!line.empty()) runs.push_back(nlohmann::ordered_json::parse(line));
    } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "%s: error: unreadable sweep results: %s\n", dir.string().c_str(), e.what());
        return false;
    }
    return true;
}

/// Why shard `p` (in `dir`) cannot join shards planned as `plan`: empty when it can.
std::string shardMismatch(const SweepPlan& plan, const SweepPlan& p, const std::string& first) {
    if (p.levels != plan.levels || p.runs != plan.runs || p.seed != plan.seed || p.ticks != plan.ticks ||
        p.shards != plan.shards || p.players != plan.players || p.sets != plan.sets)
        return "a shard of another sweep (levels, runs, seed, ticks, players, --set or shard count differ)";
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
        const auto at = [&](const std::vector<std::string>& v) { return l < v.size() ? v[l] : std::string(); };
        for (const auto& [mine, theirs, what] : {std::tuple{at(p.levelHashes), at(plan.levelHashes), "level"},
                                                 std::tuple{at(p.brainHashes), at(plan.brainHashes), "brains of level"}})
            if (mine != theirs)
                return std::string(what) + " " + plan.levels[l] + " differs from shard " + first + "'s (content hash " +
                       (mine.empty() ? "none" : mine) + " here, " + (theirs.empty() ? "none" : theirs) +
                       " there): the shards were made from different versions of it";
    }
    return {};
}

/// The level `l` of a merged plan for its pictures: beside the first shard's plan (where it was when the
/// shard was made), else as named, from the working directory; only the very version the shards played
/// (by content hash). Null, with one line saying so, when neither is there.
std::unique_ptr<game::RunFiles> findMergedLevel(const SweepPlan& plan, std::size_t l, const fs::path& shardDir) {
    std::vector<std::string> tried;
    if (l < plan.levelFiles.size() && !plan.levelFiles[l].empty()) tried.push_back((shardDir / plan.levelFiles[l]).lexically_normal().string());
    tried.push_back(plan.levels[l]);
    std::string changed;
    for (const std::string& path : tried) {
        if (!fs::exists(path)) continue;
        game::RunFilesLoad load = game::loadRunFiles(path);
        if (!load.files) continue;
        const bool same = l >= plan.levelHashes.size() || plan.levelHashes[l].empty() ||
                          (game::hashHex(game::hashBytes(load.files->levelBytes)) == plan.levelHashes[l] &&
                           (l >= plan.brainHashes.size() || brainsHash(*load.files) == plan.brainHashes[l]));
        if (same) return std::move(load.files);
        changed = path;
    }
    std::string where;
    for (const std::string& t : tried) where += (where.empty() ? "" : ", ") + t;
    std::fprintf(stderr,
                 "deixis sweep merge: %s: %s; the level is needed only for its pictures: the numbers are merged "
                 "without them (run the merge where the level is)\n",
                 plan.levels[l].c_str(),
                 changed.empty() ? ("not found (looked for " + where + ")").c_str()
                                 : (changed + " has changed since the sweep (content hash differs)").c_str());
    return nullptr;
}

int runMerge(int argc, char** argv) {
    CLI::App cli{"Combines the shard directories of one sweep into DIR, as if it had run unsharded. Shards must come\n"
                 "from the same plan and the same version of every level and brain (content hashes in sweep.json).\n"
                 "The level files are read only for the pictures: first relative to the first shard's sweep.json,\n"
                 "then as named from the working directory.",
                 "deixis sweep merge"};
    std::vector<std::string> dirs;
    std::string out;
    double scale = 0;
    cli.add_option("dirs", dirs, "shard directories")->required();
    cli.add_option("--out", out, "output directory")->required();
    addScaleOption(cli, scale);
    if (const std::optional<int> rc = parseCommandLine(cli, argc, argv, "sweep merge")) return *rc;
    SweepPlan plan;
    std::vector<nlohmann::ordered_json> runs;
    std::vector<int> seen;
    for (const std::string& d : dirs) {
        SweepPlan p;
        if (!readShard(d, p, runs)) return kExitUsage;
        if (!seen.empty())
            if (const std::string why = shardMismatch(plan, p, dirs.front()); !why.empty()) {
                std::fprintf(stderr, "%s: error: %s\n", d.c_str(), why.c_str());
                return kExitCheckFailed;
            }
        if (seen.empty()) plan = p;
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
    std::vector<std::unique_ptr<game::RunFiles>> levels;
    for (std::size_t l = 0; l < plan.levels.size(); ++l) levels.push_back(findMergedLevel(plan, l, dirs.front()));
    for (std::size_t l = 0; l < plan.levels.size(); ++l)  // a level not found: where the shard had it
        if (!levels[l] && l < plan.levelFiles.size() && !plan.levelFiles[l].empty())
            plan.levelFiles[l] = relativeTo((fs::path(dirs.front()) / plan.levelFiles[l]).string(), out);
    stampLevels(plan, out, levels);  // the found levels relative to the merged plan
    return writeResults(out, plan, runs, levels, scale);
}

int runSweep(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "merge") return runMerge(argc - 1, argv + 1);
    return runSweepCommand(argc, argv);
}

const CommandRegistration kRegistration{{"sweep", "balance a level: many seeded autopilot runs, a summary, pictures", runSweep}};

}  // namespace
}  // namespace deixis::app
