// The world: builds Box2D bodies from a level, runs the tick phases and applies the game rules deterministically.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/monsters.hpp"

namespace deixis::game {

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

namespace {

// Collision categories. Ice blocks are static at rest and kinematic while sliding, so a sliding block
// never touches static bodies (walls, doors, generators, eggs, resting blocks): the grid decides where
// it stops.
constexpr std::uint16_t kCatWall = 1u << 0;
constexpr std::uint16_t kCatHero = 1u << 1;
constexpr std::uint16_t kCatMonster = 1u << 2;
constexpr std::uint16_t kCatBolt = 1u << 3;
constexpr std::uint16_t kCatPickup = 1u << 4;
constexpr std::uint16_t kCatBlock = 1u << 5;
constexpr std::uint16_t kCatDoor = 1u << 6;
constexpr std::uint16_t kCatGenerator = 1u << 7;
constexpr std::uint16_t kCatEgg = 1u << 8;
constexpr std::uint16_t kSightBlockers = kCatWall | kCatDoor | kCatBlock;

constexpr float kBoltRadius = 0.12f;
constexpr float kPickupRadius = 0.3f;
constexpr float kEggRadius = 0.3f;
constexpr float kSquareHalf = 0.5f;      // blocks and doors fill their tile
constexpr float kGeneratorHalf = 0.45f;

// Wall fixtures have no entity: user data pointer 0. Entities store slot + 1.
std::uint32_t entityOf(b2Fixture* f) {
    const auto p = f->GetBody()->GetUserData().pointer;
    return p == 0 ? EntityId::kNone : static_cast<std::uint32_t>(p - 1);
}

b2Vec2 toB2(Vec2 v) { return {v.x, v.y}; }
Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

int secondsToTicks(float s) { return static_cast<int>(std::lround(static_cast<double>(s) * kTickRate)); }

// Per-kind monster tuning relative to monster_speed; health in hit points.
constexpr float kKindSpeed[kMonsterKindCount] = {1.0f, 1.2f, 1.35f, 1.1f};
constexpr std::int32_t kKindHealth[kMonsterKindCount] = {2, 1, 1, 2};

/// 4-way direction (TickInput 1 E, 3 N, 5 W, 7 S) nearest to a facing vector; horizontal wins ties.
std::uint8_t cardinal(Vec2 f) {
    if (std::fabs(f.x) >= std::fabs(f.y)) return f.x >= 0 ? 1 : 5;
    return f.y >= 0 ? 3 : 7;
}
CellPos cardinalStep(std::uint8_t dir) {
    switch (dir) {
        case 1: return {1, 0};
        case 3: return {0, 1};
        case 5: return {-1, 0};
        default: return {0, -1};
    }
}

}  // namespace

/// Buffers BeginContact events (entity handles only, never contact pointers) so rules() can process
/// them after Step, sorted, with bodies safe to destroy.
struct World::ContactListener final : b2ContactListener {
    struct Event {
        EntityId a, b;  // a < b in id order; walls have index kNone and sort last
    };
    std::vector<Event> events;
    const World* world = nullptr;

    void BeginContact(b2Contact* contact) override {
        const std::uint32_t ia = entityOf(contact->GetFixtureA());
        const std::uint32_t ib = entityOf(contact->GetFixtureB());
        EntityId a = ia == EntityId::kNone ? EntityId{} : world->idAt(ia);
        EntityId b = ib == EntityId::kNone ? EntityId{} : world->idAt(ib);
        if (b < a) std::swap(a, b);
        events.push_back({a, b});
    }
};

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
    controller_ = std::make_unique<SimpleMonsters>();
    cellOwner_.assign(static_cast<std::size_t>(level.width * level.height), EntityId::kNone);
    resting_ = StaticIndex(level.width, level.height);
    buildWalls();

