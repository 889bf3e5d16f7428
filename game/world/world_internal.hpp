// What the world's source files share: collision categories, body specs, Box2D conversions, the contact buffer.
#pragma once

#include <box2d/box2d.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "world/world.hpp"

namespace deixis::game::world_detail {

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

inline constexpr float kBoltRadius = 0.12f;
inline constexpr float kPickupRadius = 0.3f;
inline constexpr float kEggRadius = 0.3f;
inline constexpr float kSquareHalf = 0.5f;      // blocks and doors fill their tile
inline constexpr float kGeneratorHalf = 0.45f;

// Side in metres of the chunks whose static bodies carry the resting solids' fixtures: small, so the
// active chunks hug what moves (their fixtures are the broadphase's work) and adding or removing one
// fixture (which walks its body's fixture and contact lists) stays cheap; not so small that the step
// walks many chunk bodies.
inline constexpr int kSolidChunkSide = 8;
/// Where the static body of solid chunk (cx, cy) sits: its corner.
inline b2Vec2 chunkCorner(std::uint32_t cx, std::uint32_t cy) {
    return {static_cast<float>(cx * kSolidChunkSide), static_cast<float>(cy * kSolidChunkSide)};
}
// A chunk is active while the square around a moving thing, its radius plus a margin, overlaps it. No
// resting solid reaches more than 0.5 m past its chunk, so a margin of 0.5 m plus the farthest anything
// moves in one step puts both fixtures of every pair that could touch in the coming step into Box2D
// before the step begins. At the default speeds nothing moves 0.2 m in a step; the margin is at least
// kActivationMargin, and grows with the speeds a level sets (activationMargin).
inline constexpr float kActivationMargin = 2.0f;
// Ticks a chunk stays active after the last mover left its margin (no flicker at a crowd's edge).
inline constexpr std::uint32_t kActivationLinger = 120;

// Every entity fixture stores its slot + 1 in its own user data (a chunk body holds many entities);
// wall fixtures have no entity: 0.
inline std::uint32_t entityOf(b2Fixture* f) {
    const auto p = f->GetUserData().pointer;
    return p == 0 ? EntityId::kNone : static_cast<std::uint32_t>(p - 1);
}
/// The entity on the other side of a contact from `self` (kNone for walls).
inline std::uint32_t otherEntity(b2Contact* c, const b2Body* self) {
    return entityOf(c->GetFixtureA()->GetBody() == self ? c->GetFixtureB() : c->GetFixtureA());
}

/// How each kind of entity is built in Box2D (see hasOwnBody, hasFixture).
struct BodySpec {
    b2BodyType type = b2_staticBody;  // of its own body, when it has one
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
BodySpec bodySpec(EntityKind kind, const GameParams& params);

/// Pickups have no fixture at all: only the hero touches them, and its overlaps come from the resting
/// index. Everything else has one.
inline bool hasFixture(EntityKind k) { return (kindBit(k) & kPickupKinds) == 0; }
/// Moving things have a body of their own: Box2D steps them. Resting solids share their chunk's body.
inline bool hasOwnBody(EntityKind k, std::uint32_t flags) {
    return k == EntityKind::Hero || k == EntityKind::Monster || k == EntityKind::Bolt ||
           (k == EntityKind::Block && (flags & kFlagSliding));
}
/// The Box2D shape of a resting solid at `position`, as a fixture of the chunk body at `corner`: built
/// the same way for its fixture and for line of sight while its chunk has none.
struct SolidShape {
    b2CircleShape circle;
    b2PolygonShape box;
    bool round = false;
    const b2Shape* get() const { return round ? static_cast<const b2Shape*>(&circle) : &box; }
};
SolidShape solidShape(const BodySpec& spec, b2Vec2 position, b2Vec2 corner);

/// A wall box from (x0, y0) to (x1, y1), as a fixture of the wall body (at the origin).
inline b2PolygonShape wallShape(Vec2 lo, Vec2 hi) {
    b2PolygonShape box;
    box.SetAsBox((hi.x - lo.x) * 0.5f, (hi.y - lo.y) * 0.5f, b2Vec2((lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f), 0.0f);
    return box;
}

/// Kinds whose timer or cooldown runs every tick (updateTimers).
inline bool isTimed(EntityKind k) {
    return k == EntityKind::Bolt || k == EntityKind::Monster || k == EntityKind::Egg || k == EntityKind::Generator;
}

inline b2Vec2 toB2(Vec2 v) { return {v.x, v.y}; }
inline Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

inline int secondsToTicks(float s) { return static_cast<int>(std::lround(static_cast<double>(s) * kTickRate)); }

// Per-kind monster tuning relative to monster_speed; health in hit points.
inline constexpr float kKindSpeed[kMonsterKindCount] = {1.0f, 1.2f, 1.35f, 1.1f};

/// The activation margin for a level's speeds: the fastest mover's step (bolts, the hero, monsters of
/// the fastest kind) plus 0.5 m of reach and 0.5 m of slack, and never under kActivationMargin.
inline float activationMargin(const GameParams& p) {
    float fastest = std::fmax(p.heroSpeed, p.boltSpeed);
    for (float scale : kKindSpeed) fastest = std::fmax(fastest, p.monsterSpeed * scale);
    return std::fmax(kActivationMargin, 1.0f + fastest * kTickSeconds);
}
inline constexpr std::int32_t kKindHealth[kMonsterKindCount] = {2, 1, 1, 2};

/// 4-way direction (TickInput 1 E, 3 N, 5 W, 7 S) nearest to a facing vector; horizontal wins ties.
inline std::uint8_t cardinal(Vec2 f) {
    if (std::fabs(f.x) >= std::fabs(f.y)) return f.x >= 0 ? 1 : 5;
    return f.y >= 0 ? 3 : 7;
}
inline CellPos cardinalStep(std::uint8_t dir) {
    switch (dir) {
        case 1: return {1, 0};
        case 3: return {0, 1};
        case 5: return {-1, 0};
        default: return {0, -1};
    }
}

}  // namespace deixis::game::world_detail

namespace deixis::game {

/// Buffers BeginContact events (entity handles only, never contact pointers) so mechanics() can process
/// them after Step, sorted, with bodies safe to destroy.
struct World::ContactListener final : b2ContactListener {
    struct Event {
        EntityId a, b;  // a < b in id order; walls have index kNone and sort last
    };
    std::vector<Event> events;
    const World* world = nullptr;

    void BeginContact(b2Contact* contact) override {
        const std::uint32_t ia = world_detail::entityOf(contact->GetFixtureA());
        const std::uint32_t ib = world_detail::entityOf(contact->GetFixtureB());
        EntityId a = ia == EntityId::kNone ? EntityId{} : world->idAt(ia);
        EntityId b = ib == EntityId::kNone ? EntityId{} : world->idAt(ib);
        if (b < a) std::swap(a, b);
        events.push_back({a, b});
    }
};

}  // namespace deixis::game
