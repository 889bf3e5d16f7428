// The one table of level header keys and legend names that the .lvl and Tiled readers and writers share.
#include "level/level_schema.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <iterator>
#include <cstdio>

#include "files/named_path.hpp"
#include "level/monster_kinds.hpp"

namespace deixis::game {

namespace {

// Terrain, the hero and items; then every monster kind's monster and generator, from its row.
constexpr LegendName kFixedNames[] = {
    {"floor", {Cell::Floor, MonsterKind::Grunt}, '.'},
    {"wall", {Cell::Wall, MonsterKind::Grunt}, '#'},
    {"door", {Cell::Door, MonsterKind::Grunt}, 'D'},
    {"exit", {Cell::Exit, MonsterKind::Grunt}, 'X'},
    {"hero", {Cell::HeroStart, MonsterKind::Grunt}, '@'},
    {"key", {Cell::Key, MonsterKind::Grunt}, 'k'},
    {"treasure", {Cell::Treasure, MonsterKind::Grunt}, '$'},
    {"food", {Cell::Food, MonsterKind::Grunt}, 'f'},
    {"potion", {Cell::Potion, MonsterKind::Grunt}, '!'},
    {"block", {Cell::Block, MonsterKind::Grunt}, '='},
    {"egg", {Cell::Egg, MonsterKind::SnoBee}, 'e'},
};
constexpr std::size_t kFixedCount = std::size(kFixedNames);

constexpr std::array<LegendName, kFixedCount + 2 * kMonsterKindCount> kLegendNames = [] {
    std::array<LegendName, kFixedCount + 2 * kMonsterKindCount> a{};
    for (std::size_t i = 0; i < kFixedCount; ++i) a[i] = kFixedNames[i];
    for (int k = 0; k < kMonsterKindCount; ++k) {
        const MonsterKindDef& d = kMonsterKinds[k];
        const auto kind = static_cast<MonsterKind>(k);
        a[kFixedCount + static_cast<std::size_t>(k)] = {d.name, {Cell::Monster, kind}, d.legend};
        a[kFixedCount + kMonsterKindCount + static_cast<std::size_t>(k)] = {d.generatorName, {Cell::Generator, kind}, d.generatorLegend};
    }
    return a;
}();

/// A numeric header key: where its value goes and the accepted range (inclusive).
struct KeySpec {
    const char* key;
    HeaderKeyType type;
    float GameParams::*f = nullptr;
    int GameParams::*i = nullptr;
    float minValue = 0;
    float maxValue = 1e9f;
    const char* meaning = "";  // README's key table (levelKeyTable)
};

const std::vector<KeySpec>& keySpecs() {
    static const std::vector<KeySpec> specs = [] {
        std::vector<KeySpec> s;
        auto f = [&](const char* k, float GameParams::*m, float lo, float hi, const char* meaning) {
            s.push_back({k, HeaderKeyType::Float, m, nullptr, lo, hi, meaning});
        };
        auto i = [&](const char* k, int GameParams::*m, float lo, float hi, const char* meaning) {
            s.push_back({k, HeaderKeyType::Int, nullptr, m, lo, hi, meaning});
        };
        s.push_back({"name", HeaderKeyType::Name});
        s.push_back({"seed", HeaderKeyType::Seed, nullptr, nullptr, 0, 0, "the world RNG seed"});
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
        f("lod_radius", &GameParams::lodRadius, 0, 10000,
          "m; a monster farther than this plus 2 m from every hero leaves the Box2D step and moves on the grid "
          "(no shoves; bolts and sliding ice pass it) until it comes within this radius again (0 = off; see \"Simulation level of detail\")");
        i("velocity_iterations", &GameParams::velocityIterations, 1, 20, "Box2D solver velocity iterations per tick");
        i("position_iterations", &GameParams::positionIterations, 1, 20, "Box2D solver position iterations per tick");
        return s;
    }();
    return specs;
}

const KeySpec* findSpec(std::string_view key) {
    for (const KeySpec& s : keySpecs())
        if (key == s.key) return &s;
    return nullptr;
}

/// The monster kind named by the part of a `brain.<kind>` key after the dot, or -1.
int brainKind(std::string_view kind) {
    for (int k = 0; k < kMonsterKindCount; ++k)
        if (kind == monsterKindName(static_cast<MonsterKind>(k))) return k;
    return -1;
}

std::optional<KeyProblem> valueProblem(std::string message) { return KeyProblem{false, std::move(message)}; }

std::span<const std::string_view> kindNames() {
    static const auto names = [] {
        std::array<std::string_view, kMonsterKindCount> n{};
        for (int k = 0; k < kMonsterKindCount; ++k) n[static_cast<std::size_t>(k)] = monsterKindName(static_cast<MonsterKind>(k));
        return n;
    }();
    return names;
}

/// A bound as the messages and README show it: integers exactly, floats as %g.
std::string showBound(const KeySpec& s, float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, s.type == HeaderKeyType::Int ? "%.0f" : "%g", static_cast<double>(v));
    return buf;
}

std::string showRange(const KeySpec& s) {
    if (s.type == HeaderKeyType::Seed) return "0..18446744073709551615";
    return showBound(s, s.minValue) + ".." + showBound(s, s.maxValue);
}

std::optional<KeyProblem> parseFloat(const KeySpec& s, std::string_view key, std::string_view value, float& out) {
    float v = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    const bool whole = ptr == value.data() + value.size();
    if (!(ec == std::errc::result_out_of_range && whole) && (ec != std::errc() || !whole || !(v == v)))
        return valueProblem("bad number " + quoteToken(value) + " for " + std::string(key) +
                            ": expected a decimal number in " + showRange(s));
    if (ec == std::errc::result_out_of_range || v < s.minValue || v > s.maxValue)
        return valueProblem(std::string(key) + " = " + clipToken(value) + " is out of range (expected " + showRange(s) + ")");
    out = v;
    return std::nullopt;
}

std::optional<KeyProblem> parseInt(const KeySpec& s, std::string_view key, std::string_view value, int& out) {
    long long v = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    const bool whole = ptr == value.data() + value.size();
    if (!(ec == std::errc::result_out_of_range && whole) && (ec != std::errc() || !whole))
        return valueProblem("bad number " + quoteToken(value) + " for " + std::string(key) + ": expected an integer in " +
                            showRange(s));
    if (ec == std::errc::result_out_of_range || static_cast<double>(v) < s.minValue || static_cast<double>(v) > s.maxValue)
        return valueProblem(std::string(key) + " = " + clipToken(value) + " is out of range (expected " + showRange(s) + ")");
    out = static_cast<int>(v);
    return std::nullopt;
}

}  // namespace

