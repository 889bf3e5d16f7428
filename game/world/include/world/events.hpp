// What happened in one tick, as the world reports it: spawns, deaths, shoves, thefts, damage.
#pragma once

#include <cstdint>

#include "world/entity.hpp"

namespace deixis::game {

/// The kinds of things the world reports. Order is stable (tests and stats switch on it).
enum class EventKind : std::uint8_t {
    Spawned,      // an entity came into being (level start, generator, hatching egg, bolt, dropped loot)
    Died,         // an entity is gone (killed, picked up, opened, broken, fizzled); the hero when it dies
    BlockPushed,  // the hero shoved an ice block (it slides, or shatters when wedged)
    LootTaken,    // a thief took a treasure or key (the item's Died event follows when it is removed)
    DamageDealt,  // hit points lost by the hero, a monster or a generator
};

/// Why it happened, where that means something (Died, Spawned, DamageDealt).
enum class Cause : std::uint8_t {
    None,
    Level,      // Spawned: placed by the level at tick 0
    Generator,  // Spawned: by a generator
    Hatched,    // Spawned: a sno-bee from an egg; Died: the egg that hatched
    Fired,      // Spawned: the hero's bolt
    Dropped,    // Spawned: loot a dying thief let fall
    Bolt,       // Died / DamageDealt: hit by a bolt
    Crushed,    // Died / DamageDealt: run over by a sliding ice block (monsters, eggs)
    Trampled,   // Died / DamageDealt: rammed by the powered hero
    Melee,      // DamageDealt to the hero: a monster's hit; Died (hero): killed by one
    Ghost,      // DamageDealt to the hero: a ghost spent itself; Died: the ghost itself, or the hero
    Drain,      // DamageDealt to the hero: the slow health drain; Died (hero): starved
    PickedUp,   // Died: an item the hero took
    Stolen,     // Died: an item a thief took
    Opened,     // Died: a door a key opened
    Broken,     // Died: an ice block a sno-bee broke
    Shattered,  // Died: an ice block the hero shoved against something
    Fizzled,    // Died: a bolt at the end of its range, or one that hit something
    Removed,    // Died: removed by a tool or test (World::requestKill)
    Joined,     // Spawned: the hero of a player who joined mid-level (World::joinPlayer)
};

/// "spawned", "died", ... and "level", "generator", ... (logs, stats keys).
const char* eventKindName(EventKind kind);
const char* causeName(Cause cause);

/// Who did something, as an event names it (invalid id when nobody); its kinds describe it even after
/// it is gone.
struct EventActor {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    MonsterKind monster = MonsterKind::Grunt;
};

/// One thing that happened. `by` is who did it (a monster, the hero, a block, a generator), when
/// anyone did; `byKind`/`byMonster` describe it even after it is gone. Positions are where the
/// subject was at that moment (metres).
struct WorldEvent {
    EventKind kind = EventKind::Spawned;
    Cause cause = Cause::None;
    EntityId subject;                                // what it happened to
    EntityKind subjectKind = EntityKind::Hero;
    MonsterKind subjectMonster = MonsterKind::Grunt;  // for monsters, generators, eggs
    EntityId by;                                     // who caused it, or invalid
    EntityKind byKind = EntityKind::Hero;
    MonsterKind byMonster = MonsterKind::Grunt;
    std::int32_t amount = 0;                          // DamageDealt: hit points
    Vec2 position;
};

}  // namespace deixis::game
