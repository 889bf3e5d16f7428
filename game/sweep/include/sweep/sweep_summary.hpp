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

/// `{"levels": [{level, runs, wins, win_rate, win_rate_ci95: [lo, hi], ticks_median, ticks_p90,
/// deaths, deaths_by_kind, damage_by_kind}]}` from runs.jsonl lines, levels in `levels` order.
/// ticks_median and ticks_p90 are over the won runs (time to finish; null when none won). deaths_by_kind
/// counts what killed the hero (a monster kind, or "drain"); damage_by_kind sums the hit points each
/// kind dealt over all runs.
nlohmann::ordered_json summarize(const std::vector<std::string>& levels, const std::vector<nlohmann::ordered_json>& runs);

/// The same content as CSV (one row per level; the per-kind maps as columns) and as a table for people.
std::string summaryCsv(const nlohmann::ordered_json& summary);
std::string summaryTable(const nlohmann::ordered_json& summary);

}  // namespace deixis::app