std::span<const LegendName> legendNames() { return kLegendNames; }

const LegendName* findLegendName(std::string_view name) {
    for (const LegendName& e : kLegendNames)
        if (name == e.name) return &e;
    return nullptr;
}

const LegendName& legendNameOf(Cell cell, MonsterKind kind) {
    for (const LegendName& e : kLegendNames)
        if (e.entry.cell == cell && (e.entry.kind == kind || (cell != Cell::Monster && cell != Cell::Generator)))
            return e;
    return kLegendNames[0];
}

std::string legendNameList() {
    std::string out;
    for (const LegendName& e : kLegendNames) out += std::string(out.empty() ? "" : ", ") + e.name;
    return out;
}

std::optional<HeaderKeyType> headerKeyType(std::string_view key) {
    if (key.starts_with("brain.")) {
        if (brainKind(key.substr(6)) < 0) return std::nullopt;
        return HeaderKeyType::Brain;
    }
    if (const KeySpec* s = findSpec(key)) return s->type;
    return std::nullopt;
}

std::optional<std::pair<double, double>> headerKeyRange(std::string_view key) {
    const KeySpec* s = findSpec(key);
    if (!s || (s->type != HeaderKeyType::Float && s->type != HeaderKeyType::Int)) return std::nullopt;
    return std::make_pair(static_cast<double>(s->minValue), static_cast<double>(s->maxValue));
}

double headerKeyValue(const Level& level, std::string_view key) {
    const KeySpec* s = findSpec(key);
    if (!s) return 0;
    if (s->type == HeaderKeyType::Float) return static_cast<double>(level.params.*(s->f));
    if (s->type == HeaderKeyType::Int) return static_cast<double>(level.params.*(s->i));
    return 0;
}

