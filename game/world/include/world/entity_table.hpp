// The entity table: one row per entity (identity, position, flags, health, timer), per-kind side rows, and the state-hash cache they feed.
#pragma once

#include <cstdint>
#include <vector>

#include "core/hash.hpp"
#include "core/task_pool.hpp"
#include "core/tick_input.hpp"
#include "world/entity.hpp"
#include "world/grid.hpp"

namespace deixis::game {

// --- Per-kind side rows: fields only some kinds have (as Box2D v3 keeps shapes beside bodies) ---------

/// A monster's own fields.
struct MonsterRow {
    EntityId parent;            // the generator that spawned it (invalid for the level's own)
    std::int32_t cooldown = 0;  // ticks until it may hit again
};
/// A generator's spawning schedule (the level-wide values, or a Tiled object's own).
struct GeneratorRow {
    std::int32_t interval = 1;  // ticks between two spawns
    std::int32_t cap = 0;       // live children at most
};
/// An ice block's slide.
struct BlockRow {
    Direction slide = Direction::None;  // E, N, W or S while sliding
    EntityId pusher;                    // the hero who shoved it last (its crushes are credited to it)
};
/// The map cell a block, door, generator or egg claims (its owner in the world's cell table).
struct CellRow {
    CellPos cell;
};
/// A bolt's shooter (the hero its hits are credited to).
struct BoltRow {
    EntityId shooter;
};
/// What a thief carries (it drops the same kind where it dies).
struct LootRow {
    EntityKind item = EntityKind::Treasure;
};

/// Rows of one side table: dense rows plus the slot -> row map. Rows move when one is removed (swap
/// with the last), so iterate by slot lists where order matters, never by row.
template <class Row>
class KindRows {
public:
    static constexpr std::uint32_t kNone = 0xffffffffu;
    bool has(std::uint32_t slot) const { return slot < rowOf_.size() && rowOf_[slot] != kNone; }
    /// The row of `slot`, which must have one.
    const Row& operator[](std::uint32_t slot) const { return rows_[rowOf_[slot]]; }
    /// The row of `slot`, or a default row when it has none (what the hash reads for other kinds).
    Row get(std::uint32_t slot) const { return has(slot) ? (*this)[slot] : Row{}; }
    std::size_t size() const { return rows_.size(); }

private:
    friend class EntityTable;
    Row& edit(std::uint32_t slot) { return rows_[rowOf_[slot]]; }
    void add(std::uint32_t slot, Row row);
    void remove(std::uint32_t slot);

    std::vector<Row> rows_;
    std::vector<std::uint32_t> slotOf_;  // by row
    std::vector<std::uint32_t> rowOf_;   // by slot
};

/// Every entity of a world, structure of arrays: slots with {index, generation} handles (freed slots
/// are reused LIFO, so reuse is deterministic), the columns every entity has, the side rows of the
/// kinds that need more, and the sorted rosters the per-tick passes walk (their cost follows what moves
/// or ticks, not the number of slots).
///
/// It also owns the state-hash cache, and is the only code that writes what the hash reads: every
/// setter below drops the cached hash of the slot it writes (and its group's word), so no caller can
/// forget to. The one exception is syncMover: a moving entity's hash is never cached (Box2D changes it
/// every step), so its position and velocity are copied back after a step without touching the cache.
class EntityTable {
public:
    /// Slots per group of the hash's resting part (see hashInto).
    static constexpr std::uint32_t kHashGroupSlots = 256;

    // --- Identity -------------------------------------------------------------------------------------
    /// Number of slots, live or not: iterate 0..capacity() and skip !aliveAt(i).
    std::uint32_t capacity() const { return static_cast<std::uint32_t>(kind_.size()); }
    bool aliveAt(std::uint32_t i) const { return i < alive_.size() && alive_[i]; }
    bool alive(EntityId id) const { return aliveAt(id.index) && generation_[id.index] == id.generation; }
    EntityId idAt(std::uint32_t i) const { return {i, generation_[i]}; }
    EntityKind kind(std::uint32_t i) const { return kind_[i]; }
    MonsterKind monsterKind(std::uint32_t i) const { return monsterKind_[i]; }

    // --- Columns every entity has -----------------------------------------------------------------------
    Vec2 position(std::uint32_t i) const { return position_[i]; }
    /// Zero for entities at rest (no body of their own); a mover's as of the last step or setVelocity.
    Vec2 velocity(std::uint32_t i) const { return velocity_[i]; }
    float radius(std::uint32_t i) const { return radius_[i]; }
    Vec2 facing(std::uint32_t i) const { return facing_[i]; }
    std::int32_t health(std::uint32_t i) const { return health_[i]; }
    std::uint32_t flags(std::uint32_t i) const { return flags_[i]; }
    /// Ticks: egg until hatching, bolt until fizzling, generator until its next spawn.
    std::int32_t timer(std::uint32_t i) const { return timer_[i]; }
    /// Whether it has a Box2D body of its own (hero, monsters, bolts, sliding ice); else it rests.
    bool moving(std::uint32_t i) const { return moving_[i] != 0; }

    // --- Side rows --------------------------------------------------------------------------------------
    const KindRows<MonsterRow>& monsters() const { return monsterRows_; }
    const KindRows<GeneratorRow>& generators() const { return generatorRows_; }
    const KindRows<BlockRow>& blocks() const { return blockRows_; }
    const KindRows<CellRow>& cells() const { return cellRows_; }
    const KindRows<BoltRow>& bolts() const { return boltRows_; }
    const KindRows<LootRow>& loot() const { return lootRows_; }

