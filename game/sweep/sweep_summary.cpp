// Sweep summaries from run lines: Wilson intervals, nearest-rank percentiles, tallies; JSON, CSV and a table.
#include "sweep/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "files/dirs.hpp"

namespace deixis::app {

namespace {

const char* const kKinds[] = {"grunt", "ghost", "thief", "snobee"};
constexpr double kTicksPerSecond = 60.0;

double round4(double v) { return std::round(v * 10000.0) / 10000.0; }
double round2(double v) { return std::round(v * 100.0) / 100.0; }

/// The median of `values` (sorted here), rounded to 2 places; 0 for none.
double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return round2(percentile(values, 50));
}

/// Total damage of one run (every monster kind).
double runDamage(const nlohmann::ordered_json& r) {
    double d = 0;
    for (const char* k : kKinds) d += r["damage_by_kind"].value(k, 0.0);
    return d;
}

/// Median, mean and the mean's 95% interval (normal approximation, z = 1.96) of per-run damage.
nlohmann::ordered_json damagePerRun(const std::vector<double>& damage) {
    const double n = static_cast<double>(damage.size());
    double mean = 0, var = 0;
    for (const double d : damage) mean += d;
    mean = n > 0 ? mean / n : 0;
    for (const double d : damage) var += (d - mean) * (d - mean);
    const double half = n > 1 ? 1.96 * std::sqrt(var / (n - 1) / n) : 0.0;
    nlohmann::ordered_json j;
    j["median"] = median(damage);
    j["mean"] = round2(mean);
    j["mean_ci95"] = {round2(std::max(0.0, mean - half)), round2(mean + half)};
    return j;
}

nlohmann::ordered_json worstRuns(const std::vector<const nlohmann::ordered_json*>& runs, const std::string& level,
                                 const std::string& picture) {
    std::vector<const nlohmann::ordered_json*> died;
    for (const nlohmann::ordered_json* r : runs)
        if (!(*r)["death"].is_null()) died.push_back(r);
    std::sort(died.begin(), died.end(), [](const auto* a, const auto* b) {
        const auto ta = (*a)["ticks"].template get<std::uint32_t>(), tb = (*b)["ticks"].template get<std::uint32_t>();
        return ta != tb ? ta < tb : (*a).value("run", 0) < (*b).value("run", 0);
    });
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < died.size() && i < static_cast<std::size_t>(kWorstRuns); ++i) {
        const nlohmann::ordered_json& r = *died[i];
        nlohmann::ordered_json w;
        w["run"] = r.value("run", 0);
        w["seed"] = r.value("seed", std::uint64_t{0});
        w["died_s"] = round2(r["ticks"].get<double>() / kTicksPerSecond);
        w["by"] = r["death"].value("by", "");
        w["at"] = r["death"].value("at", nlohmann::ordered_json::array());
        w["command"] = reproduceCommand(level, picture, w["run"], w["seed"], r["ticks"].get<std::uint32_t>());
        out.push_back(w);
    }
    return out;
}

nlohmann::ordered_json levelSummary(const std::string& level, const std::string& picture,
                                    const std::vector<const nlohmann::ordered_json*>& runs) {
    int wins = 0, deaths = 0, timeUp = 0;
    std::vector<double> finish, score, health, treasure, thefts, kills, damage;
    nlohmann::ordered_json deathsBy = nlohmann::ordered_json::object(), damageBy = nlohmann::ordered_json::object();
    for (const char* k : kKinds) {
        deathsBy[k] = 0;
        damageBy[k] = 0;
    }
    deathsBy["drain"] = 0;
    for (const nlohmann::ordered_json* r : runs) {
        if ((*r)["outcome"] == "completed") {
            ++wins;
            finish.push_back((*r)["ticks"].get<double>() / kTicksPerSecond);
        }
        if ((*r)["outcome"] == "time_up") ++timeUp;
        if (!(*r)["death"].is_null()) {
            ++deaths;
            const std::string by = (*r)["death"]["by"];
            deathsBy[by] = deathsBy[by].get<int>() + 1;
        }
        for (const char* k : kKinds)
            damageBy[k] = damageBy[k].get<long long>() + (*r)["damage_by_kind"].value(k, 0LL);
        score.push_back(r->value("score", 0.0));
        health.push_back(r->value("health", 0.0));
        treasure.push_back(r->value("treasure", 0.0));
        thefts.push_back(r->value("loot_stolen", 0.0));
        kills.push_back(r->value("kills", 0.0));
        damage.push_back(runDamage(*r));
    }
    std::sort(finish.begin(), finish.end());
    const int n = static_cast<int>(runs.size());
    const auto [lo, hi] = wilson95(wins, n);
    const auto seconds = [&](double p) {
        return finish.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(round2(percentile(finish, p)));
    };
    nlohmann::ordered_json s;
    s["level"] = level;
    s["runs"] = n;
    s["wins"] = wins;
    s["win_rate"] = n ? round4(static_cast<double>(wins) / n) : 0.0;
    s["win_rate_ci95"] = {round4(lo), round4(hi)};
    s["time_up"] = timeUp;
    s["deaths"] = deaths;
    s["finish_s_median"] = seconds(50);
    s["finish_s_p90"] = seconds(90);
    s["score_median"] = median(score);
    s["health_end_median"] = median(health);
    s["treasure_median"] = median(treasure);
    s["thefts_median"] = median(thefts);
    s["kills_median"] = median(kills);
    s["damage_per_run"] = damagePerRun(damage);
    s["deaths_by_kind"] = deathsBy;
    s["damage_by_kind"] = damageBy;
    s["worst_runs"] = worstRuns(runs, level, picture);
    return s;
}

