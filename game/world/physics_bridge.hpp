// The Box2D bridge: bodies of the moving entities, resting solids and walls as fixtures of chunk bodies, the step, contacts and ray casts.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "level/level.hpp"
#include "world/entity_table.hpp"

namespace deixis::game {

// Collision categories. Ice blocks are fixtures of a static chunk body at rest and kinematic bodies
// while sliding, so a sliding block never touches static bodies (walls, doors, generators, eggs,
// resting blocks): the grid decides where it stops. Pickups have no fixture (bit 4 is unused).
inline constexpr std::uint16_t kCatWall = 1u << 0;
inline constexpr std::uint16_t kCatHero = 1u << 1;
inline constexpr std::uint16_t kCatMonster = 1u << 2;
inline constexpr std::uint16_t kCatBolt = 1u << 3;
inline constexpr std::uint16_t kCatBlock = 1u << 5;
inline constexpr std::uint16_t kCatDoor = 1u << 6;
inline constexpr std::uint16_t kCatGenerator = 1u << 7;
inline constexpr std::uint16_t kCatEgg = 1u << 8;
inline constexpr std::uint16_t kSightBlockers = kCatWall | kCatDoor | kCatBlock;

/// Side in metres of the chunks whose static bodies carry the resting solids' fixtures: small, so the
/// active chunks hug what moves (their fixtures are the broadphase's work) and adding or removing one
/// fixture (which walks its body's fixture and contact lists) stays cheap; not so small that the step
/// walks many chunk bodies.
inline constexpr int kSolidChunkSide = 8;
/// A chunk is active while the square around a moving thing, its radius plus a margin, overlaps it. No
/// resting solid reaches more than 0.5 m past its chunk, so a margin of 0.5 m plus the farthest anything
/// moves in one step puts both fixtures of every pair that could touch in the coming step into Box2D
/// before the step begins. At the default speeds nothing moves 0.2 m in a step; the margin is at least
/// kActivationMargin, and grows with the speeds a level sets (activationMargin).
inline constexpr float kActivationMargin = 2.0f;
/// Ticks a chunk stays active after the last mover left its margin (no flicker at a crowd's edge).
inline constexpr std::uint32_t kActivationLinger = 120;

/// How each kind of entity is built in Box2D, from its row in kEntityKinds and the level's sizes.
struct BodySpec {
    b2BodyType type = b2_staticBody;  // of its own body, when it has one
    bool circle = true;
    float size = 0;            // circle radius, or half side of the square
    float shapeInset = 0;      // the square fixture is this much smaller than its tile
    std::uint16_t category = 0, mask = 0;
    bool sensor = false;       // reports overlaps, never shoves
    bool bullet = false;
    float density = 1.0f;
};
BodySpec bodySpec(EntityKind kind, const GameParams& params);

/// A begin-contact of the last step, by entity handle (walls: an invalid id, sorting last).
struct ContactPair {
    EntityId a, b;  // a < b in id order
};

/// Everything Box2D knows about a world, and the only code that talks to Box2D. Only moving things have
/// a Box2D body of their own: Box2D 2.4's step walks every body, static ones included. Resting solids
/// (ice at rest, doors, generators, eggs) are fixtures on one static body per 8 m chunk, present only
/// while something that moves is near that chunk (else they would still cost every step's broadphase
/// queries), and so are the wall boxes: nothing can touch them otherwise, and line of sight tests the
/// absent ones' shapes directly. Pickups are not in Box2D at all.
///
/// Non-copyable and non-movable (Box2D keeps pointers into it). Bodies are created in call order, so
/// the world must call it in a deterministic order.
class PhysicsBridge {
public:
    PhysicsBridge(const Level& level, EntityTable& entities);
    ~PhysicsBridge();
    PhysicsBridge(const PhysicsBridge&) = delete;
    PhysicsBridge& operator=(const PhysicsBridge&) = delete;

    /// Gives entity `i` its Box2D presence at its position, as its kind and table row ask: a body of its
    /// own (moving), membership of its solid chunk (resting solids: a fixture while the chunk is
    /// active), or none (pickups). detach removes whichever it has.
    void attach(std::uint32_t i);
    void detach(std::uint32_t i);
    /// A resting block starts sliding at `velocity` (a kinematic body of its own), or stops at its
    /// table position (back onto its chunk body). The table's moving flag follows.
    void startSliding(std::uint32_t block, Vec2 velocity);
    void stopSliding(std::uint32_t block);
    /// Simulation level of detail (physics_lod.cpp decides when): a monster leaves the step (its body
    /// goes; it stays a mover of the table, which the world then moves on the grid) or rejoins it (a
    /// body again, at its table position and velocity). Bodies are destroyed rather than disabled:
    /// Box2D 2.4's step walks every body in its list, enabled or not.
    void leaveStep(std::uint32_t monster);
    void rejoinStep(std::uint32_t monster);
    bool inStep(std::uint32_t i) const { return i < body_.size() && body_[i]; }

