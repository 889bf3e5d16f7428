// The deterministic game world: Box2D bodies, entities (SoA, {index, generation} handles), rules and the tick.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "world/grid.hpp"
#include "core/hash.hpp"
#include "level/level.hpp"
#include "core/rng.hpp"
#include "world/static_index.hpp"
#include "core/tick_input.hpp"

class b2World;
class b2Body;

namespace deixis::game {

inline constexpr int kTickRate = 60;                     // ticks per second, fixed
inline constexpr float kTickSeconds = 1.0f / kTickRate;  // one tick of game time
inline constexpr int kVelocityIterations = 8;            // Box2D solver iterations, fixed for determinism
inline constexpr int kPositionIterations = 3;

struct Vec2 {
    float x = 0, y = 0;
    friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// A handle to an entity: the slot index plus the slot's generation when the handle was made, so a
/// handle to a dead entity never aliases the one that reuses its slot.
struct EntityId {
    static constexpr std::uint32_t kNone = 0xffffffffu;
    std::uint32_t index = kNone;
    std::uint32_t generation = 0;
    bool valid() const { return index != kNone; }
    friend bool operator==(const EntityId&, const EntityId&) = default;
    friend bool operator<(const EntityId& a, const EntityId& b) {
        return a.index != b.index ? a.index < b.index : a.generation < b.generation;
    }
};

/// What an entity is. Order is stable (hashed, and used as bit positions of KindMask).
enum class EntityKind : std::uint8_t { Hero, Monster, Generator, Bolt, Key, Treasure, Food, Potion, Block, Egg, Door };
inline constexpr int kEntityKindCount = 11;
const char* entityKindName(EntityKind kind);

/// A set of entity kinds for queries.
using KindMask = std::uint32_t;
constexpr KindMask kindBit(EntityKind k) { return KindMask{1} << static_cast<unsigned>(k); }
inline constexpr KindMask kAllKinds = (KindMask{1} << kEntityKindCount) - 1;
inline constexpr KindMask kPickupKinds =
    kindBit(EntityKind::Key) | kindBit(EntityKind::Treasure) | kindBit(EntityKind::Food) | kindBit(EntityKind::Potion);

/// Per-entity state flags (EntityView::flags). Plain constants, so `cond ? kFlagX : 0` is well-typed.
inline constexpr std::uint32_t kFlagSliding = 1u << 0;   // an ice block in motion (it crushes what it hits)
inline constexpr std::uint32_t kFlagPowered = 1u << 1;   // the hero while a potion lasts
inline constexpr std::uint32_t kFlagCarrying = 1u << 2;  // a monster holding loot (thieves; dropped on death)
inline constexpr std::uint32_t kFlagAfraid = 1u << 3;    // a monster currently fleeing (set by the controller)
inline constexpr std::uint32_t kFlagHurt = 1u << 4;      // took damage this tick (display flash)

/// How the run stands. Anything but Running is final.
enum class Outcome : std::uint8_t { Running, Completed, Died, TimeUp };
const char* outcomeName(Outcome outcome);  // "running", "completed", "died", "time_up"

/// A read-only snapshot of one entity (render, replay diagnostics, stats, queries).
struct EntityView {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    MonsterKind monsterKind = MonsterKind::Grunt;  // for Monster, Generator (its spawn kind), Egg (SnoBee)
    Vec2 position;                                 // metres, world frame
    Vec2 velocity;                                 // m/s
    float angle = 0;                               // radians (bodies do not rotate; kept for the hash)
    float radius = 0;  // circle radius, or half the side of a square (Block, Door, Generator)
    bool square = false;                           // drawn/collides as a square of side 2 * radius
    Vec2 facing{1, 0};                             // unit vector; hero: last move direction
    std::int32_t health = 0;                       // hit points (hero, monsters, generators)
    std::uint32_t flags = 0;                       // EntityFlag bits
    std::int32_t timer = 0;  // ticks: egg until hatching, bolt until fizzling, generator until next spawn
};

/// The hero's status (HUD, stats, autopilot).
struct HeroView {
    EntityId id;
    bool alive = false;
    Vec2 position, velocity;
    Vec2 facing{1, 0};
    std::int32_t health = 0;
    std::int32_t score = 0;
    std::int32_t keys = 0;
    std::int32_t poweredTicks = 0;  // ticks of potion left; > 0 means powered
    std::int32_t fireCooldown = 0;  // ticks until the hero may fire again
};

/// One result of World::queryRadius.
struct Neighbor {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    float distance = 0;  // centre to centre, metres
};

/// One entity's contribution to the state hash, so replay verify can say which entities differ.
struct EntityState {
    EntityView view;
    std::uint64_t hash = 0;
};

/// Targets of the shared grid distance fields (World::field). One BFS per target per tick, lazily.
enum class FieldTarget : std::uint8_t { Hero, Treasure, Food, Key, Potion, Exit };
inline constexpr int kFieldTargetCount = 6;

/// Game totals since the start of the run (stats JSON, tests).
struct WorldStats {
    std::int32_t monstersKilled = 0;    // shot, crushed or rammed while powered
    std::int32_t monstersCrushed = 0;   // of which by sliding ice
    std::int32_t monstersSpawned = 0;   // by generators and hatching eggs (not the map's own)
    std::int32_t generatorsDestroyed = 0;
    std::int32_t treasureCollected = 0;
    std::int32_t foodEaten = 0;
    std::int32_t potionsTaken = 0;
    std::int32_t keysCollected = 0;
    std::int32_t doorsOpened = 0;
    std::int32_t boltsFired = 0;
    std::int32_t blocksPushed = 0;
    std::int32_t damageTaken = 0;       // by the hero from monsters (not the slow drain)
};

class World;

/// Who moves the monsters. The world calls sense/think/act once per tick in that order, between
/// applyInput and physics. act() may steer monsters (setVelocity/applyForce/setFacing), set flags,
/// and request spawns/kills (applied between steps). The simple default is SimpleMonsters
/// (monsters.hpp); the role-passing NPC system replaces it.
class MonsterController {
public:
    virtual ~MonsterController() = default;
    /// Perception: read the world (queries, distance fields), fill your own memory.
    virtual void sense(const World& world) = 0;
    /// Decision: no world writes.
    virtual void think(const World& world) = 0;
    /// Output: forces/velocities on monster bodies.
    virtual void act(World& world) = 0;
    /// Mixes the controller's persistent state (e.g. NPC working memory) into the state hash.
    virtual void hashInto(Hasher& hasher) const { (void)hasher; }
};

/// The simulation. Non-copyable and non-movable (Box2D keeps pointers into it). Built fresh per run
/// from a Level; bodies are created in file order; identical level + inputs give identical hashes.
class World {
public:
    /// Builds the world for `level` with the SimpleMonsters controller.
    explicit World(const Level& level);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // --- The tick -----------------------------------------------------------------------------------
    /// One 60 Hz tick: applyInput, sense, think, act, physics, rules, hash. Returns the state hash.
    /// Once outcome() is not Running, tick() only advances nothing and returns the same hash.
    std::uint64_t tick(TickInput input);
    /// The phases, public so the frame benchmark can time them and the NPC system can hook in.
    void applyInput(TickInput input);  // hero velocity, facing, firing, pushing
    void sense();                      // monster controller perception
    void think();                      // monster controller decisions
    void act();                        // monster controller output -> forces
    void physics();                    // pending spawns/kills, then b2World::Step(1/60, 8, 3)
    void rules();                      // buffered contacts in id order, damage, pickups, doors, ...; tickCount+1
    std::uint64_t hash();              // computes, stores and returns stateHash()

