// What a run has done so far, counted from the world's events: kills, pickups, damage by monster kind, deaths.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "world/events.hpp"

namespace deixis::game {

/// One time the hero was hurt by something with a place (not the slow drain): heat maps, sweeps.
struct HeroHurt {
    std::uint32_t tick = 0;
    Vec2 position;
    std::int32_t amount = 0;
    Cause cause = Cause::Melee;
    MonsterKind by = MonsterKind::Grunt;
};

/// Game totals since the start of the run. The world reports events; this is their one reader for
/// numbers (stats JSON, sweeps, tests). Counts are cumulative.
/// One hero's share of a run's totals.
struct HeroTally {
    EntityId hero;                   // its entity
    std::int32_t monstersKilled = 0; // shot or trampled by it (kills are credited to the bolt's shooter)
    std::int32_t damageTaken = 0;    // from monsters (not the drain)
    std::int32_t damageDealt = 0;    // hit points its bolts and trampling took off monsters and generators
    std::int32_t generatorsDestroyed = 0;  // by its bolts
    std::int32_t timesRobbed = 0;    // thieves that took something off it (World::stealLoot on a hero)
    std::int32_t keysRobbed = 0;     // of which keys
    std::int32_t pointsRobbed = 0;   // and score taken (treasure_score per theft without a key)
    bool died = false;
    Cause deathCause = Cause::None;
};

struct RunStats {
    std::int32_t monstersKilled = 0;    // shot, crushed or trampled by the powered hero
    std::int32_t monstersCrushed = 0;   // of which by sliding ice
    std::int32_t monstersSpawned = 0;   // by generators and hatching eggs (not the map's own)
    std::int32_t generatorsDestroyed = 0;
    std::int32_t treasureCollected = 0;
    std::int32_t foodEaten = 0;
    std::int32_t potionsTaken = 0;
    std::int32_t keysCollected = 0;
    std::int32_t doorsOpened = 0;       // door tiles
    std::int32_t boltsFired = 0;
    std::int32_t blocksPushed = 0;
    std::int32_t damageTaken = 0;       // by the hero from monsters (not the slow drain)
    std::int32_t drainTaken = 0;        // by the hero from the slow drain
    std::int32_t lootStolen = 0;        // treasure and keys taken by thieves
    std::int32_t blocksBroken = 0;      // ice blocks broken by sno-bees
    std::array<std::int32_t, kMonsterKindCount> damageByKind{};  // the hero's damage by who dealt it
    bool heroDied = false;
    Cause deathCause = Cause::None;     // Melee, Ghost or Drain when heroDied
    MonsterKind deathBy = MonsterKind::Grunt;  // for Melee and Ghost
    Vec2 deathPosition;
    std::vector<HeroHurt> hurts;        // every hit the hero took (not the drain), in order
    std::vector<HeroTally> heroes;      // per player, player 1 first (the Simulation names their entities)

    /// Adds one tick's events (World::events()) at tick `tick`.
    void count(std::span<const WorldEvent> events, std::uint32_t tick);
};

}  // namespace deixis::game
