// What the world's rooms share (private to game/world): the tables, the Box2D bridge, the indexes, births and deaths.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "level/level.hpp"
#include "world/entity_table.hpp"
#include "world/events.hpp"
#include "world/grid.hpp"
#include "world/heroes.hpp"
#include "physics_bridge.hpp"
#include "world/static_index.hpp"

namespace deixis::game {

/// Query acceleration: every live entity without a body of its own is in `resting`; hero, monsters and
/// bolts are in `moving` (at their positions after the last step); every sliding block is in `sliding`.
struct SpatialIndexes {
    StaticIndex resting;
    StaticIndex moving;
    std::vector<std::uint32_t> sliding;
};

/// A birth asked for during a tick, applied at the end of it (WorldState::applyBirths).
struct PendingSpawn {
    EntityKind kind;
    MonsterKind monsterKind;
    Vec2 position;
    EntityId parent;   // a monster's generator, for its cap
    Cause cause = Cause::None;
    EntityId shooter;  // a bolt's hero
    Vec2 direction;    // a bolt's flight direction (unit)
};
inline PendingSpawn spawnRequest(EntityKind kind, MonsterKind monsterKind, Vec2 position, EntityId parent, Cause cause) {
    PendingSpawn s{kind, monsterKind, position, parent, cause, {}, {}};
    return s;
}

/// Reused buffers of the rules' passes (no allocation per tick in steady state).
struct RuleScratch {
    std::vector<std::uint32_t> timed;    // updateTimers' copy of the timed roster (entities die during it)
    std::vector<std::uint32_t> sliding;  // updateBlocks' sorted copy of the sliding list
    std::vector<std::uint32_t> touching;
    std::vector<EntityId> ids;
    std::vector<Neighbor> near;
    std::vector<std::uint8_t> lodChange;  // updateLod: per mover, 1 leave the step, 2 rejoin it, else 0
};

/// The state of one world, shared by its rooms: the facade (world.cpp), the queries, the rules
/// (rules_*.cpp) and hashing. Every rule changes entities through `entities` (whose setters keep the
/// hash cache right), asks for new ones with `pendingSpawns` and ends them with kill, which keeps the
/// Box2D bridge, the indexes, the cell table and the events in step.
///
/// Births and deaths (docs/architecture.md, "Births and deaths"): a kill takes the entity out of the
/// game at once (rules, queries, Box2D and the grid no longer see it; its Died event is reported), but
/// its slot stays taken; at the end of the tick applyBirths frees the slots ended during it, in kill
/// order, then creates every entity asked for during it, in request order. So nothing is born during
/// a tick, no slot is reused within one, and sense, think and act always see a settled world.
struct WorldState {
    WorldState(const Level& level, EntityTable& entities);

    // --- Births and deaths --------------------------------------------------------------------------
    /// A new entity now: table row, Box2D presence, index, cell, starting health and timers, a Spawned
    /// event. Only the level's construction and applyBirths call it.
    std::uint32_t create(EntityKind kind, MonsterKind monsterKind, Vec2 position, Cause cause);
    /// Ends an entity now and reports its death (cause, who did it); its slot is freed by applyBirths.
    void kill(std::uint32_t i, Cause cause, EventActor by);
    /// The end of a tick: frees the slots of this tick's kills, then creates this tick's spawns.
    void applyBirths();

    // --- Small shared rules ---------------------------------------------------------------------------
    EventActor actorAt(std::uint32_t i) const { return {entities.idAt(i), entities.kind(i), entities.monsterKind(i)}; }
    void report(EventKind kind, Cause cause, std::uint32_t subject, EventActor by, std::int32_t amount = 0);
    /// Sets kFlagHurt (the display flash); mechanics clears it at the start of the next tick.
    void markHurt(std::uint32_t i);
    /// Slot of the door, block, generator or egg claiming cell c, or kNone.
    std::uint32_t cellOwner(CellPos c) const {
        return grid.inside(c.x, c.y) ? cellOwners[static_cast<std::size_t>(grid.index(c.x, c.y))] : EntityId::kNone;
    }
    void setCellOwner(CellPos c, std::uint32_t owner) {
        if (grid.inside(c.x, c.y)) cellOwners[static_cast<std::size_t>(grid.index(c.x, c.y))] = owner;
    }
    HeroRow* heroRowOf(std::uint32_t slot);
    std::vector<std::uint32_t> heroSlots() const;

    const Level& level;
    const GameParams& params;
    Grid grid;
    Rng rng;
    EntityTable& entities;
    PhysicsBridge physics;
    SpatialIndexes index;
    std::vector<std::uint32_t> cellOwners;  // per grid cell: slot of the door/block/generator/egg there
    HeroTable heroes;
    std::vector<WorldEvent> events;
    std::vector<PendingSpawn> pendingSpawns;
    std::vector<EntityId> toolKills;  // World::requestKill between ticks, applied as the next tick begins
    std::vector<std::uint32_t> hurt;  // slots given kFlagHurt since the last mechanics
    RuleScratch scratch;
    std::uint32_t tick = 0;
    Outcome outcome = Outcome::Running;
    std::int32_t doorsOpened = 0;  // door tiles opened so far (hashed)
};

/// Live entities of the given kinds within `radius` of `center`, sorted by (distance, id): the world's
/// query (World::queryRadius documents it), for the rules as well.
void queryRadius(const WorldState& w, Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out);

/// Ticks of a duration in seconds, rounded (the level's times become whole ticks).
int secondsToTicks(float seconds);

}  // namespace deixis::game
