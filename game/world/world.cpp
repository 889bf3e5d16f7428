// The world: builds Box2D bodies from a level, owns the entity slots and applies control requests between steps.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

const char* entityKindName(EntityKind kind) {
    switch (kind) {
        case EntityKind::Hero: return "hero";
        case EntityKind::Monster: return "monster";
        case EntityKind::Generator: return "generator";
        case EntityKind::Bolt: return "bolt";
        case EntityKind::Key: return "key";
        case EntityKind::Treasure: return "treasure";
        case EntityKind::Food: return "food";
        case EntityKind::Potion: return "potion";
        case EntityKind::Block: return "block";
        case EntityKind::Egg: return "egg";
        case EntityKind::Door: return "door";
    }
    return "?";
}

const char* outcomeName(Outcome outcome) {
    switch (outcome) {
        case Outcome::Running: return "running";
        case Outcome::Completed: return "completed";
        case Outcome::Died: return "died";
        case Outcome::TimeUp: return "time_up";
    }
    return "?";
}

World::World(const Level& level) : level_(level), grid_(level), rng_(level.params.seed) {
    physics_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    // Box2D's automatic ClearForces walks every body after every step; forces are rare here (steering
    // sets velocities), so physics() clears them only after a step that had some.
    physics_->SetAutoClearForces(false);
    physics_->SetAllowSleeping(false);  // fixed sleep setting: nothing sleeps, nothing wakes by surprise
    // No continuous collision: nothing here is fast or thin enough to tunnel (walls are 1 m, the
    // fastest walker moves 0.1 m per tick, bolts are sensors), so the TOI pass would be pure cost.
    physics_->SetContinuousPhysics(false);
    listener_ = std::make_unique<ContactListener>();
    listener_->world = this;
    physics_->SetContactListener(listener_.get());
    cellOwner_.assign(static_cast<std::size_t>(level.width * level.height), EntityId::kNone);
    resting_ = StaticIndex(level.width, level.height);
    buildWalls();

    const Vec2 heroPos = cellCenter({level.heroX, level.heroY});
    heroIndex_ = createEntity(EntityKind::Hero, MonsterKind::Grunt, heroPos, Cause::Level);
    for (int y = level.height - 1; y >= 0; --y)
        for (int x = 0; x < level.width; ++x)
            if (level.tile(x, y) == Tile::Door)
                createEntity(EntityKind::Door, MonsterKind::Grunt, cellCenter({x, y}), Cause::Level);
    for (const Placement& p : level.placements) {
        const Vec2 pos = cellCenter({p.x, p.y});
        switch (p.cell) {
            case Cell::Key: createEntity(EntityKind::Key, p.kind, pos, Cause::Level); break;
            case Cell::Treasure: createEntity(EntityKind::Treasure, p.kind, pos, Cause::Level); break;
            case Cell::Food: createEntity(EntityKind::Food, p.kind, pos, Cause::Level); break;
            case Cell::Potion: createEntity(EntityKind::Potion, p.kind, pos, Cause::Level); break;
            case Cell::Block: createEntity(EntityKind::Block, p.kind, pos, Cause::Level); break;
            case Cell::Egg: createEntity(EntityKind::Egg, MonsterKind::SnoBee, pos, Cause::Level); break;
            case Cell::Monster: createEntity(EntityKind::Monster, p.kind, pos, Cause::Level); break;
            case Cell::Generator: {
                const std::uint32_t g = createEntity(EntityKind::Generator, p.kind, pos, Cause::Level);
                // A Tiled object's own interval/cap; unset keeps the level-wide values createEntity set.
                if (p.generatorInterval) timer_[g] = spawnInterval_[g] = std::max(1, secondsToTicks(*p.generatorInterval));
                if (p.generatorCap) spawnCap_[g] = *p.generatorCap;
                break;
            }
            default: break;
        }
    }
    health_[heroIndex_] = level.params.heroHealth;
    invalidateHash(heroIndex_);
}

World::~World() {
    // The listener and bodies die with the b2World; drop the listener pointer first.
    if (physics_) physics_->SetContactListener(nullptr);
}

