// Read access to the world: entity views, radius queries, line of sight and the shared distance fields.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

Vec2 World::positionAt(std::uint32_t index) const { return fromB2(body_[index]->GetPosition()); }
Vec2 World::velocityAt(std::uint32_t index) const { return fromB2(body_[index]->GetLinearVelocity()); }

EntityView World::entity(std::uint32_t i) const {
    EntityView v;
    v.id = idAt(i);
    v.kind = kind_[i];
    v.monsterKind = monsterKind_[i];
    if (body_[i]) {
        v.position = positionAt(i);
        v.velocity = velocityAt(i);
        v.angle = body_[i]->GetAngle();
    }
    v.radius = radius_[i];
    v.square = kind_[i] == EntityKind::Block || kind_[i] == EntityKind::Door || kind_[i] == EntityKind::Generator;
    v.facing = facing_[i];
    v.health = health_[i];
    v.flags = flags_[i];
    v.timer = timer_[i];
    return v;
}

HeroView World::hero() const {
    HeroView h;
    h.id = idAt(heroIndex_);
    h.alive = outcome_ != Outcome::Died;
    h.position = positionAt(heroIndex_);
    h.velocity = velocityAt(heroIndex_);
    h.facing = facing_[heroIndex_];
    h.health = health_[heroIndex_];
    h.score = score_;
    h.keys = keys_;
    h.poweredTicks = poweredTicks_;
    h.fireCooldown = fireCooldown_;
    return h;
}

std::vector<EntityId> World::entities() const {
    std::vector<EntityId> out;
    for (std::uint32_t i = 0; i < entityCapacity(); ++i)
        if (alive_[i]) out.push_back(idAt(i));
    return out;
}

std::array<int, kMonsterKindCount> World::monsterCounts() const {
    std::array<int, kMonsterKindCount> c{};
    for (const EntityId m : monsters_) ++c[static_cast<std::size_t>(monsterKind_[m.index])];
    return c;
}

float World::monsterSpeed(MonsterKind kind) const {
    return level_.params.monsterSpeed * kKindSpeed[static_cast<int>(kind)];
}



// --- Queries -------------------------------------------------------------------------------------------

namespace {

// Kinds whose bodies Box2D moves: only these are looked up in its tree by queryRadius.
constexpr KindMask kMovingKinds = kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Bolt);
constexpr std::uint16_t kMovingCats = kCatHero | kCatMonster | kCatBolt;

}  // namespace

void World::collectBox2D(Vec2 center, float radius, KindMask kinds, std::uint16_t categories,
                         std::vector<Neighbor>& out) const {
    struct Collect final : b2QueryCallback {
        const World* world;
        Vec2 c;
        float r2;
        KindMask kinds;
        std::uint16_t categories;
        std::vector<Neighbor>* out;
        bool ReportFixture(b2Fixture* f) override {
            // The category sits in the fixture: skipping unwanted ones here saves reading their body
            // and World's arrays (in a big world most fixtures in range are resting ones).
            if (!(f->GetFilterData().categoryBits & categories)) return true;
            const std::uint32_t i = entityOf(f);
            if (i == EntityId::kNone || !world->aliveAt(i)) return true;
            const EntityKind k = world->kind_[i];
            if (!(kinds & kindBit(k))) return true;
            const b2Vec2 p = f->GetBody()->GetPosition();
            const float dx = p.x - c.x, dy = p.y - c.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 <= r2) out->push_back({world->idAt(i), k, std::sqrt(d2)});
            return true;
        }
    } cb;
    cb.world = this;
    cb.c = center;
    cb.r2 = radius * radius;
    cb.kinds = kinds;
    cb.categories = categories;
    cb.out = &out;
    b2AABB box;
    box.lowerBound.Set(center.x - radius, center.y - radius);
    box.upperBound.Set(center.x + radius, center.y + radius);
    physics_->QueryAABB(&cb, box);
}

void World::queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    out.clear();
    collectBox2D(center, radius, kinds, 0xffff, out);
    std::sort(out.begin(), out.end(), byDistanceThenId);
}

