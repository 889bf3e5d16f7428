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
    moving_ = StaticIndex(level.width, level.height);
    solidChunksX_ = std::max(1, (level.width + kSolidChunkSide - 1) / kSolidChunkSide);
    solidChunksY_ = std::max(1, (level.height + kSolidChunkSide - 1) / kSolidChunkSide);
    solidChunks_.resize(static_cast<std::size_t>(solidChunksX_) * static_cast<std::size_t>(solidChunksY_));
    buildWalls();

    const Vec2 heroPos = cellCenter({level.heroX, level.heroY});
    heroIndex_ = createEntity(EntityKind::Hero, MonsterKind::Grunt, heroPos, Cause::Level);
    heroStepStart_ = std::make_unique<b2Transform>(body_[heroIndex_]->GetTransform());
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
        positions_.push_back({});
        body_.push_back(nullptr);
        fixture_.push_back(nullptr);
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
        if (i % kHashGroupSlots == 0) {
            groupHash_.push_back(0);
            groupHashValid_.push_back(0);
        }
    }
    kind_[i] = kind;
    monsterKind_[i] = monsterKind;
    alive_[i] = 1;
    positions_[i] = {};
    body_[i] = nullptr;
    fixture_[i] = nullptr;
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

std::uint32_t World::createEntity(EntityKind kind, MonsterKind monsterKind, Vec2 position, Cause cause) {
    const std::uint32_t i = allocate(kind, monsterKind);
    const GameParams& P = level_.params;
    const BodySpec spec = bodySpec(kind, P);
    positions_[i] = position;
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
    attachPhysics(i);
    invalidateHash(i);  // health, timer and cell were written
    // The indexes hold positions as Box2D reports them (a body's position is exactly its definition's),
    // so queries compute bit-identical distances.
    const auto k8 = static_cast<std::uint8_t>(kind);
    if (body_[i]) {
        movers_.insert(std::lower_bound(movers_.begin(), movers_.end(), i), i);
        moving_.insert(i, generation_[i], k8, position.x, position.y);
    } else {
        resting_.insert(i, generation_[i], k8, position.x, position.y);
    }
    if (isTimed(kind)) timed_.insert(std::lower_bound(timed_.begin(), timed_.end(), i), i);
    if (kind == EntityKind::Monster) {
        // Sorted insert: a reused slot can have a lower index than monsters already listed.
        const EntityId id = idAt(i);
        monsters_.insert(std::lower_bound(monsters_.begin(), monsters_.end(), id), id);
    }
    report(EventKind::Spawned, cause, i, {});
    return i;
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
    moving_.remove(i);
    if (body_[i]) movers_.erase(std::lower_bound(movers_.begin(), movers_.end(), i));
    if (isTimed(k)) timed_.erase(std::lower_bound(timed_.begin(), timed_.end(), i));
    detachPhysics(i);
    alive_[i] = 0;
    invalidateHash(i);  // its slot group's word loses it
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


// --- Control -------------------------------------------------------------------------------------------

void World::setVelocity(EntityId id, Vec2 velocity) {
    if (alive(id) && body_[id.index] && body_[id.index]->GetType() == b2_dynamicBody) body_[id.index]->SetLinearVelocity(toB2(velocity));
}

void World::applyForce(EntityId id, Vec2 force) {
    if (alive(id) && body_[id.index] && body_[id.index]->GetType() == b2_dynamicBody) {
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
    if (set & kFlagHurt) hurt_.push_back(id.index);  // so that mechanics() clears it like its own
    invalidateHash(id.index);
}

void World::markHurt(std::uint32_t i) {
    flags_[i] |= kFlagHurt;
    hurt_.push_back(i);
    invalidateHash(i);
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
    e.position = positionAt(subject);
    events_.push_back(e);
}

void World::beginTick() { events_.clear(); }


}  // namespace deixis::game
