// The act phase: resource arbitration, then the granted leaf behaviors steer, look, take loot and break ice.
#include <algorithm>
#include <cmath>
#include <span>

#include "npc_handles.hpp"
#include "npc/npc_system.hpp"

namespace deixis::game {

void NpcSystem::act(World& world) {
    // Serial first: the shared hero field (read by every part), then the parts, then in NPC order the
    // steps that draw on the world's one RNG or take and break things, exactly as a single pass would.
    heroField_.update(world, static_cast<int>(std::ceil(perception_)) + 8);  // perception + room to route round a corner
    fanOut(world, [&](int part) { actRange(world, part); });
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        for (PartScratch& ps : parts_)
            for (const Deferred& d : ps.deferred)
                if (d.kind == static_cast<int>(pp->kind())) finishNpc(world, *pp, d);
    }
    writeBodies(world);
}

void NpcSystem::writeBodies(World& world) {
    // The steering and turning of every NPC in one tight pass on the calling thread: the writes do not
    // depend on each other, so their cache misses overlap (as the gather in sense does for the reads),
    // and the Box2D bodies stay in the cache of the core that steps the physics (a worker writing them
    // paid a cross-core transfer per body: five times slower, measured).
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        NpcPopulation& p = *pp;
        for (int n = 0; n < p.capacity; ++n) {
            NpcBody& body = p.body[static_cast<std::size_t>(n)];
            if (!p.used[static_cast<std::size_t>(n)]) continue;
            if (body.steering) world.setVelocity(p.entity[static_cast<std::size_t>(n)], body.steer);
            if (body.turned) world.setFacing(p.entity[static_cast<std::size_t>(n)], body.facing);
            if (body.scared) world.setFlags(p.entity[static_cast<std::size_t>(n)], body.afraid ? kFlagAfraid : 0, body.afraid ? 0 : kFlagAfraid);
            body.steering = body.turned = body.scared = 0;
        }
    }
}

void NpcSystem::actRange(World& world, int part) {
    PartScratch& ps = parts_[static_cast<std::size_t>(part)];
    ps.deferred.clear();
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        NpcPopulation& p = *pp;
        const auto [first, last] = TaskPool::range(p.capacity, part, pool_->threads());
        for (int n = first; n < last; ++n)
            if (p.used[static_cast<std::size_t>(n)]) actNpc(world, p, n, part, ps);
    }
}

int resourceRequests(const NpcBrainDef& d, std::span<const ai::BehaviorChoice> choice, std::span<ai::ResourceRequest> out) {
    int n = 0;
    for (std::size_t i = 0; i < choice.size(); ++i) {
        if (!choice[i].active()) continue;
        const LeafBehavior lb = d.leaf[i];
        for (const ai::ResourceRequestDecl& r : d.brain.spec.behaviors[i].resources) {
            if (static_cast<std::size_t>(n) == out.size()) return n;
            const bool lookAhead = r.resource == d.gaze && (lb == LeafBehavior::Flee || lb == LeafBehavior::Wander);
            out[static_cast<std::size_t>(n++)] = {static_cast<int>(i), r.resource,
                                                  std::fabs(choice[i].strength) * static_cast<float>(r.priority),
                                                  lookAhead ? -1 : choice[i].slot};
        }
    }
    return n;
}

