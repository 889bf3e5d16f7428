// The sense phase: what each NPC perceives, what it keeps in working memory, and its sensor masks.
#include <algorithm>
#include <bit>
#include <cmath>

#include "npc_handles.hpp"
#include "npc/npc_system.hpp"

namespace deixis::game {

using ai::SlotMask;

void NpcSystem::sense(const World& world) {
    tick_ = world.tickCount();
    heroCount_ = 0;
    anyHeroPowered_ = false;
    for (int h = 0; h < world.players(); ++h) {
        const HeroView hero = world.hero(h);
        if (!hero.alive) continue;
        heroes_[static_cast<std::size_t>(heroCount_++)] = {hero.id, hero.position, hero.poweredTicks > 0, hero.keys > 0,
                                                           world.heroCarriesLoot(world.heroes()[static_cast<std::size_t>(h)])};
        anyHeroPowered_ = anyHeroPowered_ || hero.poweredTicks > 0;
    }
    applyPopulation(world);
    // A shoved ice block is loud (track heard it at the end of the last tick): NPCs that care about
    // sliding blocks look around at once, so a block launched between two of their senses gets no
    // head start.
    const int shoves = shovesNoted_;
    shovesNoted_ = 0;
    shovesHeard_ += shoves;
    const bool shove = shoves > 0;
    // A block slides at block_speed until it hits something; watch for as long as it can take to cross the map.
    if (shove) shoveWatch_ = static_cast<std::int32_t>(static_cast<float>(std::max(world.width(), world.height())) /
                                                       std::max(0.5f, world.params().blockSpeed) * kTickRate) + 2;
    else if (shoveWatch_ > 0) --shoveWatch_;
    fanOut(world, [&](int part) { gatherBodies(world, part); });
    fanOut(world, [&](int part) { senseRange(world, part, shove); });
}

void NpcSystem::gatherBodies(const World& world, int part) {
    // A tight gather of the part's body states before anyone senses: the loads do not depend on each
    // other, so the CPU overlaps their misses, where the per-NPC passes would take them one at a time.
    // In parts of its own (20,000 NPCs' gather on one thread was most of what kept sense from scaling),
    // and a job of its own, since sensing may read any NPC's body.
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        NpcPopulation& p = *pp;
        const bool hurt = p.brain().sensor[kSenseHurt] >= 0;
        const auto [first, last] = TaskPool::range(p.capacity, part, pool_->threads());
        for (int n = first; n < last; ++n) {
            if (!p.used[static_cast<std::size_t>(n)]) continue;
            NpcBody& body = p.body[static_cast<std::size_t>(n)];
            const std::uint32_t e = p.entity[static_cast<std::size_t>(n)].index;
            body.position = world.positionAt(e);
            body.velocity = world.velocityAt(e);
            if (hurt) body.health = world.healthAt(e);
        }
    }
}

void NpcSystem::senseRange(const World& world, int part, bool shove) {
    const auto k = static_cast<std::uint32_t>(options_.senseInterval);
    const auto scan = static_cast<std::uint32_t>(options_.scanInterval);
    PartScratch& ps = parts_[static_cast<std::size_t>(part)];
    for (auto& pp : kinds_) {
        if (!pp || pp->live == 0) continue;
        NpcPopulation& p = *pp;
        const bool alarmed = shove && p.brain().sensor[kSenseInPath] >= 0;
        const auto [first, last] = TaskPool::range(p.capacity, part, pool_->threads());
        for (int n = first; n < last; ++n) {
            if (!p.used[static_cast<std::size_t>(n)]) continue;
            const NpcBody& body = p.body[static_cast<std::size_t>(n)];
            const std::uint32_t phase = static_cast<std::uint32_t>(n) + tick_;
            if (body.fresh || alarmed || phase % k == 0) fullSense(world, p, n, body.fresh || alarmed || phase % scan == 0, ps);
            updateMasks(world, p, n);
            if (p.brain().functionCount() > 0) updateFunctions(p, n);
        }
    }
}

