// The heroes' side table: what a player's hero has beyond its entity (score, keys, potion, fire control).
#pragma once

#include <cstdint>
#include <vector>

#include "world/entity.hpp"
#include "world/events.hpp"

namespace deixis::game {

/// One player's hero. The entity (position, health, flags) is in the entity table like any other;
/// this row is what only heroes have.
struct HeroRow {
    EntityId entity;                // ended (not alive) once the hero has died
    bool alive = true;
    Vec2 diedAt;                    // where it died (its entity is gone by then)
    std::int32_t score = 0;
    std::int32_t keys = 0;
    std::int32_t poweredTicks = 0;  // ticks of potion left; > 0 means powered
    std::int32_t fireCooldown = 0;  // ticks until it may fire again
    std::int32_t drainTicks = 0;    // ticks since the drain last took a hit point
    bool usePressed = false;        // a push happens on the press, not on every held tick
    Cause hurtBy = Cause::None;     // the last thing that hurt it this tick (its death's cause)
    EventActor hurtActor;           // and who did it
};

/// The heroes in player order (player 1 first).
using HeroTable = std::vector<HeroRow>;

}  // namespace deixis::game