std::optional<KeyProblem> setHeaderKey(Level& level, std::string_view key, std::string_view value) {
    if (key.starts_with("brain.")) {
        const int k = brainKind(key.substr(6));
        if (k < 0) {
            const std::string near = nearestName(key.substr(6), kindNames());
            return KeyProblem{true, "unknown monster kind " + quoteToken(key.substr(6)) +
                                        (near.empty() ? " (expected grunt, ghost, thief or snobee)" : " (did you mean " + near + "?)")};
        }
        // What the text alone rules out (an absolute path, ...) is an error of the level itself; where a
        // relative path leads is checked when the brain is loaded (brain_files.cpp).
        if (const std::string why = namedPathTextError(value); !why.empty()) return valueProblem(std::string(key) + ": " + why);
        level.brains[static_cast<std::size_t>(k)] = std::string(value);
        return std::nullopt;
    }
    const KeySpec* s = findSpec(key);
    if (!s) {
        const std::string near = nearestName(key, headerKeyNames());
        return KeyProblem{true, "unknown key " + quoteToken(key) +
                                    (near.empty() ? " (expected name, seed, time_limit, hero_speed, monster_speed, "
                                                    "perception_radius, wm_slots, brain.<kind>, ... see README)"
                                                  : " (did you mean " + near + "?)")};
    }
    switch (s->type) {
        case HeaderKeyType::Name: level.name = std::string(value); return std::nullopt;
        case HeaderKeyType::Seed: {
            std::uint64_t v = 0;
            auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
            if (ec != std::errc() || ptr != value.data() + value.size())
                return valueProblem("bad number " + quoteToken(value) + " for seed: expected an integer in " + showRange(*s));
            level.params.seed = v;
            return std::nullopt;
        }
        case HeaderKeyType::Int: return parseInt(*s, key, value, level.params.*(s->i));
        case HeaderKeyType::Float: return parseFloat(*s, key, value, level.params.*(s->f));
        case HeaderKeyType::Brain: break;
    }
    return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> headerValues(const Level& level) {
    std::vector<std::pair<std::string, std::string>> out;
    const GameParams defaults;
    for (const KeySpec& s : keySpecs()) {
        switch (s.type) {
            case HeaderKeyType::Name:
                if (!level.name.empty()) out.emplace_back(s.key, level.name);
                break;
            case HeaderKeyType::Seed:
                if (level.params.seed != defaults.seed) out.emplace_back(s.key, std::to_string(level.params.seed));
                break;
            case HeaderKeyType::Int:
                if (level.params.*(s.i) != defaults.*(s.i)) out.emplace_back(s.key, std::to_string(level.params.*(s.i)));
                break;
            case HeaderKeyType::Float:
                if (level.params.*(s.f) != defaults.*(s.f)) out.emplace_back(s.key, floatText(level.params.*(s.f)));
                break;
            case HeaderKeyType::Brain: break;
        }
    }
    for (int k = 0; k < kMonsterKindCount; ++k)
        if (!level.brains[static_cast<std::size_t>(k)].empty())
            out.emplace_back(std::string("brain.") + monsterKindName(static_cast<MonsterKind>(k)),
                             level.brains[static_cast<std::size_t>(k)]);
    return out;
}

std::optional<HeaderKeyType> objectPropertyType(Cell cell, std::string_view name) {
    if (cell != Cell::Generator) return std::nullopt;
    if (name == "interval") return HeaderKeyType::Float;
    if (name == "cap") return HeaderKeyType::Int;
    return std::nullopt;
}

std::optional<KeyProblem> setObjectProperty(Placement& placement, std::string_view name, std::string_view value) {
    if (!objectPropertyType(placement.cell, name)) {
        constexpr std::string_view kGeneratorProperties[] = {"interval", "cap"};
        const std::string near = placement.cell == Cell::Generator ? nearestName(name, kGeneratorProperties) : std::string();
        return KeyProblem{true, "unknown property " + quoteToken(name) + " for a " +
                                    legendNameOf(placement.cell, placement.kind).name +
                                    (placement.cell != Cell::Generator ? " (it takes no properties)"
                                     : near.empty()                    ? " (expected interval or cap)"
                                                                       : " (did you mean " + near + "?)")};
    }
    if (name == "interval") {
        float v = 0;
        if (auto p = parseFloat(*findSpec("generator_interval"), name, value, v)) return p;
        placement.generatorInterval = v;
    } else {
        int v = 0;
        if (auto p = parseInt(*findSpec("generator_cap"), name, value, v)) return p;
        placement.generatorCap = v;
    }
    return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> objectProperties(const Placement& placement) {
    std::vector<std::pair<std::string, std::string>> out;
    if (placement.generatorInterval) out.emplace_back("interval", floatText(*placement.generatorInterval));
    if (placement.generatorCap) out.emplace_back("cap", std::to_string(*placement.generatorCap));
    return out;
}

std::string floatText(float v) {
    char buf[64];
    // Fixed notation, shortest digits that round-trip: "86400" and "0.05", never "1e+05" in a header.
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    return ec == std::errc() ? std::string(buf, ptr) : std::string("0");
}

namespace {

/// Bytes of the UTF-8 character starting at text[i] (1 for a byte that starts none).
std::size_t characterBytes(std::string_view text, std::size_t i) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t n = lead < 0xC2 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : lead < 0xF5 ? 4 : 1;
    if (i + n > text.size()) return 1;
    for (std::size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 1;
    return n;
}

char lowerAscii(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (lowerAscii(a[i]) != lowerAscii(b[i])) return false;
    return true;
}

/// Edits from a to b, ignoring case: insertions, deletions, changes and swaps of two neighbours
/// (optimal string alignment).
std::size_t editDistance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> d((n + 1) * (m + 1));
    auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
    for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
    for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = lowerAscii(a[i - 1]) == lowerAscii(b[j - 1]) ? 0 : 1;
            std::size_t best = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
            if (i > 1 && j > 1 && lowerAscii(a[i - 1]) == lowerAscii(b[j - 2]) && lowerAscii(a[i - 2]) == lowerAscii(b[j - 1]))
                best = std::min(best, at(i - 2, j - 2) + 1);
            at(i, j) = best;
        }
    return at(n, m);
}

}  // namespace

