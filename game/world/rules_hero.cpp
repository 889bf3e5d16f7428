// Rules of the hero: the player's command (move, fire, push), potion time, the drain, death and the exit.
#include <algorithm>
#include <cmath>

#include "world/entity_kinds.hpp"
#include "world/world.hpp"
#include "world/world_rules.hpp"

namespace deixis::game::rules {

namespace {

void fireBolt(WorldState& w, HeroRow& hero) {
    const GameParams& P = w.params;
    const std::uint32_t h = hero.entity.index;
    const Vec2 f = w.entities.facing(h);
    const Vec2 hp = w.entities.position(h);
    const float off = w.entities.radius(h) + entityKindDef(EntityKind::Bolt).size + 0.02f;
    const Vec2 start{hp.x + f.x * off, hp.y + f.y * off};
    const std::uint32_t b = w.create(EntityKind::Bolt, MonsterKind::Grunt, start, Cause::Fired);
    w.physics.setVelocity(b, {f.x * P.boltSpeed, f.y * P.boltSpeed});
    w.entities.setFacing(b, f);
    w.entities.setTimer(b, std::max(1, static_cast<int>(std::lround(static_cast<double>(P.boltRange / P.boltSpeed) * kTickRate))));
    w.entities.setShooter(b, hero.entity);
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
            w.entities.setHealth(h, 0);
            w.outcome = Outcome::Died;
            w.report(EventKind::Died, hero.hurtBy, h, hero.hurtActor);
        } else if (w.grid.tile(hc.x, hc.y) == Tile::Exit) {
            w.outcome = Outcome::Completed;
        }
    }
}

}  // namespace deixis::game::rules
