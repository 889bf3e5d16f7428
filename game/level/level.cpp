// Level file parser: header `key = value` lines, `legend c = name` overrides, then `map:` and the ASCII map.
#include "level/level.hpp"

#include "level/level_checks.hpp"
#include "level/level_schema.hpp"
#include "level/monster_kinds.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace deixis::game {

using ai::Diagnostic;
using ai::Severity;

const char* monsterKindName(MonsterKind kind) {
    const auto k = static_cast<int>(kind);
    return kMonsterKinds[k >= 0 && k < kMonsterKindCount ? k : 0].name;
}

const char* defaultLegendHelp() {
    return "  #  wall              .  floor (space too)   @  hero start\n"
           "  D  door (a key opens it)   k  key          $  treasure\n"
           "  f  food              !  potion (monsters fear you)   X  exit\n"
           "  g  grunt   o  ghost   t  thief   s  sno-bee   (monster spawns)\n"
           "  G  grunt generator   O  ghost generator   T  thief generator   S  sno-bee generator\n"
           "  =  ice block (push with use)   e  egg (hatches a sno-bee)\n";
}

namespace {

std::map<char, LegendEntry> defaultLegend() {
    std::map<char, LegendEntry> l;
    for (const LegendName& e : legendNames()) l[e.symbol] = e.entry;
    l[' '] = {Cell::Floor, MonsterKind::Grunt};
    return l;
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s, int* leading = nullptr) {
    std::size_t b = 0;
    while (b < s.size() && isBlank(s[b])) ++b;
    std::size_t e = s.size();
    while (e > b && isBlank(s[e - 1])) --e;
    if (leading) *leading = static_cast<int>(b);
    return s.substr(b, e - b);
}

std::string describeChar(char c) {
    if (c >= 33 && c < 127) return std::string("'") + c + "'";
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02x", static_cast<unsigned char>(c));
    return buf;
}

class Parser {
public:
    // A byte-order mark is dropped before the lines are split: it is neither part of the first key nor a column.
    Parser(std::string_view text, std::string_view file, LevelChecks checks)
        : text_(ai::withoutByteOrderMark(text)), file_(file), checks_(checks) {}

    LevelParse run() {
        splitLines();
        Level level;
        level.file = file_;
        std::map<std::string, int> seen;
        std::size_t mapLine = lines_.size();
        for (std::size_t n = 0; n < lines_.size(); ++n) {
            std::string_view raw = lines_[n];
            const std::size_t hash = raw.find('#');
            std::string_view content = hash == std::string_view::npos ? raw : raw.substr(0, hash);
            int lead = 0;
            std::string_view line = trim(content, &lead);
            const int lineNo = static_cast<int>(n) + 1;
            if (line.empty()) continue;
            if (line == "map:") {
                mapLine = n;
                break;
            }
            if (line.starts_with("legend") && line.size() > 6 && isBlank(line[6])) {
                parseLegend(line, lineNo, lead);
                continue;
            }
            const std::size_t eq = line.find('=');
            if (eq == std::string_view::npos) {
                error(lineNo, lead + 1, "expected 'key = value', 'legend <char> = <name>' or 'map:'");
                continue;
            }
            int keyLead = 0;
            std::string_view key = trim(line.substr(0, eq), &keyLead);
            int valueLead = 0;
            std::string_view value = trim(line.substr(eq + 1), &valueLead);
            const int keyCol = lead + keyLead + 1;
            const int valueCol = lead + static_cast<int>(eq) + 1 + valueLead + 1;
            if (key.empty()) {
                error(lineNo, keyCol, "expected a key before '='");
                continue;
            }
            const std::string keyStr(key);
            if (auto it = seen.find(keyStr); it != seen.end()) {
                error(lineNo, keyCol, "duplicate key " + quoteToken(keyStr) + " (first set on line " + std::to_string(it->second) + ")");
                continue;
            }
            seen[keyStr] = lineNo;
            keyPos_[keyStr] = {lineNo, valueCol};
            if (value.empty()) {
                error(lineNo, valueCol, "expected a value after " + quoteToken(keyStr + " ="));
                continue;
            }
            setKey(level, keyStr, value, lineNo, keyCol, valueCol);
        }
        if (mapLine == lines_.size()) {
            error(static_cast<int>(lines_.empty() ? 1 : lines_.size()), 1, "missing map: expected a line 'map:' followed by the ASCII map");
            return finish(std::nullopt);
        }
        parseMap(level, mapLine);
        if (ai::hasErrors(diags_)) return finish(std::nullopt);
        if (checks_ == LevelChecks::Design) designWarnings(level, mapLine);
        return finish(std::move(level));
    }

private:
    void splitLines() {
        std::size_t start = 0;
        while (start <= text_.size()) {
            const std::size_t nl = text_.find('\n', start);
            if (nl == std::string_view::npos) {
                if (start < text_.size()) lines_.push_back(text_.substr(start));
                break;
            }
            lines_.push_back(text_.substr(start, nl - start));
            start = nl + 1;
        }
    }

