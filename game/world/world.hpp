// The deterministic game world: Box2D bodies, entities (SoA, {index, generation} handles) and the game mechanics.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "world/grid.hpp"
#include "core/hash.hpp"
#include "core/rng.hpp"
#include "core/tick_input.hpp"
#include "level/level.hpp"
#include "world/entity.hpp"
#include "world/events.hpp"
#include "world/static_index.hpp"

class b2World;
class b2Body;

namespace deixis::game {

/// Targets of the shared grid distance fields (World::field). One BFS per target per tick, lazily.
enum class FieldTarget : std::uint8_t { Hero, Treasure, Food, Key, Potion, Exit };
inline constexpr int kFieldTargetCount = 6;

/// The world of one run: Box2D bodies, entities and the game mechanics. Non-copyable and non-movable
/// (Box2D keeps pointers into it). Built fresh per run from a Level; bodies are created in file order;
/// identical level + inputs give identical hashes. Who moves the monsters is not the world's business:
/// the Simulation (sim/simulation.hpp) runs the NPC system between applyInput and physics, and the NPC
/// system steers through the control functions below. The world reports what happened in each tick
/// as events().
class World {
public:
    explicit World(const Level& level);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // --- The world's phases of a tick (Simulation::tick runs them in order, NPC phases in between) ----
    void beginTick();                  // forgets the last tick's events
    void applyInput(TickInput input);  // hero velocity, facing, firing, pushing
    void physics();                    // pending spawns/kills, then b2World::Step(1/60, 8, 3)
    void mechanics();                  // game mechanics: contacts in id order, damage, pickups, doors,
                                       // sliding ice, timers, how the run ends; then tickCount + 1
    /// Everything that happened since beginTick (at tick 0: the level's own spawns), in order.
    const std::vector<WorldEvent>& events() const { return events_; }

    // --- Read-only state (render, replay, stats) -------------------------------------------------------
    const Level& level() const { return level_; }
    const GameParams& params() const { return level_.params; }
    int width() const { return grid_.width(); }
    int height() const { return grid_.height(); }
    /// Current terrain (opened doors read as Floor).
    Tile tile(int x, int y) const { return grid_.tile(x, y); }
    const Grid& grid() const { return grid_; }
    /// Ticks completed so far (0 before the first tick).
    std::uint32_t tickCount() const { return tick_; }
    Outcome outcome() const { return outcome_; }
    HeroView hero() const;

    /// Number of entity slots (live or dead); iterate 0..entityCapacity() and skip !aliveAt(i).
    std::uint32_t entityCapacity() const { return static_cast<std::uint32_t>(kind_.size()); }
    bool aliveAt(std::uint32_t index) const { return index < alive_.size() && alive_[index]; }
    bool alive(EntityId id) const { return aliveAt(id.index) && generation_[id.index] == id.generation; }
    /// Snapshot of the entity in slot `index` (must be aliveAt).
    EntityView entity(std::uint32_t index) const;
    EntityView entity(EntityId id) const { return entity(id.index); }
    EntityId idAt(std::uint32_t index) const { return {index, generation_[index]}; }
    EntityKind kindAt(std::uint32_t index) const { return kind_[index]; }
    MonsterKind monsterKindAt(std::uint32_t index) const { return monsterKind_[index]; }
    Vec2 positionAt(std::uint32_t index) const;
    Vec2 velocityAt(std::uint32_t index) const;
    std::uint32_t flagsAt(std::uint32_t index) const { return flags_[index]; }
    std::int32_t healthAt(std::uint32_t index) const { return health_[index]; }
    float radiusAt(std::uint32_t index) const { return radius_[index]; }
    /// Live entities in slot order.
    std::vector<EntityId> entities() const;
    /// Live monsters in slot order (kept up to date between steps; cheap).
    const std::vector<EntityId>& monsters() const { return monsters_; }
    /// Live monsters per MonsterKind.
    std::array<int, kMonsterKindCount> monsterCounts() const;
    /// Max speed of a monster kind in m/s (monster_speed scaled per kind).
    float monsterSpeed(MonsterKind kind) const;