void NpcSystem::fullSense(const World& world, NpcPopulation& p, int npc, bool scan, PartScratch& ps) {
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    body.fresh = 0;
    // The heroes are a few known entities: their distances need no tree query. Brains that perceive
    // nothing else (grunts, ghosts) skip the Box2D query altogether, which keeps their sensing cost
    // independent of how crowded the room is; the others query for their kinds only, and every hero in
    // range joins the sorted list.
    const KindMask queryKinds = p.brain().queryKinds;
    const KindMask others = queryKinds & ~kindBit(EntityKind::Hero);
    if (others != 0 && scan) world.queryRadius(body.position, perception_, others, ps.neighbors);
    else ps.neighbors.clear();
    if (queryKinds & kindBit(EntityKind::Hero))
        for (int h = 0; h < heroCount_; ++h) {
            const SensedHero& hero = heroes_[static_cast<std::size_t>(h)];
            const float hd = len(sub(hero.position, body.position));
            if (hd > perception_) continue;
            const Neighbor hn{hero.id, EntityKind::Hero, hd};
            ps.neighbors.insert(std::lower_bound(ps.neighbors.begin(), ps.neighbors.end(), hn, byDistanceThenId), hn);
        }
    keepWorthwhile(world, p, npc, ps);
    if (coop_ && p.brain().sensor[kSenseQuarry] < 0 && p.brain().sensor[kSenseHurtBy] < 0) keepOneHero(p, npc, ps);
    lookAt(world, p, npc, ps);
    p.memory.offer(npc, ps.offers, tick_);
    refreshSlots(world, p, npc, scan, ps);
}

void NpcSystem::keepWorthwhile(const World& world, const NpcPopulation& p, int npc, PartScratch& ps) const {
    // Appraise everything in range, keep the kMaxKept most worth-while (ties: the query's distance/id order).
    const EntityId self = p.entity[static_cast<std::size_t>(npc)];
    ps.kept.clear();
    const std::size_t keep = static_cast<std::size_t>(std::min(kMaxKept, p.slots + 4));
    for (const Neighbor& nb : ps.neighbors) {
        if (nb.id == self) continue;
        const std::uint32_t flags = world.flagsAt(nb.id.index);
        const SensedHero* hero = nb.kind == EntityKind::Hero ? sensedHero(nb.id) : nullptr;
        AppraisalValue a = appraise(p.kind(), nb.kind, flags, nb.distance, perception_, hero && hero->powered);
        if (coop_ && hero) a.interest += heroRivalry(p.kind(), p.body[static_cast<std::size_t>(npc)].hurtBy == nb.id, hero->loot);
        const float worth = a.interest + std::fabs(a.valence);
        if (worth < p.memory.minWorth()) continue;
        if (ps.kept.size() == keep) {
            const Candidate& last = ps.kept.back();
            if (worth <= last.interest + std::fabs(last.valence)) continue;
            ps.kept.pop_back();
        }
        Candidate c{nb.id, nb.kind, nb.distance, a.interest, a.valence, 0};
        auto at = ps.kept.end();
        while (at != ps.kept.begin()) {
            const Candidate& prev = *(at - 1);
            if (prev.interest + std::fabs(prev.valence) >= worth) break;
            --at;
        }
        ps.kept.insert(at, c);
    }
}

void NpcSystem::keepOneHero(NpcPopulation& p, int npc, PartScratch& ps) const {
    // A brain written for one hero (it declares neither quarry/1 nor hurt_by/1) keeps one hero in mind:
    // the one appraisal ranks first, the hero it already has winning ties within kHeroStickiness (so it
    // does not dither between two heroes at about the same distance). The others leave its memory.
    int best = -1;
    float bestWorth = -1e30f;
    for (std::size_t c = 0; c < ps.kept.size(); ++c) {
        const Candidate& k = ps.kept[c];
        if (k.kind != EntityKind::Hero) continue;
        const float stick = p.memory.find(npc, toHandle(k.id)) >= 0 ? kHeroStickiness : 0.0f;
        const float worth = k.interest + std::fabs(k.valence) + stick;
        if (worth > bestWorth) {
            bestWorth = worth;
            best = static_cast<int>(c);
        }
    }
    if (best < 0) return;  // no hero in range: whichever it has in mind stays (searched for, then lost)
    const EntityId chosen = ps.kept[static_cast<std::size_t>(best)].id;
    std::erase_if(ps.kept, [&](const Candidate& k) { return k.kind == EntityKind::Hero && k.id != chosen; });
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots);
    for (int s = 0; s < p.slots; ++s)
        if (p.memory.handle(npc, s) != 0 && p.slot[s0 + static_cast<std::size_t>(s)].kind == EntityKind::Hero &&
            fromHandle(p.memory.handle(npc, s)) != chosen)
            p.memory.forget(npc, s);
}

