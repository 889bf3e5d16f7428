// The Box2D bridge: bodies for moving things, fixtures on chunk bodies for resting solids and walls, the step, contacts, ray casts.
#include "physics_bridge.hpp"

#include <algorithm>
#include <cmath>

#include "entity_kinds.hpp"

namespace deixis::game {

namespace {

b2Vec2 toB2(Vec2 v) { return {v.x, v.y}; }
Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

/// Where the static body of solid chunk (cx, cy) sits: its corner.
b2Vec2 chunkCorner(std::uint32_t cx, std::uint32_t cy) {
    return {static_cast<float>(cx * kSolidChunkSide), static_cast<float>(cy * kSolidChunkSide)};
}

// Every entity fixture stores its slot + 1 in its own user data (a chunk body holds many entities);
// wall fixtures have no entity: 0.
std::uint32_t entityOf(b2Fixture* f) {
    const auto p = f->GetUserData().pointer;
    return p == 0 ? EntityId::kNone : static_cast<std::uint32_t>(p - 1);
}
/// The entity on the other side of a contact from `self` (kNone for walls).
std::uint32_t otherEntity(b2Contact* c, const b2Body* self) {
    return entityOf(c->GetFixtureA()->GetBody() == self ? c->GetFixtureB() : c->GetFixtureA());
}

/// The Box2D shape of a resting solid at `position`, as a fixture of the chunk body at `corner`: built
/// the same way for its fixture and for line of sight while its chunk has none.
struct SolidShape {
    b2CircleShape circle;
    b2PolygonShape box;
    bool round = false;
    const b2Shape* get() const { return round ? static_cast<const b2Shape*>(&circle) : &box; }
};

SolidShape solidShape(const BodySpec& spec, b2Vec2 position, b2Vec2 corner) {
    // Placed by its offset from the chunk's corner: offsets stay below the chunk side, so they keep
    // their precision whatever the world's size.
    SolidShape s;
    const b2Vec2 offset = position - corner;
    const float half = spec.size - spec.shapeInset;
    s.round = spec.circle;
    s.circle.m_radius = spec.size;
    s.circle.m_p = offset;
    s.box.SetAsBox(half, half, offset, 0.0f);
    return s;
}

/// A wall box from lo to hi, as a fixture of the wall body (at the origin).
b2PolygonShape wallShape(Vec2 lo, Vec2 hi) {
    b2PolygonShape box;
    box.SetAsBox((hi.x - lo.x) * 0.5f, (hi.y - lo.y) * 0.5f, b2Vec2((lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f), 0.0f);
    return box;
}

b2FixtureDef fixtureDef(const BodySpec& spec, std::uint32_t entity) {
    b2FixtureDef fd;
    fd.density = spec.density;
    fd.friction = 0.0f;
    fd.isSensor = spec.sensor;
    fd.filter.categoryBits = spec.category;
    fd.filter.maskBits = spec.mask;
    fd.userData.pointer = static_cast<std::uintptr_t>(entity) + 1;
    return fd;
}

b2Fixture* createSolidFixture(b2Body* chunk, const BodySpec& spec, std::uint32_t entity, b2Vec2 position) {
    const SolidShape shape = solidShape(spec, position, chunk->GetPosition());
    b2FixtureDef fd = fixtureDef(spec, entity);
    fd.shape = shape.get();
    return chunk->CreateFixture(&fd);
}

b2Fixture* createWallFixture(b2Body* walls, Vec2 lo, Vec2 hi) {
    const b2PolygonShape shape = wallShape(lo, hi);
    b2FixtureDef fd;
    fd.friction = 0.0f;
    fd.filter.categoryBits = kCatWall;
    fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
    fd.shape = &shape;
    return walls->CreateFixture(&fd);
}

// Chunk column or row of a coordinate, clamped to 0..count-1 (NaN goes to 0).
std::uint32_t chunkCoord(float v, int count) {
    const float c = std::floor(v * (1.0f / static_cast<float>(kSolidChunkSide)));
    if (!(c >= 0.0f)) return 0;
    return static_cast<std::uint32_t>(c >= static_cast<float>(count - 1) ? count - 1 : static_cast<int>(c));
}

}  // namespace

BodySpec bodySpec(EntityKind kind, const GameParams& P) {
    constexpr std::uint16_t kSolid = kCatHero | kCatMonster | kCatBolt;  // what resting things stop
    const float size = entityKindDef(kind).size;
    switch (kind) {
        case EntityKind::Hero:
            return {b2_dynamicBody, true, P.heroRadius, 0, kCatHero,
                    kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Monster:
            return {b2_dynamicBody, true, P.monsterRadius, 0, kCatMonster,
                    kCatWall | kCatHero | kCatMonster | kCatBolt | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Bolt:  // a sensor: a bolt never shoves what it hits, it reports the overlap
            return {b2_dynamicBody, true, size, 0, kCatBolt,
                    kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg, true, true, 0.1f};
        case EntityKind::Block:  // kinematic while sliding: the grid, not Box2D, decides where it stops
            return {b2_kinematicBody, false, size, 0.01f, kCatBlock, kSolid};
        case EntityKind::Door:  // the Door tile already blocks walkers
            return {b2_staticBody, false, size, 0, kCatDoor, kSolid};
        case EntityKind::Generator: return {b2_staticBody, false, size, 0, kCatGenerator, kSolid};
        case EntityKind::Egg: return {b2_staticBody, true, size, 0, kCatEgg, kSolid};
        default: return {b2_staticBody, true, size, 0, 0, 0};  // pickups: no fixture at all
    }
}

/// Buffers BeginContact events (entity handles only, never contact pointers) so the world can process
/// them after the step, sorted, with bodies safe to destroy.
struct PhysicsBridge::ContactListener final : b2ContactListener {
    std::vector<ContactPair> events;
    const EntityTable* entities = nullptr;
    bool sorted = true;

    void BeginContact(b2Contact* contact) override {
        const std::uint32_t ia = entityOf(contact->GetFixtureA());
        const std::uint32_t ib = entityOf(contact->GetFixtureB());
        EntityId a = ia == EntityId::kNone ? EntityId{} : entities->idAt(ia);
        EntityId b = ib == EntityId::kNone ? EntityId{} : entities->idAt(ib);
        if (b < a) std::swap(a, b);
        events.push_back({a, b});
        sorted = false;
    }
};

PhysicsBridge::PhysicsBridge(const Level& level, EntityTable& entities) : params_(level.params), entities_(entities) {
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    // Box2D's automatic ClearForces walks every body after every step; forces are rare here (steering
    // sets velocities), so step() clears them only after a step that had some.
    world_->SetAutoClearForces(false);
    world_->SetAllowSleeping(false);  // fixed sleep setting: nothing sleeps, nothing wakes by surprise
    // No continuous collision: nothing here is fast or thin enough to tunnel (walls are 1 m, the
    // fastest walker moves 0.1 m per tick, bolts are sensors), so the TOI pass would be pure cost.
    world_->SetContinuousPhysics(false);
    listener_ = std::make_unique<ContactListener>();
    listener_->entities = &entities_;
    world_->SetContactListener(listener_.get());
    chunksX_ = std::max(1, (level.width + kSolidChunkSide - 1) / kSolidChunkSide);
    chunksY_ = std::max(1, (level.height + kSolidChunkSide - 1) / kSolidChunkSide);
    chunks_.resize(static_cast<std::size_t>(chunksX_) * static_cast<std::size_t>(chunksY_));
    buildWalls(level);
}

PhysicsBridge::~PhysicsBridge() {
    // The listener and bodies die with the b2World; drop the listener pointer first.
    if (world_) world_->SetContactListener(nullptr);
}

void PhysicsBridge::addWallBox(Vec2 lo, Vec2 hi) {
    const auto index = static_cast<std::uint32_t>(wallBoxes_.size());
    wallBoxes_.push_back({lo, hi, nullptr, 0});
    const ChunkRange r = chunksIn(lo, hi);
    const auto nx = static_cast<std::uint32_t>(chunksX_);
    for (std::uint32_t cy = r.y0; cy <= r.y1; ++cy)
        for (std::uint32_t cx = r.x0; cx <= r.x1; ++cx) chunks_[cy * nx + cx].walls.push_back(index);
}

void PhysicsBridge::buildWalls(const Level& level) {
    // Greedy merge: horizontal runs of wall tiles, then stack runs with the same span in consecutive
    // rows into one rectangle: a few boxes instead of one per tile. They are fixtures of one static body
    // while a chunk they overlap is active (activateChunk); here they are only listed per chunk.
    const int w = level.width, h = level.height;
    b2BodyDef bd;
    bd.type = b2_staticBody;
    wallBody_ = world_->CreateBody(&bd);
    std::vector<std::uint8_t> used(static_cast<std::size_t>(w * h), 0);
    auto isWall = [&](int x, int y) { return level.tile(x, y) == Tile::Wall && !used[static_cast<std::size_t>(y * w + x)]; };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (!isWall(x, y)) continue;
            int x1 = x;
            while (x1 + 1 < w && isWall(x1 + 1, y)) ++x1;
            int y1 = y;
            for (;;) {
                if (y1 + 1 >= h) break;
                bool full = true;
                for (int i = x; i <= x1 && full; ++i) full = isWall(i, y1 + 1);
                // Only grow when the run above is exactly as wide (its ends are not wall), so rows
                // stay maximal and the box count small.
                if (full && (x > 0 && isWall(x - 1, y1 + 1))) full = false;
                if (full && (x1 + 1 < w && isWall(x1 + 1, y1 + 1))) full = false;
                if (!full) break;
                ++y1;
            }
            for (int j = y; j <= y1; ++j)
                for (int i = x; i <= x1; ++i) used[static_cast<std::size_t>(j * w + i)] = 1;
            addWallBox({static_cast<float>(x), static_cast<float>(y)}, {static_cast<float>(x1 + 1), static_cast<float>(y1 + 1)});
        }
    }
    // The map edge is a wall even where the map text has floor: nothing leaves the map.
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    addWallBox({-1.0f, -1.0f}, {fw + 1.0f, 0.0f});
    addWallBox({-1.0f, fh}, {fw + 1.0f, fh + 1.0f});
    addWallBox({-1.0f, 0.0f}, {0.0f, fh});
    addWallBox({fw, 0.0f}, {fw + 1.0f, fh});
}

std::uint32_t PhysicsBridge::chunkAt(Vec2 p) const {
    return chunkCoord(p.y, chunksY_) * static_cast<std::uint32_t>(chunksX_) + chunkCoord(p.x, chunksX_);
}

PhysicsBridge::ChunkRange PhysicsBridge::chunksIn(Vec2 lo, Vec2 hi) const {
    return {chunkCoord(lo.x, chunksX_), chunkCoord(lo.y, chunksY_), chunkCoord(hi.x, chunksX_), chunkCoord(hi.y, chunksY_)};
}

void PhysicsBridge::grow(std::uint32_t slot) {
    if (slot < body_.size()) return;
    body_.resize(slot + 1, nullptr);
    fixture_.resize(slot + 1, nullptr);
    stepStart_.resize(slot + 1);
}

void PhysicsBridge::attach(std::uint32_t i) {
    grow(i);
    const EntityKind kind = entities_.kind(i);
    if (!entityKindDef(kind).solid) return;
    const BodySpec spec = bodySpec(kind, params_);
    const Vec2 position = entities_.position(i);
    if (!entities_.moving(i)) {
        // A resting solid joins its chunk; it gets a fixture now only if the chunk is active.
        SolidChunk& chunk = chunks_[chunkAt(position)];
        chunk.solids.push_back(i);
        if (chunk.body) fixture_[i] = createSolidFixture(chunk.body, spec, i, toB2(position));
        return;
    }
    b2BodyDef bd;
    bd.type = spec.type;
    bd.position = toB2(position);
    bd.fixedRotation = true;
    bd.bullet = spec.bullet;
    bd.userData.pointer = static_cast<std::uintptr_t>(i) + 1;
    body_[i] = world_->CreateBody(&bd);
    b2CircleShape circle;
    b2PolygonShape box;
    circle.m_radius = spec.size;
    box.SetAsBox(spec.size - spec.shapeInset, spec.size - spec.shapeInset);
    b2FixtureDef fd = fixtureDef(spec, i);
    fd.shape = spec.circle ? static_cast<const b2Shape*>(&circle) : &box;
    body_[i]->CreateFixture(&fd);
    stepStart_[i] = body_[i]->GetTransform();
}

void PhysicsBridge::detach(std::uint32_t i) {
    grow(i);
    if (body_[i]) {
        world_->DestroyBody(body_[i]);
        body_[i] = nullptr;
        return;
    }
    if (entities_.moving(i)) return;  // a monster out of the step: no body, no chunk membership
    if (!entityKindDef(entities_.kind(i)).solid) return;
    SolidChunk& chunk = chunks_[chunkAt(entities_.position(i))];
    chunk.solids.erase(std::find(chunk.solids.begin(), chunk.solids.end(), i));
    if (fixture_[i]) chunk.body->DestroyFixture(fixture_[i]);
    fixture_[i] = nullptr;
}

void PhysicsBridge::startSliding(std::uint32_t b, Vec2 velocity) {
    // From the chunk body's fixture to a kinematic body of its own (created before its velocity is set:
    // a static body ignores SetLinearVelocity).
    detach(b);
    entities_.setMoving(b, true);
    attach(b);
    body_[b]->SetLinearVelocity(toB2(velocity));
    entities_.setVelocity(b, velocity);
}

void PhysicsBridge::stopSliding(std::uint32_t b) {
    // The block's table position is the cell it stopped in: back onto its chunk body.
    detach(b);
    entities_.setMoving(b, false);
    attach(b);
}

void PhysicsBridge::setVelocity(std::uint32_t i, Vec2 velocity) {
    if (i < body_.size() && body_[i] && body_[i]->GetType() == b2_dynamicBody) {
        body_[i]->SetLinearVelocity(toB2(velocity));
        entities_.syncMover(i, entities_.position(i), velocity);
    } else if (i < body_.size() && !body_[i] && entities_.moving(i) && entities_.kind(i) == EntityKind::Monster) {
        entities_.syncMover(i, entities_.position(i), velocity);  // out of the step: the table is its body
    }
}

void PhysicsBridge::leaveStep(std::uint32_t i) {
    if (!inStep(i)) return;
    world_->DestroyBody(body_[i]);
    body_[i] = nullptr;
}

void PhysicsBridge::rejoinStep(std::uint32_t i) {
    if (inStep(i) || !entities_.moving(i)) return;
    attach(i);  // a body at the table position, as at birth
    body_[i]->SetLinearVelocity(toB2(entities_.velocity(i)));
}

void PhysicsBridge::applyForce(std::uint32_t i, Vec2 force) {
    if (i < body_.size() && body_[i] && body_[i]->GetType() == b2_dynamicBody) {
        body_[i]->ApplyForceToCenter(toB2(force), true);
        forcesApplied_ = true;
    }
}

void PhysicsBridge::activateChunk(std::uint32_t c) {
    SolidChunk& chunk = chunks_[c];
    b2BodyDef bd;
    bd.type = b2_staticBody;
    const auto nx = static_cast<std::uint32_t>(chunksX_);
    bd.position = chunkCorner(c % nx, c / nx);
    chunk.body = world_->CreateBody(&bd);
    for (const std::uint32_t k : chunk.walls) {
        WallBox& box = wallBoxes_[k];
        if (box.activeChunks++ == 0) box.fixture = createWallFixture(wallBody_, box.lo, box.hi);
    }
    std::sort(chunk.solids.begin(), chunk.solids.end());  // fixtures in slot order, whatever the history
    for (const std::uint32_t s : chunk.solids)
        fixture_[s] = createSolidFixture(chunk.body, bodySpec(entities_.kind(s), params_), s, toB2(entities_.position(s)));
    activeChunks_.push_back(c);
}

void PhysicsBridge::deactivateChunk(std::uint32_t c) {
    SolidChunk& chunk = chunks_[c];
    for (const std::uint32_t k : chunk.walls) {
        WallBox& box = wallBoxes_[k];
        if (--box.activeChunks > 0) continue;
        wallBody_->DestroyFixture(box.fixture);
        box.fixture = nullptr;
    }
    for (const std::uint32_t s : chunk.solids) fixture_[s] = nullptr;
    world_->DestroyBody(chunk.body);  // and its fixtures (nothing is near enough to have a contact)
    chunk.body = nullptr;
    activeChunks_.erase(std::find(activeChunks_.begin(), activeChunks_.end(), c));
}

void PhysicsBridge::activateNearMovers(std::uint32_t tick, float margin) {
    // Sliding ice is kinematic: it never touches resting things, so it needs no chunk.
    const std::uint32_t until = tick + kActivationLinger;
    const auto nx = static_cast<std::uint32_t>(chunksX_);
    for (const std::uint32_t i : entities_.movers()) {
        if (entities_.kind(i) == EntityKind::Block || !body_[i]) continue;  // out of the step: the grid is its wall
        const Vec2 p = entities_.position(i);
        const float r = entities_.radius(i) + margin;
        const ChunkRange near = chunksIn({p.x - r, p.y - r}, {p.x + r, p.y + r});
        for (std::uint32_t cy = near.y0; cy <= near.y1; ++cy)
            for (std::uint32_t cx = near.x0; cx <= near.x1; ++cx) {
                SolidChunk& chunk = chunks_[cy * nx + cx];
                chunk.neededUntil = until;
                if (!chunk.body) activateChunk(cy * nx + cx);
            }
    }
    for (std::size_t k = activeChunks_.size(); k-- > 0;)
        if (chunks_[activeChunks_[k]].neededUntil < tick) deactivateChunk(activeChunks_[k]);
}

void PhysicsBridge::beginStep(std::uint32_t tick, float margin, const std::vector<std::uint32_t>& heroes) {
    activateNearMovers(tick, margin);
    listener_->events.clear();
    for (const std::uint32_t h : heroes)
        if (h < body_.size() && body_[h]) stepStart_[h] = body_[h]->GetTransform();
}

void PhysicsBridge::solve() { world_->Step(kTickSeconds, params_.velocityIterations, params_.positionIterations); }

void PhysicsBridge::endStep() {
    if (forcesApplied_) {
        world_->ClearForces();
        forcesApplied_ = false;
    }
    // Positions are copied as Box2D reports them, so queries compute bit-identical distances.
    for (const std::uint32_t i : entities_.movers())
        if (body_[i]) entities_.syncMover(i, fromB2(body_[i]->GetPosition()), fromB2(body_[i]->GetLinearVelocity()));
}

const std::vector<ContactPair>& PhysicsBridge::contacts() {
    if (!listener_->sorted) {
        std::sort(listener_->events.begin(), listener_->events.end(),
                  [](const ContactPair& x, const ContactPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
        listener_->sorted = true;
    }
    return listener_->events;
}

void PhysicsBridge::touching(std::uint32_t i, std::vector<std::uint32_t>& out) const {
    out.clear();
    const b2Body* body = i < body_.size() ? body_[i] : nullptr;
    if (!body) return;
    for (const b2ContactEdge* edge = body->GetContactList(); edge; edge = edge->next) {
        if (!edge->contact->IsTouching()) continue;
        const std::uint32_t o = otherEntity(edge->contact, body);
        if (o != EntityId::kNone) out.push_back(o);
    }
}

bool PhysicsBridge::overlapsAtStepStart(std::uint32_t hero, Vec2 at, float radius) const {
    const b2Shape* heroShape = body_[hero]->GetFixtureList()->GetShape();
    b2CircleShape pickup;
    pickup.m_radius = radius;
    const b2Transform xf(toB2(at), b2Rot(0.0f));
    return b2TestOverlap(heroShape, 0, &pickup, 0, stepStart_[hero], xf);
}

Vec2 PhysicsBridge::stepStart(std::uint32_t hero) const { return fromB2(stepStart_[hero].p); }

void PhysicsBridge::queryFixtures(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const {
    struct Collect final : b2QueryCallback {
        const PhysicsBridge* bridge;
        Vec2 c;
        float r2;
        KindMask kinds;
        std::vector<Neighbor>* out;
        bool ReportFixture(b2Fixture* f) override {
            const std::uint32_t i = entityOf(f);
            const EntityTable& t = bridge->entities_;
            if (i == EntityId::kNone || !t.aliveAt(i)) return true;
            const EntityKind k = t.kind(i);
            if (!(kinds & kindBit(k))) return true;
            // A body of its own: where Box2D has it. A resting solid's fixture lies on its chunk's
            // body; finding the fixture here is what this checks, its centre is the entity's.
            const b2Body* own = bridge->body_[i];
            const Vec2 p = own ? fromB2(own->GetPosition()) : t.position(i);
            const float dx = p.x - c.x, dy = p.y - c.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 <= r2) out->push_back({t.idAt(i), k, std::sqrt(d2)});
            return true;
        }
    } cb;
    cb.bridge = this;
    cb.c = center;
    cb.r2 = radius * radius;
    cb.kinds = kinds;
    cb.out = &out;
    b2AABB box;
    box.lowerBound.Set(center.x - radius, center.y - radius);
    box.upperBound.Set(center.x + radius, center.y + radius);
    world_->QueryAABB(&cb, box);
}

bool PhysicsBridge::lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore) const {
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
    world_->RayCast(&cb, toB2(from), toB2(to));
    if (cb.blocked) return false;
    // Resting blockers and wall boxes of chunks that have no fixtures now: the ray test their fixtures
    // would get (the same shape on the same body transform), for those near the segment.
    const float pad = 0.5f + 0.1f;  // a block's or door's half side, and a little
    const ChunkRange near = chunksIn({std::fmin(from.x, to.x) - pad, std::fmin(from.y, to.y) - pad},
                                     {std::fmax(from.x, to.x) + pad, std::fmax(from.y, to.y) + pad});
    const auto nx = static_cast<std::uint32_t>(chunksX_);
    b2RayCastInput ray;
    ray.p1 = toB2(from);
    ray.p2 = toB2(to);
    ray.maxFraction = 1.0f;
    for (std::uint32_t cy = near.y0; cy <= near.y1; ++cy)
        for (std::uint32_t cx = near.x0; cx <= near.x1; ++cx) {
            const SolidChunk& chunk = chunks_[cy * nx + cx];
            if (chunk.body) continue;  // its fixtures were in the cast above
            const b2Transform corner(chunkCorner(cx, cy), b2Rot(0.0f));
            b2RayCastOutput hit;
            for (const std::uint32_t s : chunk.solids) {
                const BodySpec spec = bodySpec(entities_.kind(s), params_);
                if (s == ignore || !(spec.category & kSightBlockers)) continue;
                const SolidShape shape = solidShape(spec, toB2(entities_.position(s)), corner.p);
                if (shape.get()->RayCast(&hit, ray, corner, 0)) return false;
            }
            for (const std::uint32_t k : chunk.walls) {
                const WallBox& box = wallBoxes_[k];
                if (!box.fixture && wallShape(box.lo, box.hi).RayCast(&hit, ray, wallBody_->GetTransform(), 0)) return false;
            }
        }
    return true;
}

}  // namespace deixis::game