    /// Replaces the monster controller (the NPC system installs its own). Never null.
    void setMonsterController(std::unique_ptr<MonsterController> controller);
    MonsterController& monsterController() { return *controller_; }
    const MonsterController& monsterController() const { return *controller_; }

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
    const WorldStats& stats() const { return stats_; }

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

    // --- Control (monster controllers; between steps only) -------------------------------------------
    /// The world's one RNG: use it only in a fixed order (controllers: in act/think, monsters by slot order).
    Rng& rng() { return rng_; }
    const Rng& rng() const { return rng_; }
    void setVelocity(EntityId id, Vec2 velocity);
    void applyForce(EntityId id, Vec2 force);  // newtons at the centre, for this step
    void setFacing(EntityId id, Vec2 facing);
    void setFlags(EntityId id, std::uint32_t set, std::uint32_t clear);
    /// Requests a new entity at a position (applied before the next step, in request order). For
    /// Monster/Generator/Egg, `monsterKind` selects the kind.
    void requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position);
    /// Requests an entity's removal (applied between steps; idempotent).
    void requestKill(EntityId id);
    /// Credits the hero's score (e.g. a thief's loot recovered).
    void addScore(std::int32_t points) { score_ += points; }

    // --- Hashing -----------------------------------------------------------------------------------------
    /// 64-bit hash of everything that matters: tick, outcome, RNG, hero status, every live entity
    /// (id, generation, kind, position, velocity, angle bit patterns, health, flags, timers), grid
    /// doors, and the monster controller's state.
    /// Entities at rest reuse their hash from the last call until a field of theirs is written (the
    /// cache is filled here: call it from one thread at a time, as the tick does).
    std::uint64_t stateHash() const;
    /// stateHash with every entity rehashed from scratch (tests: the cache must never differ).
    std::uint64_t stateHashUncached() const;
    /// The per-entity parts of stateHash, in slot order.
    std::vector<EntityState> entityStates() const;
    /// The hash stored by the last hash() phase (0 before the first tick).
    std::uint64_t lastHash() const { return lastHash_; }

private:
    struct ContactListener;
    struct Pending {
        EntityKind kind;
        MonsterKind monsterKind;
        Vec2 position;
        EntityId parent;  // the generator, for its cap
    };

