// The world's part of the state hash, with per-entity and per-slot-group caches for things at rest.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

std::uint64_t World::entityHash(std::uint32_t i) const {
    Hasher h;
    h.u32(i);
    h.u32(generation_[i]);
    h.u32(static_cast<std::uint32_t>(kind_[i]) | static_cast<std::uint32_t>(monsterKind_[i]) << 8);
    // Resting things have no body of their own; they hash as a static body would: zero velocity and
    // angle, so their words are those they had when every entity had a body.
    const b2Body* body = body_[i];
    const b2Vec2 p = body ? body->GetPosition() : toB2(positions_[i]);
    const b2Vec2 v = body ? body->GetLinearVelocity() : b2Vec2(0.0f, 0.0f);
    h.f32(p.x);
    h.f32(p.y);
    h.f32(v.x);
    h.f32(v.y);
    h.f32(body ? body->GetAngle() : 0.0f);
    h.f32(body ? body->GetAngularVelocity() : 0.0f);
    h.f32(facing_[i].x);
    h.f32(facing_[i].y);
    h.i32(health_[i]);
    h.u32(flags_[i]);
    h.i32(timer_[i]);
    h.i32(cooldown_[i]);
    h.u32(parent_[i].index);
    h.u32(parent_[i].generation);
    h.u32(slideDir_[i]);
    h.i32(cell_[i].x);
    h.i32(cell_[i].y);
    return h.value();
}

void World::hashInto(Hasher& h) const { hashWorld(h, true); }
void World::hashIntoUncached(Hasher& h) const { hashWorld(h, false); }

void World::hashWorld(Hasher& h, bool useCache) const {
    h.u32(tick_);
    h.u32(static_cast<std::uint32_t>(outcome_));
    h.u64(rng_.state());
    h.u64(rng_.increment());
    h.i32(score_);
    h.i32(keys_);
    h.i32(poweredTicks_);
    h.i32(fireCooldown_);
    h.i32(drainTicks_);
    h.u32(usePressed_ ? 1u : 0u);
    h.i32(doorsOpened_);
    h.u32(static_cast<std::uint32_t>(entityCapacity()));
    // Resting entities by slot group, then the moving ones (bodies of their own) one by one: every
    // live entity is exactly one of the two, and both parts go in slot order.
    const auto groups = static_cast<std::uint32_t>(groupHash_.size());
    for (std::uint32_t g = 0; g < groups; ++g) {
        if (useCache && groupHashValid_[g]) {
            h.u64(groupHash_[g]);
            continue;
        }
        const std::uint64_t word = groupHash(g, useCache);
        if (useCache) {
            groupHash_[g] = word;
            groupHashValid_[g] = 1;
        }
        h.u64(word);
    }
    for (const std::uint32_t i : movers_) h.u64(entityHash(i));
}

std::uint64_t World::groupHash(std::uint32_t g, bool useCache) const {
    // Resting entities' state changes only through World's own writes, each of which invalidates the
    // entity (and so its group): their hashes and the group's word hold until then.
    Hasher h;
    const std::uint32_t end = std::min(entityCapacity(), (g + 1) * kHashGroupSlots);
    for (std::uint32_t i = g * kHashGroupSlots; i < end; ++i) {
        if (!alive_[i] || !resting_.contains(i)) continue;
        if (useCache && hashValid_[i]) {
            h.u64(hashCache_[i]);
            continue;
        }
        const std::uint64_t e = entityHash(i);
        if (useCache) {
            hashCache_[i] = e;
            hashValid_[i] = 1;
        }
        h.u64(e);
    }
    return h.value();
}

std::vector<EntityState> World::entityStates() const {
    std::vector<EntityState> out;
    for (std::uint32_t i = 0; i < entityCapacity(); ++i)
        if (alive_[i]) out.push_back({entity(i), entityHash(i)});
    return out;
}

}  // namespace deixis::game