    /// Velocity and force of a dynamic body (hero, monsters); others ignore them. setVelocity also
    /// writes the table (and is all a monster out of the step gets; it feels no forces).
    void setVelocity(std::uint32_t i, Vec2 velocity);
    void applyForce(std::uint32_t i, Vec2 force);
    /// A step in three calls (World::physics runs other threads' work beside solve):
    /// beginStep activates the chunks near movers and remembers each hero's transform (pickups are
    /// tested there: see overlapsAtStepStart); solve steps b2World(1/60) with the level's iterations
    /// (8, 3 by default) and touches nothing outside Box2D but the contact list; endStep copies the
    /// bodies' positions and velocities back into the table (movers out of the step are the world's).
    void beginStep(std::uint32_t tick, float activationMargin, const std::vector<std::uint32_t>& heroes);
    void solve();
    void endStep();

    /// The begin-contacts of the last step, sorted by the pair of ids (so the order never depends on
    /// Box2D's internal pair order). Cleared by the next step.
    const std::vector<ContactPair>& contacts();
    /// Entities whose fixtures touch slot i's body now (its Box2D contact list), unsorted.
    void touching(std::uint32_t i, std::vector<std::uint32_t>& out) const;
    /// Whether hero `i`'s shape, where it was as the last step began, overlaps a pickup at `at`: a Box2D
    /// sensor contact's touching state is its b2TestOverlap at the start of the step (b2Contact::Update
    /// runs in Collide, before the solver moves anything), so this picks the same pickups on the same
    /// tick as a sensor fixture would.
    bool overlapsAtStepStart(std::uint32_t hero, Vec2 at, float radius) const;
    /// Where hero `i` was as the last step began.
    Vec2 stepStart(std::uint32_t hero) const;

    /// True when the segment crosses no wall, closed door or ice block (see World::lineOfSight).
    bool lineOfSight(Vec2 from, Vec2 to, std::uint32_t ignore) const;
    /// Every live entity with a fixture whose centre lies within `radius` (World::queryRadiusBox2D).
    void queryFixtures(Vec2 center, float radius, KindMask kinds, std::vector<Neighbor>& out) const;
    /// Whether slot i has a fixture now (its own body's, or its chunk's while active).
    bool inBox2D(std::uint32_t i) const { return i < body_.size() && (body_[i] || fixture_[i]); }
    int bodyCount() const { return world_->GetBodyCount(); }

private:
    struct ContactListener;
    struct SolidChunk {
        b2Body* body = nullptr;             // while active: at the chunk's corner
        std::vector<std::uint32_t> solids;  // resting solids whose position lies in the chunk
        std::vector<std::uint32_t> walls;   // wall boxes overlapping the chunk
        std::uint32_t neededUntil = 0;      // tick until which it stays active without a mover near
    };
    // One box of the merged walls; a fixture of wallBody_ while any chunk it overlaps is active.
    struct WallBox {
        Vec2 lo, hi;
        b2Fixture* fixture = nullptr;
        std::uint32_t activeChunks = 0;
    };
    // The columns x0..x1 and rows y0..y1 of the solid chunks a box overlaps (clamped to the map).
    struct ChunkRange {
        std::uint32_t x0, y0, x1, y1;
    };

    std::uint32_t chunkAt(Vec2 p) const;
    ChunkRange chunksIn(Vec2 lo, Vec2 hi) const;
    void activateChunk(std::uint32_t chunk);
    void deactivateChunk(std::uint32_t chunk);
    void activateNearMovers(std::uint32_t tick, float margin);
    void buildWalls(const Level& level);
    void addWallBox(Vec2 lo, Vec2 hi);
    void grow(std::uint32_t slot);

    const GameParams params_;
    EntityTable& entities_;
    std::unique_ptr<b2World> world_;
    std::unique_ptr<ContactListener> listener_;
    b2Body* wallBody_ = nullptr;
    std::vector<SolidChunk> chunks_;
    std::vector<WallBox> wallBoxes_;
    std::vector<std::uint32_t> activeChunks_;
    int chunksX_ = 1, chunksY_ = 1;
    std::vector<b2Body*> body_;        // by slot: a body of its own, else null
    std::vector<b2Fixture*> fixture_;  // by slot: a resting solid's fixture on its chunk body, else null
    std::vector<b2Transform> stepStart_;  // by slot (heroes only): the transform as the last step began
    bool forcesApplied_ = false;       // applyForce since the last step: clear forces after it
};

}  // namespace deixis::game
