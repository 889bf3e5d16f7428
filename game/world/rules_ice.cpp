// Rules of Pengo's ice: a shoved block slides until something stops it, crushing monsters and eggs; a wedged one shatters.
#include <algorithm>
#include <cmath>

#include "world/world.hpp"
#include "world_rules.hpp"

namespace deixis::game::rules {

Direction cardinal(Vec2 f) {
    if (std::fabs(f.x) >= std::fabs(f.y)) return f.x >= 0 ? Direction::E : Direction::W;
    return f.y >= 0 ? Direction::N : Direction::S;
}

CellPos cardinalStep(Direction d) {
    switch (d) {
        case Direction::E: return {1, 0};
        case Direction::N: return {0, 1};
        case Direction::W: return {-1, 0};
        default: return {0, -1};
    }
}

namespace {

constexpr float kBlockHalf = 0.5f;  // a block fills its tile

/// Whether a block can move into cell c: inside, no wall or closed door, nothing solid claiming it
/// (an egg does not stop a block: it is crushed).
bool blockCanEnter(const WorldState& w, CellPos c) {
    if (!w.grid.inside(c.x, c.y) || w.grid.tile(c.x, c.y) == Tile::Wall || w.grid.tile(c.x, c.y) == Tile::Door) return false;
    const std::uint32_t owner = w.cellOwner(c);
    return owner == EntityId::kNone || !w.entities.aliveAt(owner) || w.entities.kind(owner) == EntityKind::Egg;
}

/// A sliding block comes to rest in cell `at`: back on the grid, in the cell table, on its chunk body.
void stopAt(WorldState& w, std::uint32_t b, CellPos at) {
    w.entities.setPosition(b, World::cellCenter(at));
    w.entities.setFlags(b, 0, kFlagSliding);
    w.entities.setSlide(b, Direction::None);
    w.entities.setCell(b, at);
    w.grid.occupy(at.x, at.y);
    w.setCellOwner(at, b);
    w.physics.stopSliding(b);
    auto& sliding = w.index.sliding;
    sliding.erase(std::remove(sliding.begin(), sliding.end(), b), sliding.end());
    const Vec2 p = w.entities.position(b);
    w.index.resting.insert(b, w.entities.idAt(b).generation, static_cast<std::uint8_t>(EntityKind::Block), p.x, p.y);
}

}  // namespace

void pushBlock(WorldState& w, HeroRow& hero) {
    // Pengo: the hero shoves the ice block in the next tile in its (4-way) facing direction. A block
    // with room slides; a block wedged against something shatters.
    const std::uint32_t h = hero.entity.index;
    const Vec2 hp = w.entities.position(h);
    const Direction dir = cardinal(w.entities.facing(h));
    const CellPos step = cardinalStep(dir);
    const CellPos hc = World::cellOf(hp);
    const CellPos bc{hc.x + step.x, hc.y + step.y};
    if (!w.grid.inside(bc.x, bc.y)) return;
    const std::uint32_t b = w.cellOwner(bc);
    if (b == EntityId::kNone || !w.entities.aliveAt(b) || w.entities.kind(b) != EntityKind::Block ||
        (w.entities.flags(b) & kFlagSliding))
        return;
    const Vec2 bp = w.entities.position(b);
    const float along = std::fabs(step.x != 0 ? bp.x - hp.x : bp.y - hp.y);
    const float across = std::fabs(step.x != 0 ? bp.y - hp.y : bp.x - hp.x);
    if (along > kBlockHalf + w.entities.radius(h) + 0.2f || across > 0.6f) return;
    const CellPos next{bc.x + step.x, bc.y + step.y};
    w.report(EventKind::BlockPushed, Cause::None, b, w.actorAt(h));
    if (!blockCanEnter(w, next)) {
        w.kill(b, Cause::Shattered, w.actorAt(h));
        return;
    }
    // Leave the cell: while sliding the block is a moving obstacle, not part of the grid.
    w.grid.vacate(bc.x, bc.y);
    w.setCellOwner(bc, EntityId::kNone);
    w.entities.setFlags(b, kFlagSliding, 0);
    w.index.resting.remove(b);
    const Vec2 velocity{static_cast<float>(step.x) * w.params.blockSpeed, static_cast<float>(step.y) * w.params.blockSpeed};
    w.physics.startSliding(b, velocity);
    w.index.sliding.push_back(b);
    w.entities.setSlide(b, dir);
    w.entities.setPusher(b, hero.entity);
    w.entities.setTimer(b, 0);
    w.entities.setFacing(b, {static_cast<float>(step.x), static_cast<float>(step.y)});
}

void updateBlocks(WorldState& w) {
    const GameParams& P = w.params;
    // Only the sliding blocks, in slot order (as a scan of every slot would visit them); a copy, since
    // a block that stops or breaks leaves the sliding list during the loop.
    std::vector<std::uint32_t>& scan = w.scratch.sliding;
    scan.assign(w.index.sliding.begin(), w.index.sliding.end());
    std::sort(scan.begin(), scan.end());
    std::vector<EntityId>& victims = w.scratch.ids;
    for (const std::uint32_t b : scan) {
        if (!w.entities.aliveAt(b) || w.entities.kind(b) != EntityKind::Block || !(w.entities.flags(b) & kFlagSliding)) continue;
        const CellPos step = cardinalStep(w.entities.blocks()[b].slide);
        // Crush monsters it runs into; a hero in front stops it (a block never squeezes the hero into a
        // wall). Only what lies ahead counts: the hero who just pushed it is still touching its back.
        bool hitHero = false;
        victims.clear();
        const Vec2 bp = w.entities.position(b);
        w.physics.touching(b, w.scratch.touching);
        for (const std::uint32_t o : w.scratch.touching) {
            if (!w.entities.aliveAt(o)) continue;
            const Vec2 op = w.entities.position(o);
            const float ahead = (op.x - bp.x) * static_cast<float>(step.x) + (op.y - bp.y) * static_cast<float>(step.y);
            if (ahead <= 0.25f) continue;
            if (w.entities.kind(o) == EntityKind::Monster) victims.push_back(w.entities.idAt(o));
            if (w.entities.kind(o) == EntityKind::Hero) hitHero = true;
        }
        std::sort(victims.begin(), victims.end());
        for (const EntityId v : victims)
            if (w.entities.alive(v)) damageMonster(w, v.index, w.entities.health(v.index), Cause::Crushed, w.actorAt(b));
        CellPos c = w.entities.cells()[b].cell;
        if (hitHero) {
            stopAt(w, b, c);
            continue;
        }
        const Vec2 cc = World::cellCenter(c);
        const float progress = (bp.x - cc.x) * static_cast<float>(step.x) + (bp.y - cc.y) * static_cast<float>(step.y);
        if (progress < 1.0f) continue;
        c = {c.x + step.x, c.y + step.y};
        w.entities.setCell(b, c);
        // Eggs in the way are crushed as the block passes over them.
        const std::uint32_t owner = w.cellOwner(c);
        if (owner != EntityId::kNone && w.entities.aliveAt(owner) && w.entities.kind(owner) == EntityKind::Egg) {
            w.kill(owner, Cause::Crushed, w.actorAt(b));
            HeroRow* pusher = w.heroRowOf(w.entities.blocks()[b].pusher.index);
            (pusher && pusher->entity == w.entities.blocks()[b].pusher ? *pusher : w.heroes.front()).score += P.killScore * 5;
        }
        if (!blockCanEnter(w, {c.x + step.x, c.y + step.y})) stopAt(w, b, c);
    }
}

}  // namespace deixis::game::rules