void NpcSystem::lookAt(const World& world, const NpcPopulation& p, int npc, PartScratch& ps) const {
    // Sight: the gaze cone sees to the perception radius, the periphery only close by; walls, doors and
    // ice block the ray. The hero is also heard anywhere in range, so it is offered either way.
    const NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    ps.offers.clear();
    for (Candidate& c : ps.kept) {
        const Vec2 pos = world.positionAt(c.id.index);
        const Vec2 d = sub(pos, body.position);
        const bool inCone = c.distance <= kPeripheral * perception_ || dot(normalized(d), body.facing) >= kGazeCosine;
        // Stop the ray just short of the object (the end cell is the object's own, so this only matters
        // for the rare object that overlaps a cell edge).
        const float stop = c.distance > 1e-3f ? std::fmin(0.55f, 0.5f * c.distance) / c.distance : 0.0f;
        const Vec2 end{pos.x - d.x * stop, pos.y - d.y * stop};
        // The grid knows walls, doors and resting ice exactly; sliding ice is mid-cell and moving, so
        // where some slides near the line of sight, Box2D's ray cast decides.
        c.sight = inCone && gridLineOfSight(world.grid(), body.position, end) &&
                  (!world.slidingBlockNear(body.position, end, c.id.index) ||
                   world.lineOfSight(body.position, end, c.id.index));
        if (c.sight || c.kind == EntityKind::Hero) ps.offers.push_back({toHandle(c.id), c.interest, c.valence});
    }
}

void NpcSystem::refreshSlots(const World& world, NpcPopulation& p, int npc, bool scan, const PartScratch& ps) {
    // Changed slots take their new object; every offered object updates its position and visibility.
    const SlotMask changed = p.memory.changed(npc);
    const auto s0 = static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots);
    for (int s = 0; s < p.slots; ++s) {
        SlotObject& so = p.slot[s0 + static_cast<std::size_t>(s)];
        const ai::Handle h = p.memory.handle(npc, s);
        if ((changed >> s) & 1u) {
            so = SlotObject{};
            if (h != 0) {
                so.id = fromHandle(h);
                if (world.alive(so.id)) {
                    so.kind = world.kindAt(so.id.index);
                    so.radius = world.radiusAt(so.id.index);
                    so.position = world.positionAt(so.id.index);
                    so.seenTick = tick_;
                }
            }
        }
        if (h != 0 && !world.alive(so.id)) {
            p.memory.forget(npc, s);
            so = SlotObject{};
        }
    }
    p.memory.acknowledge(npc);
    SlotMask vis = 0;
    for (const Candidate& c : ps.kept) {
        const int s = p.memory.find(npc, toHandle(c.id));
        if (s < 0) continue;
        SlotObject& so = p.slot[s0 + static_cast<std::size_t>(s)];
        so.position = world.positionAt(c.id.index);
        if (c.sight) {
            vis |= SlotMask{1} << s;
            so.seenTick = tick_;
        } else if (c.kind == EntityKind::Hero) {
            so.seenTick = tick_;  // heard: position known, not in sight
        }
    }
    if (!scan) {
        // Only the hero was looked at: everything else keeps its sighting from the last scan.
        SlotMask heroSlots = 0;
        for (int s = 0; s < p.slots; ++s)
            if (p.memory.handle(npc, s) != 0 && p.slot[s0 + static_cast<std::size_t>(s)].kind == EntityKind::Hero)
                heroSlots |= SlotMask{1} << s;
        vis |= p.visible[static_cast<std::size_t>(npc)] & ~heroSlots & p.memory.occupied(npc);
    }
    p.visible[static_cast<std::size_t>(npc)] = vis;
}

namespace {

/// The sensor masks of one NPC for one tick, built slot by slot, then written to the brain's predicates.
struct MaskBuilder {
    SlotMask m[kSensorCount + 1];
    float nearestDist[kEntityKindCount];
    int nearestSlot[kEntityKindCount];
    SlotMask heroSlots = 0;

    MaskBuilder() {
        // Zeroed two at a time on purpose: `= {}` compiles to `rep stos`, whose start-up alone cost a
        // fifth of updateMasks (perf annotate); the pair loop becomes a few vector stores.
        for (int s = 0; s < kSensorCount; s += 2) {
            m[s] = 0;
            m[s + 1] = 0;
        }
        for (int k = 0; k < kEntityKindCount; ++k) {
            nearestDist[k] = 1e30f;
            nearestSlot[k] = -1;
        }
    }

