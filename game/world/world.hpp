// The deterministic game world: entities (SoA, {index, generation} handles), their Box2D bodies and the game mechanics.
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
class b2Fixture;
struct b2Transform;

namespace deixis::game {

/// Targets of the shared grid distance fields (World::field). One BFS per target per tick, lazily.
enum class FieldTarget : std::uint8_t { Hero, Treasure, Food, Key, Potion, Exit };
inline constexpr int kFieldTargetCount = 6;

/// The world of one run: entities, their Box2D bodies and the game mechanics. Non-copyable and
/// non-movable (Box2D keeps pointers into it). Built fresh per run from a Level; entities are created
/// in file order; identical level + inputs give identical hashes.
///
/// What costs per tick follows what moves, not the world's size. Only moving things have a Box2D body
/// of their own (hero, monsters, bolts, sliding ice): Box2D 2.4's step walks every body, static ones
/// included. Resting solids (ice at rest, doors, generators, eggs) are fixtures on one static body per
/// 8 m chunk, present only while something that moves is near that chunk (else they would still cost
/// every step's broadphase queries), and so are the wall boxes: nothing can touch them otherwise, and
/// line of sight tests the absent ones' shapes directly. Pickups are not in Box2D at all (only the hero touches them; its
/// overlaps come from the resting index). The state hash keeps the resting entities' part per group of
/// slots, so a tick rehashes what changed. Who moves the monsters is not the world's business:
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
    void physics();                    // pending spawns/kills, then b2World::Step(1/60, 8, 3), then
                                       // the moving entities' positions are read back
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
    Vec2 positionAt(std::uint32_t index) const { return positions_[index]; }
    /// Zero for entities without a body of their own (everything at rest).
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
    /// Live entities of the given kinds whose centre lies within `radius` of `center` (distance
    /// sqrt(dx * dx + dy * dy) in floats, dx = x - center.x), sorted by distance then id. `out` is
    /// cleared first (pass a reused vector: no allocation in steady state). A negative or NaN radius
    /// finds nothing. Resting kinds come from a chunked index, moving ones (hero, monsters, bolts) from
    /// another one updated after each step, sliding blocks from a short list: the cost follows what
    /// is near, not the world size.
    void queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// The same query answered without either index: b2World::QueryAABB for everything that has a
    /// Box2D fixture (its own body's position, as Box2D has it), and a scan of every slot for pickups
    /// (they have no fixture). The reference the tests hold queryRadius to; same contract and output.
    void queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// True when the segment from -> to crosses no wall, closed door or ice block (Box2D ray cast; the
    /// same shape test for resting blockers whose chunk has no fixtures at the moment).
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
    /// Layout (a pure function of the state): the header; then, per group of kHashGroupSlots slots in
    /// slot order, one word combining the entity hashes of that group's resting entities in slot
    /// order; then each moving entity's hash in slot order. A group's word and a resting entity's hash
    /// are reused until something of theirs is written, so a tick costs what changed plus one word per
    /// group (the caches are filled here: call it from one thread at a time, as the tick does).
    void hashInto(Hasher& hasher) const;
    /// hashInto with every entity rehashed from scratch (tests: the cache must never differ).
    void hashIntoUncached(Hasher& hasher) const;
    /// The per-entity parts of the hash, in slot order.
    std::vector<EntityState> entityStates() const;
    /// Slots per group of the hash's resting part (see hashInto).
    static constexpr std::uint32_t kHashGroupSlots = 256;
    /// Bodies in the Box2D world (tests: things at rest add one per active chunk at most).
    int box2dBodyCount() const;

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
    /// Gives entity `index` its Box2D presence at positions_[index], as its kind and state ask: a body
    /// of its own (moving things, sliding ice), membership of its solid chunk (resting solids: a
    /// fixture while the chunk is active), or none (pickups). detachPhysics removes whichever it has.
    void attachPhysics(std::uint32_t index);
    void detachPhysics(std::uint32_t index);
    /// The solid chunk containing `p` (positions off the map: the nearest edge chunk).
    std::uint32_t solidChunkAt(Vec2 p) const;
    /// The columns x0..x1 and rows y0..y1 of the solid chunks the box lo..hi overlaps (clamped likewise).
    struct ChunkRange {
        std::uint32_t x0, y0, x1, y1;
    };
    ChunkRange solidChunksIn(Vec2 lo, Vec2 hi) const;
    /// Gives a solid chunk its static body and its solids their fixtures, or takes them away.
    void activateChunk(std::uint32_t chunk);
    void deactivateChunk(std::uint32_t chunk);
    /// Before a step: activates every chunk a moving thing is near, deactivates those nothing came
    /// near for a while.
    void activateNearMovers();
    /// Reads the moving entities' positions back from Box2D after a step (positions_, moving_).
    void syncMovers();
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
    /// The combined word of one slot group's resting entities (hashInto's layout).
    std::uint64_t groupHash(std::uint32_t group, bool useCache) const;
    /// Drops entity `index`'s cached hash and its slot group's word. Called by every path that writes a
    /// field entityHash reads (flags, health, timer, cooldown, facing, parent, slideDir, cell, position,
    /// body) and by every change of whether it rests (birth, death, sliding), so no cache is ever stale.
    void invalidateHash(std::uint32_t index) {
        hashValid_[index] = 0;
        groupHashValid_[index / kHashGroupSlots] = 0;
    }
    /// Sets kFlagHurt (the display flash); mechanics() clears it at the start of the next tick.
    void markHurt(std::uint32_t index);
    /// Moves a block between the resting index (a fixture on its chunk body) and the sliding list (a
    /// kinematic body of its own).
    void startSliding(std::uint32_t block);
    void stopSliding(std::uint32_t block);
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
    // Resting solids and wall boxes by kSolidChunkSide-metre chunk. While something that moves is near a
    // chunk, it has a static body carrying its solids' fixtures and its wall boxes have theirs on
    // wallBody_; the other chunks cost Box2D nothing (no body, no proxy).
    struct SolidChunk {
        b2Body* body = nullptr;               // while active: at the chunk's corner
        std::vector<std::uint32_t> solids;    // resting solids whose position lies in the chunk
        std::vector<std::uint32_t> walls;     // wall boxes overlapping the chunk
        std::uint32_t neededUntil = 0;        // tick until which it stays active without a mover near
    };
    // One box of the merged walls; a fixture of wallBody_ while any chunk it overlaps is active.
    struct WallBox {
        Vec2 lo, hi;
        b2Fixture* fixture = nullptr;
        std::uint32_t activeChunks = 0;
    };
    std::vector<SolidChunk> solidChunks_;
    std::vector<WallBox> wallBoxes_;
    std::vector<std::uint32_t> activeChunks_;
    int solidChunksX_ = 1, solidChunksY_ = 1;
    // The hero's transform as the last step began: Box2D's sensor contacts report overlaps at that
    // moment, so pickups (which have no fixture) are tested there too (heroTouches).
    std::unique_ptr<b2Transform> heroStepStart_;