    const Vec2 heroPos = cellCenter({level.heroX, level.heroY});
    heroIndex_ = createEntity(EntityKind::Hero, MonsterKind::Grunt, heroPos);
    for (int y = level.height - 1; y >= 0; --y)
        for (int x = 0; x < level.width; ++x)
            if (level.tile(x, y) == Tile::Door) createEntity(EntityKind::Door, MonsterKind::Grunt, cellCenter({x, y}));
    for (const Placement& p : level.placements) {
        const Vec2 pos = cellCenter({p.x, p.y});
        switch (p.cell) {
            case Cell::Key: createEntity(EntityKind::Key, p.kind, pos); break;
            case Cell::Treasure: createEntity(EntityKind::Treasure, p.kind, pos); break;
            case Cell::Food: createEntity(EntityKind::Food, p.kind, pos); break;
            case Cell::Potion: createEntity(EntityKind::Potion, p.kind, pos); break;
            case Cell::Block: createEntity(EntityKind::Block, p.kind, pos); break;
            case Cell::Egg: createEntity(EntityKind::Egg, MonsterKind::SnoBee, pos); break;
            case Cell::Monster: createEntity(EntityKind::Monster, p.kind, pos); break;
            case Cell::Generator: {
                const std::uint32_t g = createEntity(EntityKind::Generator, p.kind, pos);
                // A Tiled object's own interval/cap; unset keeps the level-wide values createEntity set.
                if (p.generatorInterval) timer_[g] = spawnInterval_[g] = std::max(1, secondsToTicks(*p.generatorInterval));
                if (p.generatorCap) spawnCap_[g] = *p.generatorCap;
                break;
            }
            default: break;
        }
    }
    health_[heroIndex_] = level.params.heroHealth;
    touch(heroIndex_);
    lastHash_ = stateHash();
}

World::~World() {
    // The listener and bodies die with the b2World; drop the listener pointer first.
    if (physics_) physics_->SetContactListener(nullptr);
}

void World::setMonsterController(std::unique_ptr<MonsterController> controller) {
    if (controller) controller_ = std::move(controller);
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
    touch(i);
    return i;
}

std::uint32_t World::createEntity(EntityKind kind, MonsterKind monsterKind, Vec2 position) {
    const std::uint32_t i = allocate(kind, monsterKind);
    const GameParams& P = level_.params;
    b2BodyDef bd;
    bd.position = toB2(position);
    bd.fixedRotation = true;
    bd.userData.pointer = static_cast<std::uintptr_t>(i) + 1;
    b2FixtureDef fd;
    fd.density = 1.0f;
    fd.friction = 0.0f;
    b2CircleShape circle;
    b2PolygonShape box;
    const CellPos cell = cellOf(position);
    auto claimCell = [&](bool blocksWalkers) {
        cell_[i] = cell;
        if (grid_.inside(cell.x, cell.y)) cellOwner_[static_cast<std::size_t>(grid_.index(cell.x, cell.y))] = i;
        if (blocksWalkers) grid_.occupy(cell.x, cell.y);
    };
    switch (kind) {
        case EntityKind::Hero:
            bd.type = b2_dynamicBody;
            circle.m_radius = radius_[i] = P.heroRadius;
            fd.shape = &circle;
            fd.filter.categoryBits = kCatHero;
            fd.filter.maskBits = kCatWall | kCatMonster | kCatPickup | kCatBlock | kCatDoor | kCatGenerator | kCatEgg;
            health_[i] = P.heroHealth;
            break;
        case EntityKind::Monster:
            bd.type = b2_dynamicBody;
            circle.m_radius = radius_[i] = P.monsterRadius;
            fd.shape = &circle;
            fd.filter.categoryBits = kCatMonster;
            fd.filter.maskBits = kCatWall | kCatHero | kCatMonster | kCatBolt | kCatBlock | kCatDoor | kCatGenerator | kCatEgg;
            health_[i] = kKindHealth[static_cast<int>(monsterKind)];
            break;
        case EntityKind::Bolt:
            bd.type = b2_dynamicBody;
            bd.bullet = true;
            circle.m_radius = radius_[i] = kBoltRadius;
            fd.shape = &circle;
            fd.isSensor = true;  // a bolt never shoves what it hits; it just reports the overlap
            fd.density = 0.1f;
            fd.filter.categoryBits = kCatBolt;
            fd.filter.maskBits = kCatWall | kCatMonster | kCatBlock | kCatDoor | kCatGenerator | kCatEgg;
            break;
        case EntityKind::Key:
        case EntityKind::Treasure:
        case EntityKind::Food:
        case EntityKind::Potion:
            bd.type = b2_staticBody;
            circle.m_radius = radius_[i] = kPickupRadius;
            fd.shape = &circle;
            fd.isSensor = true;
            fd.filter.categoryBits = kCatPickup;
            fd.filter.maskBits = kCatHero;
            break;
        case EntityKind::Block:
            // Static at rest (costs the solver nothing), kinematic while sliding: a kinematic body is an
            // island of its own every step, and an ice field has hundreds of blocks.
            bd.type = b2_staticBody;
            radius_[i] = kSquareHalf;
            box.SetAsBox(kSquareHalf - 0.01f, kSquareHalf - 0.01f);
            fd.shape = &box;
            fd.filter.categoryBits = kCatBlock;
            fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
            claimCell(true);
            break;
        case EntityKind::Door:
            bd.type = b2_staticBody;
            radius_[i] = kSquareHalf;
            box.SetAsBox(kSquareHalf, kSquareHalf);
            fd.shape = &box;
            fd.filter.categoryBits = kCatDoor;
            fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
            claimCell(false);  // the Door tile already blocks walkers
            break;
        case EntityKind::Generator:
            bd.type = b2_staticBody;
            radius_[i] = kGeneratorHalf;
            box.SetAsBox(kGeneratorHalf, kGeneratorHalf);
            fd.shape = &box;
            fd.filter.categoryBits = kCatGenerator;
            fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
            health_[i] = P.generatorHealth;
            timer_[i] = spawnInterval_[i] = std::max(1, secondsToTicks(P.generatorInterval));
            spawnCap_[i] = P.generatorCap;
            claimCell(true);
            break;
        case EntityKind::Egg: {
            bd.type = b2_staticBody;
            circle.m_radius = radius_[i] = kEggRadius;
            fd.shape = &circle;
            fd.filter.categoryBits = kCatEgg;
            fd.filter.maskBits = kCatHero | kCatMonster | kCatBolt;
            // Eggs hatch at staggered times (world RNG, in creation order) so a field does not burst at once.
            const int base = std::max(1, secondsToTicks(P.eggHatch));
            const std::uint32_t jitter = rng_.below(static_cast<std::uint32_t>(base / 2 + 1));
            timer_[i] = base + static_cast<std::int32_t>(jitter);
            claimCell(true);
            break;
        }
    }
    body_[i] = physics_->CreateBody(&bd);
    body_[i]->CreateFixture(&fd);
    touch(i);  // the switch above wrote health, timer and cell
    indexIfStatic(i);
    if (kind == EntityKind::Monster) {
        // Sorted insert: a reused slot can have a lower index than monsters already listed.
        const EntityId id = idAt(i);
        monsters_.insert(std::lower_bound(monsters_.begin(), monsters_.end(), id), id);
    }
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
    touch(b);
}