std::string padRight(std::string text, int width) {
    if (static_cast<int>(text.size()) < width) text.resize(static_cast<std::size_t>(width), ' ');
    return text;
}

std::string number(const nlohmann::ordered_json& v) { return v.is_null() ? "" : v.dump(); }

/// A number for the table: integers without decimals, others with one; "-" for null.
std::string cell(const nlohmann::ordered_json& v) {
    if (v.is_null()) return "-";
    const double d = v.get<double>();
    char b[32];
    std::snprintf(b, sizeof b, d == std::floor(d) && std::fabs(d) < 1e15 ? "%.0f" : "%.1f", d);
    return b;
}

}  // namespace

std::pair<double, double> wilson95(int wins, int runs) {
    if (runs <= 0) return {0.0, 0.0};
    const double z = 1.96, n = runs, p = wins / n;
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

std::string shellWord(const std::string& text) {
    const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view("_-./+=:,@%").find(c) != std::string_view::npos;
    });
    if (plain) return text;
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string reproduceCommand(const std::string& level, const std::string& picture, int run, std::uint64_t seed,
                             std::uint32_t ticks) {
    const std::string name = (picture.empty() ? std::filesystem::path(level).stem().string() : picture) + "-run" +
                             std::to_string(run) + ".replay";
    return std::string(game::commandName()) + " play " + shellWord(level) + " --headless --autopilot --seed " +
           std::to_string(seed) + " --ticks " + std::to_string(ticks) + " --record " + shellWord(name);
}

nlohmann::ordered_json summarize(const std::vector<std::string>& levels, const std::vector<nlohmann::ordered_json>& runs,
                                 const std::vector<std::string>& pictures) {
    nlohmann::ordered_json out;
    out["levels"] = nlohmann::ordered_json::array();
    for (std::size_t l = 0; l < levels.size(); ++l) {
        std::vector<const nlohmann::ordered_json*> mine;
        for (const nlohmann::ordered_json& r : runs)
            if (r["level"] == levels[l]) mine.push_back(&r);
        out["levels"].push_back(levelSummary(levels[l], l < pictures.size() ? pictures[l] : std::string(), mine));
    }
    return out;
}

// A CSV field: quoted when it holds a comma, a quote or a line break, as spreadsheets expect.
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

std::string summaryCsv(const nlohmann::ordered_json& summary) {
    std::string csv =
        "level,runs,wins,win_rate,win_rate_lo,win_rate_hi,time_up,deaths,finish_s_median,finish_s_p90,score_median,"
        "health_end_median,treasure_median,thefts_median,kills_median,damage_per_run_median,damage_per_run_mean,"
        "damage_per_run_mean_lo,damage_per_run_mean_hi";
    for (const char* k : kKinds) csv.append(",deaths_").append(k);
    csv += ",deaths_drain";
    for (const char* k : kKinds) csv.append(",damage_").append(k);
    csv += '\n';
    for (const auto& s : summary["levels"]) {
        const auto& d = s["damage_per_run"];
        std::vector<std::string> row = {csvField(s["level"].get<std::string>()), s["runs"].dump(), s["wins"].dump(),
                                        s["win_rate"].dump(), s["win_rate_ci95"][0].dump(), s["win_rate_ci95"][1].dump(),
                                        s["time_up"].dump(), s["deaths"].dump(), number(s["finish_s_median"]),
                                        number(s["finish_s_p90"]), s["score_median"].dump(), s["health_end_median"].dump(),
                                        s["treasure_median"].dump(), s["thefts_median"].dump(), s["kills_median"].dump(),
                                        d["median"].dump(), d["mean"].dump(), d["mean_ci95"][0].dump(),
                                        d["mean_ci95"][1].dump()};
        for (const char* k : kKinds) row.push_back(s["deaths_by_kind"][k].dump());
        row.push_back(s["deaths_by_kind"]["drain"].dump());
        for (const char* k : kKinds) row.push_back(s["damage_by_kind"][k].dump());
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i > 0) csv += ',';
            csv += row[i];
        }
        csv += '\n';
    }
    return csv;
}

