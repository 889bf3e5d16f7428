// One row per monster kind (as DOOM's mobjinfo[] has one per thing): everything that differs by kind.
#pragma once

#include <cstdint>

#include "level/level.hpp"

namespace deixis::game {

/// How interesting (0..1) and how desirable (-1 threat .. +1 desire) a kind of object is to a monster
/// before distance fades it (see appraise in npc/npc_perception.hpp).
struct AppraisalWeights {
    float interest = 0, valence = 0;
};

/// Everything about one monster kind. Adding a kind is one row here (plus its sprite in the quad
/// shader if it needs a new shape, and its default brain file): docs/architecture.md, "A monster kind".
struct MonsterKindDef {
    const char* name;            // "grunt": brain.<name> keys, legend and Tiled class names, stats keys
    const char* generatorName;   // "generator.grunt": the legend and Tiled class of its generator
    char legend;                 // its map character in the default .lvl legend
    char generatorLegend;        // its generator's map character
    float speedScale;            // top speed = monster_speed x this
    std::int32_t health;         // hit points when born (bolts to kill it, at bolt_damage 1)
    float radiusScale;           // body radius = monster_radius x this
    float heroValence;           // valence of an unpowered hero (a powered one is a threat to everyone: -1)
    AppraisalWeights loot;       // treasure and keys lying around
    AppraisalWeights restingIce; // an ice block at rest (a sliding one is a threat to everyone)
    const char* defaultBrain;    // the brain a level gets unless it names one (relative to the project)
    int sprite;                  // the shape the quad shader draws (render/scene.hpp Shape: 11..14)
    float colour[4];             // RGBA of its body (render's palette)
};

/// The kinds in MonsterKind order (the order is hashed: add new kinds at the end).
inline constexpr MonsterKindDef kMonsterKinds[kMonsterKindCount] = {
    // name     generator           map  gen  speed  hp  radius heroVal  loot          restingIce   brain                          sprite colour
    {"grunt", "generator.grunt", 'g', 'G', 1.0f, 2, 1.0f, 1.0f, {0.02f, 0.0f}, {0.02f, 0.0f}, "assets/brains/grunt.pl", 11, {0.86f, 0.22f, 0.18f, 1.0f}},
    {"ghost", "generator.ghost", 'o', 'O', 1.2f, 1, 1.0f, 1.0f, {0.02f, 0.0f}, {0.02f, 0.0f}, "assets/brains/ghost.pl", 12, {0.88f, 0.86f, 0.96f, 0.9f}},
    {"thief", "generator.thief", 't', 'T', 1.35f, 1, 1.0f, -0.5f, {0.8f, 0.8f}, {0.02f, 0.0f}, "assets/brains/thief.pl", 13, {0.30f, 0.78f, 0.26f, 1.0f}},
    {"snobee", "generator.snobee", 's', 'S', 1.1f, 2, 1.0f, 1.0f, {0.02f, 0.0f}, {0.5f, 0.0f}, "assets/brains/snobee.pl", 14, {1.00f, 0.52f, 0.12f, 1.0f}},
};

/// The row of a kind.
constexpr const MonsterKindDef& monsterKindDef(MonsterKind kind) { return kMonsterKinds[static_cast<int>(kind)]; }

}  // namespace deixis::game