void World::stopSliding(std::uint32_t b) {
    body_[b]->SetType(b2_staticBody);
    sliding_.erase(std::remove(sliding_.begin(), sliding_.end(), b), sliding_.end());
    indexIfStatic(b);
    touch(b);
}

void World::destroyEntity(std::uint32_t i) {
    if (!aliveAt(i)) return;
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
    for (const EntityId id : pendingKills_)
        if (alive(id)) destroyEntity(id.index);
    pendingKills_.clear();
    for (const Pending& p : pendingSpawns_) {
        if (p.kind == EntityKind::Hero) continue;  // exactly one hero
        const std::uint32_t i = createEntity(p.kind, p.monsterKind, p.position);
        parent_[i] = p.parent;
        touch(i);
    }
    pendingSpawns_.clear();
}

// --- Tick ----------------------------------------------------------------------------------------------

std::uint64_t World::tick(TickInput input) {
    if (outcome_ != Outcome::Running) return lastHash_;
    applyInput(input);
    sense();
    think();
    act();
    physics();
    rules();
    return hash();
}

void World::applyInput(TickInput input) {
    const GameParams& P = level_.params;
    b2Body* body = body_[heroIndex_];
    const MoveVector m = moveVector(input.move);
    if (input.move >= 1 && input.move <= 8) facing_[heroIndex_] = {m.x, m.y};
    touch(heroIndex_);
    // Top-down friction by velocity control: the velocity follows the stick with bounded acceleration,
    // so the hero starts and stops crisply but collisions still push it.
    const b2Vec2 v = body->GetLinearVelocity();
    const b2Vec2 target(m.x * P.heroSpeed, m.y * P.heroSpeed);
    b2Vec2 dv = target - v;
    const float maxDv = P.heroAccel * kTickSeconds;
    const float len = dv.Length();
    if (len > maxDv) dv *= maxDv / len;
    body->SetLinearVelocity(v + dv);

    if (fireCooldown_ > 0) --fireCooldown_;
    if ((input.buttons & TickInput::kFire) && fireCooldown_ == 0) fireBolt();
    const bool use = (input.buttons & TickInput::kUse) != 0;
    if (use && !usePressed_) tryPush();
    usePressed_ = use;
}

