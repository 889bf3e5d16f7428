// One row per entity kind (DOOM's mobjinfo[] for Deixis): how each kind exists in the world.
#pragma once

#include "world/entity.hpp"

namespace deixis::game {

/// What is fixed about an entity kind. Box2D categories and shapes live with the Box2D bridge
/// (physics_bridge.cpp), derived from these rows; monster kinds have their own table
/// (level/monster_kinds.hpp).
struct EntityKindDef {
    const char* name;    // "hero", "monster", ... (logs, stats, diagnostics)
    float size;          // circle radius or half side in metres; 0: from the level (hero_radius, monster_radius)
    bool square;         // shaped and drawn as a square of side 2 x size (blocks, doors, generators)
    bool movesAlone;     // a Box2D body of its own from birth (ice blocks get one while they slide)
    bool solid;          // has a fixture at all (pickups have none: only the hero touches them)
    bool pickup;         // the hero takes it by touching it
    bool claimsCell;     // owns its map cell (the world's cell table knows it is there)
    bool blocksWalkers;  // while it rests, its cell is not walkable
    bool timed;          // a timer or cooldown counts down every tick
};

/// The kinds in EntityKind order.
inline constexpr EntityKindDef kEntityKinds[kEntityKindCount] = {
    //  name        size   square movesAlone solid  pickup claims blocks timed
    {"hero",       0.0f,  false, true,  true,  false, false, false, false},
    {"monster",    0.0f,  false, true,  true,  false, false, false, true},
    {"generator",  0.45f, true,  false, true,  false, true,  true,  true},
    {"bolt",       0.12f, false, true,  true,  false, false, false, true},
    {"key",        0.3f,  false, false, false, true,  false, false, false},
    {"treasure",   0.3f,  false, false, false, true,  false, false, false},
    {"food",       0.3f,  false, false, false, true,  false, false, false},
    {"potion",     0.3f,  false, false, false, true,  false, false, false},
    {"block",      0.5f,  true,  false, true,  false, true,  true,  false},
    {"egg",        0.3f,  false, false, true,  false, true,  true,  true},
    {"door",       0.5f,  true,  false, true,  false, true,  false, false},
};

constexpr const EntityKindDef& entityKindDef(EntityKind kind) { return kEntityKinds[static_cast<int>(kind)]; }

}  // namespace deixis::game
