// The world's vocabulary: vectors, entity handles, kinds, flags and the read-only views of entities.
#pragma once

#include <cstdint>

#include "level/level.hpp"

namespace deixis::game {

inline constexpr int kTickRate = 60;                     // ticks per second, fixed
inline constexpr float kTickSeconds = 1.0f / kTickRate;  // one tick of game time
inline constexpr int kVelocityIterations = 8;            // Box2D solver iterations: the defaults of the level keys
inline constexpr int kPositionIterations = 3;            // velocity_iterations and position_iterations

struct Vec2 {
    float x = 0, y = 0;
    friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// A handle to an entity: the slot index plus the slot's generation when the handle was made, so a
/// handle to a dead entity never aliases the one that reuses its slot.
struct EntityId {
    static constexpr std::uint32_t kNone = 0xffffffffu;
    std::uint32_t index = kNone;
    std::uint32_t generation = 0;
    bool valid() const { return index != kNone; }
    friend bool operator==(const EntityId&, const EntityId&) = default;
    friend bool operator<(const EntityId& a, const EntityId& b) {
        return a.index != b.index ? a.index < b.index : a.generation < b.generation;
    }
};

/// What an entity is. Order is stable (hashed, and used as bit positions of KindMask).
enum class EntityKind : std::uint8_t { Hero, Monster, Generator, Bolt, Key, Treasure, Food, Potion, Block, Egg, Door };
inline constexpr int kEntityKindCount = 11;
const char* entityKindName(EntityKind kind);

/// A set of entity kinds for queries.
using KindMask = std::uint32_t;
constexpr KindMask kindBit(EntityKind k) { return KindMask{1} << static_cast<unsigned>(k); }
inline constexpr KindMask kAllKinds = (KindMask{1} << kEntityKindCount) - 1;
inline constexpr KindMask kPickupKinds =
    kindBit(EntityKind::Key) | kindBit(EntityKind::Treasure) | kindBit(EntityKind::Food) | kindBit(EntityKind::Potion);

/// Per-entity state flags (EntityView::flags). Plain constants, so `cond ? kFlagX : 0` is well-typed.
inline constexpr std::uint32_t kFlagSliding = 1u << 0;   // an ice block in motion (it crushes what it hits)
inline constexpr std::uint32_t kFlagPowered = 1u << 1;   // the hero while a potion lasts
inline constexpr std::uint32_t kFlagCarrying = 1u << 2;  // a monster holding loot (thieves; dropped on death)
inline constexpr std::uint32_t kFlagAfraid = 1u << 3;    // a monster currently fleeing (set by the NPC system)
inline constexpr std::uint32_t kFlagHurt = 1u << 4;      // took damage this tick (display flash)
inline constexpr std::uint32_t kFlagLod = 1u << 5;       // a monster out of the Box2D step, moving on the grid (lod_radius)
/// A monster leaves the Box2D step beyond lod_radius + this from every hero and rejoins within lod_radius:
/// the gap keeps one at the edge from flickering in and out (each change makes or destroys a body).
inline constexpr float kLodHysteresis = 2.0f;

/// How the run stands. Anything but Running is final.
enum class Outcome : std::uint8_t { Running, Completed, Died, TimeUp };
const char* outcomeName(Outcome outcome);  // "running", "completed", "died", "time_up"

/// A read-only snapshot of one entity (render, replay diagnostics, stats, queries).
struct EntityView {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    MonsterKind monsterKind = MonsterKind::Grunt;  // for Monster, Generator (its spawn kind), Egg (SnoBee)
    Vec2 position;                                 // metres, world frame
    Vec2 velocity;                                 // m/s
    float angle = 0;                               // radians (bodies do not rotate; kept for the hash)
    float radius = 0;  // circle radius, or half the side of a square (Block, Door, Generator)
    bool square = false;                           // drawn/collides as a square of side 2 * radius
    Vec2 facing{1, 0};                             // unit vector; hero: last move direction
    std::int32_t health = 0;                       // hit points (hero, monsters, generators)
    std::uint32_t flags = 0;                       // kFlag* bits
    std::int32_t timer = 0;  // ticks: egg until hatching, bolt until fizzling, generator until next spawn
};

/// The hero's status (HUD, stats, autopilot).
struct HeroView {
    EntityId id;
    bool alive = false;
    Vec2 position, velocity;
    Vec2 facing{1, 0};
    std::int32_t health = 0;
    std::int32_t score = 0;
    std::int32_t keys = 0;
    std::int32_t poweredTicks = 0;  // ticks of potion left; > 0 means powered
    std::int32_t fireCooldown = 0;  // ticks until the hero may fire again
};

/// One result of World::queryRadius.
struct Neighbor {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    float distance = 0;  // centre to centre, metres
};

/// The one order of query results everywhere (distance, then id): a total order on distinct entities,
/// so sorted results never depend on the order Box2D or an index produced them in.
inline bool byDistanceThenId(const Neighbor& a, const Neighbor& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.id < b.id;
}

/// One entity's contribution to the state hash, so replay verify can say which entities differ.
struct EntityState {
    EntityView view;
    std::uint64_t hash = 0;
};

}  // namespace deixis::game