    // --- Queries (NPC perception, autopilot) -----------------------------------------------------------
    /// Live entities of the given kinds whose centre lies within `radius` of `center`, sorted by
    /// distance then id. `out` is cleared first (pass a reused vector: no allocation in steady state).
    /// Resting kinds come from a chunked index of static bodies, moving ones (hero, monsters, bolts)
    /// from Box2D, sliding blocks from a short list: the cost follows what is near, not the world size.
    void queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// The same query answered by Box2D alone (b2World::QueryAABB over every body): the reference the
    /// tests hold queryRadius to. Same contract and output.
    void queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// True when the segment from -> to crosses no wall, closed door or ice block (Box2D ray cast).
    /// `ignore`: an entity slot whose own fixture does not block (the thing being looked at).
    bool lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore = EntityId::kNone) const;
    /// Whether a sliding ice block (other than `ignore`) lies near the segment a -> b: within its
    /// bounding box grown by a block's half diagonal. Cheap (sliding blocks are few); NPC sight asks
    /// Box2D's ray cast only then, since the tile grid knows resting blocks but not sliding ones.
    bool slidingBlockNear(Vec2 a, Vec2 b, std::uint32_t ignore = EntityId::kNone) const;
    /// The shared distance field to a target kind, reused by everyone until its sources (hero cell,
    /// item cells) or the grid change. Not thread-safe when it needs a rebuild: call it once from one
    /// thread before fanning out.
    const DistanceField& field(FieldTarget target) const;
    /// The cell containing a world position.
    static CellPos cellOf(Vec2 p) {
        return {static_cast<int>(p.x >= 0 ? p.x : p.x - 1.0f), static_cast<int>(p.y >= 0 ? p.y : p.y - 1.0f)};
    }
    static Vec2 cellCenter(CellPos c) { return {static_cast<float>(c.x) + 0.5f, static_cast<float>(c.y) + 0.5f}; }

    // --- Control (the NPC system during act; tools and tests between ticks) -----------------------------
    /// The world's one RNG: use it only in a fixed order (NPCs: in act, in NPC order).
    Rng& rng() { return rng_; }
    const Rng& rng() const { return rng_; }
    void setVelocity(EntityId id, Vec2 velocity);
    void applyForce(EntityId id, Vec2 force);  // newtons at the centre, for this step
    void setFacing(EntityId id, Vec2 facing);
    void setFlags(EntityId id, std::uint32_t set, std::uint32_t clear);
    /// A thief takes loot: the rule is the world's. Succeeds when `thief` is a live monster carrying
    /// nothing and `item` a live treasure or key that nobody took this tick; then the thief carries it
    /// (kFlagCarrying), the item is removed before the next step and a LootTaken event is reported. The
    /// world drops the loot where a carrying monster dies. (The NPC system decides when to try.)
    bool stealLoot(EntityId thief, EntityId item);
    /// A monster breaks an ice block it has been pushing: removed before the next step (a Died event
    /// with Cause::Broken). false when `block` is not a live block.
    bool breakBlock(EntityId by, EntityId block);
    /// Requests a new entity at a position (applied before the next step, in request order). For
    /// Monster/Generator/Egg, `monsterKind` selects the kind. For tools and tests.
    void requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position);
    /// Requests an entity's removal (applied between steps; idempotent). For tools and tests.
    void requestKill(EntityId id);

    // --- Hashing -----------------------------------------------------------------------------------------
    /// Feeds everything about the world that matters into `hasher`: tick, outcome, RNG, hero status,
    /// every live entity (id, generation, kind, position, velocity, angle bit patterns, health, flags,
    /// timers), doors. The Simulation adds the NPCs' minds after it (Simulation::stateHash).
    /// Entities at rest reuse their hash from the last call until a field of theirs is written (the
    /// cache is filled here: call it from one thread at a time, as the tick does).
    void hashInto(Hasher& hasher) const;
    /// hashInto with every entity rehashed from scratch (tests: the cache must never differ).
    void hashIntoUncached(Hasher& hasher) const;
    /// The per-entity parts of the hash, in slot order.
    std::vector<EntityState> entityStates() const;

