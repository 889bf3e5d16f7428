// Rules of damage: what bolts hit, how monsters and heroes lose hit points, and what a dying thief drops.
#include <algorithm>

#include "world_rules.hpp"

namespace deixis::game::rules {

void boltHits(WorldState& w) {
    // Only bolts use the buffered begin-contacts (they die on the first thing they touch), in id order.
    const GameParams& P = w.params;
    EntityTable& t = w.entities;
    for (const ContactPair& e : w.physics.contacts()) {
        EntityId bolt, other;
        if (e.a.valid() && t.alive(e.a) && t.kind(e.a.index) == EntityKind::Bolt) {
            bolt = e.a;
            other = e.b;
        } else if (e.b.valid() && t.alive(e.b) && t.kind(e.b.index) == EntityKind::Bolt) {
            bolt = e.b;
            other = e.a;
        } else {
            continue;
        }
        if (other.valid() && !t.alive(other)) continue;  // hit something already gone this tick
        const EntityId shooterId = t.bolts()[bolt.index].shooter;
        w.kill(bolt.index, Cause::Fizzled, EventActor{});
        if (!other.valid()) continue;  // a wall
        const std::uint32_t o = other.index;
        HeroRow* hero = w.heroRowOf(shooterId.index);
        if (!hero) hero = &w.heroes.front();
        const EventActor shooter = w.actorAt(hero->entity.index);
        switch (t.kind(o)) {
            case EntityKind::Monster: damageMonster(w, o, P.boltDamage, Cause::Bolt, shooter); break;
            case EntityKind::Generator:
                t.setHealth(o, t.health(o) - P.boltDamage);
                w.markHurt(o);
                w.report(EventKind::DamageDealt, Cause::Bolt, o, shooter, P.boltDamage);
                if (t.health(o) <= 0) {
                    w.kill(o, Cause::Bolt, shooter);
                    hero->score += P.generatorScore;
                }
                break;
            case EntityKind::Egg:
                w.kill(o, Cause::Bolt, shooter);
                hero->score += P.killScore;
                break;
            default: break;  // blocks and doors just stop bolts
        }
    }
}

void damageMonster(WorldState& w, std::uint32_t i, std::int32_t damage, Cause cause, EventActor by) {
    const GameParams& P = w.params;
    EntityTable& t = w.entities;
    t.setHealth(i, t.health(i) - std::max(1, damage));
    w.markHurt(i);
    w.report(EventKind::DamageDealt, cause, i, by, std::max(1, damage));
    if (t.health(i) > 0) return;
    const Vec2 p = t.position(i);
    const bool carrying = t.loot().has(i);
    const EntityKind loot = t.loot().get(i).item;
    w.kill(i, cause, by);
    // Kills are scored to the hero who made them (a bolt's shooter, a trampling hero, the hero who
    // shoved the crushing block), else the first.
    EntityId credited = by.kind == EntityKind::Hero ? by.id : EntityId{};
    if (by.kind == EntityKind::Block && by.id.valid() && t.alive(by.id)) credited = t.blocks()[by.id.index].pusher;
    HeroRow* hero = credited.valid() ? w.heroRowOf(credited.index) : nullptr;
    if (!hero || hero->entity != credited) hero = &w.heroes.front();
    hero->score += cause == Cause::Crushed ? P.killScore * 5 : P.killScore;
    // A thief drops its loot where it dies: what it took, a treasure or a key.
    if (carrying) w.pendingSpawns.push_back(spawnRequest(loot, MonsterKind::Grunt, p, {}, Cause::Dropped));
}

void hurtHero(WorldState& w, HeroRow& hero, std::int32_t damage, Cause cause, EventActor by) {
    const std::uint32_t h = hero.entity.index;
    w.entities.setHealth(h, w.entities.health(h) - damage);
    hero.hurtBy = cause;
    hero.hurtActor = by;
    w.report(EventKind::DamageDealt, cause, h, by, damage);
}

}  // namespace deixis::game::rules