std::string summaryTable(const nlohmann::ordered_json& summary) {
    // The level column is as wide as the longest name, so paths of any length keep the columns lined up.
    int width = 5;
    for (const auto& s : summary["levels"]) width = std::max(width, static_cast<int>(s["level"].get<std::string>().size()));
    std::string out;
    char line[512];
    const char* const head = " %5s %5s %17s %5s %6s %15s  %28s  %20s\n";
    std::snprintf(line, sizeof line, head, "runs", "wins", "win rate [95% CI]", "time", "deaths", "to finish, s",
                  "medians of the runs", "damage per run");
    out += padRight("level", width) + line;
    std::snprintf(line, sizeof line, head, "", "", "", "up", "", "median   p90", "score  hp treas theft kills",
                  "mean [95% CI]");
    out += padRight("", width) + line;
    for (const auto& s : summary["levels"]) {
        char rate[40], medians[64], damage[64], finish[32];
        std::snprintf(rate, sizeof rate, "%3.0f%% [%2.0f-%3.0f%%]", 100 * s["win_rate"].get<double>(),
                      100 * s["win_rate_ci95"][0].get<double>(), 100 * s["win_rate_ci95"][1].get<double>());
        std::snprintf(finish, sizeof finish, "%7s %6s", cell(s["finish_s_median"]).c_str(), cell(s["finish_s_p90"]).c_str());
        std::snprintf(medians, sizeof medians, "%5s %3s %5s %5s %5s", cell(s["score_median"]).c_str(),
                      cell(s["health_end_median"]).c_str(), cell(s["treasure_median"]).c_str(),
                      cell(s["thefts_median"]).c_str(), cell(s["kills_median"]).c_str());
        const auto& d = s["damage_per_run"];
        std::snprintf(damage, sizeof damage, "%s [%s-%s]", cell(d["mean"]).c_str(), cell(d["mean_ci95"][0]).c_str(),
                      cell(d["mean_ci95"][1]).c_str());
        std::snprintf(line, sizeof line, " %5d %5d %17s %5d %6d %15s  %28s  %20s\n", s["runs"].get<int>(),
                      s["wins"].get<int>(), rate, s["time_up"].get<int>(), s["deaths"].get<int>(), finish, medians, damage);
        out += padRight(s["level"].get<std::string>(), width) + line;
    }
    std::snprintf(line, sizeof line, " %-30s  %s\n", "deaths by  grunt ghost thief snobee drain",
                  "hit points lost to  grunt ghost thief snobee");
    out += "\n" + padRight("level", width) + line;
    for (const auto& s : summary["levels"]) {
        const auto& k = s["deaths_by_kind"];
        const auto& h = s["damage_by_kind"];
        std::snprintf(line, sizeof line, "            %5d %5d %5d %6d %5d                       %5lld %5lld %5lld %6lld\n",
                      k["grunt"].get<int>(), k["ghost"].get<int>(), k["thief"].get<int>(), k["snobee"].get<int>(),
                      k["drain"].get<int>(), h["grunt"].get<long long>(), h["ghost"].get<long long>(),
                      h["thief"].get<long long>(), h["snobee"].get<long long>());
        out += padRight(s["level"].get<std::string>(), width) + line;
    }
    for (const auto& s : summary["levels"]) {
        if (s["worst_runs"].empty()) continue;
        out += "\nearliest deaths in " + s["level"].get<std::string>() + " (replay one alone and record it):\n";
        for (const auto& w : s["worst_runs"]) {
            std::snprintf(line, sizeof line, "  run %-5d died at %6.1f s (%s): ", w["run"].get<int>(),
                          w["died_s"].get<double>(), w["by"].get<std::string>().c_str());
            out += line + w["command"].get<std::string>() + "\n";
        }
    }
    return out;
}

}  // namespace deixis::app
