// NPC perception vocabulary: sensor names, appraisal and the sliding-block path test.
#include "npc/npc_perception.hpp"

#include <cmath>

#include "level/monster_kinds.hpp"

namespace deixis::game {

const char* sensorName(int sensor) {
    static constexpr const char* kNames[kSensorCount] = {
        "hero", "monster", "treasure", "food", "key", "potion", "block", "egg", "generator",
        "visible", "heard", "near", "touching", "far", "nearest", "sliding", "in_path", "blocking", "watched",
        "lost", "struck", "quarry", "hurt_by", "has_loot", "hero_powered", "carrying", "hurt", "sees_hero", "sees_loot"};
    return sensor >= 0 && sensor < kSensorCount ? kNames[sensor] : "?";
}

AppraisalValue appraise(MonsterKind self, EntityKind kind, std::uint32_t flags, float distance, float radius,
                        bool heroPowered) {
    // What differs by kind is in its row (level/monster_kinds.hpp); threats are threats to everyone.
    const MonsterKindDef& me = monsterKindDef(self);
    AppraisalValue a{0.02f, 0.0f};
    switch (kind) {
        case EntityKind::Hero: a = {1.0f, heroPowered ? -1.0f : me.heroValence}; break;
        case EntityKind::Treasure:
        case EntityKind::Key: a = {me.loot.interest, me.loot.valence}; break;
        case EntityKind::Block:
            if (flags & kFlagSliding) a = {1.0f, -1.0f};
            else a = {me.restingIce.interest, me.restingIce.valence};
            break;
        default: break;
    }
    // Closer things matter more, but never drop below half: a far hero is still the hero.
    const float fade = radius > 0 ? 1.0f - 0.5f * std::fmin(distance / radius, 1.0f) : 1.0f;
    a.interest *= fade;
    return a;
}

float heroRivalry(MonsterKind self, bool hurtMe, bool carriesLoot) {
    const MonsterKindDef& me = monsterKindDef(self);
    return (hurtMe ? 0.5f : 0.0f) + (carriesLoot && me.loot.interest > 0 ? 0.5f * me.loot.interest : 0.0f);
}

bool gridLineOfSight(const Grid& grid, Vec2 from, Vec2 to) {
    const CellPos a = World::cellOf(from), b = World::cellOf(to);
    int x = a.x, y = a.y;
    const float dx = to.x - from.x, dy = to.y - from.y;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const float inf = 1e30f;
    const float tdx = dx != 0 ? std::fabs(1.0f / dx) : inf;
    const float tdy = dy != 0 ? std::fabs(1.0f / dy) : inf;
    float tx = dx != 0 ? (dx > 0 ? (static_cast<float>(x) + 1.0f - from.x) : (from.x - static_cast<float>(x))) * tdx : inf;
    float ty = dy != 0 ? (dy > 0 ? (static_cast<float>(y) + 1.0f - from.y) : (from.y - static_cast<float>(y))) * tdy : inf;
    const int steps = std::abs(b.x - a.x) + std::abs(b.y - a.y);
    for (int i = 0; i < steps; ++i) {
        if (tx < ty) {
            x += sx;
            tx += tdx;
        } else {
            y += sy;
            ty += tdy;
        }
        if (x == b.x && y == b.y) return true;
        if (grid.opaque(x, y) || grid.occupied(x, y)) return false;
    }
    return true;
}

bool inSlidingPath(Vec2 blockPos, Vec2 v, Vec2 p, float r) {
    const float speed = std::sqrt(v.x * v.x + v.y * v.y);
    if (speed < 0.5f) return false;
    const float ux = v.x / speed, uy = v.y / speed;
    const float rx = p.x - blockPos.x, ry = p.y - blockPos.y;
    const float along = rx * ux + ry * uy;
    const float lateral = std::fabs(rx * uy - ry * ux);
    // Lane: the block's half side (0.5) plus the body; ahead of it, within about a second of sliding.
    return along > -0.2f && along < 1.2f * speed + 1.0f && lateral < 0.5f + r + 0.1f;
}

}  // namespace deixis::game
