// The one table of level header keys and legend names that the .lvl and Tiled readers and writers share.
#include "level/level_schema.hpp"

#include <charconv>
#include <cstdio>

namespace deixis::game {

namespace {

constexpr LegendName kLegendNames[] = {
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
    {"grunt", {Cell::Monster, MonsterKind::Grunt}, 'g'},
    {"ghost", {Cell::Monster, MonsterKind::Ghost}, 'o'},
    {"thief", {Cell::Monster, MonsterKind::Thief}, 't'},
    {"snobee", {Cell::Monster, MonsterKind::SnoBee}, 's'},
    {"generator.grunt", {Cell::Generator, MonsterKind::Grunt}, 'G'},
    {"generator.ghost", {Cell::Generator, MonsterKind::Ghost}, 'O'},
    {"generator.thief", {Cell::Generator, MonsterKind::Thief}, 'T'},
    {"generator.snobee", {Cell::Generator, MonsterKind::SnoBee}, 'S'},
};

/// A numeric header key: where its value goes and the accepted range (inclusive).
struct KeySpec {
    const char* key;
    HeaderKeyType type;
    float GameParams::*f = nullptr;
    int GameParams::*i = nullptr;
    float minValue = 0;
    float maxValue = 1e9f;
};

const std::vector<KeySpec>& keySpecs() {
    static const std::vector<KeySpec> specs = [] {
        std::vector<KeySpec> s;
        auto f = [&](const char* k, float GameParams::*m, float lo, float hi) {
            s.push_back({k, HeaderKeyType::Float, m, nullptr, lo, hi});
        };
        auto i = [&](const char* k, int GameParams::*m, float lo, float hi) {
            s.push_back({k, HeaderKeyType::Int, nullptr, m, lo, hi});
        };
        s.push_back({"name", HeaderKeyType::Name});
        s.push_back({"seed", HeaderKeyType::Seed});
        f("time_limit", &GameParams::timeLimit, 0, 86400);
        f("hero_speed", &GameParams::heroSpeed, 0.1f, 50);
        f("hero_accel", &GameParams::heroAccel, 0.1f, 1000);
        f("hero_radius", &GameParams::heroRadius, 0.1f, 0.49f);
        i("hero_health", &GameParams::heroHealth, 1, 100000);
        i("hero_max_health", &GameParams::heroMaxHealth, 1, 100000);
        f("health_drain", &GameParams::healthDrain, 0, 1000);
        f("monster_speed", &GameParams::monsterSpeed, 0, 50);
        f("monster_radius", &GameParams::monsterRadius, 0.1f, 0.49f);
        f("perception_radius", &GameParams::perceptionRadius, 0, 1000);
        i("wm_slots", &GameParams::wmSlots, 1, 64);
        i("monster_damage", &GameParams::monsterDamage, 0, 100000);
        f("monster_hit_interval", &GameParams::monsterHitInterval, 0, 3600);
        i("ghost_damage", &GameParams::ghostDamage, 0, 100000);
        f("bolt_speed", &GameParams::boltSpeed, 0.5f, 100);
        f("bolt_range", &GameParams::boltRange, 0.1f, 1000);
        f("fire_interval", &GameParams::fireInterval, 0, 3600);
        i("bolt_damage", &GameParams::boltDamage, 0, 100000);
        i("treasure_score", &GameParams::treasureScore, -1000000, 1000000);
        i("kill_score", &GameParams::killScore, -1000000, 1000000);
        i("generator_score", &GameParams::generatorScore, -1000000, 1000000);
        i("food_health", &GameParams::foodHealth, 0, 100000);
        f("potion_time", &GameParams::potionTime, 0, 3600);
        f("generator_interval", &GameParams::generatorInterval, 0.05f, 3600);
        i("generator_cap", &GameParams::generatorCap, 0, 10000);
        i("generator_health", &GameParams::generatorHealth, 1, 100000);
        f("block_speed", &GameParams::blockSpeed, 0.5f, 60);
        f("egg_hatch", &GameParams::eggHatch, 0, 3600);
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

std::optional<KeyProblem> parseFloat(const KeySpec& s, std::string_view key, std::string_view value, float& out) {
    float v = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size() || !(v == v))
        return valueProblem("bad number '" + std::string(value) + "' for " + std::string(key) + ": expected a decimal number");
    if (v < s.minValue || v > s.maxValue) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " is out of range (expected %g..%g)", static_cast<double>(s.minValue),
                      static_cast<double>(s.maxValue));
        return valueProblem(std::string(key) + " = " + std::string(value) + buf);
    }
    out = v;
    return std::nullopt;
}

std::optional<KeyProblem> parseInt(const KeySpec& s, std::string_view key, std::string_view value, int& out) {
    long long v = 0;
    auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size())
        return valueProblem("bad number '" + std::string(value) + "' for " + std::string(key) + ": expected an integer");
    if (static_cast<double>(v) < s.minValue || static_cast<double>(v) > s.maxValue)
        return valueProblem(std::string(key) + " = " + std::string(value) + " is out of range (expected " +
                            std::to_string(static_cast<long long>(s.minValue)) + ".." +
                            std::to_string(static_cast<long long>(s.maxValue)) + ")");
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

std::optional<KeyProblem> setHeaderKey(Level& level, std::string_view key, std::string_view value) {
    if (key.starts_with("brain.")) {
        const int k = brainKind(key.substr(6));
        if (k < 0)
            return KeyProblem{true, "unknown monster kind '" + std::string(key.substr(6)) +
                                        "' (expected grunt, ghost, thief or snobee)"};
        level.brains[static_cast<std::size_t>(k)] = std::string(value);
        return std::nullopt;
    }
    const KeySpec* s = findSpec(key);
    if (!s)
        return KeyProblem{true, "unknown key '" + std::string(key) +
                                    "' (expected name, seed, time_limit, hero_speed, monster_speed, "
                                    "perception_radius, wm_slots, brain.<kind>, ... see README)"};
    switch (s->type) {
        case HeaderKeyType::Name: level.name = std::string(value); return std::nullopt;
        case HeaderKeyType::Seed: {
            std::uint64_t v = 0;
            auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
            if (ec != std::errc() || ptr != value.data() + value.size())
                return valueProblem("bad number '" + std::string(value) + "' for seed: expected a non-negative integer");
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
    if (!objectPropertyType(placement.cell, name))
        return KeyProblem{true, "unknown property '" + std::string(name) + "' for a " +
                                    legendNameOf(placement.cell, placement.kind).name +
                                    (placement.cell == Cell::Generator ? " (expected interval or cap)"
                                                                       : " (it takes no properties)")};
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

}  // namespace deixis::game