    void error(int line, int col, std::string message) {
        diags_.push_back({std::string(file_), line, col, Severity::Error, std::move(message)});
    }
    void warning(int line, int col, std::string message) {
        diags_.push_back({std::string(file_), line, col, Severity::Warning, std::move(message)});
    }

    LevelParse finish(std::optional<Level> level) {
        LevelParse out;
        out.level = std::move(level);
        out.diagnostics = std::move(diags_);
        return out;
    }

    void parseLegend(std::string_view line, int lineNo, int lead) {
        // legend <char> = <name>; the char is taken literally (so '#' cannot be redefined in a header line).
        std::size_t p = 6;
        while (p < line.size() && isBlank(line[p])) ++p;
        if (p >= line.size()) {
            error(lineNo, lead + static_cast<int>(p) + 1, "expected a map character after 'legend'");
            return;
        }
        const char c = line[p];
        const int charCol = lead + static_cast<int>(p) + 1;
        ++p;
        while (p < line.size() && isBlank(line[p])) ++p;
        if (p >= line.size() || line[p] != '=') {
            error(lineNo, lead + static_cast<int>(p) + 1, "expected '=' after the legend character");
            return;
        }
        ++p;
        int vlead = 0;
        std::string_view name = trim(line.substr(p), &vlead);
        const int nameCol = lead + static_cast<int>(p) + vlead + 1;
        if (const LegendName* e = findLegendName(name)) {
            if (c == ' ') {
                error(lineNo, charCol, "the space character always means floor");
                return;
            }
            legend_[c] = e->entry;
            return;
        }
        const std::string near = nearestName(name, legendNameViews());
        error(lineNo, nameCol, "unknown legend name " + quoteToken(name) +
                                   (near.empty() ? " (expected one of: " + legendNameList() + ")" : " (did you mean " + near + "?)"));
    }

    void setKey(Level& level, const std::string& key, std::string_view value, int lineNo, int keyCol, int valueCol) {
        if (std::optional<KeyProblem> p = setHeaderKey(level, key, value)) {
            error(lineNo, p->atKey ? keyCol + (key.starts_with("brain.") ? 6 : 0) : valueCol, std::move(p->message));
            return;
        }
        // Where a relative brain path leads is checked when the brain is loaded (brain_files.cpp), at this position.
        if (key.starts_with("brain."))
            for (int k = 0; k < kMonsterKindCount; ++k)
                if (key.substr(6) == monsterKindName(static_cast<MonsterKind>(k)))
                    level.brainPos[static_cast<std::size_t>(k)] = {lineNo, valueCol};
    }