private:
    struct ContactListener;
    struct Pending {
        EntityKind kind;
        MonsterKind monsterKind;
        Vec2 position;
        EntityId parent;  // the generator, for its cap
        Cause cause = Cause::None;
    };
    struct PendingKill {
        EntityId id;
        Cause cause = Cause::Removed;
        EntityId by;
    };
    /// Who did something, for an event (invalid when nobody).
    struct Actor {
        EntityId id;
        EntityKind kind = EntityKind::Hero;
        MonsterKind monster = MonsterKind::Grunt;
    };

    std::uint32_t allocate(EntityKind kind, MonsterKind monsterKind);
    std::uint32_t createEntity(EntityKind kind, MonsterKind monsterKind, Vec2 position, Cause cause);
    /// Removes an entity and reports its death (cause, who did it).
    void destroyEntity(std::uint32_t index, Cause cause, Actor by);
    Actor actorAt(std::uint32_t index) const;
    void report(EventKind kind, Cause cause, std::uint32_t subject, Actor by, std::int32_t amount = 0);
    /// The hero loses hit points (monsters, ghosts, the drain); remembers the cause for a death this tick.
    void hurtHero(std::int32_t damage, Cause cause, Actor by);
    void flushPending();
    void buildWalls();
    std::uint64_t entityHash(std::uint32_t index) const;
    void hashWorld(Hasher& hasher, bool useCache) const;
    /// Appends (unsorted) the live entities of `kinds` within `radius` found by b2World::QueryAABB,
    /// skipping fixtures whose collision category is not in `categories`.
    void collectBox2D(Vec2 center, float radius, KindMask kinds, std::uint16_t categories, std::vector<Neighbor>& out) const;
    /// Drops entity `index`'s cached hash. Called by every path that writes a field entityHash reads
    /// (flags, health, timer, cooldown, facing, parent, slideDir, cell, body type or transform), so a
    /// cached hash is never stale. The one exception is documented at the hurt-flag clear in mechanics().
    void invalidateHash(std::uint32_t index) { hashValid_[index] = 0; }
    /// Moves a block between the resting index (static body) and the sliding list (kinematic body).
    void startSliding(std::uint32_t block);
    void stopSliding(std::uint32_t block);
    /// Adds the entity to resting_ when its body is static, at the body's exact position.
    void indexIfStatic(std::uint32_t index);
    void fireBolt();
    void tryPush();
    void updateBlocks();
    void processContacts();
    void heroTouches();
    void openDoor(std::uint32_t doorIndex);
    void damageMonster(std::uint32_t index, std::int32_t damage, Cause cause, Actor by);
    void updateTimers();
    void updateHero();
    bool cellFreeForSpawn(CellPos c, float radius) const;
    void spawnFromGenerator(std::uint32_t generator);

    Level level_;
    Grid grid_;
    Rng rng_;
    std::unique_ptr<b2World> physics_;
    std::unique_ptr<ContactListener> listener_;
    b2Body* wallBody_ = nullptr;

    // Entity slots, structure-of-arrays: the mechanics loop touches kind/alive/flags/timers of all
    // entities every tick, while positions live in Box2D bodies.
    std::vector<EntityKind> kind_;
    std::vector<MonsterKind> monsterKind_;
    std::vector<std::uint32_t> generation_;
    std::vector<std::uint8_t> alive_;
    std::vector<b2Body*> body_;
    std::vector<float> radius_;
    std::vector<Vec2> facing_;
    std::vector<std::int32_t> health_;
    std::vector<std::uint32_t> flags_;
    std::vector<std::int32_t> timer_;
    std::vector<std::int32_t> cooldown_;     // monster: ticks until it may hit again
    std::vector<std::int32_t> spawnInterval_;  // generator: ticks between spawns (level-wide or its own)
    std::vector<std::int32_t> spawnCap_;       // generator: live children at most (level-wide or its own)
    std::vector<EntityId> parent_;           // monster: the generator that spawned it (invalid otherwise)
    std::vector<std::uint8_t> slideDir_;     // block: TickInput direction while sliding (1,3,5,7)
    std::vector<CellPos> cell_;              // block/generator/egg/door: the cell it occupies
    std::vector<std::uint32_t> cellOwner_;   // per grid cell: slot of the door/block/generator/egg there
    std::vector<std::uint32_t> freeSlots_;   // LIFO; deterministic reuse
    std::vector<EntityId> monsters_;         // sorted by id
    // Query acceleration: every live entity with a static body is in resting_ (at its body position);
    // every block with a kinematic body is in sliding_. Hero, monsters and bolts stay Box2D-only.
    StaticIndex resting_;
    std::vector<std::uint32_t> sliding_;
    std::vector<std::uint32_t> slidingScan_;  // updateBlocks' sorted copy of sliding_ (reused)
    bool forcesApplied_ = false;              // applyForce since the last step: clear forces after it
    // State-hash cache: hashCache_[i] is entityHash(i) while hashValid_[i]; only entities at rest
    // (in resting_) are ever marked valid, since Box2D changes the others every step.
    mutable std::vector<std::uint64_t> hashCache_;
    mutable std::vector<std::uint8_t> hashValid_;
    std::vector<Pending> pendingSpawns_;
    std::vector<PendingKill> pendingKills_;
    std::vector<WorldEvent> events_;

    std::uint32_t heroIndex_ = EntityId::kNone;
    std::int32_t score_ = 0;
    std::int32_t keys_ = 0;
    std::int32_t poweredTicks_ = 0;
    std::int32_t fireCooldown_ = 0;
    std::int32_t drainTicks_ = 0;
    std::uint32_t tick_ = 0;
    Outcome outcome_ = Outcome::Running;
    bool usePressed_ = false;    // push happens on the press, not every held tick
    std::int32_t doorsOpened_ = 0;  // door tiles opened so far (hashed)
    Cause heroHurtBy_ = Cause::None;  // the last thing that hurt the hero this tick (its death's cause)
    Actor heroHurtActor_;

    struct FieldCache {
        DistanceField field;
        std::vector<CellPos> sources;  // what it was built from
        std::uint64_t gridVersion = 0;
        bool built = false;
    };
    mutable std::array<FieldCache, kFieldTargetCount> fields_;
    mutable std::vector<CellPos> fieldSources_;
};

}  // namespace deixis::game