void World::fireBolt() {
    const GameParams& P = level_.params;
    const Vec2 f = facing_[heroIndex_];
    const Vec2 hp = positionAt(heroIndex_);
    const float off = radius_[heroIndex_] + kBoltRadius + 0.02f;
    const Vec2 start{hp.x + f.x * off, hp.y + f.y * off};
    const std::uint32_t b = createEntity(EntityKind::Bolt, MonsterKind::Grunt, start);
    body_[b]->SetLinearVelocity(b2Vec2(f.x * P.boltSpeed, f.y * P.boltSpeed));
    facing_[b] = f;
    timer_[b] = std::max(1, static_cast<int>(std::lround(static_cast<double>(P.boltRange / P.boltSpeed) * kTickRate)));
    touch(b);
    fireCooldown_ = std::max(1, secondsToTicks(P.fireInterval));
    ++stats_.boltsFired;
}

void World::tryPush() {
    // Pengo: the hero shoves the ice block in the next tile in its (4-way) facing direction. A block
    // with room slides; a block wedged against something shatters.
    const Vec2 hp = positionAt(heroIndex_);
    const std::uint8_t dir = cardinal(facing_[heroIndex_]);
    const CellPos step = cardinalStep(dir);
    const CellPos hc = cellOf(hp);
    const CellPos bc{hc.x + step.x, hc.y + step.y};
    if (!grid_.inside(bc.x, bc.y)) return;
    const std::uint32_t b = cellOwner_[static_cast<std::size_t>(grid_.index(bc.x, bc.y))];
    if (b == EntityId::kNone || !aliveAt(b) || kind_[b] != EntityKind::Block || (flags_[b] & kFlagSliding)) return;
    const Vec2 bp = positionAt(b);
    const float along = std::fabs(step.x != 0 ? bp.x - hp.x : bp.y - hp.y);
    const float across = std::fabs(step.x != 0 ? bp.y - hp.y : bp.x - hp.x);
    if (along > kSquareHalf + radius_[heroIndex_] + 0.2f || across > 0.6f) return;
    const CellPos next{bc.x + step.x, bc.y + step.y};
    const bool terrainFree = grid_.inside(next.x, next.y) && grid_.tile(next.x, next.y) != Tile::Wall &&
                             grid_.tile(next.x, next.y) != Tile::Door;
    const std::uint32_t owner = terrainFree ? cellOwner_[static_cast<std::size_t>(grid_.index(next.x, next.y))] : EntityId::kNone;
    const bool ownerBlocks = owner != EntityId::kNone && aliveAt(owner) && kind_[owner] != EntityKind::Egg;
    ++stats_.blocksPushed;
    if (!terrainFree || ownerBlocks) {
        destroyEntity(b);
        return;
    }
    // Leave the cell: while sliding the block is a moving obstacle, not part of the grid.
    grid_.vacate(bc.x, bc.y);
    cellOwner_[static_cast<std::size_t>(grid_.index(bc.x, bc.y))] = EntityId::kNone;
    flags_[b] |= kFlagSliding;
    startSliding(b);  // before SetLinearVelocity, which a static body ignores; touches b for what follows
    slideDir_[b] = dir;
    timer_[b] = 0;
    facing_[b] = {static_cast<float>(step.x), static_cast<float>(step.y)};
    body_[b]->SetLinearVelocity(b2Vec2(static_cast<float>(step.x) * level_.params.blockSpeed,
                                       static_cast<float>(step.y) * level_.params.blockSpeed));
}

void World::sense() { controller_->sense(*this); }
void World::think() { controller_->think(*this); }
void World::act() { controller_->act(*this); }

void World::physics() {
    flushPending();
    listener_->events.clear();
    physics_->Step(kTickSeconds, kVelocityIterations, kPositionIterations);
    if (forcesApplied_) {
        physics_->ClearForces();
        forcesApplied_ = false;
    }
}