    std::uint32_t allocate(EntityKind kind, MonsterKind monsterKind);
    std::uint32_t createEntity(EntityKind kind, MonsterKind monsterKind, Vec2 position);
    void destroyEntity(std::uint32_t index);
    void flushPending();
    void buildWalls();
    std::uint64_t entityHash(std::uint32_t index) const;
    std::uint64_t computeStateHash(bool useCache) const;
    /// Appends (unsorted) the live entities of `kinds` within `radius` found by b2World::QueryAABB,
    /// skipping fixtures whose collision category is not in `categories`.
    void collectBox2D(Vec2 center, float radius, KindMask kinds, std::uint16_t categories, std::vector<Neighbor>& out) const;
    /// Drops entity `index`'s cached hash. Called by every path that writes a field entityHash reads
    /// (flags, health, timer, cooldown, facing, parent, slideDir, cell, body type or transform), so a
    /// cached hash is never stale. The one exception is documented at the hurt-flag clear in rules().
    void touch(std::uint32_t index) { hashValid_[index] = 0; }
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
    void damageMonster(std::uint32_t index, std::int32_t damage, bool crushed);
    bool cellFreeForSpawn(CellPos c, float radius) const;
    void spawnFromGenerator(std::uint32_t generator);

    Level level_;
    Grid grid_;
    Rng rng_;
    std::unique_ptr<b2World> physics_;
    std::unique_ptr<ContactListener> listener_;
    std::unique_ptr<MonsterController> controller_;
    b2Body* wallBody_ = nullptr;

    // Entity slots, structure-of-arrays: the rules loop touches kind/alive/flags/timers of all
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
    std::vector<EntityId> pendingKills_;

    std::uint32_t heroIndex_ = EntityId::kNone;
    std::int32_t score_ = 0;
    std::int32_t keys_ = 0;
    std::int32_t poweredTicks_ = 0;
    std::int32_t fireCooldown_ = 0;
    std::int32_t drainTicks_ = 0;
    std::uint32_t tick_ = 0;
    Outcome outcome_ = Outcome::Running;
    std::uint64_t lastHash_ = 0;
    bool usePressed_ = false;  // push happens on the press, not every held tick
    WorldStats stats_;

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
