// Balance sweeps, the runs: many seeded autopilot playthroughs of levels, spread over worker threads.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/run_files.hpp"

namespace deixis::app {

/// What a sweep plays (Box2D-style definition struct). Written to DIR/sweep.json so `sweep merge` knows
/// which shards belong together and in which order the levels come.
struct SweepPlan {
    std::vector<std::string> levels;  // as given on the command line, in that order
    int runs = 100;                   // per level
    std::uint64_t seed = 1;           // S: run i plays seed runSeed(S, i)
    std::uint32_t ticks = 0;          // per run at most; 0 = until the run is decided (time limit, death, exit)
    int shard = 0, shards = 1;        // this process plays runs shard, shard + shards, ...
    int players = 1;                  // heroes per run (1..4), every one on the autopilot
    std::vector<std::string> sets;    // KEY=VALUE level keys changed in every level (sweep --set)
    // Per level, in `levels` order (empty in plans of older versions, and until the levels are read):
    std::vector<std::string> levelFiles;   // the level file relative to the plan's own directory
    std::vector<std::string> levelHashes;  // content hash of the level file's bytes ("0x..." hex)
    std::vector<std::string> brainHashes;  // content hash of the brains it uses, together
};

/// `base` with level key `key` set to `value` (the text a level file would hold): brains shared, compiled
/// again only when the key sizes their working memory (wm_slots) or names one (brain.KIND). null and *why
/// on a bad key or value, or a brain that does not load.
std::unique_ptr<game::RunFiles> withLevelKey(const game::RunFiles& base, const std::string& key, const std::string& value,
                                             std::string* why);

/// A distinct picture name per level (DIR/<name>-damage.png): the file stem; where two levels share it,
/// the file name with its extension (`arena.tmx`, `arena.json`); where those are the same too, with its
/// folder in front (`a-crypt.lvl`), then a number. Control characters become '_' (a file name should
/// print on one line); anything else is kept as it is.
std::vector<std::string> pictureNames(const std::vector<std::string>& levels);

/// The seed of run `run` of a sweep with seed `sweepSeed`: the world's RNG and the autopilot's style
/// both take it, so every run can be reproduced alone (`play LEVEL --headless --seed X` plays the
/// world the same way; `sweep --seed S` gives run i the same seed on any machine and shard).
std::uint64_t runSeed(std::uint64_t sweepSeed, int run);

/// One run's record: the line of DIR/runs.jsonl (keys in a fixed order, so the file is byte-identical
/// whatever the number of workers or shards).
struct RunRecord {
    int level = 0;  // index into SweepPlan::levels
    int run = 0;
    nlohmann::ordered_json line;
};

/// Plays the runs of `plan` that belong to its shard on `jobs` threads, with a progress line (runs done
/// of all, ETA) on stderr. Records come back in (level, run) order.
std::vector<RunRecord> playSweep(const SweepPlan& plan, const std::vector<std::unique_ptr<game::RunFiles>>& levels, int jobs);

}  // namespace deixis::app