    // Entity slots, structure-of-arrays: per-tick passes touch only the lists below (movers, timed,
    // hurt), so their cost follows what moves or ticks, not the number of slots.
    std::vector<EntityKind> kind_;
    std::vector<MonsterKind> monsterKind_;
    std::vector<std::uint32_t> generation_;
    std::vector<std::uint8_t> alive_;
    std::vector<Vec2> positions_;            // every entity's position (movers: read back after each step)
    std::vector<b2Body*> body_;              // a body of its own: hero, monsters, bolts, sliding ice; else null
    std::vector<b2Fixture*> fixture_;        // a resting solid's fixture on its chunk body; else null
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
    std::vector<std::uint32_t> movers_;      // sorted slots with a body of their own (body_ not null)
    std::vector<std::uint32_t> timed_;       // sorted slots with a timer: bolts, monsters, eggs, generators
    std::vector<std::uint32_t> timedScan_;   // updateTimers' copy of timed_ (entities die during the pass)
    std::vector<std::uint32_t> hurt_;        // slots given kFlagHurt since the last mechanics()
    // Query acceleration: every live entity without a body of its own is in resting_; hero, monsters
    // and bolts are in moving_ (at their body positions after the last step); every sliding block is
    // in sliding_.
    StaticIndex resting_;
    StaticIndex moving_;
    std::vector<std::uint32_t> sliding_;
    std::vector<std::uint32_t> slidingScan_;  // updateBlocks' sorted copy of sliding_ (reused)
    bool forcesApplied_ = false;              // applyForce since the last step: clear forces after it
    // State-hash caches: hashCache_[i] is entityHash(i) while hashValid_[i]; only entities at rest
    // (in resting_) are ever marked valid, since Box2D changes the others every step. groupHash_[g] is
    // the combined word of group g's resting entities while groupHashValid_[g].
    mutable std::vector<std::uint64_t> hashCache_;
    mutable std::vector<std::uint8_t> hashValid_;
    mutable std::vector<std::uint64_t> groupHash_;
    mutable std::vector<std::uint8_t> groupHashValid_;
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
