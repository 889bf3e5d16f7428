// The entity table: slots, columns, side rows and rosters, and the state hash with its per-group cache.
#include "world/entity_table.hpp"

#include <algorithm>

#include "entity_kinds.hpp"

namespace deixis::game {

namespace {

template <class T>
void insertSorted(std::vector<T>& v, T x) {
    v.insert(std::lower_bound(v.begin(), v.end(), x), x);
}
template <class T>
void eraseSorted(std::vector<T>& v, T x) {
    const auto at = std::lower_bound(v.begin(), v.end(), x);
    if (at != v.end() && *at == x) v.erase(at);
}

}  // namespace

template <class Row>
void KindRows<Row>::add(std::uint32_t slot, Row row) {
    if (slot >= rowOf_.size()) rowOf_.resize(slot + 1, kNone);
    rowOf_[slot] = static_cast<std::uint32_t>(rows_.size());
    rows_.push_back(row);
    slotOf_.push_back(slot);
}

template <class Row>
void KindRows<Row>::remove(std::uint32_t slot) {
    if (!has(slot)) return;
    const std::uint32_t r = rowOf_[slot];
    const std::uint32_t last = static_cast<std::uint32_t>(rows_.size()) - 1;
    if (r != last) {
        rows_[r] = rows_[last];
        slotOf_[r] = slotOf_[last];
        rowOf_[slotOf_[r]] = r;
    }
    rows_.pop_back();
    slotOf_.pop_back();
    rowOf_[slot] = kNone;
}

std::uint32_t EntityTable::create(EntityKind kind, MonsterKind monsterKind, Vec2 position, bool moving) {
    std::uint32_t i;
    if (!freeSlots_.empty()) {
        i = freeSlots_.back();
        freeSlots_.pop_back();
        ++generation_[i];
    } else {
        i = capacity();
        kind_.push_back(kind);
        monsterKind_.push_back(monsterKind);
        generation_.push_back(0);
        alive_.push_back(0);
        position_.push_back({});
        velocity_.push_back({});
        radius_.push_back(0);
        facing_.push_back({1, 0});
        health_.push_back(0);
        flags_.push_back(0);
        timer_.push_back(0);
        moving_.push_back(0);
        cache_.entity.push_back(0);
        cache_.entityValid.push_back(0);
        if (i % kHashGroupSlots == 0) {
            cache_.group.push_back(0);
            cache_.groupValid.push_back(0);
        }
    }
    kind_[i] = kind;
    monsterKind_[i] = monsterKind;
    alive_[i] = 1;
    position_[i] = position;
    velocity_[i] = {};
    radius_[i] = 0;
    facing_[i] = {1, 0};
    health_[i] = 1;
    flags_[i] = 0;
    timer_[i] = 0;
    moving_[i] = moving ? 1 : 0;
    switch (kind) {  // the side rows of its kind
        case EntityKind::Monster: monsterRows_.add(i, {}); break;
        case EntityKind::Generator: generatorRows_.add(i, {}); break;
        case EntityKind::Block: blockRows_.add(i, {}); break;
        case EntityKind::Bolt: boltRows_.add(i, {}); break;
        default: break;
    }
    if (entityKindDef(kind).claimsCell) cellRows_.add(i, {});
    if (moving) insertSorted(rosters_.movers, i);
    if (entityKindDef(kind).timed) insertSorted(rosters_.timed, i);
    // Sorted insert: a reused slot can have a lower index than monsters already listed.
    if (kind == EntityKind::Monster) insertSorted(rosters_.monsters, idAt(i));
    invalidateHash(i);
    return i;
}

void EntityTable::retire(std::uint32_t i) {
    if (!aliveAt(i)) return;
    if (kind_[i] == EntityKind::Monster) eraseSorted(rosters_.monsters, idAt(i));
    if (moving_[i]) eraseSorted(rosters_.movers, i);
    if (entityKindDef(kind_[i]).timed) eraseSorted(rosters_.timed, i);
    monsterRows_.remove(i);
    generatorRows_.remove(i);
    blockRows_.remove(i);
    cellRows_.remove(i);
    boltRows_.remove(i);
    lootRows_.remove(i);
    alive_[i] = 0;
    moving_[i] = 0;
    invalidateHash(i);  // its slot group's word loses it
    retired_.push_back(i);
}

void EntityTable::releaseRetired() {
    freeSlots_.insert(freeSlots_.end(), retired_.begin(), retired_.end());
    retired_.clear();
}

void EntityTable::setPosition(std::uint32_t i, Vec2 p) {
    position_[i] = p;
    invalidateHash(i);
}
void EntityTable::setVelocity(std::uint32_t i, Vec2 v) {
    velocity_[i] = v;
    invalidateHash(i);
}
void EntityTable::setRadius(std::uint32_t i, float r) {
    radius_[i] = r;
    invalidateHash(i);
}
void EntityTable::setFacing(std::uint32_t i, Vec2 f) {
    facing_[i] = f;
    invalidateHash(i);
}
void EntityTable::setHealth(std::uint32_t i, std::int32_t hp) {
    health_[i] = hp;
    invalidateHash(i);
}
void EntityTable::setFlags(std::uint32_t i, std::uint32_t set, std::uint32_t clear) {
    flags_[i] = (flags_[i] & ~clear) | set;
    invalidateHash(i);
}
void EntityTable::setTimer(std::uint32_t i, std::int32_t ticks) {
    timer_[i] = ticks;
    invalidateHash(i);
}
void EntityTable::setMoving(std::uint32_t i, bool moving) {
    if (moving == (moving_[i] != 0)) return;
    moving_[i] = moving ? 1 : 0;
    if (moving) insertSorted(rosters_.movers, i);
    else eraseSorted(rosters_.movers, i);
    if (!moving) velocity_[i] = {};  // at rest: no body, no velocity (as a static body's)
    invalidateHash(i);
}
void EntityTable::setCooldown(std::uint32_t i, std::int32_t ticks) {
    monsterRows_.edit(i).cooldown = ticks;
    invalidateHash(i);
}
void EntityTable::setParent(std::uint32_t i, EntityId generator) {
    monsterRows_.edit(i).parent = generator;
    invalidateHash(i);
}
void EntityTable::setSchedule(std::uint32_t i, GeneratorRow schedule) {
    generatorRows_.edit(i) = schedule;
    invalidateHash(i);
}
void EntityTable::setSlide(std::uint32_t i, Direction d) {
    blockRows_.edit(i).slide = d;
    invalidateHash(i);
}
void EntityTable::setCell(std::uint32_t i, CellPos cell) {
    cellRows_.edit(i).cell = cell;
    invalidateHash(i);
}
void EntityTable::setShooter(std::uint32_t i, EntityId hero) {
    boltRows_.edit(i).shooter = hero;
    invalidateHash(i);
}
void EntityTable::setLoot(std::uint32_t i, EntityKind item) {
    if (lootRows_.has(i)) lootRows_.edit(i).item = item;
    else lootRows_.add(i, {item});
    invalidateHash(i);
}

std::uint64_t EntityTable::entityHash(std::uint32_t i) const {
    Hasher h;
    h.u32(i);
    h.u32(generation_[i]);
    h.u32(static_cast<std::uint32_t>(kind_[i]) | static_cast<std::uint32_t>(monsterKind_[i]) << 8);
    // Resting things hash as a static body would: zero velocity. Bodies never rotate (fixed rotation),
    // so every angle and angular velocity is zero.
    const Vec2 p = position_[i];
    const Vec2 v = moving_[i] ? velocity_[i] : Vec2{};
    h.f32(p.x);
    h.f32(p.y);
    h.f32(v.x);
    h.f32(v.y);
    h.f32(0.0f);
    h.f32(0.0f);
    h.f32(facing_[i].x);
    h.f32(facing_[i].y);
    h.i32(health_[i]);
    h.u32(flags_[i]);
    h.i32(timer_[i]);
    const MonsterRow m = monsterRows_.get(i);
    h.i32(m.cooldown);
    h.u32(m.parent.index);
    h.u32(m.parent.generation);
    h.u32(static_cast<std::uint32_t>(blockRows_.get(i).slide));
    const CellPos c = cellRows_.get(i).cell;
    h.i32(c.x);
    h.i32(c.y);
    h.u32(lootRows_.has(i) ? static_cast<std::uint32_t>(lootRows_[i].item) + 1 : 0);
    return h.value();
}

void EntityTable::hashInto(Hasher& h, bool useCache, TaskPool* pool) const {
    // Resting entities by slot group, then the moving ones one by one: every live entity is exactly
    // one of the two, and both parts go in slot order.
    const auto groups = static_cast<std::uint32_t>(cache_.group.size());
    for (std::uint32_t g = 0; g < groups; ++g) {
        if (useCache && cache_.groupValid[g]) {
            h.u64(cache_.group[g]);
            continue;
        }
        const std::uint64_t word = groupHash(g, useCache);
        if (useCache) {
            cache_.group[g] = word;
            cache_.groupValid[g] = 1;
        }
        h.u64(word);
    }
    const std::vector<std::uint32_t>& movers = rosters_.movers;
    if (!pool) {
        for (const std::uint32_t i : movers) h.u64(entityHash(i));
        return;
    }
    // Each mover's hash is its own chain: those run on the pool, and only the words are chained here.
    moverHashes_.resize(movers.size());
    pool->run([&](int part) {
        const auto [begin, end] = TaskPool::range(static_cast<int>(movers.size()), part, pool->threads(), 8);
        for (int k = begin; k < end; ++k) moverHashes_[static_cast<std::size_t>(k)] = entityHash(movers[static_cast<std::size_t>(k)]);
    });
    for (const std::uint64_t e : moverHashes_) h.u64(e);
}

std::uint64_t EntityTable::groupHash(std::uint32_t g, bool useCache) const {
    // A resting entity's hash changes only through the setters, each of which drops it (and so its
    // group): its hash and the group's word hold until then.
    Hasher h;
    const std::uint32_t end = std::min(capacity(), (g + 1) * kHashGroupSlots);
    for (std::uint32_t i = g * kHashGroupSlots; i < end; ++i) {
        if (!alive_[i] || moving_[i]) continue;
        if (useCache && cache_.entityValid[i]) {
            h.u64(cache_.entity[i]);
            continue;
        }
        const std::uint64_t e = entityHash(i);
        if (useCache) {
            cache_.entity[i] = e;
            cache_.entityValid[i] = 1;
        }
        h.u64(e);
    }
    return h.value();
}

}  // namespace deixis::game
