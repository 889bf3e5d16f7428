// Level files (*.lvl): the parsed form of a level and the parser that turns text into it or into diagnostics.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"

namespace deixis::game {

/// The four monster kinds. Order is stable: it indexes per-kind arrays and is hashed.
enum class MonsterKind : std::uint8_t { Grunt, Ghost, Thief, SnoBee };
inline constexpr int kMonsterKindCount = 4;
/// "grunt", "ghost", "thief", "snobee" (the names used in level keys such as brain.grunt).
const char* monsterKindName(MonsterKind kind);

/// Static terrain of one map cell. Everything else on the map (items, monsters, blocks) is an entity.
enum class Tile : std::uint8_t { Floor, Wall, Door, Exit };

/// What a map character stands for (the legend's right-hand side).
enum class Cell : std::uint8_t {
    Floor, Wall, Door, Exit, HeroStart, Key, Treasure, Food, Potion, Block, Egg, Monster, Generator
};

/// One legend entry: a cell meaning plus the monster kind for Monster/Generator cells.
struct LegendEntry {
    Cell cell = Cell::Floor;
    MonsterKind kind = MonsterKind::Grunt;

    bool operator==(const LegendEntry&) const = default;
};

/// Every tunable number of the game, with defaults. A level header may override each one with
/// `key = value` (the key is in the comment). Units: metres (1 tile = 1 m), seconds, ticks at 60 Hz.
struct GameParams {
    float timeLimit = 180.0f;          // time_limit: seconds until TimeUp (0 = no limit)
    float heroSpeed = 5.0f;            // hero_speed: m/s
    float heroAccel = 40.0f;           // hero_accel: m/s^2, how fast velocity follows the stick
    float heroRadius = 0.35f;          // hero_radius: m
    int heroHealth = 100;              // hero_health: starting hit points
    int heroMaxHealth = 200;           // hero_max_health: food cannot raise health above this
    float healthDrain = 1.0f;          // health_drain: hit points lost per second, just for living
    float monsterSpeed = 3.0f;         // monster_speed: m/s (grunt; other kinds scale it)
    float monsterRadius = 0.35f;       // monster_radius: m
    float perceptionRadius = 8.0f;     // perception_radius: m, how far monsters notice things
    int wmSlots = 8;                   // wm_slots: working-memory slots per NPC (1..64)
    int monsterDamage = 5;             // monster_damage: hit points per melee hit
    float monsterHitInterval = 0.5f;   // monster_hit_interval: seconds between hits of one monster
    int ghostDamage = 10;              // ghost_damage: hit points when a ghost touches the hero (it dies)
    float boltSpeed = 12.0f;           // bolt_speed: m/s
    float boltRange = 9.0f;            // bolt_range: m before a bolt fizzles
    float fireInterval = 0.2f;         // fire_interval: seconds between two shots
    int boltDamage = 1;                // bolt_damage: hit points per bolt
    int treasureScore = 100;           // treasure_score
    int killScore = 10;                // kill_score: per monster shot or crushed
    int generatorScore = 50;           // generator_score: per generator destroyed
    int foodHealth = 30;               // food_health: hit points a food item restores
    float potionTime = 10.0f;          // potion_time: seconds the hero stays powered
    float generatorInterval = 4.0f;    // generator_interval: seconds between two spawns of a generator
    int generatorCap = 8;              // generator_cap: live monsters per generator at most
    int generatorHealth = 5;           // generator_health: bolts to destroy a generator
    float blockSpeed = 10.0f;          // block_speed: m/s of a sliding ice block
    float eggHatch = 12.0f;            // egg_hatch: seconds until an egg hatches a sno-bee
    float lodRadius = 0.0f;            // lod_radius: m; monsters farther from every hero move without Box2D (0 = off)
    int velocityIterations = 8;        // velocity_iterations: Box2D solver velocity iterations per step
    int positionIterations = 3;        // position_iterations: Box2D solver position iterations per step
    std::uint64_t seed = 1;            // seed: the world RNG seed

