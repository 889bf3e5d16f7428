// The app's side of the high scores: where the table lives for a run, its keys, its lines on screen, a save's messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "play_session.hpp"
#include "render/scene.hpp"
#include "scores/high_scores.hpp"

namespace deixis::app {

/// The table a run may write: --scores FILE when given; else, in a window without --record, the user's
/// (userDataDir()/scores.json, $XDG_DATA_HOME/deixis/ or ~/.local/share/deixis/); else none (empty):
/// headless and recorded runs leave the table alone unless asked.
std::string scoresPathFor(const PlayOptions& options, bool window);

std::string levelTableKey(const std::string& levelName);      // "level:<name>"
std::string campaignTableKey(const std::string& campaignName);  // "campaign:<name>"
/// "Tutorial Arena" for "level:Tutorial Arena", "Campaign: campaign" for a campaign's key.
std::string tableTitle(const std::string& key);

/// Today's UTC date, YYYY-MM-DD.
std::string todayUtc();

/// The rows of a table as the menu card shows them (rank, name, score, time), `highlight` in gold.
std::vector<render::HudLine> tableLines(const std::vector<scores::ScoreEntry>& table, int highlight);

/// Reads the tables at `path`, printing the notice of a broken file moved aside (one stderr line).
scores::HighScores readScores(const std::string& path);

/// Saves `entry` in table `key` of `path`, printing one line: where it ranks (stdout), or why it was not
/// saved (stderr), and a broken file's notice. The rank, -1 when it did not make the table or was not saved.
int saveScore(const std::string& path, const std::string& key, const scores::ScoreEntry& entry, scores::HighScores* tables = nullptr);

}  // namespace deixis::app
