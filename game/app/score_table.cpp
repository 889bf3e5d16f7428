// The app's side of the high scores (see score_table.hpp).
#include "score_table.hpp"

#include <cstdio>
#include <ctime>
#include <filesystem>

#include "files/dirs.hpp"

namespace deixis::app {

std::string scoresPathFor(const PlayOptions& options, bool window) {
    if (!options.scoresPath.empty()) return options.scoresPath;
    if (!window || !options.recordPath.empty()) return {};
    return (std::filesystem::path(game::userDataDir()) / "scores.json").string();
}

std::string levelTableKey(const std::string& levelName) { return "level:" + levelName; }
std::string campaignTableKey(const std::string& campaignName) { return "campaign:" + campaignName; }

std::string tableTitle(const std::string& key) {
    if (key.rfind("level:", 0) == 0) return key.substr(6);
    if (key.rfind("campaign:", 0) == 0) return "Campaign: " + key.substr(9);
    return key;
}

std::string todayUtc() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[16];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

std::vector<render::HudLine> tableLines(const std::vector<scores::ScoreEntry>& table, int highlight) {
    std::vector<render::HudLine> lines;
    lines.push_back({"RANK  NAME      SCORE    TIME  DATE", render::Colour{0.6f, 0.6f, 0.7f, 1}});
    for (std::size_t i = 0; i < scores::HighScores::kTop; ++i) {
        char buf[96];
        if (i < table.size()) {
            const scores::ScoreEntry& e = table[i];
            const unsigned long long secs = e.ticks / 60;
            std::snprintf(buf, sizeof buf, "%4zu  %-4s %10lld  %3llu:%02llu  %s", i + 1, e.name.c_str(), static_cast<long long>(e.score),
                          secs / 60, secs % 60, e.when.c_str());
        } else {
            std::snprintf(buf, sizeof buf, "%4zu  ---           -       -", i + 1);
        }
        render::HudLine line{buf};
        if (static_cast<int>(i) == highlight) line.colour = {1.0f, 0.85f, 0.3f, 1};
        else if (i >= table.size()) line.colour = {0.45f, 0.45f, 0.5f, 1};
        lines.push_back(std::move(line));
    }
    return lines;
}

scores::HighScores readScores(const std::string& path) {
    std::string notice;
    scores::HighScores tables = scores::HighScores::load(path, &notice);
    if (!notice.empty()) std::fprintf(stderr, "%s\n", notice.c_str());
    return tables;
}

int saveScore(const std::string& path, const std::string& key, const scores::ScoreEntry& entry, scores::HighScores* tables) {
    scores::HighScores::Recorded r = scores::HighScores::record(path, key, entry);
    if (!r.notice.empty()) std::fprintf(stderr, "%s\n", r.notice.c_str());
    if (!r.error.empty()) {
        std::fprintf(stderr, "%s\n", r.error.c_str());
        r.rank = -1;
    } else if (r.rank < 0) {
        std::printf("high score: %s %lld is not in the top %zu of %s (%s)\n", entry.name.c_str(), static_cast<long long>(entry.score),
                    scores::HighScores::kTop, key.c_str(), path.c_str());
    } else {
        std::printf("high score: %s %lld is number %d of %s (%s)\n", entry.name.c_str(), static_cast<long long>(entry.score), r.rank + 1,
                    key.c_str(), path.c_str());
    }
    std::fflush(stdout);
    if (tables) *tables = std::move(r.tables);
    return r.rank;
}

}  // namespace deixis::app
