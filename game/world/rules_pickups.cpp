// Rules of touch: what a hero touches after the step, in id order: monsters (melee, ghosts, trampling), items, doors.
#include <algorithm>

#include "entity_kinds.hpp"
#include "world_rules.hpp"

namespace deixis::game::rules {

namespace {

/// A monster touching a hero: a powered hero tramples it, a ghost spends itself, others hit when rearmed.
void monsterTouch(WorldState& w, HeroRow& hero, std::uint32_t o) {
    const GameParams& P = w.params;
    EntityTable& t = w.entities;
    const EventActor heroActor = w.actorAt(hero.entity.index);
    if (hero.poweredTicks > 0) {
        damageMonster(w, o, t.health(o), Cause::Trampled, heroActor);
    } else if (t.monsterKind(o) == MonsterKind::Ghost) {
        hurtHero(w, hero, P.ghostDamage, Cause::Ghost, w.actorAt(o));
        w.markHurt(hero.entity.index);
        w.kill(o, Cause::Ghost, heroActor);
    } else if (t.monsters()[o].cooldown == 0) {
        hurtHero(w, hero, P.monsterDamage, Cause::Melee, w.actorAt(o));
        w.markHurt(hero.entity.index);
        t.setCooldown(o, std::max(1, secondsToTicks(P.monsterHitInterval)));
    }
}

}  // namespace

void heroTouches(WorldState& w, HeroRow& hero) {
    const std::uint32_t h = hero.entity.index;
    EntityTable& t = w.entities;
    std::vector<EntityId>& touching = w.scratch.ids;
    touching.clear();
    w.physics.touching(h, w.scratch.touching);
    for (const std::uint32_t o : w.scratch.touching)
        if (t.aliveAt(o)) touching.push_back(t.idAt(o));
    // Pickups have no fixture: the bridge tests the overlap a sensor contact would have found.
    const float pickupRadius = entityKindDef(EntityKind::Treasure).size;
    const Vec2 at = w.physics.stepStart(h);
    const float reach = t.radius(h) + pickupRadius + 0.01f;  // more than the overlap test's tolerance
    w.index.resting.forEachWithin(at.x, at.y, reach, kPickupKinds, [&](const StaticIndex::Record& r, float) {
        if (w.physics.overlapsAtStepStart(h, {r.x, r.y}, pickupRadius)) touching.push_back({r.index, r.generation});
    });
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
    const GameParams& P = w.params;
    const EventActor heroActor = w.actorAt(h);
    for (const EntityId id : touching) {
        if (!t.alive(id)) continue;
        const std::uint32_t o = id.index;
        switch (t.kind(o)) {
            case EntityKind::Monster: monsterTouch(w, hero, o); break;
            case EntityKind::Treasure:
                hero.score += P.treasureScore;
                w.kill(o, Cause::PickedUp, heroActor);
                break;
            case EntityKind::Food:
                t.setHealth(h, std::min(P.heroMaxHealth, t.health(h) + P.foodHealth));
                w.kill(o, Cause::PickedUp, heroActor);
                break;
            case EntityKind::Key:
                ++hero.keys;
                w.kill(o, Cause::PickedUp, heroActor);
                break;
            case EntityKind::Potion:
                hero.poweredTicks = std::max(hero.poweredTicks, secondsToTicks(P.potionTime));
                w.kill(o, Cause::PickedUp, heroActor);
                break;
            case EntityKind::Door:
                if (hero.keys > 0) {
                    --hero.keys;
                    openDoor(w, o, heroActor);
                }
                break;
            default: break;
        }
    }
}

}  // namespace deixis::game::rules
