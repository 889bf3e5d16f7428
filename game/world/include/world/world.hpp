// The deterministic game world: the entity table, the Box2D bridge and the game's rules behind one facade.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/hash.hpp"
#include "core/rng.hpp"
#include "core/tick_input.hpp"
#include "level/level.hpp"
#include "world/entity.hpp"
#include "world/entity_table.hpp"
#include "world/events.hpp"
#include "world/grid.hpp"
#include "world/heroes.hpp"

namespace deixis::game {

class TaskPool;

struct WorldState;

/// Targets of the shared grid distance fields (World::field). One BFS per target, rebuilt lazily.
enum class FieldTarget : std::uint8_t { Hero, Treasure, Food, Key, Potion, Exit };
inline constexpr int kFieldTargetCount = 6;

/// Where the heroes of `players` players start (1..kMaxPlayers), player 1 first: the level's hero starts
/// in their order, then, for players the level has no start for, the free floor cells nearest player 1's
/// start (a breadth-first walk from it, E N W S, over floor not walled off; a free cell is floor with
/// nothing placed on it and no other start). Fewer cells than players when the floor runs out.
std::vector<CellPos> heroStarts(const Level& level, int players);

/// The world of one run, built fresh from a Level (entities created in file order); identical level +
/// inputs give identical hashes. Non-copyable and non-movable (Box2D keeps pointers into it).
///
/// Inside (docs/architecture.md, "The world"): an EntityTable (one row per entity, per-kind side rows,
/// the hash cache), a Box2D bridge (bodies for what moves, chunk bodies for what rests), spatial
/// indexes, and one file per game rule. What costs per tick follows what moves, not the world's size.
/// Who moves the monsters is not the world's business: the Simulation (sim/simulation.hpp) runs the
/// NPC system between applyInput and physics, and it steers through the control functions below.
class World {
public:
    /// `players` heroes (1..kMaxPlayers; clamped): player k starts on the level's k-th hero start, or on
    /// free floor next to player 1 when the level has fewer (freeStartsNear).
    explicit World(const Level& level, int players = 1);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // --- The world's phases of a tick (Simulation::tick runs them in order, NPC phases in between) ----
    void beginTick();                  // forgets the last tick's events
    void applyInput(TickInput input);  // player 1's velocity, facing, firing, pushing
    void applyInputs(const PlayerInputs& inputs);  // every living hero's, in player order
    /// Level of detail, b2World::Step(1/60, the level's iterations), the movers read back. With a pool,
    /// the level of detail's per-monster work (distances, moves on the grid) runs in its parts; what
    /// makes or destroys bodies stays on this thread, in slot order, so any thread count gives the same
    /// hashes.
    void physics(TaskPool* pool = nullptr);
    void mechanics();                  // contacts, damage, pickups, doors, sliding ice, timers, the
                                       // outcome; then the tick's births; then tickCount + 1
    /// Everything that happened since beginTick (at tick 0: the level's own spawns), in order.
    const std::vector<WorldEvent>& events() const;

    // --- Read-only state (render, replay, stats) -------------------------------------------------------
    const Level& level() const { return level_; }
    const GameParams& params() const { return level_.params; }
    int width() const { return level_.width; }
    int height() const { return level_.height; }
    /// Current terrain (opened doors read as Floor).
    Tile tile(int x, int y) const { return grid().tile(x, y); }
    const Grid& grid() const;
    /// Ticks completed so far (0 before the first tick).
    std::uint32_t tickCount() const;
    Outcome outcome() const;
    /// Player 1's hero.
    HeroView hero() const { return hero(0); }
    /// The hero of player `player` + 1 (0-based, < heroes().size()).
    HeroView hero(int player) const;
    /// Heroes in play (1..kMaxPlayers).
    int players() const { return static_cast<int>(heroes().size()); }
    /// Every hero's side row, in player order.
    const HeroTable& heroes() const;