void World::rules() {
    const GameParams& P = level_.params;
    // Last tick's hurt flash ends. No touch needed: an entity whose hurt flag is set never has a
    // cached hash (computeStateHash does not cache it), so this pass stays a plain vectorised clear.
    for (std::uint32_t& f : flags_) f &= ~kFlagHurt;
    processContacts();
    heroTouches();
    updateBlocks();

    // One pass over all slots for timers: bolts fizzle, generators spawn, eggs hatch, monsters rearm.
    // New entities are queued and created after the pass, so the pass never sees its own spawns.
    const std::uint32_t n = entityCapacity();
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!alive_[i]) continue;
        switch (kind_[i]) {  // every case writes a timer or cooldown: touch(i) in each
            case EntityKind::Bolt:
                touch(i);
                if (--timer_[i] <= 0) destroyEntity(i);
                break;
            case EntityKind::Monster:
                if (cooldown_[i] > 0) --cooldown_[i];
                touch(i);
                break;
            case EntityKind::Egg:
                touch(i);
                if (--timer_[i] <= 0) {
                    const Vec2 p = positionAt(i);
                    destroyEntity(i);
                    pendingSpawns_.push_back({EntityKind::Monster, MonsterKind::SnoBee, p, {}});
                    ++stats_.monstersSpawned;
                }
                break;
            case EntityKind::Generator:
                touch(i);
                if (--timer_[i] <= 0) {
                    timer_[i] = spawnInterval_[i];
                    spawnFromGenerator(i);
                }
                break;
            default: break;
        }
    }

    // The hero: potion time, the slow drain, and how the run ends.
    if (poweredTicks_ > 0) --poweredTicks_;
    if (poweredTicks_ > 0)
        flags_[heroIndex_] |= kFlagPowered;
    else
        flags_[heroIndex_] &= ~kFlagPowered;
    if (P.healthDrain > 0.0f) {
        const int interval = std::max(1, static_cast<int>(std::lround(kTickRate / static_cast<double>(P.healthDrain))));
        if (++drainTicks_ >= interval) {
            drainTicks_ = 0;
            --health_[heroIndex_];
        }
    }
    const CellPos hc = cellOf(positionAt(heroIndex_));
    if (health_[heroIndex_] <= 0) {
        health_[heroIndex_] = 0;
        outcome_ = Outcome::Died;
    } else if (grid_.tile(hc.x, hc.y) == Tile::Exit) {
        outcome_ = Outcome::Completed;
    }
    touch(heroIndex_);  // flags, health (and in heroTouches: health, hurt) of the hero
    flushPending();
    ++tick_;
    if (outcome_ == Outcome::Running && P.timeLimit > 0.0f && static_cast<int>(tick_) >= secondsToTicks(P.timeLimit))
        outcome_ = Outcome::TimeUp;
}

void World::spawnFromGenerator(std::uint32_t g) {
    const GameParams& P = level_.params;
    const EntityId gid = idAt(g);
    int children = 0;
    for (const EntityId m : monsters_)
        if (parent_[m.index] == gid) ++children;
    for (const Pending& p : pendingSpawns_)
        if (p.parent == gid) ++children;
    if (children >= spawnCap_[g]) return;
    const CellPos c = cell_[g];
    const std::uint32_t start = rng_.below(8);
    for (std::uint32_t k = 0; k < 8; ++k) {
        const int d = static_cast<int>((start + k) % 8);
        const CellPos s{c.x + kNeighbourDx[d], c.y + kNeighbourDy[d]};
        if (!grid_.walkable(s.x, s.y) || !cellFreeForSpawn(s, P.monsterRadius)) continue;
        pendingSpawns_.push_back({EntityKind::Monster, monsterKind_[g], cellCenter(s), gid});
        ++stats_.monstersSpawned;
        return;
    }
}

bool World::cellFreeForSpawn(CellPos c, float radius) const {
    const Vec2 p = cellCenter(c);
    static thread_local std::vector<Neighbor> near;
    queryRadius(p, radius * 2.0f + 0.05f, kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Block), near);
    if (!near.empty()) return false;
    for (const Pending& q : pendingSpawns_)
        if (cellOf(q.position) == c) return false;
    return true;
}