void NpcSystem::arbitrate(NpcPopulation& p, int npc, int part, PartScratch& ps) {
    // Requests: each active behavior asks for its declared resources at |strength| x declared priority.
    // Fleeing and wandering point the gaze where they run (slot -1); the others at their target.
    const NpcBrainDef& d = p.brain();
    const int nb = d.behaviorCount();
    const ai::BehaviorChoice* choice = p.choices.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(nb);
    std::vector<ai::ResourceRequest>& req = ps.requests;  // sized kMaxRequests once: no per-NPC initialization
    const int nreq = resourceRequests(d, std::span<const ai::BehaviorChoice>(choice, static_cast<std::size_t>(nb)),
                                      std::span<ai::ResourceRequest>(req.data(), static_cast<std::size_t>(kMaxRequests)));
    const int nr = p.arbiter.resources();
    std::span<ai::ResourceGrant> grants(p.grants.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(nr),
                                        static_cast<std::size_t>(nr));
    p.arbiter.arbitrate(npc, std::span<const ai::ResourceRequest>(req.data(), static_cast<std::size_t>(nreq)), grants,
                        p.partArbiter[static_cast<std::size_t>(part)]);
    std::uint32_t heldMask = 0;  // behaviors holding something this tick
    for (int r = 0; r < nr; ++r) {
        const ai::ResourceGrant& g = grants[static_cast<std::size_t>(r)];
        if (g.behavior < 0) continue;
        heldMask |= 1u << g.behavior;
        if (g.slot >= 0) p.memory.markUsed(npc, g.slot, tick_);
    }
    for (int i = 0; i < nb; ++i)
        if ((heldMask >> i) & 1u) ++ps.ticks[static_cast<std::size_t>(p.kind())][static_cast<std::size_t>(i)];
}

void NpcSystem::actNpc(World& world, NpcPopulation& p, int npc, int part, PartScratch& ps) {
    arbitrate(p, npc, part, ps);
    const NpcBrainDef& d = p.brain();
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const ai::ResourceGrant* grants = p.grants.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.arbiter.resources());
    bool pushing = false;
    const bool reroll = moveLegs(world, p, npc, pushing, ps);
    // Hands (they take and break things) and new wander headings (the RNG) run later, in NPC order.
    const bool hands = d.hands >= 0 && grants[d.hands].behavior >= 0;
    if (hands || reroll) ps.deferred.push_back({static_cast<int>(p.kind()), npc, reroll, pushing});
    else if (!pushing) body.pushTicks = 0;
    turnGaze(world, p, npc);
    const bool afraid = d.legs >= 0 && grants[d.legs].behavior >= 0 &&
                        d.leaf[static_cast<std::size_t>(grants[d.legs].behavior)] == LeafBehavior::Flee;
    // The afraid flag is this system's alone (the world never changes it): compare with what was last set,
    // and write it with the steering in the serial pass (the world is locked while the parts run).
    if (afraid != (body.afraid != 0)) {
        body.afraid = afraid ? 1 : 0;
        body.scared = 1;
    }
}

bool NpcSystem::moveLegs(const World& world, NpcPopulation& p, int npc, bool& pushing, PartScratch& ps) {
    // The behavior holding the legs steers; returns whether a wandering NPC needs a new heading.
    const NpcBrainDef& d = p.brain();
    if (d.legs < 0) return false;
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const ai::ResourceGrant& g = p.grants[static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.arbiter.resources()) +
                                          static_cast<std::size_t>(d.legs)];
    if (g.behavior < 0) {
        steer(world, p, npc, {0, 0});  // nothing to do: come to rest instead of drifting on
        return false;
    }
    const SlotObject* t = slotTarget(world, p, npc, g.slot);
    // The hero field leads to where the hero is now: only for a hero sensed this tick (a remembered
    // place is searched by a path of its own).
    const bool heroNow = t && t->kind == EntityKind::Hero && t->seenTick == tick_;
    switch (d.leaf[static_cast<std::size_t>(g.behavior)]) {
        case LeafBehavior::Chase:
        case LeafBehavior::Attack:
        case LeafBehavior::Pickup:
        case LeafBehavior::LookAt:
            if (t) steer(world, p, npc, routeTo(world, body.position, t->position, heroNow, ps));
            break;
        case LeafBehavior::Push:
            if (t) {
                steer(world, p, npc, normalized(sub(t->position, body.position)));
                pushing = true;
            }
            break;
        case LeafBehavior::Flee:
            if (t) steer(world, p, npc, fleeFrom(world, body, *t));
            break;
        case LeafBehavior::Avoid:
            if (t) steer(world, p, npc, sidestep(world, body, *t));
            break;
        case LeafBehavior::Wander:
            // A new heading draws on the world's RNG, so it waits for the serial pass (finishNpc).
            if (--body.wanderTicks <= 0 || len(body.velocity) < 0.2f * world.monsterSpeed(p.kind())) return true;
            wander(world, p, npc);
            break;
    }
    return false;
}