    /// The entity table: every entity's columns and side rows (the accessors below are its shorthands).
    const EntityTable& table() const { return entities_; }
    std::uint32_t entityCapacity() const { return entities_.capacity(); }
    bool aliveAt(std::uint32_t index) const { return entities_.aliveAt(index); }
    bool alive(EntityId id) const { return entities_.alive(id); }
    /// The player (0-based) whose hero is in slot `index`, or -1.
    int playerAt(std::uint32_t index) const;
    /// Snapshot of the entity in slot `index` (must be aliveAt).
    EntityView entity(std::uint32_t index) const;
    EntityView entity(EntityId id) const { return entity(id.index); }
    EntityId idAt(std::uint32_t index) const { return entities_.idAt(index); }
    EntityKind kindAt(std::uint32_t index) const { return entities_.kind(index); }
    MonsterKind monsterKindAt(std::uint32_t index) const { return entities_.monsterKind(index); }
    Vec2 positionAt(std::uint32_t index) const { return entities_.position(index); }
    /// Zero for entities without a body of their own (everything at rest).
    Vec2 velocityAt(std::uint32_t index) const { return entities_.velocity(index); }
    std::uint32_t flagsAt(std::uint32_t index) const { return entities_.flags(index); }
    std::int32_t healthAt(std::uint32_t index) const { return entities_.health(index); }
    float radiusAt(std::uint32_t index) const { return entities_.radius(index); }
    /// Live entities in slot order.
    std::vector<EntityId> entities() const;
    /// Live monsters in id order (kept up to date between steps; cheap).
    const std::vector<EntityId>& monsters() const { return entities_.monsterIds(); }
    /// Live monsters per MonsterKind.
    std::array<int, kMonsterKindCount> monsterCounts() const;
    /// Top speed of a monster kind in m/s (monster_speed scaled per kind).
    float monsterSpeed(MonsterKind kind) const;

    // --- Queries (NPC perception, autopilot) -----------------------------------------------------------
    /// Live entities of the given kinds whose centre lies within `radius` of `center` (distance
    /// sqrt(dx * dx + dy * dy) in floats, dx = x - center.x), sorted by distance then id. `out` is
    /// cleared first (pass a reused vector: no allocation in steady state). A negative or NaN radius
    /// finds nothing. Resting kinds come from a chunked index, moving ones (hero, monsters, bolts) from
    /// another one updated after each step, sliding blocks from a short list: the cost follows what is
    /// near, not the world size.
    void queryRadius(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// The same query answered by Box2D (b2World::QueryAABB for everything with a fixture) and a scan of
    /// every slot for the rest: the reference the tests hold queryRadius to.
    void queryRadiusBox2D(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// True when the segment from -> to crosses no wall, closed door or ice block (Box2D ray cast, and
    /// the same shape test for resting blockers whose chunk has no fixtures now). `ignore`: an entity
    /// slot whose own fixture does not block (the thing being looked at).
    bool lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore = EntityId::kNone) const;
    /// Whether a sliding ice block (other than `ignore`) lies near the segment a -> b (within its
    /// bounding box grown by a block's half diagonal): NPC sight asks lineOfSight only then.
    bool slidingBlockNear(Vec2 a, Vec2 b, std::uint32_t ignore = EntityId::kNone) const;
    /// The shared distance field to a target kind, rebuilt only when its sources (hero cell, item
    /// cells) or the grid change. Not thread-safe when it needs a rebuild: call it from one thread.
    const DistanceField& field(FieldTarget target) const;
    /// The cell containing a world position.
    static CellPos cellOf(Vec2 p) {
        return {static_cast<int>(p.x >= 0 ? p.x : p.x - 1.0f), static_cast<int>(p.y >= 0 ? p.y : p.y - 1.0f)};
    }
    static Vec2 cellCenter(CellPos c) { return {static_cast<float>(c.x) + 0.5f, static_cast<float>(c.y) + 0.5f}; }

    // --- Control (the NPC system's serial parts; tools and tests between ticks) -------------------------
    // Every function here asserts (Debug) that the world is not locked: see Lock.
    /// The world's one RNG: use it only in a fixed order (NPCs: in act's serial pass, in NPC order).
    Rng& rng();
    const Rng& rng() const;
    void setVelocity(EntityId id, Vec2 velocity);
    void applyForce(EntityId id, Vec2 force);  // newtons at the centre, for this step
    void setFacing(EntityId id, Vec2 facing);
    void setFlags(EntityId id, std::uint32_t set, std::uint32_t clear);
    /// A thief takes loot: the rule is the world's. Succeeds when `thief` is a live monster carrying
    /// nothing and `item` a live treasure or key; then the item is gone (a LootTaken event, then its
    /// Died), and the thief carries its kind (kFlagCarrying and a loot row): it drops the same where it
    /// dies. (The NPC system decides when to try.) `item` may also be a living hero: the thief robs it
    /// of a key if it has one, else of treasure_score points of its score (false when it has neither:
    /// heroCarriesLoot); a LootTaken event names the hero as its subject, with the points or 1 key.
    bool stealLoot(EntityId thief, EntityId item);
    /// Whether a thief touching hero row `hero` would take something (a key, or a treasure's worth of score).
    bool heroCarriesLoot(const HeroRow& hero) const {
        return hero.keys > 0 || (params().treasureScore > 0 && hero.score >= params().treasureScore);
    }
    /// A monster breaks an ice block it has been pushing: it is gone at once (a Died event with
    /// Cause::Broken). false when `block` is not a live block.
    bool breakBlock(EntityId by, EntityId block);
    /// Asks for a new entity, created at the end of the next tick with the tick's other births, in
    /// request order. For Monster, Generator and Egg, `monsterKind` selects the kind. For tools and tests.
    void requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position);
    /// A player joins mid-level (a controller's Start): a new hero, the next player, on the free floor
    /// nearest player 1 (the first living hero when player 1 is dead): a breadth-first walk from its
    /// cell, E N W S, over walkable cells, taking the first that is floor (not an exit) with no entity's
    /// centre within a metre. Between ticks; returns the new player (0-based), or -1 when kMaxPlayers
    /// already play, the run is decided, no hero is alive, or no free cell is reachable.
    int joinPlayer();
    /// Ends an entity as the next tick begins (its Died event is that tick's; its slot is freed at the
    /// tick's end). For tools and tests, between ticks.
    void requestKill(EntityId id);

