// Level file parser: header `key = value` lines, `legend c = name` overrides, then `map:` and the ASCII map.
#include "level/level.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <deque>
#include <map>

#include "files/named_path.hpp"

namespace deixis::game {

using ai::Diagnostic;
using ai::Severity;

const char* monsterKindName(MonsterKind kind) {
    switch (kind) {
        case MonsterKind::Grunt: return "grunt";
        case MonsterKind::Ghost: return "ghost";
        case MonsterKind::Thief: return "thief";
        case MonsterKind::SnoBee: return "snobee";
    }
    return "grunt";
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

/// Legend names accepted on the right of `legend c = name`.
struct NamedEntry {
    const char* name;
    LegendEntry entry;
};
constexpr NamedEntry kLegendNames[] = {
    {"floor", {Cell::Floor, MonsterKind::Grunt}},
    {"wall", {Cell::Wall, MonsterKind::Grunt}},
    {"door", {Cell::Door, MonsterKind::Grunt}},
    {"exit", {Cell::Exit, MonsterKind::Grunt}},
    {"hero", {Cell::HeroStart, MonsterKind::Grunt}},
    {"key", {Cell::Key, MonsterKind::Grunt}},
    {"treasure", {Cell::Treasure, MonsterKind::Grunt}},
    {"food", {Cell::Food, MonsterKind::Grunt}},
    {"potion", {Cell::Potion, MonsterKind::Grunt}},
    {"block", {Cell::Block, MonsterKind::Grunt}},
    {"egg", {Cell::Egg, MonsterKind::SnoBee}},
    {"grunt", {Cell::Monster, MonsterKind::Grunt}},
    {"ghost", {Cell::Monster, MonsterKind::Ghost}},
    {"thief", {Cell::Monster, MonsterKind::Thief}},
    {"snobee", {Cell::Monster, MonsterKind::SnoBee}},
    {"generator.grunt", {Cell::Generator, MonsterKind::Grunt}},
    {"generator.ghost", {Cell::Generator, MonsterKind::Ghost}},
    {"generator.thief", {Cell::Generator, MonsterKind::Thief}},
    {"generator.snobee", {Cell::Generator, MonsterKind::SnoBee}},
};

std::map<char, LegendEntry> defaultLegend() {
    std::map<char, LegendEntry> l;
    l['#'] = {Cell::Wall, MonsterKind::Grunt};
    l['.'] = {Cell::Floor, MonsterKind::Grunt};
    l[' '] = {Cell::Floor, MonsterKind::Grunt};
    l['@'] = {Cell::HeroStart, MonsterKind::Grunt};
    l['D'] = {Cell::Door, MonsterKind::Grunt};
    l['k'] = {Cell::Key, MonsterKind::Grunt};
    l['$'] = {Cell::Treasure, MonsterKind::Grunt};
    l['f'] = {Cell::Food, MonsterKind::Grunt};
    l['!'] = {Cell::Potion, MonsterKind::Grunt};
    l['X'] = {Cell::Exit, MonsterKind::Grunt};
    l['g'] = {Cell::Monster, MonsterKind::Grunt};
    l['o'] = {Cell::Monster, MonsterKind::Ghost};
    l['t'] = {Cell::Monster, MonsterKind::Thief};
    l['s'] = {Cell::Monster, MonsterKind::SnoBee};
    l['G'] = {Cell::Generator, MonsterKind::Grunt};
    l['O'] = {Cell::Generator, MonsterKind::Ghost};
    l['T'] = {Cell::Generator, MonsterKind::Thief};
    l['S'] = {Cell::Generator, MonsterKind::SnoBee};
    l['='] = {Cell::Block, MonsterKind::Grunt};
    l['e'] = {Cell::Egg, MonsterKind::SnoBee};
    return l;
}

/// A numeric header key: where its value goes, the range the parser accepts, and what it means. This
/// table is the one place the ranges live: the parser enforces it and levelKeyTable() prints it for README.
struct KeySpec {
    const char* key;
    enum Type { Float, Int, U64 } type;
    float GameParams::*f = nullptr;
    int GameParams::*i = nullptr;
    double minValue = 0;  // inclusive bounds (ints and floats; U64 takes every 64-bit value)
    double maxValue = 0;
    const char* meaning = "";
};

const std::vector<KeySpec>& keySpecs() {
    static const std::vector<KeySpec> specs = [] {
        std::vector<KeySpec> s;
        auto f = [&](const char* k, float GameParams::*m, double lo, double hi, const char* meaning) {
            s.push_back({k, KeySpec::Float, m, nullptr, lo, hi, meaning});
        };
        auto i = [&](const char* k, int GameParams::*m, double lo, double hi, const char* meaning) {
            s.push_back({k, KeySpec::Int, nullptr, m, lo, hi, meaning});
        };
        s.push_back({"seed", KeySpec::U64, nullptr, nullptr, 0, 18446744073709551615.0, "the world RNG seed"});
        f("time_limit", &GameParams::timeLimit, 0, 86400, "seconds until time is up (0 = no limit)");
        f("hero_speed", &GameParams::heroSpeed, 0.1f, 50, "m/s");
        f("hero_accel", &GameParams::heroAccel, 0.1f, 1000, "m/s², how fast the hero's velocity follows the stick");
        f("hero_radius", &GameParams::heroRadius, 0.1f, 0.49f, "m");
        i("hero_health", &GameParams::heroHealth, 1, 100000, "starting hit points");
        i("hero_max_health", &GameParams::heroMaxHealth, 1, 100000, "food cannot raise health above this");
        f("health_drain", &GameParams::healthDrain, 0, 1000, "hit points lost per second, just for living");
        f("monster_speed", &GameParams::monsterSpeed, 0, 50, "m/s (grunt; other kinds scale it)");
        f("monster_radius", &GameParams::monsterRadius, 0.1f, 0.49f, "m");
        f("perception_radius", &GameParams::perceptionRadius, 0, 1000, "m, how far monsters notice things");
        i("wm_slots", &GameParams::wmSlots, 1, 64, "working-memory slots per monster");
        i("monster_damage", &GameParams::monsterDamage, 0, 100000, "hit points per melee hit");
        f("monster_hit_interval", &GameParams::monsterHitInterval, 0, 3600, "seconds between two hits of one monster");
        i("ghost_damage", &GameParams::ghostDamage, 0, 100000, "hit points when a ghost touches the hero (it dies)");
        f("bolt_speed", &GameParams::boltSpeed, 0.5f, 100, "m/s");
        f("bolt_range", &GameParams::boltRange, 0.1f, 1000, "m before a bolt fizzles");
        f("fire_interval", &GameParams::fireInterval, 0, 3600, "seconds between two shots");
        i("bolt_damage", &GameParams::boltDamage, 0, 100000, "hit points per bolt");
        i("treasure_score", &GameParams::treasureScore, -1000000, 1000000, "points per treasure");
        i("kill_score", &GameParams::killScore, -1000000, 1000000, "points per monster shot or crushed");
        i("generator_score", &GameParams::generatorScore, -1000000, 1000000, "points per generator destroyed");
        i("food_health", &GameParams::foodHealth, 0, 100000, "hit points a food item restores");
        f("potion_time", &GameParams::potionTime, 0, 3600, "seconds the hero stays powered");
        f("generator_interval", &GameParams::generatorInterval, 0.05f, 3600, "seconds between two spawns of a generator");
        i("generator_cap", &GameParams::generatorCap, 0, 10000, "live monsters per generator at most");
        i("generator_health", &GameParams::generatorHealth, 1, 100000, "bolts to destroy a generator");
        f("block_speed", &GameParams::blockSpeed, 0.5f, 60, "m/s of a sliding ice block");
        f("egg_hatch", &GameParams::eggHatch, 0, 3600, "seconds until an egg hatches a sno-bee");
        return s;
    }();
    return specs;
}

/// A bound or default as the table and the messages show it: integers exactly, floats as %g.
std::string showNumber(const KeySpec& s, double v) {
    if (s.type == KeySpec::U64) return v >= 1e19 ? "18446744073709551615" : std::to_string(static_cast<std::uint64_t>(v));
    char buf[32];
    std::snprintf(buf, sizeof buf, s.type == KeySpec::Int ? "%.0f" : "%g", v);
    return buf;
}

std::string showRange(const KeySpec& s) { return showNumber(s, s.minValue) + ".." + showNumber(s, s.maxValue); }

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
    Parser(std::string_view text, std::string_view file) : text_(ai::withoutByteOrderMark(text)), file_(file) {}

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
                error(lineNo, keyCol, "duplicate key '" + keyStr + "' (first set on line " + std::to_string(it->second) + ")");
                continue;
            }
            seen[keyStr] = lineNo;
            if (value.empty()) {
                error(lineNo, valueCol, "expected a value after '" + keyStr + " ='");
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
        for (const NamedEntry& e : kLegendNames) {
            if (name == e.name) {
                if (c == ' ') {
                    error(lineNo, charCol, "the space character always means floor");
                    return;
                }
                legend_[c] = e.entry;
                return;
            }
        }
        std::string expected;
        for (const NamedEntry& e : kLegendNames) expected += std::string(expected.empty() ? "" : ", ") + e.name;
        error(lineNo, nameCol, "unknown legend name '" + std::string(name) + "' (expected one of: " + expected + ")");
    }

