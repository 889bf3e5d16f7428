// How entities exist in Box2D: bodies of their own for moving things, fixtures on chunk bodies for resting solids, nothing for pickups.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

namespace world_detail {

BodySpec bodySpec(EntityKind kind, const GameParams& P) {
    constexpr std::uint16_t kSolid = kCatHero | kCatMonster | kCatBolt;  // what resting things stop
    switch (kind) {
        case EntityKind::Hero:
            return {b2_dynamicBody, true, P.heroRadius, 0, kCatHero,
                    kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Monster:
            return {b2_dynamicBody, true, P.monsterRadius, 0, kCatMonster,
                    kCatWall | kCatHero | kCatMonster | kCatBolt | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Bolt:  // a sensor: a bolt never shoves what it hits, it reports the overlap
            return {b2_dynamicBody, true, kBoltRadius, 0, kCatBolt,
                    kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg, true, true, 0.1f};
        case EntityKind::Key:  // no fixture (see hasFixture): the hero's overlaps come from the resting index
        case EntityKind::Treasure:
        case EntityKind::Food:
        case EntityKind::Potion:
            return {b2_staticBody, true, kPickupRadius, 0, 0, 0};
        case EntityKind::Block:  // kinematic while sliding: the grid, not Box2D, decides where it stops
            return {b2_kinematicBody, false, kSquareHalf, 0.01f, kCatBlock, kSolid, false, false, 1.0f, true, true};
        case EntityKind::Door:  // the Door tile already blocks walkers
            return {b2_staticBody, false, kSquareHalf, 0, kCatDoor, kSolid, false, false, 1.0f, true, false};
        case EntityKind::Generator:
            return {b2_staticBody, false, kGeneratorHalf, 0, kCatGenerator, kSolid, false, false, 1.0f, true, true};
        case EntityKind::Egg:
            return {b2_staticBody, true, kEggRadius, 0, kCatEgg, kSolid, false, false, 1.0f, true, true};
    }
    return {};
}

}  // namespace world_detail

void World::buildWalls() {
    // Greedy merge: horizontal runs of wall tiles, then stack runs with the same span in consecutive
    // rows into one rectangle: a few boxes instead of one per tile. They are fixtures of one static body
    // while a chunk they overlap is active (activateChunk); here they are only listed per chunk.
    const int w = level_.width, h = level_.height;
    b2BodyDef bd;
    bd.type = b2_staticBody;
    wallBody_ = physics_->CreateBody(&bd);
    std::vector<std::uint8_t> used(static_cast<std::size_t>(w * h), 0);
    auto isWall = [&](int x, int y) { return level_.tile(x, y) == Tile::Wall && !used[static_cast<std::size_t>(y * w + x)]; };
    auto addBox = [&](float x0, float y0, float x1, float y1) {
        const auto index = static_cast<std::uint32_t>(wallBoxes_.size());
        wallBoxes_.push_back({{x0, y0}, {x1, y1}, nullptr, 0});
        const ChunkRange r = solidChunksIn({x0, y0}, {x1, y1});
        const auto nx = static_cast<std::uint32_t>(solidChunksX_);
        for (std::uint32_t cy = r.y0; cy <= r.y1; ++cy)
            for (std::uint32_t cx = r.x0; cx <= r.x1; ++cx) solidChunks_[cy * nx + cx].walls.push_back(index);
    };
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
            addBox(static_cast<float>(x), static_cast<float>(y), static_cast<float>(x1 + 1), static_cast<float>(y1 + 1));
        }
    }
    // The map edge is a wall even where the map text has floor: nothing leaves the map.
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    addBox(-1.0f, -1.0f, fw + 1.0f, 0.0f);
    addBox(-1.0f, fh, fw + 1.0f, fh + 1.0f);
    addBox(-1.0f, 0.0f, 0.0f, fh);
    addBox(fw, 0.0f, fw + 1.0f, fh);
}