void World::processContacts() {
    // Only bolts use the buffered begin-contact events (they die on the first thing they touch);
    // sorted by the pair of ids so the order never depends on Box2D's internal pair order.
    auto& ev = listener_->events;
    std::sort(ev.begin(), ev.end(), [](const ContactListener::Event& x, const ContactListener::Event& y) {
        return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    const GameParams& P = level_.params;
    for (const ContactListener::Event& e : ev) {
        EntityId bolt, other;
        if (e.a.valid() && alive(e.a) && kind_[e.a.index] == EntityKind::Bolt) {
            bolt = e.a;
            other = e.b;
        } else if (e.b.valid() && alive(e.b) && kind_[e.b.index] == EntityKind::Bolt) {
            bolt = e.b;
            other = e.a;
        } else {
            continue;
        }
        if (other.valid() && !alive(other)) continue;  // hit something already gone this tick
        destroyEntity(bolt.index);
        if (!other.valid()) continue;  // a wall
        const std::uint32_t o = other.index;
        switch (kind_[o]) {
            case EntityKind::Monster: damageMonster(o, P.boltDamage, false); break;
            case EntityKind::Generator:
                health_[o] -= P.boltDamage;
                flags_[o] |= kFlagHurt;
                touch(o);
                if (health_[o] <= 0) {
                    destroyEntity(o);
                    score_ += P.generatorScore;
                    ++stats_.generatorsDestroyed;
                }
                break;
            case EntityKind::Egg:
                destroyEntity(o);
                score_ += P.killScore;
                break;
            default: break;  // blocks and doors just stop bolts
        }
    }
    ev.clear();
}

void World::heroTouches() {
    // Everything touching the hero after the step, sorted by id: melee, pickups (sensors), doors.
    static thread_local std::vector<EntityId> touching;
    touching.clear();
    for (b2ContactEdge* edge = body_[heroIndex_]->GetContactList(); edge; edge = edge->next) {
        if (!edge->contact->IsTouching()) continue;
        const auto p = edge->other->GetUserData().pointer;
        if (p == 0) continue;
        const std::uint32_t o = static_cast<std::uint32_t>(p - 1);
        if (aliveAt(o)) touching.push_back(idAt(o));
    }
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
    const GameParams& P = level_.params;
    std::int32_t& hp = health_[heroIndex_];
    for (const EntityId id : touching) {
        if (!alive(id)) continue;
        const std::uint32_t o = id.index;
        switch (kind_[o]) {
            case EntityKind::Monster:
                if (poweredTicks_ > 0) {
                    damageMonster(o, health_[o], false);  // a powered hero tramples monsters
                } else if (monsterKind_[o] == MonsterKind::Ghost) {
                    hp -= P.ghostDamage;  // ghosts spend themselves in one hit
                    stats_.damageTaken += P.ghostDamage;
                    flags_[heroIndex_] |= kFlagHurt;
                    destroyEntity(o);
                } else if (cooldown_[o] == 0) {
                    hp -= P.monsterDamage;
                    stats_.damageTaken += P.monsterDamage;
                    flags_[heroIndex_] |= kFlagHurt;
                    cooldown_[o] = std::max(1, secondsToTicks(P.monsterHitInterval));
                    touch(o);
                }
                break;
            case EntityKind::Treasure:
                score_ += P.treasureScore;
                ++stats_.treasureCollected;
                destroyEntity(o);
                break;
            case EntityKind::Food:
                hp = std::min(P.heroMaxHealth, hp + P.foodHealth);
                ++stats_.foodEaten;
                destroyEntity(o);
                break;
            case EntityKind::Key:
                ++keys_;
                ++stats_.keysCollected;
                destroyEntity(o);
                break;
            case EntityKind::Potion:
                poweredTicks_ = std::max(poweredTicks_, secondsToTicks(P.potionTime));
                ++stats_.potionsTaken;
                destroyEntity(o);
                break;
            case EntityKind::Door:
                if (keys_ > 0) {
                    --keys_;
                    openDoor(o);
                }
                break;
            default: break;
        }
    }
}

void World::openDoor(std::uint32_t door) {
    // A key opens the whole connected door (4-neighbour run of door tiles), as in Gauntlet.
    std::vector<CellPos> todo{cell_[door]};
    while (!todo.empty()) {
        const CellPos c = todo.back();
        todo.pop_back();
        if (grid_.tile(c.x, c.y) != Tile::Door) continue;
        const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(c.x, c.y))];
        grid_.setTile(c.x, c.y, Tile::Floor);
        if (owner != EntityId::kNone && aliveAt(owner) && kind_[owner] == EntityKind::Door) destroyEntity(owner);
        ++stats_.doorsOpened;
        for (int k = 0; k < 4; ++k) todo.push_back({c.x + kNeighbourDx[k], c.y + kNeighbourDy[k]});
    }
}

