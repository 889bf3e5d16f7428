// NPC perception vocabulary: the sensory predicates a brain may declare, per-slot object records, appraisal.
#pragma once

#include <cstdint>

#include "world/world.hpp"

namespace deixis::game {

/// Every sensor the NPC system writes. Unary ones (one bit per working-memory slot) come first, then
/// the nullary state predicates. The brain reference in the README lists them with their meaning.
enum Sensor : int {
    kSenseHero, kSenseMonster, kSenseTreasure, kSenseFood, kSenseKey, kSensePotion, kSenseBlock, kSenseEgg,
    kSenseGenerator,
    kSenseVisible,   // in line of sight and in the gaze cone (or close) at the last full sense
    kSenseHeard,     // the hero within perception radius, walls or not (Gauntlet monsters home in)
    kSenseNear,      // centre distance <= 1.5 m
    kSenseTouching,  // bodies (almost) in contact
    kSenseFar,       // distance >= 0.75 * perception radius
    kSenseNearest,   // the closest slot holding an object of the same kind
    kSenseSliding,   // an ice block in motion
    kSenseInPath,    // a sliding block heading at this NPC (within its lane, ahead of it)
    kSenseBlocking,  // a resting block between this NPC and the hero it is after
    kSenseWatched,   // inside the NPC's gaze cone right now
    kSenseLost,      // the hero, out of sight and hearing, and its last seen place reached or stale
    kSenseStruck,    // this monster's melee blow landed on it in the last tick
    kSenseQuarry,    // the one hero appraisal ranks first among the heroes in mind ("the hero I chase")
    kSenseHurtBy,    // the hero whose bolt (or trampling) last hurt this NPC
    kSenseHasLoot,   // a hero with something a thief can take (a key, or a treasure's worth of score)
    kFirstNullary,
    kSenseHeroPowered = kFirstNullary,  // the quarry (with no hero in mind: any hero) is powered up
    kSenseCarrying,                     // this NPC holds loot (thieves)
    kSenseHurt,                         // health below what it spawned with
    kSenseSeesHero,                     // some slot holds the hero, visible or heard
    kSenseSeesLoot,                     // some slot holds visible treasure or a key
    kSensorCount
};
/// The predicate name a brain declares for a sensor ("hero", "in_path", "hero_powered", ...).
const char* sensorName(int sensor);
inline constexpr bool sensorIsNullary(int sensor) { return sensor >= kFirstNullary; }

/// Perception tunables (metres, ticks).
inline constexpr float kNearDistance = 1.5f;
inline constexpr float kTouchSlack = 0.02f;    // added to the radii sum for touching/1 (Box2D contact)
inline constexpr float kFarFraction = 0.75f;   // far/1 threshold as a fraction of perception radius
inline constexpr float kGazeCosine = 0.5f;     // gaze cone half-angle 60 degrees
inline constexpr float kPeripheral = 0.4f;     // fraction of perception radius seen outside the cone
inline constexpr std::uint32_t kLostTicks = 300;  // a hero unseen this long is lost (5 s)
inline constexpr int kMaxKept = 16;            // candidates kept per full sense (after appraisal)
inline constexpr float kHeroStickiness = 0.1f; // co-op: appraisal a one-hero brain's hero in mind is ahead by

/// Where an NPC is and what it is doing between ticks (one per NPC, SoA vector element).
struct NpcBody {
    Vec2 position;
    Vec2 velocity;
    Vec2 facing{1, 0};
    float radius = 0.35f;
    std::int32_t startHealth = 0;
    std::int32_t health = 0;
    std::int32_t wanderTicks = 0;   // ticks until a new wander heading
    std::uint8_t wanderDir = 0;     // 0..7, kNeighbourDx/Dy order
    std::uint8_t carrying = 0;
    EntityId hurtBy;                // the hero who last hurt it (NpcSystem::track, from DamageDealt events)
    std::int32_t pushTicks = 0;     // ticks pushed against the same block
    std::uint32_t pushTarget = 0xffffffffu;
    std::uint8_t fresh = 1;         // never fully sensed yet
    std::uint8_t afraid = 0;        // kFlagAfraid as last set on the entity
    std::uint8_t steering = 0;      // act chose a velocity (steer) to write to the body this tick
    std::uint8_t turned = 0;        // act changed the facing: write it to the entity this tick
    std::uint8_t scared = 0;        // act changed `afraid`: write kFlagAfraid to the entity this tick
    EntityId struck;                // whom this monster's blow hit in the last tick (track), for struck/1
    Vec2 steer;
};

/// What the NPC knows about the object in one working-memory slot.
struct SlotObject {
    EntityId id;                 // invalid when the slot is empty
    EntityKind kind = EntityKind::Hero;
    float radius = 0;
    Vec2 position;               // last known (current for the hero, sliding blocks and monsters)
    Vec2 velocity;
    float distance = 0;          // from the NPC this tick
    std::uint32_t seenTick = 0;  // last tick it was visible (or heard)
    std::uint8_t sliding = 0;
};

/// One perceived object kept after appraisal in a full sense.
struct Candidate {
    EntityId id;
    EntityKind kind = EntityKind::Hero;
    float distance = 0;
    float interest = 0, valence = 0;
    std::uint8_t sight = 0;  // in line of sight and gaze (set during the full sense)
};

/// Interest (monitoring priority, 0..1) and valence (-1 threat .. +1 desire) of an object for an NPC of
/// `self` kind: the hero matters to everyone (a threat while powered), and the rest as the kind's row
/// says (level/monster_kinds.hpp: thieves want loot, sno-bees watch ice); a sliding block threatens
/// everyone; interest fades with distance.
struct AppraisalValue {
    float interest = 0, valence = 0;
};
AppraisalValue appraise(MonsterKind self, EntityKind kind, std::uint32_t flags, float distance, float radius,
                        bool heroPowered);
/// With more than one hero in play, how much more interesting one hero is than its distance alone makes
/// it: the hero who hurt this NPC last (+0.5) and, for kinds that want loot, a hero carrying keys (half
/// the kind's loot interest). 0 in a one-hero run, so single-player appraisal is unchanged.
float heroRivalry(MonsterKind self, bool hurtMe, bool carriesLoot);

/// Line of sight over the tile grid: a DDA walk (Amanatides-Woo) from `from` to `to` through the cells
/// the segment crosses, blocked by walls, closed doors and occupied cells (resting ice blocks, also
/// generators and eggs); the two end cells do not count, so an NPC sees the block it stands next to.
/// Exact for those tile-aligned blockers at O(cells crossed), where a Box2D ray cast walks the body
/// tree. Sliding blocks (mid-cell, moving) are not on the grid: NpcSystem adds a Box2D ray cast when
/// one slides near the line (World::slidingBlockNear, World::lineOfSight).
bool gridLineOfSight(const Grid& grid, Vec2 from, Vec2 to);

/// Whether a block sliding with `blockVelocity` from `blockPos` will run over something at `p` of radius r.
bool inSlidingPath(Vec2 blockPos, Vec2 blockVelocity, Vec2 p, float r);

}  // namespace deixis::game
