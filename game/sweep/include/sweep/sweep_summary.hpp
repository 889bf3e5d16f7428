// Balance sweeps, the numbers: per level win rate with its interval, time to finish, deaths and damage.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace deixis::app {

/// The Wilson score interval of `wins` out of `runs` at 95% (z = 1.96): unlike the normal
/// approximation it stays inside [0, 1] and means something at 0 or all wins and for small samples.
std::pair<double, double> wilson95(int wins, int runs);

/// Percentile by the nearest-rank method (p in 0..100) of sorted values; 0 for none.
double percentile(const std::vector<double>& sorted, double p);

/// How many of a level's earliest deaths the summary lists, each with the command that replays it.
inline constexpr int kWorstRuns = 5;

/// `text` as one word for a POSIX shell: as it is when it holds only safe characters, else in single
/// quotes (a quote inside becomes '\''), so a printed command can be pasted whatever the file name.
std::string shellWord(const std::string& text);

/// The command that plays run `run` of a sweep again, alone, and records it: `deixis play LEVEL
/// --headless --autopilot --seed SEED --ticks TICKS --record NAME-runRUN.replay` (NAME: `picture`, the
/// level's picture name; the replay is written to the working directory).
std::string reproduceCommand(const std::string& level, const std::string& picture, int run, std::uint64_t seed,
                             std::uint32_t ticks);

/// `{"levels": [...]}` from runs.jsonl lines, levels in `levels` order (`pictures`: each level's picture
/// name, for the replay names of its worst runs; the level's file stem when empty). Per level: runs,
/// wins, win_rate, win_rate_ci95 [lo, hi], time_up, deaths; finish_s_median and finish_s_p90 (seconds of
/// game time over the won runs, null when none won); score_median, health_end_median,
/// treasure_median, thefts_median, kills_median; damage_per_run {median, mean, mean_ci95 [lo, hi]}
/// (hit points the hero lost to monsters per run); deaths_by_kind (a monster kind, or "drain");
/// damage_by_kind (hit points summed over all runs); worst_runs: the kWorstRuns earliest deaths {run,
/// seed, died_s, by, at, command}.
nlohmann::ordered_json summarize(const std::vector<std::string>& levels, const std::vector<nlohmann::ordered_json>& runs,
                                 const std::vector<std::string>& pictures = {});

/// The same content as CSV (one row per level; the per-kind maps as columns, worst runs left out) and
/// as a table for people (then each level's worst runs with their commands).
std::string summaryCsv(const nlohmann::ordered_json& summary);
std::string summaryTable(const nlohmann::ordered_json& summary);

}  // namespace deixis::app
