// Sweep summaries from run lines: Wilson intervals, nearest-rank percentiles, tallies; JSON, CSV and a table.
#include "sweep/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace deixis::app {

namespace {

const char* const kKinds[] = {"grunt", "ghost", "thief", "snobee"};

double round4(double v) { return std::round(v * 10000.0) / 10000.0; }

nlohmann::ordered_json levelSummary(const std::string& level, const std::vector<const nlohmann::ordered_json*>& runs) {
    int wins = 0, deaths = 0;
    std::vector<double> finish;
    nlohmann::ordered_json deathsBy = nlohmann::ordered_json::object(), damage = nlohmann::ordered_json::object();
    for (const char* k : kKinds) {
        deathsBy[k] = 0;
        damage[k] = 0;
    }
    deathsBy["drain"] = 0;
    for (const nlohmann::ordered_json* r : runs) {
        if ((*r)["outcome"] == "completed") {
            ++wins;
            finish.push_back((*r)["ticks"].get<double>());
        }
        if (!(*r)["death"].is_null()) {
            ++deaths;
            const std::string by = (*r)["death"]["by"];
            deathsBy[by] = deathsBy[by].get<int>() + 1;
        }
        for (const char* k : kKinds) damage[k] = damage[k].get<long long>() + (*r)["damage_by_kind"][k].get<long long>();
    }
    std::sort(finish.begin(), finish.end());
    const int n = static_cast<int>(runs.size());
    const auto [lo, hi] = wilson95(wins, n);
    nlohmann::ordered_json s;
    s["level"] = level;
    s["runs"] = n;
    s["wins"] = wins;
    s["win_rate"] = n ? round4(static_cast<double>(wins) / n) : 0.0;
    s["win_rate_ci95"] = {round4(lo), round4(hi)};
    s["ticks_median"] = finish.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(percentile(finish, 50));
    s["ticks_p90"] = finish.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(percentile(finish, 90));
    s["deaths"] = deaths;
    s["deaths_by_kind"] = deathsBy;
    s["damage_by_kind"] = damage;
    return s;
}

std::string padRight(std::string text, int width) {
    if (static_cast<int>(text.size()) < width) text.resize(static_cast<std::size_t>(width), ' ');
    return text;
}

std::string number(const nlohmann::ordered_json& v) { return v.is_null() ? "" : v.dump(); }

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

nlohmann::ordered_json summarize(const std::vector<std::string>& levels, const std::vector<nlohmann::ordered_json>& runs) {
    nlohmann::ordered_json out;
    out["levels"] = nlohmann::ordered_json::array();
    for (const std::string& level : levels) {
        std::vector<const nlohmann::ordered_json*> mine;
        for (const nlohmann::ordered_json& r : runs)
            if (r["level"] == level) mine.push_back(&r);
        out["levels"].push_back(levelSummary(level, mine));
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
    std::string csv = "level,runs,wins,win_rate,win_rate_lo,win_rate_hi,ticks_median,ticks_p90,deaths";
    for (const char* k : kKinds) csv.append(",deaths_").append(k);
    csv += ",deaths_drain";
    for (const char* k : kKinds) csv.append(",damage_").append(k);
    csv += '\n';
    for (const auto& s : summary["levels"]) {
        std::vector<std::string> row = {csvField(s["level"].get<std::string>()), s["runs"].dump(), s["wins"].dump(),
                                        s["win_rate"].dump(), s["win_rate_ci95"][0].dump(), s["win_rate_ci95"][1].dump(),
                                        number(s["ticks_median"]), number(s["ticks_p90"]), s["deaths"].dump()};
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
    char line[256];
    std::snprintf(line, sizeof line, " %5s %5s %17s %9s %9s %6s  %-30s %s\n", "runs", "wins", "win rate [95% CI]",
                  "median s", "p90 s", "deaths", "deaths by kind", "damage by kind");
    out += padRight("level", width);
    out += line;
    std::snprintf(line, sizeof line, " %5s %5s %17s %9s %9s %6s  %-30s %s\n", "", "", "", "", "", "",
                  "grunt ghost thief snobee drain", "grunt ghost thief snobee");
    out += padRight("", width);
    out += line;
    for (const auto& s : summary["levels"]) {
        auto secs = [](const nlohmann::ordered_json& t) {
            char b[16];
            if (t.is_null()) return std::string("-");
            std::snprintf(b, sizeof b, "%.1f", t.get<double>() / 60.0);
            return std::string(b);
        };
        char rate[40], deaths[64], damage[64];
        std::snprintf(rate, sizeof rate, "%3.0f%% [%2.0f-%3.0f%%]", 100 * s["win_rate"].get<double>(),
                      100 * s["win_rate_ci95"][0].get<double>(), 100 * s["win_rate_ci95"][1].get<double>());
        std::snprintf(deaths, sizeof deaths, "%5d %5d %5d %6d %5d", s["deaths_by_kind"]["grunt"].get<int>(),
                      s["deaths_by_kind"]["ghost"].get<int>(), s["deaths_by_kind"]["thief"].get<int>(),
                      s["deaths_by_kind"]["snobee"].get<int>(), s["deaths_by_kind"]["drain"].get<int>());
        std::snprintf(damage, sizeof damage, "%5lld %5lld %5lld %6lld", s["damage_by_kind"]["grunt"].get<long long>(),
                      s["damage_by_kind"]["ghost"].get<long long>(), s["damage_by_kind"]["thief"].get<long long>(),
                      s["damage_by_kind"]["snobee"].get<long long>());
        std::snprintf(line, sizeof line, " %5d %5d %17s %9s %9s %6d  %-30s %s\n", s["runs"].get<int>(),
                      s["wins"].get<int>(), rate, secs(s["ticks_median"]).c_str(), secs(s["ticks_p90"]).c_str(),
                      s["deaths"].get<int>(), deaths, damage);
        out += padRight(s["level"].get<std::string>(), width);
    out += line;
    }
    return out;
}

}  // namespace deixis::app