    void setKey(Level& level, const std::string& key, std::string_view value, int lineNo, int keyCol, int valueCol) {
        if (key == "name") {
            level.name = std::string(value);
            return;
        }
        if (key.starts_with("brain.")) {
            setBrain(level, key, value, lineNo, keyCol, valueCol);
            return;
        }
        for (const KeySpec& s : keySpecs())
            if (key == s.key) return setNumber(level, s, value, lineNo, valueCol);
        error(lineNo, keyCol, "unknown key '" + key + "' (expected name, seed, time_limit, hero_speed, monster_speed, "
                              "perception_radius, wm_slots, brain.<kind>, ... see README)");
    }

    void setBrain(Level& level, const std::string& key, std::string_view value, int lineNo, int keyCol, int valueCol) {
        const std::string kind = key.substr(6);
        for (int k = 0; k < kMonsterKindCount; ++k) {
            if (kind != monsterKindName(static_cast<MonsterKind>(k))) continue;
            // What the text alone rules out (an absolute path, ...) is an error of the level itself; where
            // a relative path leads is checked when the brain is loaded (brain_files.cpp), at this position.
            if (const std::string why = namedPathTextError(value); !why.empty()) {
                error(lineNo, valueCol, key + ": " + why);
                return;
            }
            level.brains[static_cast<std::size_t>(k)] = std::string(value);
            level.brainPos[static_cast<std::size_t>(k)] = {lineNo, valueCol};
            return;
        }
        error(lineNo, keyCol + 6, "unknown monster kind '" + kind + "' (expected grunt, ghost, thief or snobee)");
    }