std::string quoteToken(std::string_view token) { return "'" + clipToken(token) + "'"; }

std::string clipToken(std::string_view token) {
    std::string out;
    std::size_t columns = 0;
    for (std::size_t i = 0; i < token.size();) {
        const std::size_t n = characterBytes(token, i);
        const std::string shown = ai::printable(token.substr(i, n));
        const std::size_t width = shown.find('\\') == std::string::npos ? 1 : shown.size();
        if (columns + width > kEchoColumns) {
            out += "...";
            break;
        }
        out.append(token.substr(i, n));
        columns += width;
        i += n;
    }
    return out;
}

std::string nearestName(std::string_view word, std::span<const std::string_view> names) {
    constexpr std::size_t kLongest = 64;  // beyond that a word is garbage, not a typo (and edits cost n*m)
    if (word.empty() || word.size() > kLongest) return {};
    for (const std::string_view name : names)
        if (name == word) return {};
    for (const std::string_view name : names)
        if (equalIgnoringCase(name, word)) return std::string(name);
    const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
    std::string_view best;
    std::size_t bestDistance = allowed + 1;
    for (const std::string_view name : names) {
        const std::size_t d = editDistance(word, name);
        if (d < bestDistance) {
            bestDistance = d;
            best = name;
        }
    }
    return std::string(best);
}

std::vector<std::string_view> headerKeyNames() {
    std::vector<std::string_view> out;
    static const std::vector<std::string> brainKeys = [] {
        std::vector<std::string> keys;
        for (int k = 0; k < kMonsterKindCount; ++k) keys.push_back(std::string("brain.") + monsterKindName(static_cast<MonsterKind>(k)));
        return keys;
    }();
    for (const KeySpec& s : keySpecs()) out.push_back(s.key);
    for (const std::string& key : brainKeys) out.push_back(key);
    return out;
}

std::vector<std::string_view> legendNameViews() {
    std::vector<std::string_view> out;
    for (const LegendName& e : kLegendNames) out.push_back(e.name);
    return out;
}

std::string levelKeyTable() {
    const GameParams defaults;
    std::string out = "| key | accepted range | default | meaning |\n| --- | --- | --- | --- |\n";
    for (const KeySpec& s : keySpecs()) {
        if (s.type == HeaderKeyType::Name) continue;
        const std::string value = s.type == HeaderKeyType::Seed ? std::to_string(defaults.seed)
                                  : s.type == HeaderKeyType::Int ? std::to_string(defaults.*(s.i))
                                                                 : showBound(s, defaults.*(s.f));
        out += std::string("| `") + s.key + "` | " + showRange(s) + " | " + value + " | " + s.meaning + " |\n";
    }
    return out;
}

}  // namespace deixis::game