void World::queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    // A negative or NaN radius gives Box2D an inverted box, whose answer is an artefact of its tree
    // test; keep exactly that answer rather than imitate it.
    if (!(radius >= 0.0f)) {
        queryRadiusBox2D(center, radius, kinds, out);
        return;
    }
    out.clear();
    const float r2 = radius * radius;
    // Resting entities (static bodies): the chunked index, at their exact body positions.
    if (kinds & ~kMovingKinds)
        resting_.forEachWithin(center.x, center.y, radius, kinds, [&](const StaticIndex::Record& r, float distance) {
            out.push_back({{r.index, r.generation}, static_cast<EntityKind>(r.kind), distance});
        });
    // Sliding ice blocks (kinematic bodies): few at a time, tested directly.
    if (kinds & kindBit(EntityKind::Block))
        for (const std::uint32_t b : sliding_) {
            const b2Vec2 p = body_[b]->GetPosition();
            const float dx = p.x - center.x, dy = p.y - center.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 <= r2) out.push_back({idAt(b), EntityKind::Block, std::sqrt(d2)});
        }
    // Hero, monsters and bolts: Box2D's tree, which Step keeps up to date.
    if (kinds & kMovingKinds) collectBox2D(center, radius, kinds & kMovingKinds, kMovingCats, out);
    // (distance, id) is a total order on distinct entities, so the merge order above cannot show.
    std::sort(out.begin(), out.end(), byDistanceThenId);
}

bool World::slidingBlockNear(Vec2 a, Vec2 b, std::uint32_t ignore) const {
    const float margin = kSquareHalf * 1.5f;  // more than the half diagonal of a block
    const float x0 = std::fmin(a.x, b.x) - margin, x1 = std::fmax(a.x, b.x) + margin;
    const float y0 = std::fmin(a.y, b.y) - margin, y1 = std::fmax(a.y, b.y) + margin;
    for (const std::uint32_t s : sliding_) {
        if (s == ignore) continue;
        const b2Vec2 p = body_[s]->GetPosition();
        if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) return true;
    }
    return false;
}

bool World::lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore) const {
    const float dx = to.x - from.x, dy = to.y - from.y;
    if (dx * dx + dy * dy < 1e-8f) return true;  // Box2D asserts on zero-length rays
    struct Sight final : b2RayCastCallback {
        bool blocked = false;
        std::uint32_t ignore = EntityId::kNone;
        float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float) override {
            if (ignore != EntityId::kNone && entityOf(f) == ignore) return -1.0f;
            if (f->GetFilterData().categoryBits & kSightBlockers) {
                blocked = true;
                return 0.0f;  // any blocker settles it: stop the cast
            }
            return -1.0f;  // see through everything else
        }
    } cb;
    cb.ignore = ignore;
    physics_->RayCast(&cb, toB2(from), toB2(to));
    return !cb.blocked;
}

const DistanceField& World::field(FieldTarget target) const {
    // Rebuilt only when its sources or the grid changed: the hero field changes when the hero enters
    // a new cell (every ~12 ticks at full speed), item fields when something is picked up.
    FieldCache& cache = fields_[static_cast<std::size_t>(target)];
    fieldSources_.clear();
    EntityKind kind = EntityKind::Treasure;
    switch (target) {
        case FieldTarget::Hero: fieldSources_.push_back(cellOf(positionAt(heroIndex_))); break;
        case FieldTarget::Exit:
            for (int y = 0; y < grid_.height(); ++y)
                for (int x = 0; x < grid_.width(); ++x)
                    if (grid_.tile(x, y) == Tile::Exit) fieldSources_.push_back({x, y});
            break;
        case FieldTarget::Treasure: kind = EntityKind::Treasure; break;
        case FieldTarget::Food: kind = EntityKind::Food; break;
        case FieldTarget::Key: kind = EntityKind::Key; break;
        case FieldTarget::Potion: kind = EntityKind::Potion; break;
    }
    if (target != FieldTarget::Hero && target != FieldTarget::Exit)
        for (std::uint32_t i = 0; i < entityCapacity(); ++i)
            if (alive_[i] && kind_[i] == kind) fieldSources_.push_back(cellOf(positionAt(i)));
    if (cache.built && cache.gridVersion == grid_.version() && cache.sources == fieldSources_) return cache.field;
    cache.field.build(grid_, fieldSources_);
    cache.sources = fieldSources_;
    cache.gridVersion = grid_.version();
    cache.built = true;
    return cache.field;
}


}  // namespace deixis::game