Vec2 NpcSystem::fleeFrom(const World& world, const NpcBody& body, const SlotObject& threat) const {
    Vec2 away = normalized(sub(body.position, threat.position));
    if (threat.kind != EntityKind::Hero) return away;
    // Uphill on the hero field: away along corridors, not into the nearest wall.
    const CellPos c = World::cellOf(body.position);
    const CellPos u = heroField_.uphill(world.grid(), c.x, c.y);
    if (u == c) return away;
    const Vec2 up = normalized(sub(World::cellCenter(u), body.position));
    return normalized({up.x * 2.0f + away.x, up.y * 2.0f + away.y});
}

Vec2 NpcSystem::sidestep(const World& world, const NpcBody& body, const SlotObject& block) const {
    // Out of a sliding block's lane, to the side this NPC already is on (the other side if that is walled).
    const Vec2 u = normalized(block.velocity);
    const Vec2 r = sub(body.position, block.position);
    const float side = r.x * u.y - r.y * u.x;
    const Vec2 perp = side >= 0 ? Vec2{u.y, -u.x} : Vec2{-u.y, u.x};
    const CellPos c = World::cellOf(body.position);
    const CellPos next = World::cellOf({body.position.x + perp.x, body.position.y + perp.y});
    const bool open = world.grid().walkable(next.x, next.y) || next == c;
    return open ? perp : Vec2{-perp.x, -perp.y};
}

void NpcSystem::turnGaze(const World& world, NpcPopulation& p, int npc) {
    // Look at the granted target, else where the body is going.
    const NpcBrainDef& d = p.brain();
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    Vec2 facing = body.facing;
    const ai::ResourceGrant* g = d.gaze >= 0 ? &p.grants[static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.arbiter.resources()) +
                                                         static_cast<std::size_t>(d.gaze)]
                                             : nullptr;
    if (g && g->behavior >= 0 && g->slot >= 0) {
        if (const SlotObject* t = slotTarget(world, p, npc, g->slot)) {
            const Vec2 dir = normalized(sub(t->position, body.position));
            if (len(dir) > 0) facing = dir;
        }
    } else if (len(body.velocity) > 0.3f) {
        facing = normalized(body.velocity);
    }
    if (!(facing == body.facing)) {
        body.facing = facing;
        body.turned = 1;  // written with the steering at the end of act
    }
}

const SlotObject* NpcSystem::slotTarget(const World& world, const NpcPopulation& p, int npc, int slot) {
    if (slot < 0 || slot >= p.slots) return nullptr;
    const SlotObject& so = p.slot[static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots) + static_cast<std::size_t>(slot)];
    return so.id.valid() && world.alive(so.id) ? &so : nullptr;
}

void NpcSystem::wander(const World& world, NpcPopulation& p, int npc) {
    const NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const Vec2 dn = normalized({static_cast<float>(kNeighbourDx[body.wanderDir]), static_cast<float>(kNeighbourDy[body.wanderDir])});
    steer(world, p, npc, {dn.x * 0.6f, dn.y * 0.6f});
}

void NpcSystem::finishNpc(World& world, NpcPopulation& p, const Deferred& d) {
    NpcBody& body = p.body[static_cast<std::size_t>(d.npc)];
    if (d.reroll) {
        body.wanderDir = static_cast<std::uint8_t>(world.rng().below(8));
        body.wanderTicks = 60 + static_cast<std::int32_t>(world.rng().below(90));
        wander(world, p, d.npc);
    }
    bool pushing = d.pushing;
    useHands(world, p, d.npc, pushing);
    if (!pushing) body.pushTicks = 0;
}

