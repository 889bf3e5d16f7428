// What the world's source files share: collision categories, body sizes, Box2D conversions, the contact buffer.
#pragma once

#include <box2d/box2d.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "world/world.hpp"

namespace deixis::game::world_detail {

// Collision categories. Ice blocks are static at rest and kinematic while sliding, so a sliding block
// never touches static bodies (walls, doors, generators, eggs, resting blocks): the grid decides where
// it stops.
inline constexpr std::uint16_t kCatWall = 1u << 0;
inline constexpr std::uint16_t kCatHero = 1u << 1;
inline constexpr std::uint16_t kCatMonster = 1u << 2;
inline constexpr std::uint16_t kCatBolt = 1u << 3;
inline constexpr std::uint16_t kCatPickup = 1u << 4;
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

// Wall fixtures have no entity: user data pointer 0. Entities store slot + 1.
inline std::uint32_t entityOf(b2Fixture* f) {
    const auto p = f->GetBody()->GetUserData().pointer;
    return p == 0 ? EntityId::kNone : static_cast<std::uint32_t>(p - 1);
}

inline b2Vec2 toB2(Vec2 v) { return {v.x, v.y}; }
inline Vec2 fromB2(const b2Vec2& v) { return {v.x, v.y}; }

inline int secondsToTicks(float s) { return static_cast<int>(std::lround(static_cast<double>(s) * kTickRate)); }

// Per-kind monster tuning relative to monster_speed; health in hit points.
inline constexpr float kKindSpeed[kMonsterKindCount] = {1.0f, 1.2f, 1.35f, 1.1f};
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