SolidShape world_detail::solidShape(const BodySpec& spec, b2Vec2 position, b2Vec2 corner) {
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

namespace {

// Chunk column or row of a coordinate, clamped to 0..count-1 (NaN goes to 0).
std::uint32_t chunkCoord(float v, int count) {
    const float c = std::floor(v * (1.0f / static_cast<float>(kSolidChunkSide)));
    if (!(c >= 0.0f)) return 0;
    return static_cast<std::uint32_t>(c >= static_cast<float>(count - 1) ? count - 1 : static_cast<int>(c));
}

}  // namespace

std::uint32_t World::solidChunkAt(Vec2 p) const {
    return chunkCoord(p.y, solidChunksY_) * static_cast<std::uint32_t>(solidChunksX_) + chunkCoord(p.x, solidChunksX_);
}

World::ChunkRange World::solidChunksIn(Vec2 lo, Vec2 hi) const {
    return {chunkCoord(lo.x, solidChunksX_), chunkCoord(lo.y, solidChunksY_), chunkCoord(hi.x, solidChunksX_),
            chunkCoord(hi.y, solidChunksY_)};
}

namespace {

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

}  // namespace

void World::attachPhysics(std::uint32_t i) {
    const EntityKind kind = kind_[i];
    if (!hasFixture(kind)) return;
    const BodySpec spec = bodySpec(kind, level_.params);
    if (!hasOwnBody(kind, flags_[i])) {
        // A resting solid joins its chunk; it gets a fixture now only if the chunk is active.
        SolidChunk& chunk = solidChunks_[solidChunkAt(positions_[i])];
        chunk.solids.push_back(i);
        if (chunk.body) fixture_[i] = createSolidFixture(chunk.body, spec, i, toB2(positions_[i]));
        return;
    }
    b2BodyDef bd;
    bd.type = spec.type;
    bd.position = toB2(positions_[i]);
    bd.fixedRotation = true;
    bd.bullet = spec.bullet;
    bd.userData.pointer = static_cast<std::uintptr_t>(i) + 1;
    body_[i] = physics_->CreateBody(&bd);
    b2CircleShape circle;
    b2PolygonShape box;
    circle.m_radius = spec.size;
    box.SetAsBox(spec.size - spec.shapeInset, spec.size - spec.shapeInset);
    b2FixtureDef fd = fixtureDef(spec, i);
    fd.shape = spec.circle ? static_cast<const b2Shape*>(&circle) : &box;
    body_[i]->CreateFixture(&fd);
}

void World::detachPhysics(std::uint32_t i) {
    if (body_[i]) {
        physics_->DestroyBody(body_[i]);
        body_[i] = nullptr;
        return;
    }
    if (!hasFixture(kind_[i])) return;
    SolidChunk& chunk = solidChunks_[solidChunkAt(positions_[i])];
    chunk.solids.erase(std::find(chunk.solids.begin(), chunk.solids.end(), i));
    if (fixture_[i]) chunk.body->DestroyFixture(fixture_[i]);
    fixture_[i] = nullptr;
}

void World::activateChunk(std::uint32_t c) {
    SolidChunk& chunk = solidChunks_[c];
    b2BodyDef bd;
    bd.type = b2_staticBody;
    const auto nx = static_cast<std::uint32_t>(solidChunksX_);
    bd.position = chunkCorner(c % nx, c / nx);
    chunk.body = physics_->CreateBody(&bd);
    for (const std::uint32_t k : chunk.walls) {
        WallBox& box = wallBoxes_[k];
        if (box.activeChunks++ == 0) box.fixture = createWallFixture(wallBody_, box.lo, box.hi);
    }
    std::sort(chunk.solids.begin(), chunk.solids.end());  // fixtures in slot order, whatever the history
    for (const std::uint32_t s : chunk.solids)
        fixture_[s] = createSolidFixture(chunk.body, bodySpec(kind_[s], level_.params), s, toB2(positions_[s]));
    activeChunks_.push_back(c);
}

void World::deactivateChunk(std::uint32_t c) {
    SolidChunk& chunk = solidChunks_[c];
    for (const std::uint32_t k : chunk.walls) {
        WallBox& box = wallBoxes_[k];
        if (--box.activeChunks > 0) continue;
        wallBody_->DestroyFixture(box.fixture);
        box.fixture = nullptr;
    }
    for (const std::uint32_t s : chunk.solids) fixture_[s] = nullptr;
    physics_->DestroyBody(chunk.body);  // and its fixtures (nothing is near enough to have a contact)
    chunk.body = nullptr;
    activeChunks_.erase(std::find(activeChunks_.begin(), activeChunks_.end(), c));
}

void World::activateNearMovers() {
    // Sliding ice is kinematic: it never touches resting things, so it needs no chunk.
    const std::uint32_t until = tick_ + kActivationLinger;
    const float margin = activationMargin(params());
    for (const std::uint32_t i : movers_) {
        if (kind_[i] == EntityKind::Block) continue;
        const Vec2 p = positions_[i];
        const float r = radius_[i] + margin;
        const ChunkRange near = solidChunksIn({p.x - r, p.y - r}, {p.x + r, p.y + r});
        const auto nx = static_cast<std::uint32_t>(solidChunksX_);
        for (std::uint32_t cy = near.y0; cy <= near.y1; ++cy)
            for (std::uint32_t cx = near.x0; cx <= near.x1; ++cx) {
                SolidChunk& chunk = solidChunks_[cy * nx + cx];
                chunk.neededUntil = until;
                if (!chunk.body) activateChunk(cy * nx + cx);
            }
    }
    for (std::size_t k = activeChunks_.size(); k-- > 0;)
        if (solidChunks_[activeChunks_[k]].neededUntil < tick_) deactivateChunk(activeChunks_[k]);
}

void World::startSliding(std::uint32_t b) {
    // flags_[b] has kFlagSliding: from the chunk body's fixture to a kinematic body of its own.
    resting_.remove(b);
    detachPhysics(b);
    attachPhysics(b);
    movers_.insert(std::lower_bound(movers_.begin(), movers_.end(), b), b);
    sliding_.push_back(b);
    invalidateHash(b);
}

void World::stopSliding(std::uint32_t b) {
    // kFlagSliding is clear and positions_[b] is the cell it stopped in: back onto its chunk body.
    detachPhysics(b);
    attachPhysics(b);
    movers_.erase(std::lower_bound(movers_.begin(), movers_.end(), b));
    sliding_.erase(std::remove(sliding_.begin(), sliding_.end(), b), sliding_.end());
    resting_.insert(b, generation_[b], static_cast<std::uint8_t>(kind_[b]), positions_[b].x, positions_[b].y);
    invalidateHash(b);
}

void World::physics() {
    flushPending();
    activateNearMovers();
    listener_->events.clear();
    *heroStepStart_ = body_[heroIndex_]->GetTransform();
    physics_->Step(kTickSeconds, kVelocityIterations, kPositionIterations);
    if (forcesApplied_) {
        physics_->ClearForces();
        forcesApplied_ = false;
    }
    syncMovers();
}

void World::syncMovers() {
    // Positions are copied as Box2D reports them, so queries compute bit-identical distances.
    for (const std::uint32_t i : movers_) {
        const b2Vec2 p = body_[i]->GetPosition();
        positions_[i] = fromB2(p);
        if (kind_[i] != EntityKind::Block) moving_.move(i, p.x, p.y);  // sliding ice has its own list
    }
}

int World::box2dBodyCount() const { return physics_->GetBodyCount(); }

}  // namespace deixis::game