    void kindOf(const SlotObject& so, SlotMask bit) {
        switch (so.kind) {
            case EntityKind::Hero: m[kSenseHero] |= bit; break;
            case EntityKind::Monster: m[kSenseMonster] |= bit; break;
            case EntityKind::Treasure: m[kSenseTreasure] |= bit; break;
            case EntityKind::Food: m[kSenseFood] |= bit; break;
            case EntityKind::Key: m[kSenseKey] |= bit; break;
            case EntityKind::Potion: m[kSensePotion] |= bit; break;
            case EntityKind::Block: m[kSenseBlock] |= bit; break;
            case EntityKind::Egg: m[kSenseEgg] |= bit; break;
            case EntityKind::Generator: m[kSenseGenerator] |= bit; break;
            default: break;
        }
    }

    void geometry(const SlotObject& so, const NpcBody& body, Vec2 d, float far, int s) {
        const SlotMask bit = SlotMask{1} << s;
        if (so.distance <= kNearDistance) m[kSenseNear] |= bit;
        if (so.distance <= body.radius + so.radius + kTouchSlack) m[kSenseTouching] |= bit;
        if (so.distance >= far) m[kSenseFar] |= bit;
        if (so.sliding) {
            m[kSenseSliding] |= bit;
            if (inSlidingPath(so.position, so.velocity, body.position, body.radius)) m[kSenseInPath] |= bit;
        }
        if (so.distance > 1e-4f && dot(d, body.facing) >= kGazeCosine * so.distance) m[kSenseWatched] |= bit;
        const int k = static_cast<int>(so.kind);
        if (so.distance < nearestDist[k]) {
            nearestDist[k] = so.distance;
            nearestSlot[k] = s;
        }
    }
};

}  // namespace

void NpcSystem::updateMasks(const World& world, NpcPopulation& p, int npc) {
    NpcBody& body = p.body[static_cast<std::size_t>(npc)];
    const NpcBrainDef& d = p.brain();
    SlotObject* slots = p.slot.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots);
    const SlotMask occupied = p.memory.occupied(npc);
    const float far = kFarFraction * perception_;
    MaskBuilder mb;
    for (SlotMask rest = occupied; rest != 0; rest &= rest - 1) {
        const int s = std::countr_zero(rest);
        SlotObject& so = slots[s];
        // Moving things are tracked every tick; treasure and resting blocks stay where they were seen.
        if (so.kind == EntityKind::Hero) {
            const SensedHero* hero = sensedHero(so.id);
            if (hero && so.distance <= perception_) so.position = hero->position;
            mb.heroSlots |= SlotMask{1} << s;
        } else if (so.kind == EntityKind::Monster || (so.kind == EntityKind::Block && (shoveWatch_ > 0 || so.sliding))) {
            // Resting blocks only move when shoved: look them up only for a while after a shove.
            if (world.alive(so.id)) {
                so.sliding = (world.flagsAt(so.id.index) & kFlagSliding) ? 1 : 0;
                if (so.kind == EntityKind::Monster || so.sliding) {
                    so.position = world.positionAt(so.id.index);
                    so.velocity = world.velocityAt(so.id.index);
                } else {
                    so.velocity = {0, 0};
                }
            }
        }
        const Vec2 dv = sub(so.position, body.position);
        so.distance = len(dv);
        mb.kindOf(so, SlotMask{1} << s);
        mb.geometry(so, body, dv, far, s);
        if (body.struck.valid() && so.id == body.struck) mb.m[kSenseStruck] |= SlotMask{1} << s;
    }
    body.struck = EntityId{};  // a blow is felt for one sense
    SlotMask* m = mb.m;
    for (int k = 0; k < kEntityKindCount; ++k)
        if (mb.nearestSlot[k] >= 0) m[kSenseNearest] |= SlotMask{1} << mb.nearestSlot[k];
    m[kSenseVisible] = p.visible[static_cast<std::size_t>(npc)] & occupied;
    const int quarry = heroSlotsSense(p, npc, mb.heroSlots, slots, body, m);
    const SlotMask heard = m[kSenseVisible] | m[kSenseHeard];
    const bool seesHero = (heard & mb.heroSlots) != 0;
    const bool seesLoot = (m[kSenseVisible] & (m[kSenseTreasure] | m[kSenseKey])) != 0;
    // hero_powered is about the hero in mind; with none in mind, about any hero (one hero: that one).
    const SensedHero* chased = quarry >= 0 ? sensedHero(slots[quarry].id) : nullptr;
    const bool powered = quarry >= 0 ? chased && chased->powered : anyHeroPowered_;
    const bool nullary[kSensorCount - kFirstNullary] = {powered, body.carrying != 0, body.health < body.startHealth,
                                                        seesHero, seesLoot};
    for (int s = kFirstNullary; s < kSensorCount; ++s) m[s] = nullary[s - kFirstNullary] ? ~SlotMask{0} : 0;
    SlotMask* row = p.masks.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.stride);
    const SlotMask all = ai::allSlots(p.slots);
    for (const auto& [s, pr] : d.sensorWrites) {
        const SlotMask v = m[s] & all;
        if (row[pr] == v) continue;  // most masks do not change from one tick to the next
        row[pr] = v;
        p.sensors.set(npc, pr, v);
    }
}

