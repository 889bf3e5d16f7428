// Read access to the world: entity views, radius queries, line of sight and the shared distance fields.
#include <algorithm>
#include <cmath>

#include "level/monster_kinds.hpp"
#include "entity_kinds.hpp"
#include "world/world.hpp"
#include "world_state.hpp"

namespace deixis::game {

namespace {

// Kinds with a body of their own that Box2D moves: queryRadius finds them in the moving index.
constexpr KindMask kMovingKinds = kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Bolt);

}  // namespace

EntityView World::entity(std::uint32_t i) const {
    const EntityTable& t = entities_;
    EntityView v;
    v.id = t.idAt(i);
    v.kind = t.kind(i);
    v.monsterKind = t.monsterKind(i);
    v.position = t.position(i);
    if (t.moving(i)) v.velocity = t.velocity(i);  // bodies never rotate: angle stays 0
    v.radius = t.radius(i);
    v.square = entityKindDef(v.kind).square;
    v.facing = t.facing(i);
    v.health = t.health(i);
    v.flags = t.flags(i);
    v.timer = t.timer(i);
    return v;
}

HeroView World::hero(int player) const {
    const WorldState& w = *state_;
    const HeroRow& row = w.heroes[static_cast<std::size_t>(std::clamp(player, 0, players() - 1))];
    const std::uint32_t i = row.entity.index;
    HeroView h;
    h.id = row.entity;
    h.alive = row.alive;
    if (row.alive) {
        h.position = entities_.position(i);
        h.velocity = entities_.velocity(i);
        h.facing = entities_.facing(i);
        h.health = entities_.health(i);
    } else {
        h.position = row.diedAt;  // its slot may hold something else by now
    }
    h.score = row.score;
    h.keys = row.keys;
    h.poweredTicks = row.poweredTicks;
    h.fireCooldown = row.fireCooldown;
    return h;
}

std::vector<EntityId> World::entities() const {
    std::vector<EntityId> out;
    for (std::uint32_t i = 0; i < entities_.capacity(); ++i)
        if (entities_.aliveAt(i)) out.push_back(entities_.idAt(i));
    return out;
}

std::array<int, kMonsterKindCount> World::monsterCounts() const {
    std::array<int, kMonsterKindCount> c{};
    for (const EntityId m : entities_.monsterIds()) ++c[static_cast<std::size_t>(entities_.monsterKind(m.index))];
    return c;
}

float World::monsterSpeed(MonsterKind kind) const { return level_.params.monsterSpeed * monsterKindDef(kind).speedScale; }

// --- Queries -------------------------------------------------------------------------------------------

void queryRadius(const WorldState& w, Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) {
    out.clear();
    if (!(radius >= 0.0f)) return;
    const float r2 = radius * radius;
    auto report = [&](const StaticIndex::Record& r, float distance) {
        out.push_back({{r.index, r.generation}, static_cast<EntityKind>(r.kind), distance});
    };
    // Resting entities: the chunked index, at their exact positions.
    if (kinds & ~kMovingKinds) w.index.resting.forEachWithin(center.x, center.y, radius, kinds & ~kMovingKinds, report);
    // Sliding ice blocks (kinematic bodies): few at a time, tested directly.
    if (kinds & kindBit(EntityKind::Block))
        for (const std::uint32_t b : w.index.sliding) {
            const Vec2 p = w.entities.position(b);
            const float dx = p.x - center.x, dy = p.y - center.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 <= r2) out.push_back({w.entities.idAt(b), EntityKind::Block, std::sqrt(d2)});
        }
    // Hero, monsters and bolts: the moving index, at their positions after the last step.
    if (kinds & kMovingKinds) w.index.moving.forEachWithin(center.x, center.y, radius, kinds & kMovingKinds, report);
    // (distance, id) is a total order on distinct entities, so the merge order above cannot show.
    std::sort(out.begin(), out.end(), byDistanceThenId);
}

void World::queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    game::queryRadius(*state_, center, radius, kinds, out);
}

void World::queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    out.clear();
    if (!(radius >= 0.0f)) return;
    state_->physics.queryFixtures(center, radius, kinds, out);
    // Without a fixture (pickups, and resting solids while nothing moves near their chunk): every slot.
    const float r2 = radius * radius;
    for (std::uint32_t i = 0; i < entities_.capacity(); ++i) {
        if (!entities_.aliveAt(i) || state_->physics.inBox2D(i) || !(kinds & kindBit(entities_.kind(i)))) continue;
        const Vec2 p = entities_.position(i);
        const float dx = p.x - center.x, dy = p.y - center.y;
        const float d2 = dx * dx + dy * dy;
        if (d2 <= r2) out.push_back({entities_.idAt(i), entities_.kind(i), std::sqrt(d2)});
    }
    std::sort(out.begin(), out.end(), byDistanceThenId);
}

bool World::slidingBlockNear(Vec2 a, Vec2 b, std::uint32_t ignore) const {
    const float margin = entityKindDef(EntityKind::Block).size * 1.5f;  // more than the half diagonal of a block
    const float x0 = std::fmin(a.x, b.x) - margin, x1 = std::fmax(a.x, b.x) + margin;
    const float y0 = std::fmin(a.y, b.y) - margin, y1 = std::fmax(a.y, b.y) + margin;
    for (const std::uint32_t s : state_->index.sliding) {
        if (s == ignore) continue;
        const Vec2 p = entities_.position(s);
        if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) return true;
    }
    return false;
}

bool World::lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore) const { return state_->physics.lineOfSight(from, to, ignore); }

const DistanceField& World::field(FieldTarget target) const {
    assertUnlocked();
    // Rebuilt only when its sources or the grid changed: the hero field changes when the hero enters a
    // new cell (every ~12 ticks at full speed), item fields when something is picked up.
    FieldCache& cache = fields_[static_cast<std::size_t>(target)];
    const Grid& grid = state_->grid;
    fieldSources_.clear();
    EntityKind kind = EntityKind::Treasure;
    switch (target) {
        case FieldTarget::Hero:
            for (const HeroRow& h : state_->heroes)
                if (h.alive) fieldSources_.push_back(cellOf(entities_.position(h.entity.index)));
            break;
        case FieldTarget::Exit:
            for (int y = 0; y < grid.height(); ++y)
                for (int x = 0; x < grid.width(); ++x)
                    if (grid.tile(x, y) == Tile::Exit) fieldSources_.push_back({x, y});
            break;
        case FieldTarget::Treasure: kind = EntityKind::Treasure; break;
        case FieldTarget::Food: kind = EntityKind::Food; break;
        case FieldTarget::Key: kind = EntityKind::Key; break;
        case FieldTarget::Potion: kind = EntityKind::Potion; break;
    }
    if (target != FieldTarget::Hero && target != FieldTarget::Exit)
        for (std::uint32_t i = 0; i < entities_.capacity(); ++i)
            if (entities_.aliveAt(i) && entities_.kind(i) == kind) fieldSources_.push_back(cellOf(entities_.position(i)));
    if (cache.built && cache.gridVersion == grid.version() && cache.sources == fieldSources_) return cache.field;
    cache.field.build(grid, fieldSources_);
    cache.sources = fieldSources_;
    cache.gridVersion = grid.version();
    cache.built = true;
    return cache.field;
}

}  // namespace deixis::game
