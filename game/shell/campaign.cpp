// Campaign files, the level catalogue of a folder and the carry-over rule (see shell/campaign.hpp).
#include "shell/campaign.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "files/dirs.hpp"
#include "files/files.hpp"
#include "level/level_file.hpp"

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

ai::Diagnostic error(const std::string& file, int line, int col, std::string message) {
    return {file, line, col, ai::Severity::Error, std::move(message)};
}

bool endsWith(std::string_view s, std::string_view end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// One line's path, with a trailing ` # comment` and surrounding blanks removed; empty for a blank or
/// comment line. `col` is set to the path's 1-based column.
std::string_view entryOf(std::string_view line, int& col) {
    std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos || line[start] == '#') return {};
    std::string_view rest = line.substr(start);
    for (std::size_t i = 1; i < rest.size(); ++i)
        if (rest[i] == '#' && (rest[i - 1] == ' ' || rest[i - 1] == '\t')) {
            rest = rest.substr(0, i);
            break;
        }
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
    col = static_cast<int>(start) + 1;
    return rest;
}

}  // namespace

bool isLevelFileName(std::string_view path) {
    return endsWith(path, ".lvl") || endsWith(path, ".tmx") || endsWith(path, ".tmj") || endsWith(path, ".json");
}

std::optional<Campaign> parseCampaign(std::string_view text, const std::string& file, std::vector<ai::Diagnostic>& out) {
    Campaign c;
    c.file = file;
    c.name = fs::path(file).stem().string();
    const fs::path folder = fs::path(file).parent_path();
    const std::size_t errorsBefore = out.size();
    int lineNo = 0;
    for (std::size_t at = 0;;) {
        const std::size_t nl = text.find('\n', at);
        const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
        const std::string_view line = text.substr(at, end - at);
        ++lineNo;
        int col = 1;
        const std::string_view entry = entryOf(line, col);
        const auto bad = std::find_if(entry.begin(), entry.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; });
        if (entry.empty()) {
            // a blank or comment line
        } else if (bad != entry.end()) {
            out.push_back(error(file, lineNo, col + static_cast<int>(bad - entry.begin()), "a control character in a level path"));
        } else if (!isLevelFileName(entry)) {
            out.push_back(error(file, lineNo, col,
                                "'" + ai::printable(entry) + "' is not a level file (one path a line: .lvl, .tmx, .tmj or .json; # starts a comment)"));
        } else {
            const fs::path p(entry);
            c.levels.push_back({std::string(entry), p.is_absolute() ? p.string() : (folder / p).lexically_normal().string(), lineNo, col});
        }
        if (nl == std::string_view::npos) break;
        at = nl + 1;
    }
    if (out.size() == errorsBefore && c.levels.empty())
        out.push_back(error(file, 0, 0, "no levels in the campaign (one level path a line, relative to this file)"));
    if (out.size() != errorsBefore) return std::nullopt;
    return c;
}

CampaignLoad loadCampaign(const std::string& path) {
    CampaignLoad load;
    std::string why;
    const std::optional<std::string> bytes = readFile(path, &why);
    if (!bytes) {
        load.diagnostics.push_back(error(path, 0, 0, why));
        load.exitCode = 2;
        return load;
    }
    load.campaign = parseCampaign(*bytes, path, load.diagnostics);
    load.exitCode = load.campaign ? 0 : 1;
    return load;
}

std::string shippedCampaignPath() { return (fs::path(dataDir()) / "levels" / "campaign.txt").string(); }

std::vector<CatalogueEntry> levelCatalogue(const std::string& dir) {
    std::vector<CatalogueEntry> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string path = e.path().string();
        if (!e.is_regular_file(ec) || !isLevelFileName(path)) continue;
        CatalogueEntry entry{path, e.path().filename().string(), false};
        if (const std::optional<std::string> bytes = readFile(path)) {
            const LevelParse parse = parseLevelFile(*bytes, path);
            if (parse.level) {
                entry.loads = true;
                if (!parse.level->name.empty()) entry.name = parse.level->name;
            }
        }
        out.push_back(std::move(entry));
    }
    std::sort(out.begin(), out.end(), [](const CatalogueEntry& a, const CatalogueEntry& b) { return a.path < b.path; });
    return out;
}

int carriedStartHealth(int carried, const GameParams& next) {
    const int floor = (next.heroHealth + 1) / 2;
    return std::min(std::max(carried, floor), std::max(next.heroMaxHealth, floor));
}

}  // namespace deixis::game