void World::buildWalls() {
    // Greedy merge: horizontal runs of wall tiles, then stack runs with the same span in consecutive
    // rows into one rectangle. One static body, a few boxes, instead of one body per tile.
    const int w = level_.width, h = level_.height;
    b2BodyDef bd;
    bd.type = b2_staticBody;
    wallBody_ = physics_->CreateBody(&bd);
    std::vector<std::uint8_t> used(static_cast<std::size_t>(w * h), 0);
    auto isWall = [&](int x, int y) { return level_.tile(x, y) == Tile::Wall && !used[static_cast<std::size_t>(y * w + x)]; };
    b2FixtureDef fd;
    fd.friction = 0.0f;
    fd.filter.categoryBits = kCatWall;
    fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
    auto addBox = [&](float x0, float y0, float x1, float y1) {
        b2PolygonShape box;
        box.SetAsBox((x1 - x0) * 0.5f, (y1 - y0) * 0.5f, b2Vec2((x0 + x1) * 0.5f, (y0 + y1) * 0.5f), 0.0f);
        fd.shape = &box;
        wallBody_->CreateFixture(&fd);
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

std::uint32_t World::allocate(EntityKind kind, MonsterKind monsterKind) {
    std::uint32_t i;
    if (!freeSlots_.empty()) {
        i = freeSlots_.back();
        freeSlots_.pop_back();
        ++generation_[i];
    } else {
        i = static_cast<std::uint32_t>(kind_.size());
        kind_.push_back(kind);
        monsterKind_.push_back(monsterKind);
        generation_.push_back(0);
        alive_.push_back(0);
        body_.push_back(nullptr);
        radius_.push_back(0);
        facing_.push_back({1, 0});
        health_.push_back(0);
        flags_.push_back(0);
        timer_.push_back(0);
        cooldown_.push_back(0);
        spawnInterval_.push_back(0);
        spawnCap_.push_back(0);
        parent_.push_back({});
        slideDir_.push_back(0);
        cell_.push_back({});
        hashCache_.push_back(0);
        hashValid_.push_back(0);
    }
    kind_[i] = kind;
    monsterKind_[i] = monsterKind;
    alive_[i] = 1;
    body_[i] = nullptr;
    radius_[i] = 0;
    facing_[i] = {1, 0};
    health_[i] = 1;
    flags_[i] = 0;
    timer_[i] = 0;
    cooldown_[i] = 0;
    spawnInterval_[i] = 0;
    spawnCap_[i] = 0;
    parent_[i] = {};
    slideDir_[i] = 0;
    cell_[i] = {};
    invalidateHash(i);
    return i;
}

namespace {

/// How each kind of entity is built in Box2D. Ice blocks are static at rest (they cost the solver
/// nothing) and kinematic while sliding: a kinematic body is an island of its own every step, and an
/// ice field has hundreds of blocks.
struct BodySpec {
    b2BodyType type = b2_staticBody;
    bool circle = true;
    float size = 0;            // circle radius, or half side of the square
    float shapeInset = 0;      // the square fixture is this much smaller than its tile
    std::uint16_t category = 0, mask = 0;
    bool sensor = false;       // reports overlaps, never shoves
    bool bullet = false;
    float density = 1.0f;
    bool claimsCell = false;   // owns its map cell (blocks, doors, generators, eggs)
    bool blocksWalkers = false;
};

BodySpec bodySpec(EntityKind kind, const GameParams& P) {
    constexpr std::uint16_t kSolid = kCatHero | kCatMonster | kCatBolt;  // what resting things stop
    switch (kind) {
        case EntityKind::Hero:
            return {b2_dynamicBody, true, P.heroRadius, 0, kCatHero,
                    kCatWall | kCatMonster | kCatPickup | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Monster:
            return {b2_dynamicBody, true, P.monsterRadius, 0, kCatMonster,
                    kCatWall | kCatHero | kCatMonster | kCatBolt | kCatBlock | kCatDoor | kCatGenerator | kCatEgg};
        case EntityKind::Bolt:  // a sensor: a bolt never shoves what it hits, it reports the overlap
            return {b2_dynamicBody, true, kBoltRadius, 0, kCatBolt,
                    kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg, true, true, 0.1f};
        case EntityKind::Key:
        case EntityKind::Treasure:
        case EntityKind::Food:
        case EntityKind::Potion:
            return {b2_staticBody, true, kPickupRadius, 0, kCatPickup, kCatHero, true};
        case EntityKind::Block:
            return {b2_staticBody, false, kSquareHalf, 0.01f, kCatBlock, kSolid, false, false, 1.0f, true, true};
        case EntityKind::Door:  // the Door tile already blocks walkers
            return {b2_staticBody, false, kSquareHalf, 0, kCatDoor, kSolid, false, false, 1.0f, true, false};
        case EntityKind::Generator:
            return {b2_staticBody, false, kGeneratorHalf, 0, kCatGenerator, kSolid, false, false, 1.0f, true, true};
        case EntityKind::Egg:
            return {b2_staticBody, true, kEggRadius, 0, kCatEgg, kSolid, false, false, 1.0f, true, true};
    }
    return {};
}

}  // namespace

std::uint32_t World::createEntity(EntityKind kind, MonsterKind monsterKind, Vec2 position, Cause cause) {
    const std::uint32_t i = allocate(kind, monsterKind);
    const GameParams& P = level_.params;
    const BodySpec spec = bodySpec(kind, P);
    b2BodyDef bd;
    bd.type = spec.type;
    bd.position = toB2(position);
    bd.fixedRotation = true;
    bd.bullet = spec.bullet;
    bd.userData.pointer = static_cast<std::uintptr_t>(i) + 1;
    b2CircleShape circle;
    b2PolygonShape box;
    b2FixtureDef fd;
    fd.density = spec.density;
    fd.friction = 0.0f;
    fd.isSensor = spec.sensor;
    fd.filter.categoryBits = spec.category;
    fd.filter.maskBits = spec.mask;
    if (spec.circle) {
        circle.m_radius = spec.size;
        fd.shape = &circle;
    } else {
        box.SetAsBox(spec.size - spec.shapeInset, spec.size - spec.shapeInset);
        fd.shape = &box;
    }
    radius_[i] = spec.size;
    if (spec.claimsCell) {
        const CellPos cell = cellOf(position);
        cell_[i] = cell;
        if (grid_.inside(cell.x, cell.y)) cellOwner_[static_cast<std::size_t>(grid_.index(cell.x, cell.y))] = i;
        if (spec.blocksWalkers) grid_.occupy(cell.x, cell.y);
    }
    switch (kind) {  // starting hit points and timers
        case EntityKind::Hero: health_[i] = P.heroHealth; break;
        case EntityKind::Monster: health_[i] = kKindHealth[static_cast<int>(monsterKind)]; break;
        case EntityKind::Generator:
            health_[i] = P.generatorHealth;
            timer_[i] = spawnInterval_[i] = std::max(1, secondsToTicks(P.generatorInterval));
            spawnCap_[i] = P.generatorCap;
            break;
        case EntityKind::Egg: {
            // Eggs hatch at staggered times (world RNG, in creation order) so a field does not burst at once.
            const int base = std::max(1, secondsToTicks(P.eggHatch));
            const std::uint32_t jitter = rng_.below(static_cast<std::uint32_t>(base / 2 + 1));
            timer_[i] = base + static_cast<std::int32_t>(jitter);
            break;
        }
        default: break;
    }
    body_[i] = physics_->CreateBody(&bd);
    body_[i]->CreateFixture(&fd);
    invalidateHash(i);  // health, timer and cell were written
    indexIfStatic(i);
    if (kind == EntityKind::Monster) {
        // Sorted insert: a reused slot can have a lower index than monsters already listed.
        const EntityId id = idAt(i);
        monsters_.insert(std::lower_bound(monsters_.begin(), monsters_.end(), id), id);
    }
    report(EventKind::Spawned, cause, i, {});
    return i;
}

void World::indexIfStatic(std::uint32_t i) {
    // The index holds a body's position as Box2D reports it, so queries compute bit-identical distances.
    if (body_[i]->GetType() != b2_staticBody) return;
    const b2Vec2 p = body_[i]->GetPosition();
    resting_.insert(i, generation_[i], static_cast<std::uint8_t>(kind_[i]), p.x, p.y);
}

void World::startSliding(std::uint32_t b) {
    resting_.remove(b);
    body_[b]->SetType(b2_kinematicBody);
    sliding_.push_back(b);
    invalidateHash(b);
}

void World::stopSliding(std::uint32_t b) {
    body_[b]->SetType(b2_staticBody);
    sliding_.erase(std::remove(sliding_.begin(), sliding_.end(), b), sliding_.end());
    indexIfStatic(b);
    invalidateHash(b);
}

void World::destroyEntity(std::uint32_t i, Cause cause, Actor by) {
    if (!aliveAt(i)) return;
    report(EventKind::Died, cause, i, by);
    const EntityKind k = kind_[i];
    if (k == EntityKind::Block || k == EntityKind::Generator || k == EntityKind::Egg || k == EntityKind::Door) {
        const CellPos c = cell_[i];
        if (grid_.inside(c.x, c.y)) {
            auto& owner = cellOwner_[static_cast<std::size_t>(grid_.index(c.x, c.y))];
            if (owner == i) owner = EntityId::kNone;
            const bool blocked = k != EntityKind::Door && !(k == EntityKind::Block && (flags_[i] & kFlagSliding));
            if (blocked) grid_.vacate(c.x, c.y);
        }
    }
    if (k == EntityKind::Monster) {
        const EntityId id = idAt(i);
        const auto at = std::lower_bound(monsters_.begin(), monsters_.end(), id);
        if (at != monsters_.end() && *at == id) monsters_.erase(at);
    }
    if (!resting_.remove(i) && k == EntityKind::Block)
        sliding_.erase(std::remove(sliding_.begin(), sliding_.end(), i), sliding_.end());
    physics_->DestroyBody(body_[i]);
    body_[i] = nullptr;
    alive_[i] = 0;
    freeSlots_.push_back(i);
}

void World::flushPending() {
    // Kills first (in request order, duplicates harmless), then spawns in request order.
    for (const PendingKill& k : pendingKills_)
        if (alive(k.id)) destroyEntity(k.id.index, k.cause, alive(k.by) ? actorAt(k.by.index) : Actor{});
    pendingKills_.clear();
    for (const Pending& p : pendingSpawns_) {
        if (p.kind == EntityKind::Hero) continue;  // exactly one hero
        const std::uint32_t i = createEntity(p.kind, p.monsterKind, p.position, p.cause);
        parent_[i] = p.parent;
        invalidateHash(i);
    }
    pendingSpawns_.clear();
}


void World::physics() {
    flushPending();
    listener_->events.clear();
    physics_->Step(kTickSeconds, kVelocityIterations, kPositionIterations);
    if (forcesApplied_) {
        physics_->ClearForces();
        forcesApplied_ = false;
    }
}


// --- Control -------------------------------------------------------------------------------------------

void World::setVelocity(EntityId id, Vec2 velocity) {
    if (alive(id) && body_[id.index]->GetType() == b2_dynamicBody) body_[id.index]->SetLinearVelocity(toB2(velocity));
}

void World::applyForce(EntityId id, Vec2 force) {
    if (alive(id) && body_[id.index]->GetType() == b2_dynamicBody) {
        body_[id.index]->ApplyForceToCenter(toB2(force), true);
        forcesApplied_ = true;
    }
}

void World::setFacing(EntityId id, Vec2 facing) {
    if (!alive(id)) return;
    facing_[id.index] = facing;
    invalidateHash(id.index);
}

void World::setFlags(EntityId id, std::uint32_t set, std::uint32_t clear) {
    if (!alive(id)) return;
    flags_[id.index] = (flags_[id.index] & ~clear) | set;
    invalidateHash(id.index);
}

void World::requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position) {
    pendingSpawns_.push_back({kind, monsterKind, position, {}, Cause::None});
}

void World::requestKill(EntityId id) {
    if (alive(id) && id.index != heroIndex_) pendingKills_.push_back({id, Cause::Removed, {}});
}

bool World::stealLoot(EntityId thief, EntityId item) {
    if (!alive(thief) || kind_[thief.index] != EntityKind::Monster || (flags_[thief.index] & kFlagCarrying)) return false;
    if (!alive(item) || !(kindBit(kind_[item.index]) & (kindBit(EntityKind::Treasure) | kindBit(EntityKind::Key))))
        return false;
    for (const PendingKill& k : pendingKills_)
        if (k.id == item) return false;  // two thieves never take one item
    pendingKills_.push_back({item, Cause::Stolen, thief});
    setFlags(thief, kFlagCarrying, 0);
    report(EventKind::LootTaken, Cause::Stolen, item.index, actorAt(thief.index));
    return true;
}

bool World::breakBlock(EntityId by, EntityId block) {
    if (!alive(block) || kind_[block.index] != EntityKind::Block) return false;
    pendingKills_.push_back({block, Cause::Broken, by});
    return true;
}

// --- Events --------------------------------------------------------------------------------------------

World::Actor World::actorAt(std::uint32_t i) const { return {idAt(i), kind_[i], monsterKind_[i]}; }

void World::report(EventKind kind, Cause cause, std::uint32_t subject, Actor by, std::int32_t amount) {
    WorldEvent e;
    e.kind = kind;
    e.cause = cause;
    e.subject = idAt(subject);
    e.subjectKind = kind_[subject];
    e.subjectMonster = monsterKind_[subject];
    e.by = by.id;
    e.byKind = by.kind;
    e.byMonster = by.monster;
    e.amount = amount;
    e.position = body_[subject] ? positionAt(subject) : Vec2{};
    events_.push_back(e);
}

void World::beginTick() { events_.clear(); }


}  // namespace deixis::game
