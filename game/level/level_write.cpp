// The .lvl writer: a Level back to header lines and an ASCII map in the default legend.
#include <string>

#include "level/level_file.hpp"
#include "level/level_schema.hpp"

namespace deixis::game {

namespace {

/// Why a header value cannot be written as `key = value` text, or "" when it can. The parser trims
/// blanks around the value and cuts the line at '#', so those cannot survive.
std::string unwritable(const std::string& value) {
    if (value.find('#') != std::string::npos) return "contains '#' (a comment in .lvl files)";
    if (value.find('\n') != std::string::npos || value.find('\r') != std::string::npos) return "spans several lines";
    if (value.empty()) return "is empty";
    const char first = value.front(), last = value.back();
    if (first == ' ' || first == '\t' || last == ' ' || last == '\t') return "starts or ends with blanks";
    return "";
}

/// The map as rows of legend symbols, north row first.
std::vector<std::string> mapRows(const Level& level) {
    std::vector<std::string> rows(static_cast<std::size_t>(level.height), std::string(static_cast<std::size_t>(level.width), '.'));
    auto at = [&](int x, int y) -> char& {
        return rows[static_cast<std::size_t>(level.height - 1 - y)][static_cast<std::size_t>(x)];
    };
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x) {
            const Tile t = level.tile(x, y);
            const Cell c = t == Tile::Wall ? Cell::Wall : t == Tile::Door ? Cell::Door : t == Tile::Exit ? Cell::Exit : Cell::Floor;
            at(x, y) = legendNameOf(c, MonsterKind::Grunt).symbol;
        }
    for (const Placement& p : level.placements) at(p.x, p.y) = legendNameOf(p.cell, p.kind).symbol;
    at(level.heroX, level.heroY) = legendNameOf(Cell::HeroStart, MonsterKind::Grunt).symbol;
    for (const auto& [x, y] : level.moreHeroStarts) at(x, y) = legendNameOf(Cell::HeroStart, MonsterKind::Grunt).symbol;
    return rows;
}

}  // namespace

std::string writeLevelText(const Level& level) {
    std::string out;
    for (const auto& [key, value] : headerValues(level)) out += key + " = " + value + "\n";
    out += "\nmap:\n";
    for (const std::string& row : mapRows(level)) out += row + "\n";
    return out;
}

std::vector<std::string> levelTextLosses(const Level& level) {
    std::vector<std::string> losses;
    for (const auto& [key, value] : headerValues(level))
        if (const std::string why = unwritable(value); !why.empty()) losses.push_back(key + " '" + value + "' " + why);
    for (const Placement& p : level.placements) {
        const std::vector<std::pair<std::string, std::string>> props = objectProperties(p);
        if (props.empty()) continue;
        std::string what;
        for (const auto& [name, value] : props) what += (what.empty() ? "" : ", ") + name + " = " + value;
        losses.push_back(std::string(legendNameOf(p.cell, p.kind).name) + " at tile " + std::to_string(p.x) + "," +
                         std::to_string(level.height - 1 - p.y) + " has its own " + what +
                         " (a .lvl file has only the level-wide generator_interval and generator_cap)");
    }
    // Two things on one tile cannot both be a character (the hero start and a placement, or two placements).
    std::vector<std::uint8_t> taken(static_cast<std::size_t>(level.width * level.height), 0);
    auto claim = [&](int x, int y, const char* what) {
        if (x < 0 || y < 0 || x >= level.width || y >= level.height) return;
        std::uint8_t& t = taken[static_cast<std::size_t>(y * level.width + x)];
        if (t || level.tile(x, y) != Tile::Floor)
            losses.push_back(std::string(what) + " at tile " + std::to_string(x) + "," +
                             std::to_string(level.height - 1 - y) + " shares its tile (one character per tile)");
        t = 1;
    };
    claim(level.heroX, level.heroY, "hero");
    for (const auto& [x, y] : level.moreHeroStarts) claim(x, y, "hero");
    for (const Placement& p : level.placements) claim(p.x, p.y, legendNameOf(p.cell, p.kind).name);
    return losses;
}

}  // namespace deixis::game