void World::damageMonster(std::uint32_t i, std::int32_t damage, bool crushed) {
    const GameParams& P = level_.params;
    health_[i] -= std::max(1, damage);
    flags_[i] |= kFlagHurt;
    touch(i);
    if (health_[i] > 0) return;
    const Vec2 p = positionAt(i);
    const bool carrying = (flags_[i] & kFlagCarrying) != 0;
    destroyEntity(i);
    score_ += crushed ? P.killScore * 5 : P.killScore;
    ++stats_.monstersKilled;
    if (crushed) ++stats_.monstersCrushed;
    if (carrying) pendingSpawns_.push_back({EntityKind::Treasure, MonsterKind::Grunt, p, {}});  // a thief drops its loot
}

void World::updateBlocks() {
    const GameParams& P = level_.params;
    // Only the sliding blocks, in slot order (as a scan of every slot would visit them); a copy, since
    // a block that stops or breaks leaves sliding_ during the loop.
    slidingScan_.assign(sliding_.begin(), sliding_.end());
    std::sort(slidingScan_.begin(), slidingScan_.end());
    for (const std::uint32_t b : slidingScan_) {
        if (!alive_[b] || kind_[b] != EntityKind::Block || !(flags_[b] & kFlagSliding)) continue;
        const CellPos step = cardinalStep(slideDir_[b]);
        // Crush monsters it runs into; a hero in front stops it (a block never squeezes the hero into a
        // wall). Only what lies ahead counts: the hero who just pushed it is still touching its back.
        bool hitHero = false;
        static thread_local std::vector<EntityId> victims;
        victims.clear();
        const Vec2 bp = positionAt(b);
        for (b2ContactEdge* edge = body_[b]->GetContactList(); edge; edge = edge->next) {
            if (!edge->contact->IsTouching()) continue;
            const auto p = edge->other->GetUserData().pointer;
            if (p == 0) continue;
            const std::uint32_t o = static_cast<std::uint32_t>(p - 1);
            if (!aliveAt(o)) continue;
            const Vec2 op = positionAt(o);
            const float ahead = (op.x - bp.x) * static_cast<float>(step.x) + (op.y - bp.y) * static_cast<float>(step.y);
            if (ahead <= 0.25f) continue;
            if (kind_[o] == EntityKind::Monster) victims.push_back(idAt(o));
            if (kind_[o] == EntityKind::Hero) hitHero = true;
        }
        std::sort(victims.begin(), victims.end());
        for (const EntityId v : victims)
            if (alive(v)) damageMonster(v.index, health_[v.index], true);
        CellPos c = cell_[b];
        auto stopAt = [&](CellPos at) {
            body_[b]->SetTransform(toB2(cellCenter(at)), 0.0f);
            body_[b]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
            flags_[b] &= ~kFlagSliding;
            slideDir_[b] = 0;
            cell_[b] = at;
            grid_.occupy(at.x, at.y);
            cellOwner_[static_cast<std::size_t>(grid_.index(at.x, at.y))] = b;
            stopSliding(b);  // static again: re-enters the resting index at its final position
        };
        if (hitHero) {
            stopAt(c);
            continue;
        }
        const Vec2 cc = cellCenter(c);
        const float progress = (bp.x - cc.x) * static_cast<float>(step.x) + (bp.y - cc.y) * static_cast<float>(step.y);
        if (progress < 1.0f) continue;
        c = {c.x + step.x, c.y + step.y};
        cell_[b] = c;
        touch(b);
        // Eggs in the way are crushed as the block passes over them.
        if (grid_.inside(c.x, c.y)) {
            const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(c.x, c.y))];
            if (owner != EntityId::kNone && aliveAt(owner) && kind_[owner] == EntityKind::Egg) {
                destroyEntity(owner);
                score_ += P.killScore * 5;
            }
        }
        const CellPos next{c.x + step.x, c.y + step.y};
        bool blocked = !grid_.inside(next.x, next.y) || grid_.tile(next.x, next.y) == Tile::Wall ||
                       grid_.tile(next.x, next.y) == Tile::Door;
        if (!blocked) {
            const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(next.x, next.y))];
            blocked = owner != EntityId::kNone && aliveAt(owner) && kind_[owner] != EntityKind::Egg;
        }
        if (blocked) stopAt(c);
    }
}

