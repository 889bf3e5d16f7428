// Read access to the world: entity views, radius queries, line of sight and the shared distance fields.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

Vec2 World::velocityAt(std::uint32_t index) const {
    return body_[index] ? fromB2(body_[index]->GetLinearVelocity()) : Vec2{};
}

EntityView World::entity(std::uint32_t i) const {
    EntityView v;
    v.id = idAt(i);
    v.kind = kind_[i];
    v.monsterKind = monsterKind_[i];
    v.position = positionAt(i);
    if (body_[i]) {  // resting things have no body of their own: no velocity, angle 0 (as a static body's)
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

// Kinds with a body of their own that Box2D moves: queryRadius finds them in moving_.
constexpr KindMask kMovingKinds = kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Bolt);

}  // namespace

void World::queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    out.clear();
    if (!(radius >= 0.0f)) return;
    struct Collect final : b2QueryCallback {
        const World* world;
        Vec2 c;
        float r2;
        KindMask kinds;
        std::vector<Neighbor>* out;
        bool ReportFixture(b2Fixture* f) override {
            const std::uint32_t i = entityOf(f);
            if (i == EntityId::kNone || !world->aliveAt(i)) return true;
            const EntityKind k = world->kind_[i];
            if (!(kinds & kindBit(k))) return true;
            // A body of its own: where Box2D has it. A resting solid's fixture lies on its chunk's
            // body; finding the fixture here is what this checks, its centre is the entity's.
            const b2Body* own = world->body_[i];
            const Vec2 p = own ? fromB2(own->GetPosition()) : world->positions_[i];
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
    cb.out = &out;
    b2AABB box;
    box.lowerBound.Set(center.x - radius, center.y - radius);
    box.upperBound.Set(center.x + radius, center.y + radius);
    physics_->QueryAABB(&cb, box);
    // Without a fixture (pickups, and resting solids while nothing moves near their chunk): every slot.
    for (std::uint32_t i = 0; i < entityCapacity(); ++i) {
        if (!alive_[i] || body_[i] || fixture_[i] || !(kinds & kindBit(kind_[i]))) continue;
        const float dx = positions_[i].x - center.x, dy = positions_[i].y - center.y;
        const float d2 = dx * dx + dy * dy;
        if (d2 <= cb.r2) out.push_back({idAt(i), kind_[i], std::sqrt(d2)});
    }
    std::sort(out.begin(), out.end(), byDistanceThenId);
}

void World::queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    out.clear();
    if (!(radius >= 0.0f)) return;
    const float r2 = radius * radius;
    auto report = [&](const StaticIndex::Record& r, float distance) {
        out.push_back({{r.index, r.generation}, static_cast<EntityKind>(r.kind), distance});
    };
    // Resting entities: the chunked index, at their exact positions.
    if (kinds & ~kMovingKinds) resting_.forEachWithin(center.x, center.y, radius, kinds & ~kMovingKinds, report);
    // Sliding ice blocks (kinematic bodies): few at a time, tested directly.
    if (kinds & kindBit(EntityKind::Block))
        for (const std::uint32_t b : sliding_) {
            const Vec2 p = positions_[b];
            const float dx = p.x - center.x, dy = p.y - center.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 <= r2) out.push_back({idAt(b), EntityKind::Block, std::sqrt(d2)});
        }
    // Hero, monsters and bolts: the moving index, at their positions after the last step.
    if (kinds & kMovingKinds) moving_.forEachWithin(center.x, center.y, radius, kinds & kMovingKinds, report);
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
    if (cb.blocked) return false;
    // Resting blockers and wall boxes of chunks that have no fixtures now: the ray test their fixtures
    // would get (the same shape on the same body transform), for those near the segment.
    const float pad = kSquareHalf + 0.1f;
    const ChunkRange near = solidChunksIn({std::fmin(from.x, to.x) - pad, std::fmin(from.y, to.y) - pad},
                                          {std::fmax(from.x, to.x) + pad, std::fmax(from.y, to.y) + pad});
    const auto nx = static_cast<std::uint32_t>(solidChunksX_);
    b2RayCastInput ray;
    ray.p1 = toB2(from);
    ray.p2 = toB2(to);
    ray.maxFraction = 1.0f;
    for (std::uint32_t cy = near.y0; cy <= near.y1; ++cy)
        for (std::uint32_t cx = near.x0; cx <= near.x1; ++cx) {
            const SolidChunk& chunk = solidChunks_[cy * nx + cx];
            if (chunk.body) continue;  // its fixtures were in the cast above
            const b2Transform corner(chunkCorner(cx, cy), b2Rot(0.0f));
            b2RayCastOutput hit;
            for (const std::uint32_t s : chunk.solids) {
                const BodySpec spec = bodySpec(kind_[s], level_.params);
                if (s == ignore || !(spec.category & kSightBlockers)) continue;
                const SolidShape shape = solidShape(spec, toB2(positions_[s]), corner.p);
                if (shape.get()->RayCast(&hit, ray, corner, 0)) return false;
            }
            for (const std::uint32_t k : chunk.walls) {
                const WallBox& box = wallBoxes_[k];
                if (!box.fixture && wallShape(box.lo, box.hi).RayCast(&hit, ray, wallBody_->GetTransform(), 0)) return false;
            }
        }
    return true;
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