int NpcSystem::heroSlotsSense(const NpcPopulation& p, int npc, SlotMask heroSlots, SlotObject* slots, const NpcBody& body,
                              SlotMask* m) const {
    // Per hero in mind: heard, lost, the blocks in the way to it, who hurt this NPC; and the quarry,
    // the hero with the best appraisal (ties: the lower slot).
    const NpcBrainDef& d = p.brain();
    int quarry = -1;
    float best = -1e30f;
    for (SlotMask rest = heroSlots; rest != 0; rest &= rest - 1) {
        const int hs = std::countr_zero(rest);
        SlotObject& so = slots[hs];
        const SlotMask bit = SlotMask{1} << hs;
        const SensedHero* hero = sensedHero(so.id);
        const float heroDist = hero ? len(sub(hero->position, body.position)) : 1e30f;
        if (heroDist <= perception_) {
            m[kSenseHeard] |= bit;
            so.position = hero->position;
            so.distance = heroDist;
            so.seenTick = tick_;
        } else if (!(m[kSenseVisible] & bit) && (tick_ - so.seenTick > kLostTicks || so.distance < 1.0f)) {
            m[kSenseLost] |= bit;
        }
        // A resting block is in the way when it lies between this NPC and the hero it is after, close ahead.
        if (d.sensor[kSenseBlocking] >= 0 && so.distance > 1e-4f) {
            const Vec2 toHero = sub(so.position, body.position);
            for (int s = 0; s < p.slots; ++s) {
                const SlotObject& bo = slots[s];
                if (!((m[kSenseBlock] >> s) & 1u) || bo.sliding || bo.distance > 1.8f || bo.distance >= so.distance)
                    continue;
                if (dot(sub(bo.position, body.position), toHero) >= 0.7f * bo.distance * so.distance)
                    m[kSenseBlocking] |= SlotMask{1} << s;
            }
        }
        if (body.hurtBy == so.id) m[kSenseHurtBy] |= bit;
        if (hero && hero->robbable) m[kSenseHasLoot] |= bit;
        const float worth = p.memory.interest(npc, hs);
        if (worth > best) {
            best = worth;
            quarry = hs;
        }
    }
    if (quarry >= 0) m[kSenseQuarry] |= SlotMask{1} << quarry;
    return quarry;
}

void NpcSystem::updateFunctions(NpcPopulation& p, int npc) {
    // The per-slot functions goals may scale by (`goal(P, S, When, F)`): 0 on empty slots.
    const NpcBrainDef& d = p.brain();
    const SlotObject* objects = p.slot.data() + static_cast<std::size_t>(npc) * static_cast<std::size_t>(p.slots);
    const SlotMask occupied = p.memory.occupied(npc);
    for (int f = 0; f < d.functionCount(); ++f)
        for (int s = 0; s < p.slots; ++s) {
            float v = 0.0f;
            if ((occupied >> s) & 1u) {
                switch (d.functions[static_cast<std::size_t>(f)]) {
                    case NpcFunction::Distance: v = objects[s].distance; break;
                    case NpcFunction::Interest: v = p.memory.interest(npc, s); break;
                    case NpcFunction::Valence: v = p.memory.valence(npc, s); break;
                }
            }
            p.functions.set(npc, f, s, v);
        }
}

}  // namespace deixis::game
