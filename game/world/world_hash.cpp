// The world's part of the state hash, with the per-entity cache for things at rest.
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
    const b2Vec2 p = body_[i]->GetPosition();
    const b2Vec2 v = body_[i]->GetLinearVelocity();
    h.f32(p.x);
    h.f32(p.y);
    h.f32(v.x);
    h.f32(v.y);
    h.f32(body_[i]->GetAngle());
    h.f32(body_[i]->GetAngularVelocity());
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
    for (std::uint32_t i = 0; i < entityCapacity(); ++i) {
        if (!alive_[i]) continue;
        if (useCache && hashValid_[i]) {
            h.u64(hashCache_[i]);
            continue;
        }
        const std::uint64_t e = entityHash(i);
        // A static body's Box2D state only changes through SetTransform/SetType, which World calls
        // only when the block leaves or re-enters resting_ (and invalidates it), so its hash holds
        // until one of World's own fields for it is written (invalidateHash). Moving bodies change
        // every step. A hurt entity is not cached either: mechanics() clears that flag on every slot
        // without invalidating.
        if (useCache && resting_.contains(i) && !(flags_[i] & kFlagHurt)) {
            hashCache_[i] = e;
            hashValid_[i] = 1;
        }
        h.u64(e);
    }
}

std::vector<EntityState> World::entityStates() const {
    std::vector<EntityState> out;
    for (std::uint32_t i = 0; i < entityCapacity(); ++i)
        if (alive_[i]) out.push_back({entity(i), entityHash(i)});
    return out;
}

}  // namespace deixis::game