void NpcSystem::useHands(World& world, NpcPopulation& p, int npc, bool& pushing) {
    // Hands: take loot within reach, or keep breaking the block being pushed. Whether a theft succeeds
    // is the world's rule (World::stealLoot); deciding to try is the brain's.
    const NpcBrainDef& d = p.brain();
    if (d.hands < 0) return;
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const ai::ResourceGrant& g = p.grants[static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.arbiter.resources()) +
                                          static_cast<std::size_t>(d.hands)];
    if (g.behavior < 0) return;
    const LeafBehavior lb = d.leaf[static_cast<std::size_t>(g.behavior)];
    const SlotObject* t = slotTarget(world, p, npc, g.slot);
    const bool reach = t && t->distance <= body.radius + t->radius + kTouchSlack + 0.1f;
    const EntityId self = p.entity[static_cast<std::size_t>(npc)];
    if (lb == LeafBehavior::Pickup && reach && !body.carrying) {
        if (world.stealLoot(self, t->id)) body.carrying = 1;
    } else if (lb == LeafBehavior::Push && reach) {
        if (body.pushTarget != t->id.index) {
            body.pushTarget = t->id.index;
            body.pushTicks = 0;
        }
        if (++body.pushTicks >= kBreakTicks) {
            world.breakBlock(self, t->id);
            body.pushTicks = 0;
            body.pushTarget = 0xffffffffu;
        }
        pushing = true;
    }
}

void NpcSystem::steer(const World& world, NpcPopulation& p, int npc, Vec2 dir) {
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const float speed = world.monsterSpeed(p.kind());
    const Vec2 want{dir.x * speed, dir.y * speed};
    body.steer = {body.velocity.x + (want.x - body.velocity.x) * kSteerGain,
                  body.velocity.y + (want.y - body.velocity.y) * kSteerGain};
    body.steering = 1;  // written to the body at the end of act (nothing reads it before the step)
}

Vec2 NpcSystem::routeTo(const World& world, Vec2 from, Vec2 to, bool targetIsHero, PartScratch& ps) const {
    // Straight only when nothing stands between (a wall between two close bodies is still a wall);
    // otherwise around the walls: the hero along the shared hero field (as always beyond arm's reach,
    // where cell-to-cell steps round corners cleanly), anything else along a short search of its own.
    const Vec2 d = sub(to, from);
    // (A hero beyond arm's reach takes the field whatever the line: no grid walk needed for it.)
    if ((!targetIsHero || len(d) < 1.2f) && gridLineOfSight(world.grid(), from, to)) return normalized(d);
    const CellPos c = World::cellOf(from);
    const CellPos tc = World::cellOf(to);
    CellPos n = c;
    if (!targetIsHero) {
        n = localStep(world, c, tc, ps);
    } else if (heroField_.at(c.x, c.y) == HeroField::kUnreachable) {
        return normalized(d);  // outside the field's window: no way known
    } else if (heroField_.leadsTo(c.x, c.y) == heroField_.leadsTo(tc.x, tc.y)) {
        n = heroField_.downhill(world.grid(), c.x, c.y);
    } else {
        // With several heroes the field leads to the nearest one: towards another, a search of its own.
        n = localStep(world, c, tc, ps);
    }
    if (n == c) return normalized(d);  // at the target's cell, or no way known: straight is all there is
    return normalized(sub(World::cellCenter(n), from));
}

CellPos NpcSystem::localStep(const World& world, CellPos from, CellPos to, PartScratch& ps) const {
    // A BFS from the target over the box around both cells (a margin to go round a wall), only when the
    // straight way is blocked; too far apart for a short search: no answer (straight on).
    const int margin = 4, limit = 2 * static_cast<int>(std::ceil(perception_)) + 2 * margin + 1;
    const int x0 = std::min(from.x, to.x) - margin, y0 = std::min(from.y, to.y) - margin;
    const int w = std::abs(from.x - to.x) + 2 * margin + 1, h = std::abs(from.y - to.y) + 2 * margin + 1;
    if (w > limit || h > limit) return from;
    FieldSpec spec;
    spec.window = {x0, y0, w, h};
    ps.routeSources.assign(1, to);
    ps.route.build(world.grid(), ps.routeSources, spec);
    return ps.route.downhill(world.grid(), from.x, from.y);
}

}  // namespace deixis::game