    // --- Rosters (sorted) -------------------------------------------------------------------------------
    /// Live monsters in id order.
    const std::vector<EntityId>& monsterIds() const { return rosters_.monsters; }
    /// Slots with a body of their own, in slot order.
    const std::vector<std::uint32_t>& movers() const { return rosters_.movers; }
    /// Slots whose timer or cooldown runs every tick (bolts, monsters, eggs, generators), in slot order.
    const std::vector<std::uint32_t>& timed() const { return rosters_.timed; }

    // --- Births and deaths ------------------------------------------------------------------------------
    /// A live entity in a free slot (the last one freed, else a new one) with default columns, the side
    /// rows its kind has, and its place in the rosters. `moving`: whether it starts with a body of its own.
    std::uint32_t create(EntityKind kind, MonsterKind monsterKind, Vec2 position, bool moving);
    /// Ends entity `i` at once: it is no longer alive (every reader skips it), its side rows and roster
    /// places go; its slot stays taken until releaseRetired, so no slot is reused within a tick.
    void retire(std::uint32_t i);
    /// Frees the slots retired since the last call, in the order they were retired: the next creates
    /// reuse them last-freed first.
    void releaseRetired();

    // --- Setters (each drops slot i's cached hash) --------------------------------------------------------
    void setPosition(std::uint32_t i, Vec2 p);
    void setVelocity(std::uint32_t i, Vec2 v);
    void setRadius(std::uint32_t i, float r);
    void setFacing(std::uint32_t i, Vec2 f);
    void setHealth(std::uint32_t i, std::int32_t hp);
    void setFlags(std::uint32_t i, std::uint32_t set, std::uint32_t clear);
    void setTimer(std::uint32_t i, std::int32_t ticks);
    /// Starts or ends a body of its own (a block sliding or coming to rest): the rosters follow.
    void setMoving(std::uint32_t i, bool moving);
    void setCooldown(std::uint32_t i, std::int32_t ticks);
    void setParent(std::uint32_t i, EntityId generator);
    void setSchedule(std::uint32_t i, GeneratorRow schedule);
    void setSlide(std::uint32_t i, Direction d);
    /// Who shoved a block (not hashed: it only names whom a crush is credited to, and the scores are).
    void setPusher(std::uint32_t i, EntityId hero) { blockRows_.edit(i).pusher = hero; }
    void setCell(std::uint32_t i, CellPos cell);
    void setShooter(std::uint32_t i, EntityId hero);
    /// A monster picks up loot of kind `item` (it has none: kFlagCarrying is the caller's to set).
    void setLoot(std::uint32_t i, EntityKind item);
    /// A mover's position and velocity as Box2D has them after a step (no cache to drop: see the class).
    void syncMover(std::uint32_t i, Vec2 p, Vec2 v) {
        position_[i] = p;
        velocity_[i] = v;
    }

    // --- Hashing ----------------------------------------------------------------------------------------
    /// Slot i's part of the state hash: id, generation, kinds, position, velocity, angle, facing,
    /// health, flags, timer, cooldown, parent, slide, cell, carried loot (zeros for the fields its kind
    /// lacks).
    std::uint64_t entityHash(std::uint32_t i) const;
    /// Every live entity into `hasher`, in hashInto's layout: per group of kHashGroupSlots slots in slot
    /// order, one word combining the hashes of the group's resting entities; then each mover's hash in
    /// slot order. With `useCache`, a group's word and a resting entity's hash are reused until one of
    /// the setters writes that entity (the caches are filled here: one thread at a time). With a pool,
    /// the movers' hashes are computed on its threads first: the same value, any thread count.
    void hashInto(Hasher& hasher, bool useCache, TaskPool* pool = nullptr) const;

private:
    struct Rosters {
        std::vector<EntityId> monsters;
        std::vector<std::uint32_t> movers;
        std::vector<std::uint32_t> timed;
    };
    struct HashCache {
        std::vector<std::uint64_t> entity;  // entityHash(i) while entityValid[i] (resting entities only)
        std::vector<std::uint8_t> entityValid;
        std::vector<std::uint64_t> group;   // group g's combined word while groupValid[g]
        std::vector<std::uint8_t> groupValid;
    };
    /// Drops slot i's cached hash and its group's word.
    void invalidateHash(std::uint32_t i) {
        cache_.entityValid[i] = 0;
        cache_.groupValid[i / kHashGroupSlots] = 0;
    }
    std::uint64_t groupHash(std::uint32_t group, bool useCache) const;

    std::vector<EntityKind> kind_;
    std::vector<MonsterKind> monsterKind_;
    std::vector<std::uint32_t> generation_;
    std::vector<std::uint8_t> alive_;
    std::vector<Vec2> position_;
    std::vector<Vec2> velocity_;
    std::vector<float> radius_;
    std::vector<Vec2> facing_;
    std::vector<std::int32_t> health_;
    std::vector<std::uint32_t> flags_;
    std::vector<std::int32_t> timer_;
    std::vector<std::uint8_t> moving_;
    std::vector<std::uint32_t> freeSlots_;  // LIFO: deterministic reuse
    std::vector<std::uint32_t> retired_;    // ended this tick, slots not yet free
    KindRows<MonsterRow> monsterRows_;
    KindRows<GeneratorRow> generatorRows_;
    KindRows<BlockRow> blockRows_;
    KindRows<CellRow> cellRows_;
    KindRows<BoltRow> boltRows_;
    KindRows<LootRow> lootRows_;
    Rosters rosters_;
    mutable HashCache cache_;
    mutable std::vector<std::uint64_t> moverHashes_;  // hashInto with a pool: entityHash of movers()[k]
};

}  // namespace deixis::game