    void setNumber(Level& level, const KeySpec& s, std::string_view value, int lineNo, int valueCol) {
        const char* first = value.data();
        const char* last = value.data() + value.size();
        const std::string key = s.key;
        auto bad = [&](const char* expected) {
            error(lineNo, valueCol, "bad number '" + std::string(value) + "' for " + key + ": expected " + expected + " in " +
                                        showRange(s));
        };
        auto outOfRange = [&] {
            error(lineNo, valueCol, key + " = " + std::string(value) + " is out of range (expected " + showRange(s) + ")");
        };
        switch (s.type) {
            case KeySpec::U64: {
                std::uint64_t v = 0;
                auto [ptr, ec] = std::from_chars(first, last, v);
                if (ec != std::errc() || ptr != last) return bad("an integer");
                level.params.seed = v;
                return;
            }
            case KeySpec::Int: {
                long long v = 0;
                auto [ptr, ec] = std::from_chars(first, last, v);
                if (ec == std::errc::result_out_of_range && ptr == last) return outOfRange();
                if (ec != std::errc() || ptr != last) return bad("an integer");
                if (static_cast<double>(v) < s.minValue || static_cast<double>(v) > s.maxValue) return outOfRange();
                level.params.*(s.i) = static_cast<int>(v);
                return;
            }
            case KeySpec::Float: {
                float v = 0;
                auto [ptr, ec] = std::from_chars(first, last, v);
                if (ec == std::errc::result_out_of_range && ptr == last) return outOfRange();
                if (ec != std::errc() || ptr != last || !(v == v)) return bad("a decimal number");
                if (v < s.minValue || v > s.maxValue) return outOfRange();
                level.params.*(s.f) = v;
                return;
            }
        }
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
            readRow(level, row, lineNo, height - 1 - r, scan);
        }
        if (ai::hasErrors(diags_)) return;
        if (!scan.hero) {
            error(mapLineNo, 1, "missing hero start: expected one '@' (or a 'legend c = hero' character) in the map");
            return;
        }
        if (scan.exits.empty()) {
            warning(mapLineNo, 1, "no exit 'X' in the map: the level can only end by death or time limit");
            return;
        }
        warnUnreachableExits(level, scan.exits);
    }

    struct CellPosLite {
        int x, y, line, col;
    };

    /// What the rows read so far hold beyond tiles and placements.
    struct MapScan {
        bool hero = false;
        std::vector<CellPosLite> exits;
    };

    /// One map row of the level's width, text line lineNo, tile row y.
    void readRow(Level& level, std::string_view row, int lineNo, int y, MapScan& scan) {
        for (int x = 0; x < level.width; ++x) {
            const char c = row[static_cast<std::size_t>(x)];
            auto it = legend_.find(c);
            if (it == legend_.end()) {
                error(lineNo, x + 1, "unknown map character " + describeChar(c) +
                                         " (expected one of # . @ D k $ f ! X g o t s G O T S = e, space, or a legend entry)");
                continue;
            }
            const LegendEntry e = it->second;
            Tile& t = level.tiles[static_cast<std::size_t>(y * level.width + x)];
            switch (e.cell) {
                case Cell::Floor: t = Tile::Floor; break;
                case Cell::Wall: t = Tile::Wall; break;
                case Cell::Door: t = Tile::Door; break;
                case Cell::Exit:
                    t = Tile::Exit;
                    scan.exits.push_back({x, y, lineNo, x + 1});
                    break;
                case Cell::HeroStart:
                    if (scan.hero) {
                        error(lineNo, x + 1, "second hero start " + describeChar(c) + " (expected exactly one)");
                        break;
                    }
                    scan.hero = true;
                    level.heroX = x;
                    level.heroY = y;
                    break;
                default: level.placements.push_back({e.cell, e.kind, x, y}); break;
            }
        }
    }

    void warnUnreachableExits(const Level& level, const std::vector<CellPosLite>& exits) {
        // Flood fill from the hero over everything but walls; doors count as passable (keys may exist)
        // and ice blocks as passable (they can be pushed away or broken).
        const int w = level.width, h = level.height;
        std::vector<std::uint8_t> seen(static_cast<std::size_t>(w * h), 0);
        std::deque<int> q;
        q.push_back(level.heroY * w + level.heroX);
        seen[static_cast<std::size_t>(q.front())] = 1;
        while (!q.empty()) {
            const int i = q.front();
            q.pop_front();
            const int x = i % w, y = i / w;
            const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
            for (int k = 0; k < 4; ++k) {
                const int nx = x + dx[k], ny = y + dy[k];
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                const int j = ny * w + nx;
                if (seen[static_cast<std::size_t>(j)] || level.tile(nx, ny) == Tile::Wall) continue;
                seen[static_cast<std::size_t>(j)] = 1;
                q.push_back(j);
            }
        }
        bool any = false;
        for (const CellPosLite& e : exits) any = any || seen[static_cast<std::size_t>(e.y * w + e.x)];
        if (!any)
            for (const CellPosLite& e : exits)
                warning(e.line, e.col, "exit is unreachable from the hero start (walls all around it)");
    }

    std::string_view text_;
    std::string_view file_;
    std::vector<std::string_view> lines_;
    std::vector<Diagnostic> diags_;
    std::map<char, LegendEntry> legend_ = defaultLegend();
};

}  // namespace

LevelParse parseLevel(std::string_view text, std::string_view file) { return Parser(text, file).run(); }

std::string levelKeyTable() {
    const GameParams defaults;
    std::string out = "| key | accepted range | default | meaning |\n| --- | --- | --- | --- |\n";
    for (const KeySpec& s : keySpecs()) {
        const double value = s.type == KeySpec::U64 ? static_cast<double>(defaults.seed)
                             : s.type == KeySpec::Int ? defaults.*(s.i)
                                                      : static_cast<double>(defaults.*(s.f));
        out += std::string("| `") + s.key + "` | " + showRange(s) + " | " + showNumber(s, value) + " | " + s.meaning + " |\n";
    }
    return out;
}

}  // namespace deixis::game