    /// While a Lock lives, the world is locked: the NPC system holds one around its parallel parts
    /// (sense, think, act), which may only read the world, as Box2D's b2World::IsLocked guards its step.
    /// Every mutator (and every const function that fills a cache) asserts in Debug that it is not.
    class Lock {
    public:
        explicit Lock(const World& world) : world_(world) { world_.locked_ = true; }
        ~Lock() { world_.locked_ = false; }
        Lock(const Lock&) = delete;
        Lock& operator=(const Lock&) = delete;

    private:
        const World& world_;
    };
    bool locked() const { return locked_; }

    // --- Hashing -----------------------------------------------------------------------------------------
    /// Feeds everything about the world that matters into `hasher`: tick, outcome, RNG, the heroes'
    /// rows, doors opened, then every live entity (EntityTable::hashInto's layout, its caches filled here:
    /// one thread at a time). The Simulation adds the NPCs' minds after it (Simulation::stateHash).
    /// With a pool the moving entities are hashed on its threads: the same value.
    void hashInto(Hasher& hasher, TaskPool* pool = nullptr) const;
    /// hashInto with every entity rehashed from scratch (tests: the cache must never differ).
    void hashIntoUncached(Hasher& hasher) const;
    /// The per-entity parts of the hash, in slot order (replay verify names the entities that differ).
    std::vector<EntityState> entityStates() const;
    static constexpr std::uint32_t kHashGroupSlots = EntityTable::kHashGroupSlots;
    /// Bodies in the Box2D world (tests: things at rest add one per active chunk at most).
    int box2dBodyCount() const;

private:
    void hashWorld(Hasher& hasher, bool useCache, TaskPool* pool) const;
    bool robHero(EntityId thief, EntityId hero);
    std::optional<CellPos> freeCellNear(CellPos from) const;
    void assertUnlocked() const;

    struct FieldCache {
        DistanceField field;
        std::vector<CellPos> sources;  // what it was built from
        std::uint64_t gridVersion = 0;
        bool built = false;
    };

    Level level_;
    EntityTable entities_;
    std::unique_ptr<WorldState> state_;  // everything else (world_state.hpp, private to game/world)
    mutable std::array<FieldCache, kFieldTargetCount> fields_;
    mutable std::vector<CellPos> fieldSources_;
    mutable bool locked_ = false;
};

}  // namespace deixis::game