    void parseMap(Level& level, std::size_t mapLine) {
        // Map rows: every line after `map:` up to the end; trailing blank lines are ignored. Rows are
        // taken verbatim (no comments: '#' is a wall) except a trailing '\r'. All rows must have the
        // same width: a shorter row is an error rather than silently padded, because editors strip
        // trailing spaces and a padded row would change the level without anyone noticing.
        std::size_t first = mapLine + 1;
        std::size_t last = lines_.size();
        while (last > first && trim(lines_[last - 1]).empty()) --last;
        const int mapLineNo = static_cast<int>(mapLine) + 1;
        if (last == first) {
            error(mapLineNo, 1, "empty map: expected map rows after 'map:'");
            return;
        }
        std::vector<std::string_view> rows;
        for (std::size_t n = first; n < last; ++n) {
            std::string_view r = lines_[n];
            if (!r.empty() && r.back() == '\r') r.remove_suffix(1);
            rows.push_back(r);
        }
        const int width = static_cast<int>(rows[0].size());
        const int height = static_cast<int>(rows.size());
        if (width == 0) {
            error(static_cast<int>(first) + 1, 1, "empty map row: expected map characters");
            return;
        }
        level.width = width;
        level.height = height;
        level.tiles.assign(static_cast<std::size_t>(width * height), Tile::Floor);
        MapScan scan;
        for (int r = 0; r < height; ++r) {
            const int lineNo = static_cast<int>(first) + r + 1;
            const std::string_view row = rows[static_cast<std::size_t>(r)];
            if (static_cast<int>(row.size()) != width) {
                const int col = std::min(static_cast<int>(row.size()), width) + 1;
                error(lineNo, col, "ragged map row: " + std::to_string(row.size()) + " columns, expected " +
                                       std::to_string(width) + " like the first row (rows are not padded)");
                continue;
            }
            for (int x = 0; x < width; ++x) placeCell(level, scan, row[static_cast<std::size_t>(x)], x, height - 1 - r, lineNo);
        }
        if (ai::hasErrors(diags_)) return;
        if (scan.heroes == 0) {
            error(mapLineNo, 1, "missing hero start: expected an '@' (or a 'legend c = hero' character) in the map");
            return;
        }
        if (!scan.hasExit) warning(mapLineNo, 1, "no exit 'X' in the map: the level can only end by death or time limit");
    }

    // What the map rows have shown so far, for the checks after the last row.
    struct MapScan {
        int heroes = 0;
        bool hasExit = false;
    };

    // The design warnings (LevelChecks::Design), at the map character of the cell each is about; the
    // level-wide ones at the health_drain value (or hero_health, or the `map:` line).
    void designWarnings(const Level& level, std::size_t mapLine) {
        for (const LevelFinding& f : designFindings(level)) {
            if (f.x >= 0) {
                warning(static_cast<int>(mapLine) + 1 + (level.height - f.y), f.x + 1, f.message);
                continue;
            }
            TextPos at{static_cast<int>(mapLine) + 1, 1};
            for (const char* key : {"hero_health", "health_drain"})
                if (auto it = keyPos_.find(key); it != keyPos_.end() && f.kind == LevelFinding::Kind::Starvation) at = it->second;
            warning(at.line, at.col, f.message);
        }
        std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
            return a.line != b.line ? a.line < b.line : a.col < b.col;
        });
    }

    // One map character at cell (x, y), written on line lineNo at column x + 1.
    void placeCell(Level& level, MapScan& scan, char c, int x, int y, int lineNo) {
        auto it = legend_.find(c);
        if (it == legend_.end()) {
            error(lineNo, x + 1, "unknown map character " + describeChar(c) +
                                     " (expected one of # . @ D k $ f ! X g o t s G O T S = e, space, or a legend entry)");
            return;
        }
        const LegendEntry e = it->second;
        Tile& t = level.tiles[static_cast<std::size_t>(y * level.width + x)];
        switch (e.cell) {
            case Cell::Floor: t = Tile::Floor; break;
            case Cell::Wall: t = Tile::Wall; break;
            case Cell::Door: t = Tile::Door; break;
            case Cell::Exit:
                t = Tile::Exit;
                scan.hasExit = true;
                break;
            case Cell::HeroStart:
                // Up to four, in reading order: the first is player 1's.
                if (scan.heroes == kMaxHeroStarts) {
                    error(lineNo, x + 1, "fifth hero start " + describeChar(c) + " (at most 4: one per player)");
                    break;
                }
                if (scan.heroes++ == 0) {
                    level.heroX = x;
                    level.heroY = y;
                } else {
                    level.moreHeroStarts.push_back({x, y});
                }
                break;
            default: {
                Placement p;
                p.cell = e.cell;
                p.kind = e.kind;
                p.x = x;
                p.y = y;
                level.placements.push_back(p);
                break;
            }
        }
    }

    std::string_view text_;
    std::string_view file_;
    std::vector<std::string_view> lines_;
    std::vector<Diagnostic> diags_;
    std::map<char, LegendEntry> legend_ = defaultLegend();
    LevelChecks checks_;
    std::map<std::string, TextPos> keyPos_;  // where each header key's value starts
};

}  // namespace

LevelParse parseLevel(std::string_view text, std::string_view file, LevelChecks checks) { return Parser(text, file, checks).run(); }

Level withoutOrigin(Level level) {
    level.file.clear();
    level.dependencies.clear();
    level.brainPos = {};
    return level;
}

}  // namespace deixis::game
