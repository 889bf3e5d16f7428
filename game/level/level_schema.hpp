// What a level may say, in one table for every file format: header keys (types, ranges) and legend names.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "level/level.hpp"

namespace deixis::game {

/// One name a map cell can stand for: `legend c = name` in .lvl files, a tile or object class in Tiled
/// maps. The order of legendNames() is the tile order of the shipped Tiled tileset (tile id = index).
struct LegendName {
    const char* name;   // "wall", "generator.ghost", ...
    LegendEntry entry;  // what it places
    char symbol;        // its character in the default .lvl legend
};

/// Every legend name, terrain first (floor, wall, door, exit), then hero, items, monsters, generators.
std::span<const LegendName> legendNames();
/// The entry called `name`, or nullptr.
const LegendName* findLegendName(std::string_view name);
/// The legend name of a cell meaning (Monster and Generator by kind).
const LegendName& legendNameOf(Cell cell, MonsterKind kind);
/// "floor, wall, door, ..." for "expected one of" messages.
std::string legendNameList();

/// How a header key's value is written.
enum class HeaderKeyType { Name, Seed, Float, Int, Brain };

/// The type of a header key (`brain.<kind>` included), or nullopt when there is no such key.
std::optional<HeaderKeyType> headerKeyType(std::string_view key);

/// Why a key/value pair was refused, and whether the key itself (unknown) or its value is at fault.
struct KeyProblem {
    bool atKey = false;
    std::string message;
};

/// Sets header `key` to the text `value` (as written in a .lvl file or a Tiled property) in `level`,
/// checking the number syntax and range. nullopt when accepted.
std::optional<KeyProblem> setHeaderKey(Level& level, std::string_view key, std::string_view value);

/// The header of `level` as (key, value) pairs that setHeaderKey reads back to the same level: the
/// name, every parameter that differs from GameParams' default (header-key order), then brain.<kind>.
std::vector<std::pair<std::string, std::string>> headerValues(const Level& level);

/// Names of the per-object properties a placement may carry (Tiled objects): "interval" and "cap" on
/// generators. The type a property takes, or nullopt when `cell` has no property called `name`.
std::optional<HeaderKeyType> objectPropertyType(Cell cell, std::string_view name);
/// Sets a per-object property (see objectPropertyType) from its text; range-checked like the header key
/// it overrides (interval: generator_interval, cap: generator_cap). nullopt when accepted.
std::optional<KeyProblem> setObjectProperty(Placement& placement, std::string_view name, std::string_view value);
/// The per-object properties `placement` carries, as (name, value text) pairs.
std::vector<std::pair<std::string, std::string>> objectProperties(const Placement& placement);

/// Shortest decimal text that reads back as exactly `v` (std::to_chars).
std::string floatText(float v);

}  // namespace deixis::game