std::uint64_t World::hash() {
    lastHash_ = stateHash();
    return lastHash_;
}

// --- Read access ---------------------------------------------------------------------------------------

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

bool byDistanceThenId(const Neighbor& a, const Neighbor& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.id < b.id;
}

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
    touch(id.index);
}

void World::setFlags(EntityId id, std::uint32_t set, std::uint32_t clear) {
    if (!alive(id)) return;
    flags_[id.index] = (flags_[id.index] & ~clear) | set;
    touch(id.index);
}

void World::requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position) {
    pendingSpawns_.push_back({kind, monsterKind, position, {}});
}

void World::requestKill(EntityId id) {
    if (alive(id) && id.index != heroIndex_) pendingKills_.push_back(id);
}

// --- Hashing -------------------------------------------------------------------------------------------

std::uint64_t World::entityHash(std::uint32_t i) const {
    Hasher h;
    h.u32(i);
    h.u32(generation_[i]);
    h.u32(static_cast<std::uint32_t>(kind_[i]) | static_cast<std::uint32_t>(monsterKind_[i]) << 8);
    const b2Vec2 p = body_[i]->GetPosition();
    const b2Vec2 v = body_[i]->GetLinearVelocity();
    h.f32(p.x);
    h.f32(p.y);
    h.f32(v.x);
    h.f32(v.y);
    h.f32(body_[i]->GetAngle());
    h.f32(body_[i]->GetAngularVelocity());
    h.f32(facing_[i].x);
    h.f32(facing_[i].y);
    h.i32(health_[i]);
    h.u32(flags_[i]);
    h.i32(timer_[i]);
    h.i32(cooldown_[i]);
    h.u32(parent_[i].index);
    h.u32(parent_[i].generation);
    h.u32(slideDir_[i]);
    h.i32(cell_[i].x);
    h.i32(cell_[i].y);
    return h.value();
}

std::uint64_t World::stateHash() const { return computeStateHash(true); }
std::uint64_t World::stateHashUncached() const { return computeStateHash(false); }

std::uint64_t World::computeStateHash(bool useCache) const {
    Hasher h;
    h.u32(tick_);
    h.u32(static_cast<std::uint32_t>(outcome_));
    h.u64(rng_.state());
    h.u64(rng_.increment());
    h.i32(score_);
    h.i32(keys_);
    h.i32(poweredTicks_);
    h.i32(fireCooldown_);
    h.i32(drainTicks_);
    h.u32(usePressed_ ? 1u : 0u);
    h.i32(stats_.doorsOpened);
    h.u32(static_cast<std::uint32_t>(entityCapacity()));
    for (std::uint32_t i = 0; i < entityCapacity(); ++i) {
        if (!alive_[i]) continue;
        if (useCache && hashValid_[i]) {
            h.u64(hashCache_[i]);
            continue;
        }
        const std::uint64_t e = entityHash(i);
        // A static body's Box2D state only changes through SetTransform/SetType, which World calls
        // only when the block leaves or re-enters resting_ (and touches it), so its hash holds until
        // one of World's own fields for it is written (touch). Moving bodies change every step. A
        // hurt entity is not cached either: rules() clears that flag on every slot without touching.
        if (useCache && resting_.contains(i) && !(flags_[i] & kFlagHurt)) {
            hashCache_[i] = e;
            hashValid_[i] = 1;
        }
        h.u64(e);
    }
    controller_->hashInto(h);
    return h.value();
}

std::vector<EntityState> World::entityStates() const {
    std::vector<EntityState> out;
    for (std::uint32_t i = 0; i < entityCapacity(); ++i)
        if (alive_[i]) out.push_back({entity(i), entityHash(i)});
    return out;
}

}  // namespace deixis::game
