// Births and deaths of entities: the table row, the Box2D presence, the indexes, the cell table and the event, kept in step.
#include "world_state.hpp"

#include <algorithm>
#include <cmath>

#include "level/monster_kinds.hpp"
#include "entity_kinds.hpp"
#include "world/world.hpp"

namespace deixis::game {

int secondsToTicks(float s) { return static_cast<int>(std::lround(static_cast<double>(s) * kTickRate)); }

WorldState::WorldState(const Level& lvl, EntityTable& table)
    : level(lvl), params(lvl.params), grid(lvl), rng(lvl.params.seed), entities(table), physics(lvl, table) {
    cellOwners.assign(static_cast<std::size_t>(lvl.width * lvl.height), EntityId::kNone);
    index.resting = StaticIndex(lvl.width, lvl.height);
    index.moving = StaticIndex(lvl.width, lvl.height);
}

std::uint32_t WorldState::create(EntityKind kind, MonsterKind monsterKind, Vec2 position, Cause cause) {
    const EntityKindDef& def = entityKindDef(kind);
    const std::uint32_t i = entities.create(kind, monsterKind, position, def.movesAlone);
    switch (kind) {  // size and starting hit points
        case EntityKind::Hero:
            entities.setRadius(i, params.heroRadius);
            entities.setHealth(i, params.heroHealth);
            break;
        case EntityKind::Monster:
            entities.setRadius(i, params.monsterRadius * monsterKindDef(monsterKind).radiusScale);
            entities.setHealth(i, monsterKindDef(monsterKind).health);
            break;
        default: entities.setRadius(i, def.size); break;
    }
    if (def.claimsCell) {
        const CellPos cell = World::cellOf(position);
        entities.setCell(i, cell);
        setCellOwner(cell, i);
        if (def.blocksWalkers) grid.occupy(cell.x, cell.y);
    }
    switch (kind) {  // timers
        case EntityKind::Generator: {
            entities.setHealth(i, params.generatorHealth);
            const std::int32_t interval = std::max(1, secondsToTicks(params.generatorInterval));
            entities.setTimer(i, interval);
            entities.setSchedule(i, {interval, params.generatorCap});
            break;
        }
        case EntityKind::Egg: {
            // Eggs hatch at staggered times (world RNG, in creation order) so a field does not burst at once.
            const int base = std::max(1, secondsToTicks(params.eggHatch));
            const std::uint32_t jitter = rng.below(static_cast<std::uint32_t>(base / 2 + 1));
            entities.setTimer(i, base + static_cast<std::int32_t>(jitter));
            break;
        }
        default: break;
    }
    physics.attach(i);
    // The indexes hold positions as Box2D reports them (a body's position is exactly its definition's),
    // so queries compute bit-identical distances.
    const auto k8 = static_cast<std::uint8_t>(kind);
    if (entities.moving(i)) index.moving.insert(i, entities.idAt(i).generation, k8, position.x, position.y);
    else index.resting.insert(i, entities.idAt(i).generation, k8, position.x, position.y);
    report(EventKind::Spawned, cause, i, {});
    return i;
}

void WorldState::kill(std::uint32_t i, Cause cause, EventActor by) {
    if (!entities.aliveAt(i)) return;
    report(EventKind::Died, cause, i, by);
    const EntityKind k = entities.kind(i);
    const EntityKindDef& def = entityKindDef(k);
    if (def.claimsCell) {
        const CellPos c = entities.cells()[i].cell;
        if (cellOwner(c) == i) setCellOwner(c, EntityId::kNone);
        const bool sliding = k == EntityKind::Block && (entities.flags(i) & kFlagSliding);
        if (def.blocksWalkers && !sliding && grid.inside(c.x, c.y)) grid.vacate(c.x, c.y);
    }
    if (!index.resting.remove(i) && k == EntityKind::Block)
        index.sliding.erase(std::remove(index.sliding.begin(), index.sliding.end(), i), index.sliding.end());
    index.moving.remove(i);
    physics.detach(i);
    entities.retire(i);
}

void WorldState::applyBirths() {
    entities.releaseRetired();
    // Spawns may ask for more (none do today); those wait for the next tick.
    std::vector<PendingSpawn> births;
    births.swap(pendingSpawns);
    for (const PendingSpawn& p : births) {
        if (p.kind == EntityKind::Hero) continue;  // heroes come from the level only
        const std::uint32_t i = create(p.kind, p.monsterKind, p.position, p.cause);
        if (p.kind == EntityKind::Monster) entities.setParent(i, p.parent);
        if (p.kind == EntityKind::Bolt) {
            physics.setVelocity(i, {p.direction.x * params.boltSpeed, p.direction.y * params.boltSpeed});
            entities.setFacing(i, p.direction);
            const double flight = static_cast<double>(params.boltRange / params.boltSpeed) * kTickRate;
            entities.setTimer(i, std::max(1, static_cast<int>(std::lround(flight))));
            entities.setShooter(i, p.shooter);
        }
    }
    births.clear();
    if (pendingSpawns.empty()) pendingSpawns.swap(births);  // keep the capacity
}

void WorldState::report(EventKind kind, Cause cause, std::uint32_t subject, EventActor by, std::int32_t amount) {
    WorldEvent e;
    e.kind = kind;
    e.cause = cause;
    e.subject = entities.idAt(subject);
    e.subjectKind = entities.kind(subject);
    e.subjectMonster = entities.monsterKind(subject);
    e.by = by.id;
    e.byKind = by.kind;
    e.byMonster = by.monster;
    e.amount = amount;
    e.position = entities.position(subject);
    events.push_back(e);
}

void WorldState::markHurt(std::uint32_t i) {
    entities.setFlags(i, kFlagHurt, 0);
    hurt.push_back(i);
}

HeroRow* WorldState::heroRowOf(std::uint32_t slot) {
    for (HeroRow& h : heroes)
        if (h.entity.index == slot) return &h;
    return nullptr;
}

std::vector<std::uint32_t> WorldState::heroSlots() const {
    std::vector<std::uint32_t> out;
    for (const HeroRow& h : heroes) out.push_back(h.entity.index);
    return out;
}

}  // namespace deixis::game
