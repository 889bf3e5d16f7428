// What a level may say, in one table for every file format: header keys (types, ranges) and legend names.
#pragma once

#include <cstddef>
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

/// The accepted range (inclusive) of a numeric header key (Float or Int; the seed is not a quantity),
/// or nullopt for any other key.
std::optional<std::pair<double, double>> headerKeyRange(std::string_view key);
/// The value of the numeric header key `key` in `level` (0 for any other key).
double headerKeyValue(const Level& level, std::string_view key);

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

/// Columns a token a message echoes may take (keys, values, class and layer names): a binary file's
/// 200-byte "key" would otherwise fill the terminal.
inline constexpr std::size_t kEchoColumns = 40;

/// `token` cut after kEchoColumns printed columns (as ai::printable shows it, escapes included), with
/// "..." where it was cut. Cuts between UTF-8 characters.
std::string clipToken(std::string_view token);
/// clipToken(token) in single quotes, as messages echo a user's token: `unknown key 'speeed'`.
std::string quoteToken(std::string_view token);

/// The name among `names` a misspelt `word` most likely meant: one that differs only in case, else the
/// nearest by edits (insert, delete, change or swap two letters) when at most a third of the word's
/// letters are wrong. Empty when none is that close (or `word` is itself a name).
std::string nearestName(std::string_view word, std::span<const std::string_view> names);

/// The header keys a level may set (name, seed, time_limit, ..., then brain.grunt ... brain.snobee).
std::vector<std::string_view> headerKeyNames();
/// The legend names as views (legendNames() order).
std::vector<std::string_view> legendNameViews();

}  // namespace deixis::game
