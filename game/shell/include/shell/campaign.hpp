// Campaign files (levels in order, one path a line), the level catalogue of a folder, and what a level passes on to the next.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "level/level.hpp"

namespace deixis::game {

/// One level of a campaign, where its line is (for diagnostics that point at it).
struct CampaignLevel {
    std::string entry;  // the path as written on its line
    std::string path;   // resolved: relative to the campaign file's folder unless absolute
    int line = 0, col = 0;
};

/// A campaign: its levels in the order they are played. `name` is the file's stem ("campaign"), the key
/// of its high-score table.
struct Campaign {
    std::string file;
    std::string name;
    std::vector<CampaignLevel> levels;
};

/// What loading a campaign file gave: the campaign, or why not (exit code 1 invalid, 2 unreadable).
struct CampaignLoad {
    std::optional<Campaign> campaign;
    std::vector<ai::Diagnostic> diagnostics;
    int exitCode = 0;
};

/// Parses campaign text: one level path a line, relative to the file's folder; blank lines and lines
/// starting with `#` are skipped, and ` #` starts a comment after a path. Each bad line gives a
/// `file:line:col` error (not a level file's extension, control characters); a file without any level
/// is an error too. nullopt when there is an error.
std::optional<Campaign> parseCampaign(std::string_view text, const std::string& file, std::vector<ai::Diagnostic>& out);
/// Reads and parses the campaign file at `path`.
CampaignLoad loadCampaign(const std::string& path);

/// The shipped campaign: levels/campaign.txt under the data directory.
std::string shippedCampaignPath();

/// Whether a file name ends like a level (.lvl, .tmx, .tmj, .json).
bool isLevelFileName(std::string_view path);

/// One level file of a folder, by the `name` it gives itself.
struct CatalogueEntry {
    std::string path;
    std::string name;    // the level's name; the file name when it does not load
    bool loads = false;  // false: it does not parse (the title screen says so, choosing it shows why)
};
/// Every level file directly in `dir` (.lvl and Tiled maps), sorted by file name.
std::vector<CatalogueEntry> levelCatalogue(const std::string& dir);

/// Gauntlet's rule, as the campaign applies it: the score goes on, and so does the health, but a
/// hero never starts a level with less than half the level's own hero_health, nor above its
/// hero_max_health. `carried` is the healthiest living hero's health at the end of the last level.
int carriedStartHealth(int carried, const GameParams& next);

}  // namespace deixis::game