    bool operator==(const GameParams&) const = default;
};

/// An object placed on the map (anything but plain terrain), in file order: rows top to bottom,
/// columns left to right. The world creates bodies in exactly this order.
struct Placement {
    Cell cell = Cell::Floor;
    MonsterKind kind = MonsterKind::Grunt;  // for Monster and Generator
    int x = 0, y = 0;                       // tile coordinates, y = 0 is the bottom row
    // Per-object overrides a Tiled map can give a generator (its object's `interval` and `cap`
    // properties); unset means GameParams::generatorInterval / generatorCap, as in .lvl files.
    std::optional<float> generatorInterval;  // seconds between two spawns of this generator
    std::optional<int> generatorCap;         // live monsters of this generator at most

    bool operator==(const Placement&) const = default;
};

/// Where a header value starts in the level file: 1-based line and byte column (0 = nowhere).
struct TextPos {
    int line = 0, col = 0;
    bool operator==(const TextPos&) const = default;
};

/// A parsed, valid level. Tile (x, y) has its centre at world position (x + 0.5, y + 0.5) metres;
/// the map's top text row is y = height - 1 (north is +y, as in TickInput).
/// Hero starts a map may hold (players 1..4).
inline constexpr int kMaxHeroStarts = 4;

struct Level {
    std::string file;                   // the name the level was parsed under
    std::string name;                   // name: shown in the HUD
    int width = 0, height = 0;          // in tiles
    std::vector<Tile> tiles;            // width * height, index y * width + x
    std::vector<Placement> placements;  // file order
    int heroX = 0, heroY = 0;           // player 1's start tile
    /// Starts of players 2, 3, 4 when the map has them (map reading order: rows north to south, then
    /// west to east, after player 1's). Players beyond these start on floor next to player 1.
    std::vector<std::array<int, 2>> moreHeroStarts;
    GameParams params;
    /// brain.<kind> = path, empty when the level does not name one (the NPC system picks its default).
    std::array<std::string, kMonsterKindCount> brains;
    /// Every file besides the level file itself that the level was built from (a Tiled map's external
    /// tilesets and tileset images), as opened: what a live reload must watch too. Empty for .lvl.
    std::vector<std::string> dependencies;

    /// Where each brain.<kind> value is in the file: loading a brain reports a refused path there.
    std::array<TextPos, kMonsterKindCount> brainPos{};

    bool operator==(const Level&) const = default;

    Tile tile(int x, int y) const {
        return x < 0 || y < 0 || x >= width || y >= height ? Tile::Wall : tiles[static_cast<std::size_t>(y * width + x)];
    }
};

/// What parsing produced: a level when there is no error, and every diagnostic (warnings too), in
/// file order.
struct LevelParse {
    std::optional<Level> level;
    std::vector<ai::Diagnostic> diagnostics;
};

/// What a parse checks. `File`: the file's syntax and meaning (what every command needs). `Design` adds
/// the warnings of designFindings (level_checks.hpp: exits and items out of reach with the keys on the
/// map, generators walled in, a hero who starves), each at the position of what it is about, as
/// `level check` prints them.
enum class LevelChecks : std::uint8_t { File, Design };

/// Parses a level file's text. `file` is only used to label diagnostics and is stored in Level::file.
/// Never throws on bad input: every problem is a Diagnostic with line:col and what was expected.
LevelParse parseLevel(std::string_view text, std::string_view file, LevelChecks checks = LevelChecks::File);

/// The default legend as "char  meaning" lines (for --help and the README).
const char* defaultLegendHelp();

/// The level without what only says where it came from (its file name, the files it was built from,
/// where its keys stood): levels read from different formats compare equal this way when they mean the
/// same game.
Level withoutOrigin(Level level);

/// The numeric header keys as a markdown table (key, accepted range, default, meaning): the ranges the
/// parser enforces, which README's Levels section shows verbatim (a test keeps the two the same).
std::string levelKeyTable();

}  // namespace deixis::game
