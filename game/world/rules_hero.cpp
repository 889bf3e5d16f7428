// Rules of the hero: the player's command (move, fire, push), potion time, the drain, death and the exit.
#include <algorithm>
#include <cmath>

#include "entity_kinds.hpp"
#include "world/world.hpp"
#include "world_rules.hpp"

namespace deixis::game::rules {

namespace {

void fireBolt(WorldState& w, HeroRow& hero) {
    const GameParams& P = w.params;
    const std::uint32_t h = hero.entity.index;
    const Vec2 f = w.entities.facing(h);
    const Vec2 hp = w.entities.position(h);
    const float off = w.entities.radius(h) + entityKindDef(EntityKind::Bolt).size + 0.02f;
    const Vec2 start{hp.x + f.x * off, hp.y + f.y * off};
    // Born at the end of the tick with the others (WorldState::applyBirths), so it first flies next tick.
    PendingSpawn bolt = spawnRequest(EntityKind::Bolt, MonsterKind::Grunt, start, {}, Cause::Fired);
    bolt.shooter = hero.entity;
    bolt.direction = f;
    w.pendingSpawns.push_back(bolt);
    hero.fireCooldown = std::max(1, secondsToTicks(P.fireInterval));
}

}  // namespace

void heroInput(WorldState& w, HeroRow& hero, TickInput input) {
    const GameParams& P = w.params;
    const std::uint32_t h = hero.entity.index;
    const MoveVector m = moveVector(input.move);
    if (input.move >= 1 && input.move <= TickInput::kMaxMove) w.entities.setFacing(h, {m.x, m.y});
    // Top-down friction by velocity control: the velocity follows the stick with bounded acceleration,
    // so the hero starts and stops crisply but collisions still push it.
    const Vec2 v = w.entities.velocity(h);
    float dx = m.x * P.heroSpeed - v.x, dy = m.y * P.heroSpeed - v.y;
    const float maxDv = P.heroAccel * kTickSeconds;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len > maxDv) {
        const float s = maxDv / len;
        dx *= s;
        dy *= s;
    }
    w.physics.setVelocity(h, {v.x + dx, v.y + dy});

    if (hero.fireCooldown > 0) --hero.fireCooldown;
    if ((input.buttons & TickInput::kFire) && hero.fireCooldown == 0) fireBolt(w, hero);
    const bool use = (input.buttons & TickInput::kUse) != 0;
    if (use && !hero.usePressed) pushBlock(w, hero);
    hero.usePressed = use;
}

void updateHeroes(WorldState& w) {
    const GameParams& P = w.params;
    for (HeroRow& hero : w.heroes) {
        if (!hero.alive) continue;
        const std::uint32_t h = hero.entity.index;
        if (hero.poweredTicks > 0) --hero.poweredTicks;
        w.entities.setFlags(h, hero.poweredTicks > 0 ? kFlagPowered : 0, hero.poweredTicks > 0 ? 0 : kFlagPowered);
        if (P.healthDrain > 0.0f) {
            const int interval = std::max(1, static_cast<int>(std::lround(kTickRate / static_cast<double>(P.healthDrain))));
            if (++hero.drainTicks >= interval) {
                hero.drainTicks = 0;
                hurtHero(w, hero, 1, Cause::Drain, {});
            }
        }
        const CellPos hc = World::cellOf(w.entities.position(h));
        if (w.entities.health(h) <= 0) {
            // A dead hero leaves the world like anything else (its row stays, with where it died).
            w.entities.setHealth(h, 0);
            hero.alive = false;
            hero.diedAt = w.entities.position(h);
            w.kill(h, hero.hurtBy, hero.hurtActor);
        } else if (w.grid.tile(hc.x, hc.y) == Tile::Exit) {
            w.outcome = Outcome::Completed;
        }
    }
    // The run is lost when no hero is left (and won as soon as one reaches the exit).
    const bool anyAlive = std::any_of(w.heroes.begin(), w.heroes.end(), [](const HeroRow& r) { return r.alive; });
    if (!anyAlive && w.outcome == Outcome::Running) w.outcome = Outcome::Died;
}

}  // namespace deixis::game::rules
