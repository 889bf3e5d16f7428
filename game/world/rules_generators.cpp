// Rules of time: bolts fizzle, monsters rearm, eggs hatch, generators spawn under their cap.
#include <algorithm>

#include "world/world.hpp"
#include "world_rules.hpp"

namespace deixis::game::rules {

namespace {

bool cellFreeForSpawn(WorldState& w, CellPos c, float radius) {
    std::vector<Neighbor>& near = w.scratch.near;
    const KindMask walkers = kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Block);
    queryRadius(w, World::cellCenter(c), radius * 2.0f + 0.05f, walkers, near);
    if (!near.empty()) return false;
    for (const PendingSpawn& q : w.pendingSpawns)
        if (World::cellOf(q.position) == c) return false;
    return true;
}

void spawnFromGenerator(WorldState& w, std::uint32_t g) {
    const EntityTable& t = w.entities;
    const EntityId gid = t.idAt(g);
    int children = 0;
    for (const EntityId m : t.monsterIds())
        if (t.monsters()[m.index].parent == gid) ++children;
    for (const PendingSpawn& p : w.pendingSpawns)
        if (p.parent == gid) ++children;
    if (children >= t.generators()[g].cap) return;
    const CellPos c = t.cells()[g].cell;
    const std::uint32_t start = w.rng.below(8);
    for (std::uint32_t k = 0; k < 8; ++k) {
        const int d = static_cast<int>((start + k) % 8);
        const CellPos s{c.x + kNeighbourDx[d], c.y + kNeighbourDy[d]};
        if (!w.grid.walkable(s.x, s.y) || !cellFreeForSpawn(w, s, w.params.monsterRadius)) continue;
        w.pendingSpawns.push_back(spawnRequest(EntityKind::Monster, t.monsterKind(g), World::cellCenter(s), gid, Cause::Generator));
        return;
    }
}

}  // namespace

void updateTimers(WorldState& w) {
    // One pass in slot order over what has a timer. New entities are queued and created after the pass,
    // so the pass never sees its own spawns, and no slot is reused during it (a copy of the roster,
    // since entities die during it).
    EntityTable& t = w.entities;
    std::vector<std::uint32_t>& scan = w.scratch.timed;
    scan.assign(t.timed().begin(), t.timed().end());
    for (const std::uint32_t i : scan) {
        if (!t.aliveAt(i)) continue;
        switch (t.kind(i)) {
            case EntityKind::Bolt:
                t.setTimer(i, t.timer(i) - 1);
                if (t.timer(i) <= 0) w.kill(i, Cause::Fizzled, EventActor{});
                break;
            case EntityKind::Monster:
                if (t.monsters()[i].cooldown > 0) t.setCooldown(i, t.monsters()[i].cooldown - 1);
                break;
            case EntityKind::Egg:
                t.setTimer(i, t.timer(i) - 1);
                if (t.timer(i) <= 0) {
                    const Vec2 p = t.position(i);
                    w.kill(i, Cause::Hatched, EventActor{});
                    w.pendingSpawns.push_back(spawnRequest(EntityKind::Monster, MonsterKind::SnoBee, p, {}, Cause::Hatched));
                }
                break;
            case EntityKind::Generator:
                t.setTimer(i, t.timer(i) - 1);
                if (t.timer(i) <= 0) {
                    t.setTimer(i, t.generators()[i].interval);
                    spawnFromGenerator(w, i);
                }
                break;
            default: break;
        }
    }
}

}  // namespace deixis::game::rules
